//! What the Motomura line rules share (CONVENTIONS §6: 1 is paper, 0 is full
//! ink): the thresholds that sort texels into ink, touched and paper, and the
//! finding shape. Texels outside the texture count as paper (no wrap-around).

use cel_report::{Finding, Location, Severity};

use super::first_texel;

/// A texel darker than this is ink: where bilinear filtering draws the line's edge.
pub const INK_BELOW: f32 = 0.5;
/// A texel darker than this is touched by a line (paper is at least this light).
pub const PAPER_FROM: f32 = 0.9;
/// A texel at most this light is full ink (a line at least ~one texel wide covers it).
pub const FULL_INK_UP_TO: f32 = 0.1;

/// Which texels are ink.
pub fn ink(values: &[f32]) -> Vec<bool> {
    values.iter().map(|&v| v < INK_BELOW).collect()
}

/// `hit[x, y]`, with everything outside the texture false.
pub fn at(hit: &[bool], width: u32, height: u32, x: i64, y: i64) -> bool {
    x >= 0
        && y >= 0
        && x < i64::from(width)
        && y < i64::from(height)
        && hit[y as usize * width as usize + x as usize]
}

/// A line finding for channel `ch`: `what` says what the places are.
pub fn finding(code: &str, ch: char, what: &str, location: Location, hint: &str) -> Finding {
    Finding::new(
        code,
        Severity::Warning,
        format!(
            "channel {} (lines): {} of {} texels {what}, {}",
            ch.to_ascii_uppercase(),
            location.count,
            location.total,
            first_texel(&location)
        ),
    )
    .with_values(serde_json::json!({
        "channel": ch.to_string(),
        "ink_below": INK_BELOW, "paper_from": PAPER_FROM, "full_ink_up_to": FULL_INK_UP_TO,
    }))
    .with_hint(hint)
    .with_location(location)
}
