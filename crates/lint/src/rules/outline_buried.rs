//! `OUTLINE_BURIED`: vertices where, by the profile's formulas, the hull's
//! depth offset (`B·z_max`, [`Profile::outline_z_offset`]) exceeds the outline
//! width ([`Profile::outline_width_world`]) at some target camera distance
//! of the profile (the reference view when it lists none) while A > 0: the
//! line sinks into the neighbouring surface and cannot show there, although
//! A asks for one (CONVENTIONS.md §1, §4).

use cel_profile::Profile;
use cel_report::Finding;

use super::{f, finding, num, Memo};
use crate::scan::{Flagged, VertexTally};
use crate::PrimitiveView;

/// The narrowest outline width (world units) over the profile's target
/// distances, for controls `a` and `g`.
fn narrowest_width(profile: &Profile, a: f32, g: f32) -> f32 {
    let o = &profile.outline;
    if profile.target.distances.is_empty() {
        return profile.outline_width_world(a, g, o.d_ref, o.fov_ref_deg.to_radians());
    }
    let fov = profile.target.fov_deg.to_radians();
    profile
        .target
        .distances
        .iter()
        .map(|&d| profile.outline_width_world(a, g, d, fov))
        .fold(f32::INFINITY, f32::min)
}

/// True when the hull at a vertex with these controls is buried at some
/// target distance. The width is linear in A (`W·(2·A)·…`), so `unit`
/// gives it for A = 1, once per value of G.
fn is_buried(
    profile: &Profile,
    unit: &mut Memo<impl Fn(f32) -> f32>,
    a: f32,
    g: f32,
    b: f32,
) -> bool {
    let z = profile.outline_z_offset(b);
    a > crate::view::ZERO && z > 0.0 && z > a * unit.get(g)
}

/// What the pass over the painted colours gathers for this rule.
pub(crate) struct Tally<'p> {
    profile: &'p Profile,
    /// The narrowest width at A = 1, by G.
    unit: Memo<Box<dyn Fn(f32) -> f32 + Send + Sync + 'p>>,
    /// Buried vertices.
    buried: Flagged,
    /// The largest B among them.
    worst_b: f32,
}

impl<'p> Tally<'p> {
    /// An empty tally under `profile`.
    pub fn new(profile: &'p Profile) -> Self {
        Tally {
            profile,
            unit: Memo::new(Box::new(move |g| narrowest_width(profile, 1.0, g))),
            buried: Flagged::default(),
            worst_b: 0.0,
        }
    }
}

impl VertexTally for Tally<'_> {
    #[inline]
    fn vertex(&mut self, i: usize, rgba: &[f32; 4]) {
        let vc = &self.profile.vertex_color;
        let a = rgba[vc.outline_thickness.channel.index()];
        let g = rgba[vc.outline_distance.channel.index()];
        let b = rgba[vc.outline_z_offset.channel.index()];
        if is_buried(self.profile, &mut self.unit, a, g, b) {
            self.buried.add(i);
            self.worst_b = self.worst_b.max(b);
        }
    }

    fn merge(&mut self, later: Self) {
        self.buried.merge(later.buried);
        self.worst_b = self.worst_b.max(later.worst_b);
    }
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let vc = &profile.vertex_color;
    let Tally {
        buried, worst_b, ..
    } = &view.painted_scan()?.buried;
    let worst_b = *worst_b;
    if buried.is_empty() {
        return None;
    }
    let location = view.flagged_location(buried);
    Some(
        finding(
            "OUTLINE_BURIED",
            format!(
                "on {} of {} vertices the z-offset ({} up to {}) pushes the hull deeper than the outline is wide, while {} > 0: the line cannot show there",
                location.count,
                location.total,
                vc.outline_z_offset.channel.letter(),
                num(worst_b),
                vc.outline_thickness.channel.letter()
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "maxZOffsetValue": f(worst_b),
            "zMax": f(profile.outline.z_max),
            "width": f(profile.outline.width),
        }))
        .with_location(location)
        .with_hint(format!(
            "to erase the line set {} = 0 there; to keep it, lower {}",
            vc.outline_thickness.channel.letter(),
            vc.outline_z_offset.channel.letter()
        )),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn buried_means_deeper_than_wide_at_the_nearest_target_distance() {
        let p = cel_profile::Profile::ggxrd();
        let mut unit = super::Memo::new(|g| super::narrowest_width(&p, 1.0, g));
        // ggxrd: A 0.5, G 0.5 at 1 m is 2/3 of W = 0.002 wide; B·z_max = B·0.01.
        assert!(!super::is_buried(&p, &mut unit, 0.5, 0.5, 0.19));
        assert!(super::is_buried(&p, &mut unit, 0.5, 0.5, 0.21));
        assert!(!super::is_buried(&p, &mut unit, 0.0, 0.5, 1.0));
    }

    #[test]
    fn high_b_with_a_line_gives_it_and_high_b_with_a_zero_does_not() {
        let mut prim = clean_grid(3);
        assert!(run(super::check, &prim).is_none());
        prim.colors[0].values[4][2] = 0.9;
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.location.unwrap().first[0].index, Some(4));
        prim.colors[0].values[4][3] = 0.0;
        assert!(run(super::check, &prim).is_none());
    }
}
