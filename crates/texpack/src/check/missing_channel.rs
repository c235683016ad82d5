//! Rule `TEX_MISSING_CHANNEL`: the preset reads a channel the file does not
//! have, and gives no constant for it.

use cel_report::{Field, Finding, Shape};

use super::{codes, rules, ChannelView, Marks};

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    super::CHANNEL_KEY,
    super::SLOT_KEY,
    Field::new("channels", Shape::Count, "the channels the file has"),
];

/// The finding, if the channel is missing and the slot has no constant.
pub fn check(view: &ChannelView, _marks: &mut Marks) -> Option<Finding> {
    if view.plane.is_some() || view.slot.constant.is_some() {
        return None;
    }
    let (ch, name) = (view.ch, &view.slot.name);
    Some(
        rules::finding(
            codes::MISSING_CHANNEL,
            format!(
                "the preset puts `{name}` in channel {}, but the file has {} channel(s) and no {}",
                ch.to_ascii_uppercase(),
                view.channels,
                ch.to_ascii_uppercase()
            ),
        )
        .with_values(
            serde_json::json!({ "channel": ch.to_string(), "slot": name, "channels": view.channels }),
        )
        .with_hint("save the texture as RGBA"),
    )
}
