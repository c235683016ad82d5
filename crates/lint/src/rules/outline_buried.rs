//! `OUTLINE_BURIED`: vertices where, by the profile's formulas, the hull's
//! depth offset (`B·z_max`, [`Profile::outline_z_offset`]) exceeds the outline
//! width ([`Profile::outline_width_target_world`], with the optional pixel
//! clamp) at some target camera distance
//! of the profile (the reference view when it lists none) while A > 0: the
//! line sinks into the neighbouring surface and cannot show there, although
//! A asks for one (CONVENTIONS.md §1, §4).

use cel_profile::Profile;
use cel_report::Finding;

use super::{f, finding, num, Memo};
use crate::PrimitiveView;

/// The narrowest outline width (world units) over the profile's target
/// distances, for controls `a` and `g`, the pixel clamp applied at the
/// target resolution.
fn narrowest_width(profile: &Profile, a: f32, g: f32) -> f32 {
    let o = &profile.outline;
    if profile.target.distances.is_empty() {
        let height = profile.target.resolution[1] as f32;
        let fov = o.fov_ref_deg.to_radians();
        return profile.outline_width_world_on_viewport(a, g, o.d_ref, fov, height);
    }
    profile
        .target
        .distances
        .iter()
        .map(|&d| profile.outline_width_target_world(a, g, d))
        .fold(f32::INFINITY, f32::min)
}

/// True when the hull at a vertex with these controls is buried at some
/// target distance. Without a pixel clamp the width is linear in A
/// (`W·(2·A)·…`), so `unit` gives it for A = 1, once per value of G.
fn is_buried(
    profile: &Profile,
    unit: &mut Memo<impl Fn(f32) -> f32>,
    a: f32,
    g: f32,
    b: f32,
) -> bool {
    let z = profile.outline_z_offset(b);
    if !(a > crate::view::ZERO && z > 0.0) {
        return false;
    }
    let width = if profile.outline.has_pixel_clamp() {
        narrowest_width(profile, a, g)
    } else {
        a * unit.get(g)
    };
    z > width
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let vc = &profile.vertex_color;
    let mut buried = Vec::new();
    let mut worst_b = 0f32;
    let mut unit = Memo::new(|g| narrowest_width(profile, 1.0, g));
    for i in 0..view.len() {
        let a = view.control(i, vc.outline_thickness);
        let g = view.control(i, vc.outline_distance);
        let b = view.control(i, vc.outline_z_offset);
        if is_buried(profile, &mut unit, a, g, b) {
            buried.push(i as u32);
            worst_b = worst_b.max(b);
        }
    }
    if buried.is_empty() {
        return None;
    }
    let location = view.vertex_location(buried);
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
        // A pixel floor widens the thin line at 1 m past the offset.
        let mut floored = p.clone();
        floored.outline.min_px = Some(10.0);
        let mut unit = super::Memo::new(|g| super::narrowest_width(&floored, 1.0, g));
        assert!(!super::is_buried(&floored, &mut unit, 0.5, 0.5, 0.21));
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
