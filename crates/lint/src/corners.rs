//! The coincident-corner index: which vertices of a primitive sit at the same
//! position (within a distance), because an exporter split one corner along a
//! UV seam or a hard edge.
//!
//! Based on a uniform hash grid (as in spatial hashing for collision
//! detection): positions are bucketed into cells four tolerances wide, the
//! buckets sorted by cell, and each vertex compared only with the vertices of
//! its own cell and, when it lies within a tolerance of a cell face, of the
//! neighbouring cells. Pairs within the tolerance are merged with union–find.
//! Expected time is O(n log n) for the sort; never quadratic for real meshes.
//! The result does not depend on hashing order: each group is the sorted list
//! of its vertex indices, and groups are ordered by their lowest index.

use std::collections::HashMap;

/// Groups of coincident vertices.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Corners {
    /// Every group of two or more coincident vertices, members ascending,
    /// groups ordered by their first member.
    pub groups: Vec<Vec<u32>>,
}

/// Cell width in tolerances: wide enough that most vertices need only their own cell.
const CELL_IN_TOLERANCES: f32 = 4.0;

type Cell = [i64; 3];

impl Corners {
    /// Groups `positions` that lie within `tolerance` of each other
    /// (transitively). Non-finite positions are never grouped.
    pub fn build(positions: &[[f32; 3]], tolerance: f32) -> Corners {
        let cell_size = tolerance * CELL_IN_TOLERANCES;
        let cell_of = |p: &[f32; 3]| -> Cell { p.map(|c| (c / cell_size).floor() as i64) };
        let mut order: Vec<(Cell, u32)> = positions
            .iter()
            .enumerate()
            .filter(|(_, p)| p.iter().all(|c| c.is_finite()))
            .map(|(i, p)| (cell_of(p), i as u32))
            .collect();
        order.sort_unstable();
        let mut ranges: HashMap<Cell, (usize, usize)> = HashMap::with_capacity(order.len());
        let mut start = 0;
        while start < order.len() {
            let mut end = start + 1;
            while end < order.len() && order[end].0 == order[start].0 {
                end += 1;
            }
            ranges.insert(order[start].0, (start, end));
            start = end;
        }

        let mut parent: Vec<u32> = (0..positions.len() as u32).collect();
        let tol2 = tolerance * tolerance;
        let close = |a: &[f32; 3], b: &[f32; 3]| {
            (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2) <= tol2
        };
        for &(cell, i) in &order {
            let p = &positions[i as usize];
            // Which neighbour cells this vertex can reach, per axis.
            let mut reach = [[0i64; 2]; 3];
            for k in 0..3 {
                let local = p[k] - cell[k] as f32 * cell_size;
                reach[k] = [
                    if local <= tolerance { -1 } else { 0 },
                    if local >= cell_size - tolerance { 1 } else { 0 },
                ];
            }
            for dx in reach[0][0]..=reach[0][1] {
                for dy in reach[1][0]..=reach[1][1] {
                    for dz in reach[2][0]..=reach[2][1] {
                        let neighbour = [cell[0] + dx, cell[1] + dy, cell[2] + dz];
                        let Some(&(s, e)) = ranges.get(&neighbour) else {
                            continue;
                        };
                        for &(_, j) in &order[s..e] {
                            if j > i && close(p, &positions[j as usize]) {
                                union(&mut parent, i, j);
                            }
                        }
                    }
                }
            }
        }

        // Roots are the lowest member, so sorting (root, vertex) pairs gives
        // groups in order of their first member, members ascending.
        let mut pairs: Vec<(u32, u32)> = (0..positions.len() as u32)
            .map(|i| (find(&mut parent, i), i))
            .collect();
        pairs.sort_unstable();
        let mut groups: Vec<Vec<u32>> = Vec::new();
        for chunk in pairs.chunk_by(|a, b| a.0 == b.0) {
            if chunk.len() > 1 {
                groups.push(chunk.iter().map(|&(_, i)| i).collect());
            }
        }
        Corners { groups }
    }

    /// Vertices that belong to some group.
    pub fn grouped_vertices(&self) -> usize {
        self.groups.iter().map(Vec::len).sum()
    }
}

fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let grand = parent[parent[i as usize] as usize];
        parent[i as usize] = grand;
        i = grand;
    }
    i
}

/// Joins the sets of `a` and `b`, keeping the lower index as the root.
fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        let (low, high) = if ra < rb { (ra, rb) } else { (rb, ra) };
        parent[high as usize] = low;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_of_one_corner_group_and_others_do_not() {
        let positions = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.00001],
            [0.5, 0.5, 0.5],
            [0.0, 0.0, 0.0],
        ];
        let corners = Corners::build(&positions, 0.0001);
        assert_eq!(corners.groups, vec![vec![0, 2, 5], vec![1, 3]]);
    }

    #[test]
    fn neighbours_across_a_cell_face_are_found() {
        // 0.4 tolerance-widths apart, straddling the cell boundary at 0.
        let positions = vec![[-0.00002, 0.3, 0.3], [0.00002, 0.3, 0.3]];
        let corners = Corners::build(&positions, 0.0001);
        assert_eq!(corners.groups, vec![vec![0, 1]]);
    }

    #[test]
    fn non_finite_positions_are_never_grouped() {
        let positions = vec![[f32::NAN, 0.0, 0.0], [f32::NAN, 0.0, 0.0], [0.0; 3]];
        assert!(Corners::build(&positions, 0.1).groups.is_empty());
    }

    #[test]
    fn a_grid_of_split_quads_groups_every_shared_corner() {
        // n×n quads, each with its own four corners: inner points are shared by 4.
        let n = 30;
        let mut positions = Vec::new();
        for y in 0..n {
            for x in 0..n {
                for (dx, dy) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                    positions.push([(x + dx) as f32 * 0.1, (y + dy) as f32 * 0.1, 0.0]);
                }
            }
        }
        let corners = Corners::build(&positions, 1e-4);
        assert_eq!(corners.groups.len(), (n + 1) * (n + 1) - 4);
        assert_eq!(corners.grouped_vertices(), positions.len() - 4);
    }
}
