//! The coincident-corner index: which vertices of a primitive sit at the same
//! position (within a distance), because an exporter split one corner along a
//! UV seam or a hard edge.
//!
//! Based on a uniform grid with sorting instead of a hash table (as in
//! sort-based spatial hashing for particle neighbour search): positions are
//! bucketed into cells at least 32 tolerances wide, each cell's coordinates
//! packed with the vertex index into one 64-bit sort key, and the vertices sorted, so that one
//! cell's vertices are contiguous. Each vertex is compared with the later
//! vertices of its own cell and, only when it lies within a tolerance of a
//! cell face, with the vertices of the neighbouring cells whose key is larger
//! (found by binary search); each close pair is thus seen once and merged with
//! union–find. Time is O(n log n) for the sort; never quadratic for real
//! meshes. The result does not depend on any ordering: each group is the
//! sorted list of its vertex indices, and groups are ordered by their lowest index.

use rayon::slice::ParallelSliceMut;

/// Groups of coincident vertices.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Corners {
    /// Every group of two or more coincident vertices, members ascending,
    /// groups ordered by their first member.
    pub groups: Vec<Vec<u32>>,
}

/// Smallest cell width in tolerances: wide enough that most vertices need only their own cell.
const CELL_IN_TOLERANCES: f32 = 32.0;

/// Bits per axis in a packed cell key: three axes and a 32-bit vertex index
/// make one `u64` sort key.
const AXIS_BITS: u32 = 10;
const AXIS_MAX: i64 = (1 << AXIS_BITS) - 1;

/// The cell key, in the upper 30 bits of a sort entry.
fn pack(cell: [i64; 3]) -> u64 {
    (((cell[0] as u64) << (2 * AXIS_BITS)) | ((cell[1] as u64) << AXIS_BITS) | cell[2] as u64) << 32
}

/// The cell key of a sort entry.
fn key_of(entry: u64) -> u64 {
    entry & !0xffff_ffff
}

impl Corners {
    /// Groups `positions` that lie within `tolerance` of each other
    /// (transitively). Non-finite positions are never grouped.
    pub fn build(positions: &[[f32; 3]], tolerance: f32) -> Corners {
        let Some((min, max)) = cel_scene::bounds_of(positions.iter()) else {
            return Corners::default();
        };
        let extent = (0..3).map(|k| max[k] - min[k]).fold(0.0f32, f32::max);
        // Cells never so small that a coordinate overflows its bits.
        let cell_size = (tolerance * CELL_IN_TOLERANCES)
            .max(extent / (AXIS_MAX - 1) as f32)
            .max(f32::MIN_POSITIVE);
        let cell_of = |p: &[f32; 3]| -> [i64; 3] {
            std::array::from_fn(|k| (((p[k] - min[k]) / cell_size) as i64).clamp(0, AXIS_MAX))
        };
        let mut order: Vec<u64> = positions
            .iter()
            .enumerate()
            .filter(|(_, p)| p.iter().all(|c| c.is_finite()))
            .map(|(i, p)| pack(cell_of(p)) | i as u64)
            .collect();
        // Keys are unique (vertex index last), so the parallel sort is deterministic.
        order.par_sort_unstable();

        let mut parent: Vec<u32> = (0..positions.len() as u32).collect();
        let tol2 = tolerance * tolerance;
        let close = |a: &[f32; 3], b: &[f32; 3]| {
            (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2) <= tol2
        };
        for (at, &entry) in order.iter().enumerate() {
            let (key, i) = (key_of(entry), entry as u32);
            let p = &positions[i as usize];
            // The rest of this cell.
            for &other in &order[at + 1..] {
                let j = other as u32;
                if key_of(other) != key {
                    break;
                }
                if close(p, &positions[j as usize]) {
                    union(&mut parent, i, j);
                }
            }
            // Neighbouring cells with a larger key, where this vertex is near their face.
            let cell = cell_of(p);
            let mut reach = [[0i64; 2]; 3];
            let mut near_face = false;
            for k in 0..3 {
                let local = p[k] - min[k] - cell[k] as f32 * cell_size;
                reach[k] = [
                    -i64::from(local <= tolerance && cell[k] > 0),
                    i64::from(local >= cell_size - tolerance && cell[k] < AXIS_MAX),
                ];
                near_face |= reach[k] != [0, 0];
            }
            if !near_face {
                continue;
            }
            for dx in reach[0][0]..=reach[0][1] {
                for dy in reach[1][0]..=reach[1][1] {
                    for dz in reach[2][0]..=reach[2][1] {
                        let neighbour = pack([cell[0] + dx, cell[1] + dy, cell[2] + dz]);
                        if neighbour <= key {
                            continue;
                        }
                        let from = at + gallop(&order[at..], neighbour);
                        for &other in &order[from..] {
                            let j = other as u32;
                            if key_of(other) != neighbour {
                                break;
                            }
                            if close(p, &positions[j as usize]) {
                                union(&mut parent, i, j);
                            }
                        }
                    }
                }
            }
        }
        drop(order);

        // Roots are the lowest member, so visiting vertices in index order
        // fills each group ascending; groups are then ordered by their root.
        let roots: Vec<u32> = (0..positions.len() as u32)
            .map(|i| find(&mut parent, i))
            .collect();
        let mut size = vec![0u32; positions.len()];
        for &root in &roots {
            size[root as usize] += 1;
        }
        let mut slot = vec![u32::MAX; positions.len()];
        let mut groups: Vec<Vec<u32>> = Vec::new();
        for (i, &root) in roots.iter().enumerate() {
            let root = root as usize;
            if size[root] < 2 {
                continue;
            }
            if slot[root] == u32::MAX {
                slot[root] = groups.len() as u32;
                groups.push(Vec::with_capacity(size[root] as usize));
            }
            groups[slot[root] as usize].push(i as u32);
        }
        Corners { groups }
    }

    /// Vertices that belong to some group.
    pub fn grouped_vertices(&self) -> usize {
        self.groups.iter().map(Vec::len).sum()
    }
}

/// The first position in sorted `entries` whose entry is not below `target`,
/// searched outwards from the start: neighbour cells along z are a few
/// entries away, along y a few hundred, so this beats a plain binary search.
fn gallop(entries: &[u64], target: u64) -> usize {
    let mut high = 1;
    while high < entries.len() && entries[high] < target {
        high *= 2;
    }
    let low = high / 2;
    let high = high.min(entries.len());
    low + entries[low..high].partition_point(|&e| e < target)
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
    fn gallop_finds_the_first_entry_not_below_the_target() {
        let entries: Vec<u64> = (0..100).map(|i| i * 2).collect();
        for target in 0..210 {
            assert_eq!(
                gallop(&entries, target),
                entries.partition_point(|&e| e < target),
                "{target}"
            );
        }
        assert_eq!(gallop(&[], 5), 0);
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
