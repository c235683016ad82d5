//! `LINE_OBLIQUE_TOPOLOGY`: the mesh topology must follow the drawn lines
//! (CONVENTIONS.md §6). A triangle with ink texel centres inside it passes
//! when one of its edges runs along the line in UV space: within
//! [`ANGLE_TOLERANCE_DEG`] of the texel row for horizontal runs, of the
//! column for vertical ones. A line crossing a triangle with no such edge
//! runs across unrelated topology.

use cel_report::{Field, Finding, Shape};

use super::footprint::TriangleInk;
use super::{rules, UvLayout};
use cel_ink::Orientation;

/// How far from the line's direction an edge may turn and still run along it.
pub const ANGLE_TOLERANCE_DEG: f64 = 15.0;

fn follows(t: &TriangleInk, layout: &UvLayout) -> bool {
    let tan = ANGLE_TOLERANCE_DEG.to_radians().tan();
    let mut present = [false; 2];
    for &[x, y] in &t.inside {
        match layout.runs.orientation(x, y) {
            Some((Orientation::Horizontal, _)) => present[0] = true,
            Some((Orientation::Vertical, _)) => present[1] = true,
            Some((Orientation::Junction, _)) => present = [true, true],
            None => {}
        }
    }
    (0..3).any(|k| {
        let (a, b) = (t.texel[k], t.texel[(k + 1) % 3]);
        let (dx, dy) = ((b[0] - a[0]).abs(), (b[1] - a[1]).abs());
        if dx == 0.0 && dy == 0.0 {
            return false;
        }
        (present[0] && dy <= tan * dx) || (present[1] && dx <= tan * dy)
    })
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "triangles",
        Shape::Count,
        "triangles under a line with no edge along it",
    ),
    Field::new("underLines", Shape::Count, "triangles under a line"),
    Field::new(
        "angleToleranceDeg",
        Shape::Number,
        "how far an edge may turn from the line and still run along it",
    )
    .unit("°"),
];

/// Runs the rule.
pub fn check(layout: &UvLayout) -> Option<Finding> {
    let bad: Vec<&TriangleInk> = layout
        .triangles
        .iter()
        .filter(|t| !t.inside.is_empty() && t.uv_area2().abs() > 1e-9 && !follows(t, layout))
        .collect();
    let first = bad.first()?;
    let under = layout
        .triangles
        .iter()
        .filter(|t| !t.inside.is_empty())
        .count();
    Some(
        rules::finding(rules::OBLIQUE,
            format!(
                "{} of {under} triangles under a line have no edge along it (first: triangle {}, \
                 texel {:?}): the line crosses unrelated topology",
                bad.len(),
                first.index,
                first.inside[0]
            ),
        )
        .at_pointer(&layout.pointer)
        .with_location(layout.location(bad.iter().map(|t| (*t, t.inside[0]))))
        .with_values(serde_json::json!({ "triangles": bad.len(), "underLines": under, "angleToleranceDeg": ANGLE_TOLERANCE_DEG }))
        .with_hint("lay the faces along the line: a row of quads whose edges follow the drawn line, mapped onto the straight texel row"),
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
    fn strip_along_the_line_is_clean_and_rotated_grid_is_not() {
        assert!(run(&testmesh::strip(8, 1.0, 0.01)).is_empty());
        let turned = testmesh::lattice();
        let f = run(&turned);
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].code, "LINE_OBLIQUE_TOPOLOGY");
        assert!(f[0].location.as_ref().unwrap().count > 0);
    }
}
