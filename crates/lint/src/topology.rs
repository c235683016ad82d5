//! The mesh as the hull sees it: vertices welded across coincident corners
//! (a UV seam or a hard edge splits a corner, the surface stays closed), the
//! edges between welded vertices with how many triangles use each, and each
//! welded vertex's neighbours. An edge used by one triangle is an open
//! border; the line runs of `OUTLINE_SUBPIXEL` follow the neighbours.
//!
//! Built by sorting every triangle side as a packed pair of welded indices:
//! O(t log t) for t triangles, independent of thread count.

use crate::PrimitiveView;

/// One edge between two welded vertices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Edge {
    /// The welded end points, `a < b`.
    pub a: u32,
    /// See `a`.
    pub b: u32,
    /// The vertices of the first triangle side that lies on this edge (as
    /// the triangle names them, before welding).
    pub sides: [u32; 2],
    /// How many triangle sides lie on it: 1 is an open border.
    pub uses: u32,
}

/// Welded vertices, their edges and neighbours.
#[derive(Debug, Clone, Default)]
pub struct Topology {
    /// Each vertex's welded representative: the lowest index at its position.
    pub weld: Vec<u32>,
    /// Every edge once, ordered by `(a, b)`.
    pub edges: Vec<Edge>,
    /// `neighbours[offsets[v]..offsets[v + 1]]` are the welded neighbours of
    /// representative `v` (empty for a vertex that is not a representative).
    offsets: Vec<u32>,
    neighbours: Vec<u32>,
}

impl Topology {
    /// The topology of `view`'s triangles, welded by its coincident corners.
    pub fn build(view: &PrimitiveView) -> Topology {
        let n = view.len();
        let mut weld: Vec<u32> = (0..n as u32).collect();
        for group in view.corners.groups() {
            for &v in group {
                weld[v as usize] = group[0];
            }
        }
        let mut sides: Vec<(u64, [u32; 2])> = Vec::with_capacity(view.triangles.len() * 3);
        for t in view.triangles.iter() {
            for (p, q) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                let (a, b) = (weld[p as usize], weld[q as usize]);
                if a != b {
                    let key = (a.min(b) as u64) << 32 | a.max(b) as u64;
                    sides.push((key, [p, q]));
                }
            }
        }
        // A total order (edge, then the side's vertices): the first side of
        // an edge does not depend on the sort.
        sides.sort_unstable();
        let mut edges: Vec<Edge> = Vec::new();
        for (key, pair) in sides {
            let (a, b) = ((key >> 32) as u32, key as u32);
            match edges.last_mut() {
                Some(e) if e.a == a && e.b == b => e.uses += 1,
                _ => edges.push(Edge {
                    a,
                    b,
                    sides: pair,
                    uses: 1,
                }),
            }
        }
        let mut degree = vec![0u32; n + 1];
        for e in &edges {
            degree[e.a as usize] += 1;
            degree[e.b as usize] += 1;
        }
        let mut offsets = Vec::with_capacity(n + 1);
        let mut total = 0u32;
        for d in &degree[..n] {
            offsets.push(total);
            total += d;
        }
        offsets.push(total);
        let mut fill = offsets.clone();
        let mut neighbours = vec![0u32; total as usize];
        for e in &edges {
            for (from, to) in [(e.a, e.b), (e.b, e.a)] {
                neighbours[fill[from as usize] as usize] = to;
                fill[from as usize] += 1;
            }
        }
        Topology {
            weld,
            edges,
            offsets,
            neighbours,
        }
    }

    /// The welded neighbours of representative `v`.
    pub fn neighbours(&self, v: u32) -> &[u32] {
        let (lo, hi) = (self.offsets[v as usize], self.offsets[v as usize + 1]);
        &self.neighbours[lo as usize..hi as usize]
    }

    /// True when `v` is its own representative (the lowest index at its position).
    pub fn is_representative(&self, v: u32) -> bool {
        self.weld[v as usize] == v
    }

    /// The edges used by a single triangle: the open borders.
    pub fn open_edges(&self) -> impl Iterator<Item = &Edge> {
        self.edges.iter().filter(|e| e.uses == 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::testing::{clean_grid, split_column};

    #[test]
    fn a_grid_has_its_rim_open_and_a_seam_stays_closed() {
        let profile = cel_profile::Profile::ggxrd();
        let prim = clean_grid(3);
        let view = PrimitiveView::new(&prim, &profile);
        let t = Topology::build(&view);
        // A 3×3 grid of quads: 12 rim edges.
        assert_eq!(t.open_edges().count(), 12);
        // The centre-ish vertex 5 has six neighbours (a triangulated grid).
        assert_eq!(t.neighbours(5).len(), 6);
        let mut seamed = clean_grid(3);
        split_column(&mut seamed, 3, 1);
        let view = PrimitiveView::new(&seamed, &profile);
        let t = Topology::build(&view);
        assert_eq!(t.open_edges().count(), 12);
    }
}
