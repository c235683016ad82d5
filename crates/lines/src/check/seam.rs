//! `LINE_SEAM_CUT`: UV seams ([`super::seam_edges`]) that cut a line. The
//! seam cuts a line when the two sides' UV edges pass over different ink
//! (sampled every quarter texel, at the same places along the edge):
//! bilinear filtering then reads different texels on each side, and the
//! line breaks or jumps. Two sides over the same ink (a seam moved along
//! the line's own row) carry the line across unbroken.

use cel_report::{Field, Finding, Location, LocationKind, Sample, Shape};

use super::seam_edges::seam_edges;
use super::{rules, UvLayout};

fn length(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt()
}

/// The ink texel (or `None`) under each of `steps + 1` points from `a` to `b`.
fn ink_along<'l>(
    layout: &'l UvLayout<'l>,
    a: [f64; 2],
    b: [f64; 2],
    steps: usize,
) -> impl Iterator<Item = Option<[u32; 2]>> + 'l {
    let (w, h) = (layout.runs.width as i64, layout.runs.height as i64);
    (0..=steps).map(move |k| {
        let f = k as f64 / steps as f64;
        let (x, y) = (a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f);
        let (tx, ty) = (
            (x.floor() as i64).rem_euclid(w) as u32,
            (y.floor() as i64).rem_euclid(h) as u32,
        );
        layout.runs.is_ink(tx, ty).then_some([tx, ty])
    })
}

/// Sample points along a seam's UV edges: every quarter texel along the
/// longer one, but no more than four per texel of the texture's width and
/// height (an edge longer than the texture wraps over it again, and would
/// otherwise cost work by its UV values rather than by the data).
fn steps_along(layout: &UvLayout, a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> usize {
    let most = 4.0 * (f64::from(layout.runs.width) + f64::from(layout.runs.height));
    let longer = length(a[0], a[1]).max(length(b[0], b[1]));
    (longer * 4.0).ceil().clamp(1.0, most) as usize
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[Field::new(
    "edges",
    Shape::Count,
    "UV seam edges through a line",
)];

/// Runs the rule.
pub fn check(layout: &UvLayout) -> Option<Finding> {
    let p = layout.primitive;
    let edges = seam_edges(layout)?;
    let mut location = Location::new(LocationKind::Edge, edges.edges as u64);
    let mut first = None;
    for [a, b] in &edges.seams {
        let steps = steps_along(layout, &a.texel, &b.texel);
        let ink_a = || ink_along(layout, a.texel[0], a.texel[1], steps);
        let ink_b = || ink_along(layout, b.texel[0], b.texel[1], steps);
        let same_ink = ink_a()
            .zip(ink_b())
            .all(|(x, y)| x.is_some() == y.is_some());
        if same_ink {
            continue;
        }
        let ink = ink_a().chain(ink_b()).find_map(|t| t);
        if let Some(texel) = ink {
            let vertex = a.vertices[0];
            first.get_or_insert((a.triangle, texel));
            location.add(Sample {
                index: Some(vertex as u64),
                position: Some(p.positions[vertex as usize]),
                texel: Some(texel),
            });
        }
    }
    let (triangle, texel) = first?;
    Some(
        rules::finding(rules::SEAM,
            format!(
                "{} UV seam edge(s) cut a line (first in triangle {triangle}, over texel {texel:?}): \
                 the line breaks or jumps there",
                location.count
            ),
        )
        .at_pointer(&layout.pointer)
        .with_values(serde_json::json!({ "edges": location.count }))
        .with_location(location)
        .with_hint("move the seam off the line, or continue the line across the seam in the texture at matching texels"),
    )
}

#[cfg(test)]
mod tests {
    use super::super::testmesh;
    use super::super::*;

    fn run(p: &cel_scene::Primitive) -> Vec<Finding> {
        testmesh::run(p, |l: &UvLayout| super::check(l).into_iter().collect())
    }

    /// Splits the strip's vertices at station `at` and moves the second half's UVs by `shift`.
    fn split(at: usize, shift: [f32; 2]) -> cel_scene::Primitive {
        let mut p = testmesh::strip(8, 1.0, 0.01);
        let uvs = &mut p.texcoords[0];
        let base = p.positions.len() as u32;
        p.positions.extend_from_within(2 * at..2 * at + 2);
        uvs.extend_from_within(2 * at..2 * at + 2);
        for uv in uvs[2 * at + 2..].iter_mut() {
            uv[0] += shift[0];
            uv[1] += shift[1];
        }
        // Triangles of the cell after station `at` use the copies.
        let indices = p.indices.as_mut().unwrap();
        for i in indices[6 * at..6 * at + 6].iter_mut() {
            if *i == 2 * at as u32 {
                *i = base;
            } else if *i == 2 * at as u32 + 1 {
                *i = base + 1;
            }
        }
        p
    }

    #[test]
    fn a_seam_across_the_line_is_found_and_a_welded_twin_is_clean() {
        assert!(run(&testmesh::strip(8, 1.0, 0.01)).is_empty());
        // A split with identical UVs is no seam.
        assert!(run(&split(4, [0.0, 0.0])).is_empty());
        let f = run(&split(4, [0.0, 0.1]));
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].code, "LINE_SEAM_CUT");
        assert_eq!(f[0].location.as_ref().unwrap().count, 1);
    }

    #[test]
    fn a_seam_moved_along_the_lines_row_keeps_the_line_whole() {
        // The second half moves 6.4 texels along u: both sides of the seam
        // cross the same two ink rows, so the line runs on across it.
        assert!(run(&split(4, [0.1, 0.0])).is_empty());
        // Moved half a texel row across v, the sides read different ink.
        assert_eq!(run(&split(4, [0.0, 1.5 / 64.0])).len(), 1);
    }
}
