//! `OUTLINE_BURIED`: vertices where, by the profile's formulas, the hull's
//! depth offset (`B·z_max`, [`Profile::outline_z_offset`]) exceeds the outline
//! width at the reference view ([`Profile::outline_width_world`] at `d_ref`,
//! `fov_ref`) while A > 0: the line sinks into the neighbouring surface and
//! cannot show, although A asks for one (CONVENTIONS.md §1, §4).

use cel_profile::Profile;
use cel_report::Finding;

use super::{finding, num};
use crate::PrimitiveView;

/// True when the hull at a vertex with these controls is buried.
pub fn is_buried(profile: &Profile, a: f32, g: f32, b: f32) -> bool {
    let o = &profile.outline;
    let width = profile.outline_width_world(a, g, o.d_ref, o.fov_ref_deg.to_radians());
    a > crate::view::ZERO && profile.outline_z_offset(b) > width
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let vc = &profile.vertex_color;
    let mut buried = Vec::new();
    let mut worst_b = 0f32;
    for i in 0..view.len() {
        let a = view.control(i, vc.outline_thickness);
        let g = view.control(i, vc.outline_distance);
        let b = view.control(i, vc.outline_z_offset);
        if is_buried(profile, a, g, b) {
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
            "maxZOffsetValue": worst_b,
            "zMax": profile.outline.z_max,
            "width": profile.outline.width,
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
