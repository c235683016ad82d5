//! `NO_OUTLINE` (info): the share of surface (vertex-area weighted) with
//! outline thickness 0, where the hull draws nothing.

use cel_profile::Profile;
use cel_report::Finding;

use super::share_finding;
use crate::scan::{Flagged, VertexTally};
use crate::PrimitiveView;

/// What the pass over the painted colours gathers for this rule.
#[derive(Debug, Clone)]
pub(crate) struct Tally {
    /// The thickness channel.
    channel: usize,
    /// Vertices without an outline.
    pub none: Flagged,
}

impl Tally {
    /// An empty tally under `profile`.
    pub fn new(profile: &Profile) -> Self {
        Tally {
            channel: profile.vertex_color.outline_thickness.channel.index(),
            none: Flagged::default(),
        }
    }

    /// True when a vertex whose `COLOR_0` value is `rgba` draws no outline.
    #[inline]
    pub fn has_none(&self, rgba: &[f32; 4]) -> bool {
        !crate::view::draws_outline(rgba[self.channel])
    }
}

impl VertexTally for Tally {
    #[inline]
    fn vertex(&mut self, i: usize, rgba: &[f32; 4]) {
        if self.has_none(rgba) {
            self.none.add(i);
        }
    }

    fn merge(&mut self, later: Self) {
        self.none.merge(later.none);
    }
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let none = &view.painted_scan()?.no_outline.none;
    let share = view.surface_share(none, |area| area.no_outline);
    let letter = profile.vertex_color.outline_thickness.channel.letter();
    share_finding(view, "NO_OUTLINE", none, share, |percent, count, total| {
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
