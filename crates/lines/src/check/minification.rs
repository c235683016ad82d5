//! `LINE_MINIFIED`: where one texel under a line covers less than one pixel
//! at the profile's target view, minified bilinear lines flicker under
//! sub-pixel motion (CONVENTIONS.md §6, known limit). The smaller of the
//! row and column spacings on the model is `s` (from the triangle's Jacobian); it covers
//! `world_to_pixels(s, d)` pixels at distance `d`, which falls under one
//! pixel beyond `d* = world_to_pixels(s, 1)`. Triangles whose `d*` is
//! nearer than the farthest target distance are reported, with the nearest `d*`.

use cel_profile::formulas::world_to_pixels;
use cel_report::{Field, Finding, Shape};

use super::footprint::TriangleInk;
use super::{rules, UvLayout};

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "triangles",
        Shape::Count,
        "triangles under a line whose texels fall under a pixel",
    ),
    Field::new("underLines", Shape::Count, "triangles under a line"),
    Field::new(
        "flickerFromDistance",
        Shape::Number,
        "the camera distance from which the first of them flickers",
    )
    .unit("m"),
    Field::new(
        "targetDistances",
        Shape::List(&Shape::Number),
        "the profile's target distances",
    )
    .unit("m"),
];

/// Runs the rule.
pub fn check(layout: &UvLayout) -> Option<Finding> {
    let target = &layout.profile.target;
    let far = target.distances.iter().copied().fold(0.0, f32::max) as f64;
    let fov = target.fov_deg.to_radians();
    let height = target.resolution[1] as f32;
    let mut bad: Vec<(&TriangleInk, f64)> = Vec::new();
    let mut under = 0;
    for t in layout.triangles.iter().filter(|t| !t.inside.is_empty()) {
        let Some((lx, ly)) = t.texel_spacing() else {
            continue;
        };
        under += 1;
        let start = world_to_pixels(lx.min(ly) as f32, 1.0, fov, height) as f64;
        if start < far {
            bad.push((t, start));
        }
    }
    let nearest = bad.iter().map(|b| b.1).fold(f64::INFINITY, f64::min);
    let first = bad.first()?;
    Some(
        rules::finding(rules::MINIFIED,
            format!(
                "{} of {under} triangles under a line have texels smaller than a pixel at the \
                 target view from a camera distance of {nearest:.2} (farthest target distance \
                 {far}): the line will flicker when the camera moves (first: triangle {})",
                bad.len(),
                first.0.index
            ),
        )
        .at_pointer(&layout.pointer)
        .with_location(layout.location(bad.iter().map(|(t, _)| (*t, t.inside[0]))))
        .with_values(serde_json::json!({
            "triangles": bad.len(),
            "underLines": under,
            "flickerFromDistance": nearest,
            "targetDistances": target.distances,
        }))
        .with_hint("give the line more surface per texel (a wider UV allocation), or render it with mip-aware or analytic line sampling"),
    )
}

#[cfg(test)]
mod tests {
    use super::super::testmesh;
    use super::super::*;

    fn run(p: &cel_scene::Primitive) -> Vec<Finding> {
        testmesh::run(p, |l: &UvLayout| super::check(l).into_iter().collect())
    }

    #[test]
    fn small_texels_flicker_and_large_ones_do_not() {
        // 1 cm per texel: 1080 / (2·8·tan 15°) ≈ 252 px per world unit at 8, ≈ 2.5 px per texel.
        assert!(run(&testmesh::strip(8, 1.0, 0.01)).is_empty());
        // 0.1 mm per texel: under a pixel beyond about 0.2.
        let f = run(&testmesh::strip(8, 0.01, 0.0001));
        assert_eq!(f.len(), 1);
        let d = f[0].values.as_ref().unwrap()["flickerFromDistance"]
            .as_f64()
            .unwrap();
        let expected = 0.0001 * 1080.0 / (2.0 * 15f64.to_radians().tan());
        assert!(
            (d - expected).abs() < 1e-3 * expected.max(1.0),
            "{d} vs {expected}"
        );
    }
}
