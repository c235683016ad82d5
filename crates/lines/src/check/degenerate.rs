//! `LINE_UV_DEGENERATE`: triangles under a line with (nearly) zero area in
//! UV (under [`MIN_UV_AREA`] square texels) or on the model (under
//! [`MIN_WORLD_AREA`] of the squared bounding-box diagonal).

use cel_report::{Field, Finding, Shape};

use super::{rules, UvLayout};

/// Smallest UV area that counts, in square texels.
pub const MIN_UV_AREA: f64 = 1e-4;
/// Smallest model area that counts, as a fraction of the squared bounding-box diagonal.
pub const MIN_WORLD_AREA: f64 = 1e-12;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "triangles",
        Shape::Count,
        "zero-area UV or world triangles under a line",
    ),
    Field::new(
        "minUvAreaTexels",
        Shape::Number,
        "the smallest UV area that counts",
    )
    .unit("texels²"),
];

/// Runs the rule.
pub fn check(layout: &UvLayout) -> Option<Finding> {
    let (min, max) = layout.primitive.bounds()?;
    let d2: f64 = (0..3).map(|k| ((max[k] - min[k]) as f64).powi(2)).sum();
    let bad: Vec<_> = layout
        .under_lines()
        .filter(|t| {
            t.uv_area2().abs() / 2.0 < MIN_UV_AREA || t.world_area2() / 2.0 < MIN_WORLD_AREA * d2
        })
        .collect();
    let first = bad.first()?;
    Some(
        rules::finding(rules::DEGENERATE,
            format!(
                "{} triangle(s) under a line have zero area in UV or on the model (first: triangle {})",
                bad.len(),
                first.index
            ),
        )
        .at_pointer(&layout.pointer)
        .with_location(layout.location(bad.iter().map(|t| (*t, t.near[0]))))
        .with_values(serde_json::json!({ "triangles": bad.len(), "minUvAreaTexels": MIN_UV_AREA }))
        .with_hint("remove the collapsed faces or give them UV area along the line"),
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
    fn collapsed_uvs_are_found_and_the_clean_strip_is_not() {
        assert!(run(&testmesh::strip(8, 1.0, 0.01)).is_empty());
        let mut collapsed = testmesh::strip(8, 1.0, 0.01);
        // Station 4's two UVs onto station 3's: the cell between them has zero UV area.
        let (a, b) = (collapsed.texcoords[0][6], collapsed.texcoords[0][7]);
        collapsed.texcoords[0][8] = a;
        collapsed.texcoords[0][9] = b;
        let f = run(&collapsed);
        assert!(f.iter().any(|f| f.code == "LINE_UV_DEGENERATE"), "{f:?}");
    }
}
