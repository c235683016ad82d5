//! `NO_OUTLINE` (info): the share of surface (vertex-area weighted) with
//! outline thickness 0, where the hull draws nothing.

use cel_profile::Profile;
use cel_report::Finding;

use super::finding;
use crate::PrimitiveView;

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let none = |i: usize| !view.has_outline(i, profile);
    let vertices: Vec<u32> = (0..view.len())
        .filter(|&i| none(i))
        .map(|i| i as u32)
        .collect();
    if vertices.is_empty() {
        return None;
    }
    let share = view.surface_share(none);
    let location = view.vertex_location(vertices);
    Some(
        finding(
            "NO_OUTLINE",
            format!(
                "{:.1}% of the surface ({} of {} vertices) has no outline ({} = 0)",
                share * 100.0,
                location.count,
                location.total,
                profile.vertex_color.outline_thickness.channel.letter()
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({ "surfaceShare": share }))
        .with_location(location),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn a_zero_everywhere_is_the_whole_surface_and_painted_a_gives_none() {
        let mut prim = clean_grid(2);
        assert!(run(super::check, &prim).is_none());
        for v in &mut prim.colors[0].values {
            v[3] = 0.0;
        }
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.values.unwrap()["surfaceShare"], 1.0);
    }
}
