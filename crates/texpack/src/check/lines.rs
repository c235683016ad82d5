//! What the Motomura line rules share: the finding shape, with the ink
//! thresholds of `cel-ink` (CONVENTIONS §6: 1 is paper, 0 is full ink) in
//! its values.

use cel_ink::{FULL_INK_UP_TO, INK_BELOW, PAPER_FROM};
use cel_report::{Finding, Location};

use super::{first_texel, rules};

/// A line finding for channel `ch`: `what` says what the places are.
pub fn finding(code: &str, ch: char, what: &str, location: Location, hint: &str) -> Finding {
    rules::finding(
        code,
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
