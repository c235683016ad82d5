//! `NO_OUTLINE` (info): the share of surface (vertex-area weighted) with
//! outline thickness 0, where the hull draws nothing.

use cel_profile::Profile;
use cel_report::Finding;

use super::share_finding;
use crate::PrimitiveView;

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let none = |i: usize| !view.has_outline(i, profile);
    let letter = profile.vertex_color.outline_thickness.channel.letter();
    share_finding(view, "NO_OUTLINE", none, |percent, count, total| {
        format!("{percent:.1}% of the surface ({count} of {total} vertices) has no outline ({letter} = 0)")
    })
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
