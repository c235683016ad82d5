//! `OUTLINE_SUBPIXEL`: vertices whose outline, at the profile's target
//! resolution and farthest target camera distance, is narrower than
//! `target.min_outline_pixels` ([`Profile::outline_width_target_pixels`],
//! with the profile's optional pixel clamp `outline.min_px`/`max_px`);
//! such lines flicker. The distance where that starts is the nearest
//! [`Profile::outline_subpixel_distance`] over those vertices.

use cel_profile::Profile;
use cel_report::Finding;

use super::{f, finding, num, Memo};
use crate::PrimitiveView;

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let far = profile.target.distances.iter().copied().fold(0.0, f32::max);
    if far <= 0.0 {
        return None;
    }
    let min_px = profile.target.min_outline_pixels;
    let vc = &profile.vertex_color;
    let mut thin = Vec::new();
    let mut starts = f32::INFINITY;
    let mut thinnest = f32::INFINITY;
    let mut unit_px = Memo::new(|g| profile.outline_width_target_pixels_unclamped(1.0, g, far));
    for i in 0..view.len() {
        if !view.has_outline(i, profile) {
            continue;
        }
        let a = view.control(i, vc.outline_thickness);
        let g = view.control(i, vc.outline_distance);
        // The width is linear in A (`W·(2·A)·…`) until the profile's pixel
        // clamp: one formula call per value of G, then the clamp.
        let px = profile.clamp_outline_pixels(a * unit_px.get(g));
        if px < min_px {
            thin.push(i as u32);
            thinnest = thinnest.min(px);
            if let Some(d) = profile.outline_subpixel_distance(a, g, min_px) {
                starts = starts.min(d);
            }
        }
    }
    if thin.is_empty() {
        return None;
    }
    let location = view.vertex_location(thin);
    let [w, h] = profile.target.resolution;
    Some(
        finding(
            "OUTLINE_SUBPIXEL",
            format!(
                "on {} of {} vertices the outline is under {} px at {}×{} from camera distance {} on (down to {} px at {}): it will flicker",
                location.count,
                location.total,
                num(min_px),
                w,
                h,
                num(starts),
                num(thinnest),
                num(far)
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "startsAtDistance": f(starts),
            "thinnestPixels": f(thinnest),
            "farthestDistance": f(far),
            "minPixels": f(min_px),
        }))
        .with_location(location)
        .with_hint(format!(
            "raise {} (thickness) or {} (distance follow) there, or set {} = 0 to drop the line",
            vc.outline_thickness.channel.letter(),
            vc.outline_distance.channel.letter(),
            vc.outline_thickness.channel.letter()
        )),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run, run_with};

    #[test]
    fn a_hairline_that_does_not_follow_distance_gives_it_the_standard_does_not() {
        let mut prim = clean_grid(3);
        assert!(run(super::check, &prim).is_none());
        prim.colors[0].values[5][1] = 0.0; // G = 0: fixed world width.
        prim.colors[0].values[5][3] = 0.1;
        let f = run(super::check, &prim).expect("finding");
        let starts = f.values.unwrap()["startsAtDistance"].as_f64().unwrap();
        let profile = cel_profile::Profile::ggxrd();
        let px = profile.outline_width_target_pixels(0.1, 0.0, starts as f32);
        assert!((px - 1.0).abs() < 1e-3, "{px}");
    }

    #[test]
    fn a_pixel_floor_at_the_limit_keeps_a_hairline_from_flickering() {
        let mut prim = clean_grid(3);
        prim.colors[0].values[5][1] = 0.0;
        prim.colors[0].values[5][3] = 0.1;
        let mut profile = cel_profile::Profile::ggxrd();
        profile.outline.min_px = Some(profile.target.min_outline_pixels);
        assert!(run_with(super::check, &prim, &profile).is_none());
        // A ceiling under the limit makes every line too thin, the standard ones too.
        profile.outline.min_px = None;
        profile.outline.max_px = Some(0.5);
        let f = run_with(super::check, &clean_grid(3), &profile).expect("finding");
        let location = f.location.unwrap();
        assert_eq!(location.count, location.total);
        assert_eq!(f.values.unwrap()["thinnestPixels"].as_f64(), Some(0.5));
    }
}
