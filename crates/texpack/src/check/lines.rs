//! What the Motomura line rules share: the finding shape, with the ink
//! thresholds of `cel-ink` (CONVENTIONS §6: 1 is paper, 0 is full ink) in
//! its values.

use cel_ink::{FULL_INK_UP_TO, INK_BELOW, PAPER_FROM};
use cel_report::{Field, Finding, Location, Shape};

use super::{first_texel, rules};

/// The keys of the `values` of every line rule.
pub(crate) const VALUES: &[Field] = &[
    super::CHANNEL_KEY,
    Field::new(
        "inkBelow",
        Shape::Number,
        "a texel below this is ink (1 is paper, 0 full ink)",
    ),
    Field::new("paperFrom", Shape::Number, "a texel from this up is paper"),
    Field::new(
        "fullInkUpTo",
        Shape::Number,
        "a texel up to this is full ink",
    ),
];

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
        "inkBelow": INK_BELOW, "paperFrom": PAPER_FROM, "fullInkUpTo": FULL_INK_UP_TO,
    }))
    .with_hint(hint)
    .with_location(location)
}
