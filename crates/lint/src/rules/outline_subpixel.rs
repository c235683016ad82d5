//! `OUTLINE_SUBPIXEL`: outlines that stay under `target.min_outline_pixels`
//! at the profile's target resolution from the farthest target distance
//! ([`Profile::outline_width_target_pixels`], with the profile's optional
//! pixel clamp `outline.min_px`/`max_px`), which flicker. A pen taper is
//! not one of them: A falling to 0 at the end of a line passes through
//! sub-pixel widths on its way, as the technique wants ("thick at the
//! cheek, thin at the chin"). So the rule looks at line runs, the connected
//! regions with A > 0 (welded across split corners), and reports
//!
//! - a whole run that never reaches the minimum width, and
//! - thin stretches of a wider run that do not lead down to A = 0 (a
//!   uniformly low A, a dip): every thin vertex that cannot be reached from
//!   an A = 0 vertex by a path of thin vertices whose A never falls.
//!
//! The distance where the thinnest of them starts to flicker is the nearest
//! [`Profile::outline_subpixel_distance`] over them.

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};

use super::{f, finding, num, Memo, SHARED_BY};
use crate::PrimitiveView;

/// Thin vertices of `view` (indices of the primitive), split by kind.
#[derive(Debug, Default, PartialEq)]
struct Thin {
    /// Runs that stay thin throughout.
    whole_runs: usize,
    /// Their vertices.
    run_vertices: Vec<u32>,
    /// Thin vertices of wider runs that do not taper to 0.
    low_vertices: Vec<u32>,
}

fn thin_vertices(view: &PrimitiveView, width_px: &[f32], min_px: f32) -> Thin {
    let topo = view.topology();
    let n = view.len();
    // Per welded vertex: the widest of its copies.
    let mut px = vec![0f32; n];
    for (&r, &w) in topo.weld.iter().zip(width_px) {
        px[r as usize] = px[r as usize].max(w);
    }
    let reps: Vec<u32> = (0..n as u32)
        .filter(|&v| topo.is_representative(v))
        .collect();
    let lined = |v: u32| px[v as usize] > 0.0;
    let thin = |v: u32| lined(v) && px[v as usize] < min_px;
    // Line runs: connected regions of lined vertices.
    let mut run = vec![u32::MAX; n];
    let mut widest: Vec<f32> = Vec::new();
    for &start in &reps {
        if !lined(start) || run[start as usize] != u32::MAX {
            continue;
        }
        let id = widest.len() as u32;
        widest.push(0.0);
        let mut stack = vec![start];
        run[start as usize] = id;
        while let Some(v) = stack.pop() {
            widest[id as usize] = widest[id as usize].max(px[v as usize]);
            for &w in topo.neighbours(v) {
                if lined(w) && run[w as usize] == u32::MAX {
                    run[w as usize] = id;
                    stack.push(w);
                }
            }
        }
    }
    // Tapers: thin vertices reached uphill from A = 0.
    let mut tapers = vec![false; n];
    let mut queue: std::collections::VecDeque<u32> =
        reps.iter().copied().filter(|&v| !lined(v)).collect();
    while let Some(v) = queue.pop_front() {
        for &w in topo.neighbours(v) {
            if thin(w) && !tapers[w as usize] && px[w as usize] >= px[v as usize] {
                tapers[w as usize] = true;
                queue.push_back(w);
            }
        }
    }
    let mut out = Thin {
        whole_runs: widest.iter().filter(|&&w| w < min_px).count(),
        ..Thin::default()
    };
    for i in 0..n as u32 {
        let r = topo.weld[i as usize];
        if !thin(r) {
            continue;
        }
        if widest[run[r as usize] as usize] < min_px {
            out.run_vertices.push(i);
        } else if !tapers[r as usize] {
            out.low_vertices.push(i);
        }
    }
    out
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "startsAtDistance",
        Shape::OrNull(&Shape::Number),
        "the camera distance from which the line is under `minPixels` (null: at every distance)",
    )
    .unit("m"),
    Field::new(
        "thinnestPixels",
        Shape::Number,
        "the thinnest outline at `farthestDistance`",
    )
    .unit("px"),
    Field::new(
        "farthestDistance",
        Shape::Number,
        "the farthest target distance",
    )
    .unit("m"),
    Field::new(
        "minPixels",
        Shape::Number,
        "the width asked for (profile `target.min_outline_pixels`)",
    )
    .unit("px"),
    Field::new(
        "wholeRuns",
        Shape::Count,
        "line runs that stay under `minPixels` along their whole length",
    ),
    Field::new("wholeRunVertices", Shape::Count, "vertices of those runs"),
    Field::new(
        "lowVertices",
        Shape::Count,
        "vertices of wider lines that hold a low thickness without tapering to 0",
    ),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let far = profile.target.distances.iter().copied().fold(0.0, f32::max);
    if far <= 0.0 || !view.is_triangles() {
        return None;
    }
    let min_px = profile.target.min_outline_pixels;
    let vc = &profile.vertex_color;
    let mut unit_px = Memo::new(|g| profile.outline_width_target_pixels_unclamped(1.0, g, far));
    // The width is linear in A (`W·(2·A)·…`) until the profile's pixel
    // clamp: one formula call per value of G, then the clamp.
    let width_px: Vec<f32> = (0..view.len())
        .map(|i| {
            if view.has_outline(i, profile) {
                let a = view.control(i, vc.outline_thickness);
                profile.clamp_outline_pixels(a * unit_px.get(view.control(i, vc.outline_distance)))
            } else {
                0.0
            }
        })
        .collect();
    let thin = thin_vertices(view, &width_px, min_px);
    let flagged: Vec<u32> = thin
        .run_vertices
        .iter()
        .chain(&thin.low_vertices)
        .copied()
        .collect();
    if flagged.is_empty() {
        return None;
    }
    let mut starts = f32::INFINITY;
    let mut thinnest = f32::INFINITY;
    for &i in &flagged {
        let i = i as usize;
        thinnest = thinnest.min(width_px[i]);
        let (a, g) = (
            view.control(i, vc.outline_thickness),
            view.control(i, vc.outline_distance),
        );
        if let Some(d) = profile.outline_subpixel_distance(a, g, min_px) {
            starts = starts.min(d);
        }
    }
    let mut kinds = Vec::new();
    if thin.whole_runs > 0 {
        kinds.push(format!(
            "{} whole line run(s) never reach it ({} vertices)",
            thin.whole_runs,
            thin.run_vertices.len()
        ));
    }
    if !thin.low_vertices.is_empty() {
        kinds.push(format!(
            "{} vertices of wider lines hold a low {} that does not taper to 0",
            thin.low_vertices.len(),
            vc.outline_thickness.channel.letter()
        ));
    }
    let location = view.vertex_location(flagged);
    let [w, h] = profile.target.resolution;
    Some(
        finding(
            "OUTLINE_SUBPIXEL",
            format!(
                "on {} of {} vertices the outline stays under {} px at {}×{} from camera distance {} on (down to {} px at {}): {}; it will flicker",
                location.count,
                location.total,
                num(min_px),
                w,
                h,
                num(starts),
                num(thinnest),
                num(far),
                kinds.join(", and ")
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "startsAtDistance": f(starts),
            "thinnestPixels": f(thinnest),
            "farthestDistance": f(far),
            "minPixels": f(min_px),
            "wholeRuns": thin.whole_runs,
            "wholeRunVertices": thin.run_vertices.len(),
            "lowVertices": thin.low_vertices.len(),
        }))
        .with_location(location)
        .with_hint(format!(
            "raise {} (thickness) or {} (distance follow) there, or let the line taper to {} = 0",
            vc.outline_thickness.channel.letter(),
            vc.outline_distance.channel.letter(),
            vc.outline_thickness.channel.letter()
        )),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run, run_with};

    /// A 10×1 strip of quads with A by column.
    fn strip(a: impl Fn(usize) -> f32) -> cel_scene::Primitive {
        let mut prim = clean_grid(10);
        for (i, c) in prim.colors[0].values.iter_mut().enumerate() {
            c[3] = a(i % 11);
        }
        prim
    }

    #[test]
    fn a_hairline_dip_in_a_wide_line_gives_it_the_standard_does_not() {
        let mut prim = clean_grid(3);
        assert!(run(super::check, &prim).is_none());
        prim.colors[0].values[5][1] = 0.0; // G = 0: fixed world width.
        prim.colors[0].values[5][3] = 0.1;
        let f = run(super::check, &prim).expect("finding");
        assert!(f.message.contains("does not taper to 0"), "{}", f.message);
        let values = f.values.unwrap();
        assert_eq!(values["lowVertices"], 1);
        let starts = values["startsAtDistance"].as_f64().unwrap();
        let profile = cel_profile::Profile::ggxrd();
        let px = profile.outline_width_target_pixels(0.1, 0.0, starts as f32);
        assert!((px - 1.0).abs() < 1e-3, "{px}");
    }

    #[test]
    fn a_pen_taper_to_zero_is_not_a_finding() {
        // A from 0.55 at one end down to 0 at the other: the last columns
        // are thinner than a pixel at 8 m on their way to 0.
        let taper = strip(|x| 0.55 * (10 - x) as f32 / 10.0);
        assert!(run(super::check, &taper).is_none());
    }

    #[test]
    fn a_uniformly_thin_line_is_a_finding() {
        let thin = strip(|_| 0.2);
        let f = run(super::check, &thin).expect("finding");
        assert!(f.message.contains("1 whole line run(s)"), "{}", f.message);
        // The same line tapering from 0.2 to 0 never reaches a pixel either.
        let thin_taper = strip(|x| 0.2 * (10 - x) as f32 / 10.0);
        assert!(run(super::check, &thin_taper).is_some());
    }
    #[test]
    fn a_pixel_floor_at_the_limit_keeps_a_hairline_from_flickering() {
        let mut prim = clean_grid(3);
        prim.colors[0].values[5][1] = 0.0;
        prim.colors[0].values[5][3] = 0.1;
        let mut profile = cel_profile::Profile::ggxrd();
        assert!(run_with(super::check, &prim, &profile).is_some());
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
