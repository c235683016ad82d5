//! The UV seams of a layout. Corners closer than the profile's
//! `seam_position` tolerance (a fraction of the bounding-box diagonal) are
//! one place on the model; an edge between two such places that appears in
//! two triangles with different UVs is a seam, one place on the model
//! mapped to two places in the texture. Each seam comes as its two sides,
//! with the edge's ends in the same (place) order on both.

use std::collections::BTreeMap;

use super::UvLayout;

/// One side of a seam: the edge as one triangle maps it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeamSide {
    /// The triangle (index in the primitive).
    pub triangle: usize,
    /// The edge's vertices.
    pub vertices: [u32; 2],
    /// The edge's ends in texel space.
    pub texel: [[f64; 2]; 2],
}

/// The seams of a layout, and how many model edges were looked at.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SeamEdges {
    /// Edges between two distinct places on the model.
    pub edges: usize,
    /// The seams, each as its two sides, in place order.
    pub seams: Vec<[SeamSide; 2]>,
}

/// The seams of `layout`'s primitive; `None` for a primitive without extent.
pub fn seam_edges(layout: &UvLayout) -> Option<SeamEdges> {
    let p = layout.primitive;
    let (min, max) = p.bounds()?;
    let diagonal =
        ((max[0] - min[0]).powi(2) + (max[1] - min[1]).powi(2) + (max[2] - min[2]).powi(2)).sqrt();
    let cell = (layout.profile.tolerances.seam_position * diagonal).max(f32::MIN_POSITIVE) as f64;
    let place = |v: u32| p.positions[v as usize].map(|c| (c as f64 / cell).round() as i64);
    let mut edges: BTreeMap<([i64; 3], [i64; 3]), Vec<SeamSide>> = BTreeMap::new();
    for t in &layout.triangles {
        for k in 0..3 {
            let (i, j) = (k, (k + 1) % 3);
            let (pa, pb) = (place(t.vertices[i]), place(t.vertices[j]));
            if pa == pb {
                continue;
            }
            let (key, (a, b)) = if pa < pb {
                ((pa, pb), (i, j))
            } else {
                ((pb, pa), (j, i))
            };
            edges.entry(key).or_default().push(SeamSide {
                triangle: t.index,
                vertices: [t.vertices[a], t.vertices[b]],
                texel: [t.texel[a], t.texel[b]],
            });
        }
    }
    let seams = edges
        .values()
        .filter(|sides| sides.len() == 2)
        .filter(|sides| {
            let (a, b) = (sides[0].texel, sides[1].texel);
            (0..2).any(|e| (a[e][0] - b[e][0]).abs() > 0.01 || (a[e][1] - b[e][1]).abs() > 0.01)
        })
        .map(|sides| [sides[0], sides[1]])
        .collect();
    Some(SeamEdges {
        edges: edges.len(),
        seams,
    })
}
