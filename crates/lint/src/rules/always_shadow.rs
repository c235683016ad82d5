//! `ALWAYS_SHADOW` (info): the share of surface (vertex-area weighted) that no
//! light direction can light, by the profile's shade formula with neutral
//! ilm.G ([`Profile::is_permanent_shadow`]); R = 0 is always such a place.

use cel_profile::Profile;
use cel_report::Finding;

use super::share_finding;
use crate::scan::{Flagged, VertexTally};
use crate::PrimitiveView;

/// ilm.G that neither helps nor hinders the light (CONVENTIONS.md §2).
const NEUTRAL_ILM_G: f32 = 0.5;

/// What the pass over the painted colours gathers for this rule.
pub(crate) struct Tally<'p> {
    profile: &'p Profile,
    /// The last shadow offset's bits and its answer (painted values come in
    /// runs of equal values).
    last: Option<(u32, bool)>,
    /// Vertices always in shadow.
    pub dark: Flagged,
}

impl<'p> Tally<'p> {
    /// An empty tally under `profile`.
    pub fn new(profile: &'p Profile) -> Self {
        Tally {
            profile,
            last: None,
            dark: Flagged::default(),
        }
    }

    /// True when no light reaches a vertex whose `COLOR_0` value is `rgba`.
    #[inline]
    pub fn is_dark(&mut self, rgba: &[f32; 4]) -> bool {
        let r = rgba[self.profile.vertex_color.shadow_offset.channel.index()];
        match self.last {
            Some((bits, dark)) if bits == r.to_bits() => dark,
            _ => {
                let dark = self.profile.is_permanent_shadow(r, NEUTRAL_ILM_G);
                self.last = Some((r.to_bits(), dark));
                dark
            }
        }
    }
}

impl VertexTally for Tally<'_> {
    #[inline]
    fn vertex(&mut self, i: usize, rgba: &[f32; 4]) {
        if self.is_dark(rgba) {
            self.dark.add(i);
        }
    }

    fn merge(&mut self, later: Self) {
        self.dark.merge(later.dark);
    }
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let r = profile.vertex_color.shadow_offset;
    let dark = &view.painted_scan()?.shadow.dark;
    let share = view.surface_share(dark, |area| area.shadow);
    share_finding(
        view,
        "ALWAYS_SHADOW",
        dark,
        share,
        |percent, count, total| {
            format!(
            "{percent:.1}% of the surface ({count} of {total} vertices) is always in shadow by {} (with neutral ilm.G)",
            r.channel.letter()
        )
        },
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn r_zero_gives_its_share_standard_r_gives_none() {
        let mut prim = clean_grid(2);
        assert!(run(super::check, &prim).is_none());
        for i in [0, 1, 3, 4] {
            prim.colors[0].values[i][0] = 0.0;
        }
        let f = run(super::check, &prim).expect("finding");
        let share = f.values.unwrap()["surfaceShare"].as_f64().unwrap();
        // Corner 0 (area 1/6 of a quad's two triangles …) to centre 4: a quarter
        // of the grid's vertex area belongs to those four vertices and more.
        assert!(share > 0.2 && share < 0.6, "{share}");
        assert_eq!(f.severity, cel_report::Severity::Info);
    }

    #[test]
    fn r_below_a_half_is_always_shadow_only_under_the_scaled_formula() {
        let mut prim = clean_grid(2);
        for c in &mut prim.colors[0].values {
            c[0] = 0.3;
        }
        assert!(run(super::check, &prim).is_none());
        let scaled = cel_profile::Profile::builtin("ggxrd-scaled").unwrap();
        let view = crate::PrimitiveView::new(&prim, &scaled);
        let f = super::check(&view, &scaled).expect("finding");
        assert_eq!(f.values.unwrap()["surfaceShare"], 1.0);
    }
}
