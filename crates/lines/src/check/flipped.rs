//! `LINE_UV_FLIPPED`: folded UV triangles under a line. Triangles that
//! share an edge's two vertices form UV islands; within an island every
//! triangle should wind the same way in UV. Triangles under a line that
//! wind against their island's majority are folded (mirrored islands, as
//! on symmetric characters, are their own islands and are not flagged).

use cel_report::{Field, Finding, Shape};

use super::{rules, UvLayout};

fn find(parent: &mut [usize], i: usize) -> usize {
    let mut r = i;
    while parent[r] != r {
        r = parent[r];
    }
    let mut i = i;
    while parent[i] != r {
        let next = parent[i];
        parent[i] = r;
        i = next;
    }
    r
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[Field::new(
    "triangles",
    Shape::Count,
    "UV triangles under a line wound against their island",
)];

/// Runs the rule.
pub fn check(layout: &UvLayout) -> Option<Finding> {
    let tris = &layout.triangles;
    let mut parent: Vec<usize> = (0..tris.len()).collect();
    let mut by_edge: std::collections::HashMap<(u32, u32), usize> =
        std::collections::HashMap::new();
    for (k, t) in tris.iter().enumerate() {
        for e in 0..3 {
            let (a, b) = (t.vertices[e], t.vertices[(e + 1) % 3]);
            if let Some(&other) = by_edge.get(&(a.min(b), a.max(b))) {
                let (ra, rb) = (find(&mut parent, k), find(&mut parent, other));
                parent[ra] = rb;
            } else {
                by_edge.insert((a.min(b), a.max(b)), k);
            }
        }
    }
    let mut balance: std::collections::HashMap<usize, i64> = std::collections::HashMap::new();
    let signs: Vec<i64> = tris
        .iter()
        .map(|t| {
            let a = t.uv_area2();
            if a.abs() <= 1e-9 {
                0
            } else if a > 0.0 {
                1
            } else {
                -1
            }
        })
        .collect();
    for (k, sign) in signs.iter().enumerate() {
        let r = find(&mut parent, k);
        *balance.entry(r).or_default() += sign;
    }
    let bad: Vec<usize> = (0..tris.len())
        .filter(|&k| {
            let island = balance[&find(&mut parent, k)];
            !tris[k].near.is_empty() && signs[k] != 0 && island != 0 && signs[k] != island.signum()
        })
        .collect();
    let first = &tris[*bad.first()?];
    Some(
        rules::finding(
            rules::FLIPPED,
            format!(
                "{} triangle(s) under a line are folded in UV, wound against their UV island \
                 (first: triangle {}): the line doubles or vanishes there",
                bad.len(),
                first.index
            ),
        )
        .at_pointer(&layout.pointer)
        .with_location(layout.location(bad.iter().map(|&k| (&tris[k], tris[k].near[0]))))
        .with_values(serde_json::json!({ "triangles": bad.len() }))
        .with_hint(
            "unfold the UVs so that every face under the line keeps the island's orientation",
        ),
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
    fn a_fold_is_found_and_a_mirrored_island_is_not() {
        assert!(run(&testmesh::strip(8, 1.0, 0.01)).is_empty());
        // Mirror the whole island in u: still consistent.
        let mut mirrored = testmesh::strip(8, 1.0, 0.01);
        for uv in &mut mirrored.texcoords[0] {
            uv[0] = 1.0 - uv[0];
        }
        assert!(run(&mirrored).is_empty());
        // Fold station 4 back past station 3: its neighbouring cells wind the other way.
        let mut folded = testmesh::strip(8, 1.0, 0.01);
        let u3 = folded.texcoords[0][6][0];
        folded.texcoords[0][8][0] = u3 - 2.0 / 64.0;
        folded.texcoords[0][9][0] = u3 - 2.0 / 64.0;
        let f = run(&folded);
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].code, "LINE_UV_FLIPPED");
        assert_eq!(f[0].location.as_ref().unwrap().count, 2);
    }
}
