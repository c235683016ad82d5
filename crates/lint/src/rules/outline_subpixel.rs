//! `OUTLINE_SUBPIXEL`: vertices whose outline, at the profile's target
//! resolution and farthest target camera distance, is narrower than
//! `target.min_outline_pixels` ([`Profile::outline_width_target_pixels`]);
//! such lines flicker. The distance where that starts is the nearest
//! [`Profile::outline_subpixel_distance`] over those vertices.

use cel_profile::Profile;
use cel_report::Finding;

use super::{f, finding, num, Memo};
use crate::scan::{Flagged, VertexTally};
use crate::PrimitiveView;

/// The farthest target distance, if the profile has one.
fn farthest(profile: &Profile) -> Option<f32> {
    let far = profile.target.distances.iter().copied().fold(0.0, f32::max);
    (far > 0.0).then_some(far)
}

/// What the pass over the painted colours gathers for this rule.
pub(crate) struct Tally<'p> {
    profile: &'p Profile,
    /// The farthest target distance (no tally without one).
    far: Option<f32>,
    /// The width in pixels at A = 1 and the farthest distance, by G.
    unit_px: Memo<Box<dyn Fn(f32) -> f32 + Send + Sync + 'p>>,
    /// Vertices whose outline is too thin.
    thin: Flagged,
    /// The nearest distance from which one of them is too thin.
    starts: f32,
    /// The thinnest outline among them, pixels.
    thinnest: f32,
}

impl<'p> Tally<'p> {
    /// An empty tally under `profile`.
    pub fn new(profile: &'p Profile) -> Self {
        let far = farthest(profile);
        Tally {
            profile,
            far,
            unit_px: Memo::new(Box::new(move |g| {
                profile.outline_width_target_pixels(1.0, g, far.unwrap_or(0.0))
            })),
            thin: Flagged::default(),
            starts: f32::INFINITY,
            thinnest: f32::INFINITY,
        }
    }
}

impl VertexTally for Tally<'_> {
    #[inline]
    fn vertex(&mut self, i: usize, rgba: &[f32; 4]) {
        if self.far.is_none() {
            return;
        }
        let profile = self.profile;
        let vc = &profile.vertex_color;
        let a = rgba[vc.outline_thickness.channel.index()];
        if !crate::view::draws_outline(a) {
            return;
        }
        let g = rgba[vc.outline_distance.channel.index()];
        let min_px = profile.target.min_outline_pixels;
        // The width is linear in A (`W·(2·A)·…`): one formula call per value of G.
        let px = a * self.unit_px.get(g);
        if px < min_px {
            self.thin.add(i);
            self.thinnest = self.thinnest.min(px);
            if let Some(d) = profile.outline_subpixel_distance(a, g, min_px) {
                self.starts = self.starts.min(d);
            }
        }
    }

    fn merge(&mut self, later: Self) {
        self.thin.merge(later.thin);
        self.starts = self.starts.min(later.starts);
        self.thinnest = self.thinnest.min(later.thinnest);
    }
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let far = farthest(profile)?;
    let min_px = profile.target.min_outline_pixels;
    let vc = &profile.vertex_color;
    let Tally {
        thin,
        starts,
        thinnest,
        ..
    } = &view.painted_scan()?.subpixel;
    let (starts, thinnest) = (*starts, *thinnest);
    if thin.is_empty() {
        return None;
    }
    let location = view.flagged_location(thin);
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
    use crate::rules::testing::{clean_grid, run};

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
}
