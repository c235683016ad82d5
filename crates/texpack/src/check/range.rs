//! Rule `TEX_OUT_OF_RANGE`: every stored value of a slot within the slot's
//! declared range, with half a sample step of slack for quantisation. One
//! finding per channel, listing the texels.

use cel_report::{Field, Finding, Shape};

use super::{codes, first_texel, rules, texel_location, ChannelView, Marks};

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    super::CHANNEL_KEY,
    super::SLOT_KEY,
    Field::new(
        "range",
        Shape::Tuple(2, &Shape::Number),
        "the range the preset declares for the slot",
    ),
    Field::new(
        "minSeen",
        Shape::Number,
        "the smallest value outside the range",
    ),
    Field::new(
        "maxSeen",
        Shape::Number,
        "the largest value outside the range",
    ),
];

/// The finding for the channel, if any value is out of its slot's range.
pub fn check(view: &ChannelView, marks: &mut Marks) -> Option<Finding> {
    let (ch, slot, values) = (view.ch, view.slot, &view.values);
    let plane = view.plane.as_ref()?;
    let slack = 0.5 / f32::from(plane.depth.max());
    let [lo, hi] = slot.range;
    let hit: Vec<bool> = values
        .iter()
        .map(|&v| v < lo - slack || v > hi + slack)
        .collect();
    let location = texel_location(&hit, plane.width);
    if location.count == 0 {
        return None;
    }
    marks.set_where(&hit, Marks::OUT_OF_RANGE);
    let (min, max) = values
        .iter()
        .zip(&hit)
        .filter(|(_, &h)| h)
        .fold((f32::MAX, f32::MIN), |(a, b), (&v, _)| (a.min(v), b.max(v)));
    Some(
        rules::finding(
            codes::OUT_OF_RANGE,
            format!(
                "channel {} ({}): {} of {} texels outside [{lo}, {hi}], {}",
                ch.to_ascii_uppercase(),
                slot.name,
                location.count,
                location.total,
                first_texel(&location)
            ),
        )
        .with_values(serde_json::json!({
            "channel": ch.to_string(), "slot": slot.name, "range": [lo, hi],
            "minSeen": min, "maxSeen": max,
        }))
        .with_hint(
            "check that the right map is in this channel and that it was not colour-converted",
        )
        .with_location(location),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Depth, Plane, Preset};

    #[test]
    fn opaque_alpha_slot_flags_only_translucent_texels() {
        let preset = Preset::builtin("orm").unwrap();
        let profile = cel_profile::Profile::ggxrd();
        let plane = Plane {
            width: 3,
            height: 1,
            depth: Depth::Eight,
            values: vec![255, 254, 255],
        };
        let mut marks = Marks::new(3, 1);
        let view = ChannelView::new('a', &preset.slots.a, Some(plane), 4, &profile);
        let f = check(&view, &mut marks).unwrap();
        let location = f.location.unwrap();
        assert_eq!((location.count, location.total), (1, 3));
        assert_eq!(location.first[0].texel, Some([1, 0]));
        assert_eq!(marks.count(Marks::OUT_OF_RANGE), 1);
        let full = Plane::filled(3, 1, Depth::Eight, 255);
        let view = ChannelView::new('a', &preset.slots.a, Some(full), 4, &profile);
        assert!(check(&view, &mut marks).is_none());
    }
}
