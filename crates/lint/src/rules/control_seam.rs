//! `CONTROL_SEAM`: coincident corners (split copies of one corner, from a UV
//! seam or a hard edge) that disagree on a control channel by more than
//! `tolerances.seam_value`. Uses the coincident-corner index
//! ([`crate::corners`]); one finding per accessor, an error when G, B or A
//! tear (the outline opens), a warning when only R does (the shadow jumps).

use cel_profile::{Channel, Profile};
use cel_report::{Field, Finding, Severity, Shape};

use super::{f, finding, num, SHARED_BY};
use crate::PrimitiveView;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "channels",
        Shape::Channels(&Shape::Object(&[
            Field::new(
                "corners",
                Shape::Count,
                "split corners whose copies disagree on the channel",
            ),
            Field::new(
                "maxDifference",
                Shape::Number,
                "the largest difference between two copies of a corner",
            ),
        ])),
        "each control the copies disagree on",
    ),
    Field::new(
        "tolerance",
        Shape::Number,
        "the difference allowed (profile `tolerances.seam_value`)",
    ),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    let values = view.painted()?;
    let tolerance = profile.tolerances.seam_value;
    let mut groups = [0usize; 4];
    let mut worst = [0f32; 4];
    let mut vertices = Vec::new();
    for group in view.corners.groups() {
        // Every channel's range over the group, in one pass over its members.
        let mut lo = [f32::INFINITY; 4];
        let mut hi = [f32::NEG_INFINITY; 4];
        for &i in group {
            let v = &values[i as usize];
            for k in 0..4 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        let mut torn = false;
        for c in Channel::ALL {
            let k = c.index();
            let spread = hi[k] - lo[k];
            if spread > tolerance {
                groups[k] += 1;
                worst[k] = worst[k].max(spread);
                torn = true;
            }
        }
        if torn {
            vertices.extend_from_slice(group);
        }
    }
    if vertices.is_empty() {
        return None;
    }
    let torn: Vec<Channel> = Channel::ALL
        .into_iter()
        .filter(|c| groups[c.index()] > 0)
        .collect();
    let shadow = profile.vertex_color.shadow_offset.channel;
    let outline_torn = torn.iter().any(|&c| c != shadow);
    let described: Vec<String> = torn
        .iter()
        .map(|c| {
            format!(
                "{} at {} corner(s), up to {}",
                c.letter(),
                groups[c.index()],
                num(worst[c.index()])
            )
        })
        .collect();
    let channels: serde_json::Map<String, serde_json::Value> = torn
        .iter()
        .map(|c| {
            (
                c.letter().to_string(),
                serde_json::json!({ "corners": groups[c.index()], "maxDifference": f(worst[c.index()]) }),
            )
        })
        .collect();
    let mut f = finding(
        "CONTROL_SEAM",
        format!(
            "split copies of one corner disagree on {}: {}",
            described.join("; "),
            if outline_torn {
                "the outline tears at the seam"
            } else {
                "the shadow jumps at the seam"
            }
        ),
    )
    .at_pointer(&view.color?.pointer)
    .with_values(serde_json::json!({ "channels": channels, "tolerance": f(tolerance) }))
    .with_location(view.corner_location(vertices))
    .with_hint("weld the vertex colours across the UV seam / hard edge so every copy of a corner carries the same value");
    if !outline_torn {
        f.severity = Severity::Warning;
    }
    Some(f)
}

#[cfg(test)]
mod tests {
    use cel_report::Severity;

    use crate::rules::testing::{clean_grid, run, split_column};

    #[test]
    fn a_seam_whose_copies_differ_on_a_gives_an_error_the_welded_twin_does_not() {
        let mut prim = clean_grid(6);
        let copies = split_column(&mut prim, 6, 3);
        assert!(run(super::check, &prim).is_none());
        for &c in &copies {
            prim.colors[0].values[c as usize][3] += 0.2;
        }
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.severity, Severity::Error);
        let loc = f.location.unwrap();
        assert_eq!(loc.count, 2 * copies.len() as u64);
        // One sample per torn corner, not the two copies of the first one.
        let positions: Vec<_> = loc.first.iter().map(|s| s.position).collect();
        assert_eq!(positions.len(), 7);
        assert!(positions.windows(2).all(|w| w[0] != w[1]));
        assert!(f.message.contains("A at 7 corner(s)"), "{}", f.message);
    }

    #[test]
    fn only_r_differing_is_a_warning() {
        let mut prim = clean_grid(4);
        let copies = split_column(&mut prim, 4, 2);
        prim.colors[0].values[copies[1] as usize][0] = 0.5;
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.severity, Severity::Warning);
        assert_eq!(f.location.unwrap().count, 2);
    }

    #[test]
    fn a_primitive_without_extent_has_no_seams() {
        // Regression: a degenerate triangle (all corners at the origin, as in
        // the validator's colors_non_clamped) was reported as a torn seam.
        let mut prim = clean_grid(1);
        for p in &mut prim.positions {
            *p = [0.0; 3];
        }
        prim.colors[0].values[0] = [0.0; 4];
        assert!(run(super::check, &prim).is_none());
    }
}
