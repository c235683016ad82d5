//! The coincident-corner index: which vertices of a primitive sit at the same
//! position (within a distance), because an exporter split one corner along a
//! UV seam or a hard edge.
//!
//! Two vertices are coincident when their distance is at most the tolerance
//! (squared differences summed in `f32`), and coincidence is transitive:
//! groups are the connected components of that relation. Non-finite
//! positions are never grouped.
//!
//! Linear in practice, with sequential memory access (a uniform grid and
//! counting sorts by hashed cell, as in sort-based spatial hashing for
//! particle neighbour search, with the neighbour cells folded in as "ghost"
//! entries):
//!
//! 1. Positions are quantized to cells a few tolerances wide. A close pair
//!    lies in the same cell or in neighbouring ones; in the neighbouring case
//!    both vertices lie within a tolerance of the faces between them. So every
//!    vertex is entered in its own cell, and again (as a ghost) in each cell
//!    reached by stepping down along the axes where it lies within a tolerance
//!    of the cell's lower face. Each close pair then meets in the cell with
//!    the smaller coordinate on every axis.
//! 2. Cells are grouped into regions (blocks of cells, a sixty-fourth of the
//!    mesh wide), and regions into buckets by their place in the grid's
//!    x-then-y-then-z order of regions (consecutive regions share a bucket,
//!    and buckets follow one another through space). Each chunk of vertices
//!    sorts its entries by bucket (a counting sort, in cache) into its own
//!    list; a bucket's entries are its pieces of every chunk's list.
//! 3. Bucket by bucket (in parallel, each in cache), the vertices are placed
//!    in their cells, the entries sorted by a hash of the cell, and within
//!    each run of one hash every pair of distinct positions compared (copies
//!    of one position are joined without comparing). Close pairs are merged
//!    with union–find, keeping the lowest index as the root.
//!
//! A bucket holds whole regions, so the positions it reads lie close together
//! in memory for any mesh whose vertex order follows its surface, and the
//! buckets, done in order, read on where the previous ones stopped.
//!
//! The result is a property of the positions alone: each group lists its
//! members ascending and groups are ordered by their lowest member, whatever
//! the thread count or the order of the work.

use std::sync::atomic::{AtomicU32, Ordering};

use rayon::prelude::*;

/// Groups of coincident vertices, stored flat (one allocation for all groups).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Corners {
    /// Every group's members, group after group.
    members: Vec<u32>,
    /// Where each group starts in `members`; a group ends where the next starts.
    starts: Vec<u32>,
}

/// Cell width in tolerances: wide enough that few vertices lie near a lower
/// face (and need ghost entries), narrow enough that a cell holds few
/// vertices even in dense meshes.
const CELL_IN_TOLERANCES: f64 = 16.0;

/// Bits per axis of a cell coordinate: cells are widened when the mesh spans
/// more than this many of them, so coordinates pack into one `u64`.
const AXIS_BITS: u32 = 21;

/// Vertices per unit of parallel work (fixed, though the result does not
/// depend on it).
const CHUNK: usize = 1 << 15;

/// Runs of at most this many entries compare every pair; longer ones
/// (dense meshes, many copies of one position) sort first.
const SMALL_RUN: usize = 3;

/// Key bits that pick a bucket of the distribution (2048 buckets at most).
const TOP_BITS: u32 = 11;

impl Corners {
    /// Groups `positions` that lie within `tolerance` of each other
    /// (transitively). Non-finite positions are never grouped.
    pub fn build(positions: &[[f32; 3]], tolerance: f32) -> Corners {
        Corners::build_within(positions, tolerance, bounds(positions))
    }

    /// [`Corners::build`] for positions whose [`bounds`] are known.
    pub(crate) fn build_within(
        positions: &[[f32; 3]],
        tolerance: f32,
        bounds: Option<([f32; 3], [f32; 3])>,
    ) -> Corners {
        Corners::build_in_chunks(positions, tolerance, bounds, CHUNK)
    }

    fn build_in_chunks(
        positions: &[[f32; 3]],
        tolerance: f32,
        bounds: Option<([f32; 3], [f32; 3])>,
        chunk: usize,
    ) -> Corners {
        let n = positions.len();
        assert!(n <= u32::MAX as usize, "vertex indices are 32-bit");
        let Some(grid) = bounds.map(|b| Grid::new(positions.len(), b, tolerance)) else {
            return Corners::default();
        };
        let roots = Roots::new(n);
        grid.join_close(positions, chunk, &roots);
        roots.into_groups()
    }

    /// Every group: its members ascending; groups ordered by their first member.
    pub fn groups(&self) -> impl ExactSizeIterator<Item = &[u32]> + '_ {
        (0..self.starts.len()).map(|g| {
            let end = self
                .starts
                .get(g + 1)
                .map_or(self.members.len(), |&e| e as usize);
            &self.members[self.starts[g] as usize..end]
        })
    }

    /// How many groups.
    pub fn group_count(&self) -> usize {
        self.starts.len()
    }

    /// Vertices that belong to some group.
    pub fn grouped_vertices(&self) -> usize {
        self.members.len()
    }
}

/// The smallest and largest finite coordinates of `positions` on each axis
/// (in parallel), or `None` when no position is finite.
pub fn bounds(positions: &[[f32; 3]]) -> Option<([f32; 3], [f32; 3])> {
    let chunk = |c: &[[f32; 3]]| {
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for p in c.iter().filter(|p| p.iter().all(|v| v.is_finite())) {
            for k in 0..3 {
                // Plain comparisons (no NaN here): one instruction each.
                lo[k] = if p[k] < lo[k] { p[k] } else { lo[k] };
                hi[k] = if p[k] > hi[k] { p[k] } else { hi[k] };
            }
        }
        (lo[0] <= hi[0]).then_some((lo, hi))
    };
    positions.par_chunks(CHUNK).map(chunk).reduce(
        || None,
        |a, b| match (a, b) {
            (Some((a0, a1)), Some((b0, b1))) => Some((
                std::array::from_fn(|k| a0[k].min(b0[k])),
                std::array::from_fn(|k| a1[k].max(b1[k])),
            )),
            (a, b) => a.or(b),
        },
    )
}

/// The cell grid of one primitive. Coordinates are measured in cells,
/// from half a cell below the lowest position (see [`Grid::locate`]).
struct Grid {
    /// Cells per unit length.
    per_cell: f64,
    /// Per axis, the lowest position in cells, plus a half.
    base: [f64; 3],
    /// A vertex this close (in cells) to a lower cell face gets a ghost
    /// entry in the cell below: the tolerance, widened against rounding,
    /// minus the half of `base`.
    reach: f64,
    /// The tolerance, squared, as the distance test reads it.
    tol2: f32,
    /// Cell coordinates shifted right by this give the region of a cell.
    region_shift: u32,
    /// Regions along x and along y (see [`Grid::region_key`]).
    regions: [u64; 2],
    /// The step of the region key from one region to the next in the grid's order.
    region_step: u64,
    /// Key bits that pick a bucket: fewer for small primitives.
    top: u32,
}

/// Regions across the mesh's extent (see [`Grid::region_shift`]).
const REGIONS_PER_AXIS: f64 = 64.0;

/// Largest cell coordinate on an axis.
const AXIS_MAX: i64 = (1 << AXIS_BITS) - 1;

impl Grid {
    /// The grid for `vertices` positions within `bounds`.
    fn new(vertices: usize, (min, max): ([f32; 3], [f32; 3]), tolerance: f32) -> Grid {
        let extent = (0..3)
            .map(|k| max[k] as f64 - min[k] as f64)
            .fold(0.0, f64::max);
        let tolerance = tolerance.max(0.0);
        // Cells never so small that a coordinate overflows its bits.
        let cell = (tolerance as f64 * CELL_IN_TOLERANCES)
            .max(extent / (AXIS_MAX - 1) as f64)
            .max(f64::MIN_POSITIVE);
        let per_cell = 1.0 / cell;
        // Rounding in measuring a position in cells: a few units in the last
        // place of the largest coordinate in cells; in the f32 distance test,
        // below a millionth of the tolerance.
        let largest = (0..3)
            .map(|k| min[k].abs().max(max[k].abs()) as f64 * per_cell)
            .fold(1.0, f64::max);
        let rounding = 16.0 * f64::EPSILON * largest + 1e-9;
        let region_shift = (extent / REGIONS_PER_AXIS / cell)
            .log2()
            .ceil()
            .clamp(0.0, AXIS_BITS as f64) as u32;
        // Cell coordinates run from 0 to the extent in cells plus one (see
        // `locate`); one more for safety.
        let regions: [u64; 3] = std::array::from_fn(|k| {
            let cells = ((max[k] as f64 - min[k] as f64) * per_cell + 2.0) as u64;
            (cells.min(AXIS_MAX as u64) >> region_shift) + 1
        });
        Grid {
            per_cell,
            base: min.map(|m| m as f64 * per_cell + 0.5),
            reach: tolerance as f64 * (1.0 + 1e-3) * per_cell + rounding - 0.5,
            tol2: tolerance * tolerance,
            region_shift,
            regions: [regions[0], regions[1]],
            region_step: u64::MAX / (regions[0] * regions[1] * regions[2]),
            top: (vertices.max(1).ilog2() + 1).min(TOP_BITS),
        }
    }

    /// The cell of `p`, the axes along which `p` lies within reach of the
    /// cell's lower face (with a cell below), and the axes along which the
    /// cell is the first of its region, both as bit masks.
    ///
    /// The cell coordinate is the floor of the position in cells, except
    /// that a position exactly on a face may land in the cell below it: it
    /// is rounded, half a cell lower, to the nearest integer (to even on a
    /// tie) by adding 1.5·2⁵² in `f64`, with no conversion that must check
    /// for overflow. The position within the cell is measured from the cell
    /// found, so it lies in [0, 1] cells either way, which is all the ghost
    /// rule needs.
    #[inline]
    fn locate(&self, p: &[f32; 3]) -> ([i64; 3], u32, u32) {
        const ROUND: f64 = 6_755_399_441_055_744.0; // 1.5·2⁵²
        let region_mask = (1i64 << self.region_shift) - 1;
        let mut cell = [0i64; 3];
        let (mut low, mut first) = (0u32, 0u32);
        for k in 0..3 {
            // The position in cells, less a half.
            let t = p[k] as f64 * self.per_cell - self.base[k];
            let rounded = t + ROUND;
            let c = rounded.to_bits() as i64 - ROUND.to_bits() as i64;
            cell[k] = c;
            low |= u32::from((c > 0) & (t - (rounded - ROUND) <= self.reach)) << k;
            first |= u32::from(c & region_mask == 0) << k;
        }
        (cell, low, first)
    }

    /// The key of region `r`, whose top bits pick its bucket: its place in
    /// the grid's order of regions (x, then y, then z), spread over the
    /// whole `u64`, so that consecutive regions fall in one bucket or in
    /// consecutive ones.
    #[inline]
    fn region_key(&self, r: [i64; 3]) -> u64 {
        let [x, y] = self.regions;
        let place = r[0] as u64 + x * (r[1] as u64 + y * r[2] as u64);
        place.wrapping_mul(self.region_step)
    }

    /// Calls `emit` with the entries of a vertex `i` at `p`: its own cell
    /// first, then a ghost in every cell reached by stepping down along some
    /// of the axes where `p` lies within reach of the lower face. An entry
    /// is the cell's key (see [`Grid::key`]) << 32 | i. None for a
    /// non-finite position.
    #[inline]
    fn entries(&self, i: u32, p: &[f32; 3], mut emit: impl FnMut(u64)) {
        if !p.iter().all(|c| c.is_finite()) {
            return;
        }
        let (cell, low, first) = self.locate(p);
        let region = cell.map(|c| c >> self.region_shift);
        let region_key = self.region_key(region);
        let i = u64::from(i);
        emit(self.key(region_key, cell) | i);
        for_subsets(low, |step| {
            let crossing = step & first;
            let region_key = if crossing == 0 {
                region_key
            } else {
                self.region_key(stepped(region, crossing))
            };
            emit(self.key(region_key, stepped(cell, step)) | i);
        });
    }

    /// The key of a cell (in the upper half of a `u64`): its region's key
    /// in the top bits, which pick the bucket, and the cell's hash below.
    #[inline]
    fn key(&self, region_key: u64, cell: [i64; 3]) -> u64 {
        let low_bits = u64::MAX >> self.top;
        (region_key & !low_bits | hash(cell) >> self.top & low_bits) & !0xffff_ffff
    }

    /// Joins every pair of vertices within the tolerance in `roots`.
    fn join_close(&self, positions: &[[f32; 3]], chunk: usize, roots: &Roots) {
        let buckets = 1usize << self.top;
        let bucket_of = |e: u64| (e >> (64 - self.top)) as usize;
        // Counting sort of the entries by bucket, chunk by chunk (in
        // cache): each chunk makes its entries and counts them, then writes
        // them in bucket order into its own list.
        let chunks: Vec<(Vec<u64>, Vec<u32>)> = positions
            .par_chunks(chunk)
            .enumerate()
            .map(|(c, ps)| {
                let mut entries = Vec::with_capacity(ps.len() + ps.len() / 2);
                let mut starts = vec![0u32; buckets + 1];
                for (i, p) in (c * chunk..).zip(ps) {
                    self.entries(i as u32, p, |e| {
                        starts[bucket_of(e) + 1] += 1;
                        entries.push(e);
                    });
                }
                for b in 0..buckets {
                    starts[b + 1] += starts[b];
                }
                let mut next = starts.clone();
                let mut sorted = vec![0u64; entries.len()];
                for e in entries {
                    let slot = &mut next[bucket_of(e)];
                    sorted[*slot as usize] = e;
                    *slot += 1;
                }
                (sorted, starts)
            })
            .collect();
        (0..buckets)
            .into_par_iter()
            .for_each_init(Bucket::default, |scratch, b| {
                let pieces = chunks
                    .iter()
                    .map(|(sorted, starts)| &sorted[starts[b] as usize..starts[b + 1] as usize]);
                scratch.join_close(self, positions, pieces, roots);
            });
    }
}

/// Calls `f` with every non-empty subset of the bits of `mask`.
#[inline]
fn for_subsets(mask: u32, mut f: impl FnMut(u32)) {
    let mut step = mask;
    while step != 0 {
        f(step);
        step = (step - 1) & mask;
    }
}

/// `block` one step down along the axes in `step` (a bit mask).
#[inline]
fn stepped(block: [i64; 3], step: u32) -> [i64; 3] {
    std::array::from_fn(|k| block[k] - i64::from(step >> k & 1))
}

/// A hash of cell coordinates whose high bits depend on every coordinate
/// bit (a shift-xor, then Fibonacci hashing).
#[inline]
fn hash(c: [i64; 3]) -> u64 {
    let packed = (c[0] << (2 * AXIS_BITS) | c[1] << AXIS_BITS | c[2]) as u64;
    (packed ^ packed >> 31).wrapping_mul(0x9e37_79b9_7f4a_7c15)
}

/// Scratch space for one bucket of the distribution (reused across buckets).
#[derive(Default)]
struct Bucket {
    /// The bucket's entries, ordered by the next bits of their key.
    sorted: Vec<u64>,
    /// Where each run of equal next bits starts in `sorted`, and a write cursor per run.
    starts: Vec<u32>,
    next: Vec<u32>,
    /// One run's vertices and positions, being joined.
    members: Vec<(u32, [f32; 3])>,
    /// Union–find over the members of one run.
    local: Vec<u32>,
}

impl Bucket {
    /// Joins the close pairs among the entries in `pieces` (one bucket of
    /// the distribution, from every chunk) in `roots`.
    fn join_close<'e>(
        &mut self,
        grid: &Grid,
        positions: &[[f32; 3]],
        pieces: impl Iterator<Item = &'e [u64]> + Clone,
        roots: &Roots,
    ) {
        let count: usize = pieces.clone().map(<[u64]>::len).sum();
        if count < 2 {
            return;
        }
        // Runs by the next bits of the key, about one per entry.
        let top = grid.top;
        let bits = (32 - top).min(count.ilog2());
        let runs = 1usize << bits;
        let run_of = |e: u64| ((e << top >> 32) >> (32 - bits)) as usize & (runs - 1);
        self.starts.clear();
        self.starts.resize(runs + 1, 0);
        for &e in pieces.clone().flatten() {
            self.starts[run_of(e) + 1] += 1;
        }
        for r in 0..runs {
            self.starts[r + 1] += self.starts[r];
        }
        self.next.clear();
        self.next.extend_from_slice(&self.starts[..runs]);
        self.sorted.resize(count, 0);
        for &e in pieces.flatten() {
            let slot = &mut self.next[run_of(e)];
            self.sorted[*slot as usize] = e;
            *slot += 1;
        }
        for r in 0..runs {
            let run = self.starts[r] as usize..self.starts[r + 1] as usize;
            if run.len() >= 2 {
                self.members.clear();
                let sorted = &self.sorted[run];
                self.members.extend(sorted.iter().map(|&e| {
                    let i = e as u32;
                    (i, positions[i as usize])
                }));
                self.join_members(grid.tol2, roots);
            }
        }
    }

    /// Joins the close pairs of `members` in `roots`.
    fn join_members(&mut self, tol2: f32, roots: &Roots) {
        self.local.clear();
        self.local.extend(0..self.members.len() as u32);
        if self.members.len() <= SMALL_RUN {
            // Few enough to compare every pair.
            for a in 0..self.members.len() {
                let (i, p) = self.members[a];
                for b in a + 1..self.members.len() {
                    let (j, q) = self.members[b];
                    if i != j {
                        self.join(a, b, &p, &q, tol2, roots);
                    }
                }
            }
            return;
        }
        // By x: the search for close pairs can stop where x is too far, and
        // copies of one position mostly become neighbours.
        self.members
            .sort_unstable_by(|(_, p), (_, q)| p[0].total_cmp(&q[0]));
        // Copies of a position next to each other join the first; the
        // first copies remain.
        let mut distinct = 0;
        for at in 0..self.members.len() {
            let (i, p) = self.members[at];
            if distinct > 0 {
                let (first, q) = self.members[distinct - 1];
                if p == q {
                    roots.union(first, i);
                    continue;
                }
            }
            self.members[distinct] = (i, p);
            distinct += 1;
        }
        self.members.truncate(distinct);
        self.local.truncate(distinct);
        for a in 0..distinct {
            let (_, p) = self.members[a];
            for b in a + 1..distinct {
                let (_, q) = self.members[b];
                // The x term alone already too large: so for every later member.
                if (p[0] - q[0]).powi(2) > tol2 {
                    break;
                }
                self.join(a, b, &p, &q, tol2, roots);
            }
        }
    }

    /// Members `a` at `p` and `b` at `q`: when in different local groups and
    /// close, joins them (locally and in `roots`).
    #[inline]
    fn join(&mut self, a: usize, b: usize, p: &[f32; 3], q: &[f32; 3], tol2: f32, roots: &Roots) {
        let (ra, rb) = (
            local_find(&mut self.local, a as u32),
            local_find(&mut self.local, b as u32),
        );
        if ra != rb && close(p, q, tol2) {
            self.local[ra.max(rb) as usize] = ra.min(rb);
            roots.union(self.members[a].0, self.members[b].0);
        }
    }
}

/// The coincidence test.
fn close(a: &[f32; 3], b: &[f32; 3], tol2: f32) -> bool {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2) <= tol2
}

/// The root of `i` in the union–find forest `parent`, halving the path.
fn local_find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let grand = parent[parent[i as usize] as usize];
        parent[i as usize] = grand;
        i = grand;
    }
    i
}

/// Union–find over vertex indices, shared by the threads of the bucket pass.
/// Every set's root is its lowest member and a parent is never above its
/// child, so the sets do not depend on the order of the unions.
struct Roots {
    parent: Vec<AtomicU32>,
}

impl Roots {
    fn new(n: usize) -> Self {
        Roots {
            parent: (0..n as u32).map(AtomicU32::new).collect(),
        }
    }

    fn find(&self, mut i: u32) -> u32 {
        loop {
            let parent = self.parent[i as usize].load(Ordering::Relaxed);
            if parent == i {
                return i;
            }
            let grand = self.parent[parent as usize].load(Ordering::Relaxed);
            if grand != parent {
                // Halving the path: an ancestor stays an ancestor, whatever
                // other threads link meanwhile.
                self.parent[i as usize].store(grand, Ordering::Relaxed);
            }
            i = grand;
        }
    }

    /// Joins the sets of `a` and `b` under the lower root.
    fn union(&self, a: u32, b: u32) {
        let (mut a, mut b) = (a, b);
        loop {
            (a, b) = (self.find(a), self.find(b));
            if a == b {
                return;
            }
            let (low, high) = (a.min(b), a.max(b));
            // Only a root is linked; if another thread linked `high` first, look again.
            let linked = self.parent[high as usize].compare_exchange(
                high,
                low,
                Ordering::Relaxed,
                Ordering::Relaxed,
            );
            if linked.is_ok() {
                return;
            }
        }
    }

    /// The groups of two or more, members ascending, ordered by root.
    fn into_groups(self) -> Corners {
        let mut parent: Vec<u32> = self.parent.into_iter().map(AtomicU32::into_inner).collect();
        // A parent is never above its child, so one ascending pass leaves
        // every vertex pointing at its root.
        for i in 0..parent.len() {
            parent[i] = parent[parent[i] as usize];
        }
        let is_root = |i: usize| parent[i] as usize == i;
        // Members under each root, then each group's place in `members`:
        // its root first, the rest after it in ascending order.
        let mut place = vec![0u32; parent.len()];
        for (i, &root) in parent.iter().enumerate() {
            if !is_root(i) {
                place[root as usize] += 1;
            }
        }
        let total: usize = place
            .iter()
            .filter(|&&c| c > 0)
            .map(|&c| c as usize + 1)
            .sum();
        let mut members = vec![0u32; total];
        let mut starts = Vec::new();
        let mut at = 0u32;
        for (root, slot) in place.iter_mut().enumerate() {
            if *slot > 0 {
                starts.push(at);
                members[at as usize] = root as u32;
                let size = *slot + 1;
                *slot = at + 1;
                at += size;
            }
        }
        for (i, &root) in parent.iter().enumerate() {
            if !is_root(i) {
                let slot = &mut place[root as usize];
                members[*slot as usize] = i as u32;
                *slot += 1;
            }
        }
        Corners { members, starts }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn groups(corners: &Corners) -> Vec<Vec<u32>> {
        corners.groups().map(<[u32]>::to_vec).collect()
    }

    /// The definition, pair by pair: connected components of "within the tolerance".
    fn brute_force(positions: &[[f32; 3]], tolerance: f32) -> Vec<Vec<u32>> {
        let finite = |p: &[f32; 3]| p.iter().all(|c| c.is_finite());
        let roots = Roots::new(positions.len());
        for (i, p) in positions.iter().enumerate().filter(|(_, p)| finite(p)) {
            for (j, q) in positions.iter().enumerate().skip(i + 1) {
                if finite(q) && close(p, q, tolerance * tolerance) {
                    roots.union(i as u32, j as u32);
                }
            }
        }
        groups(&roots.into_groups())
    }

    /// A small deterministic generator (xorshift), so the tests need no crate.
    struct Noise(u64);

    impl Noise {
        fn unit(&mut self) -> f32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }
    }

    /// Points on a coarse lattice, many of them copied exactly, copied with a
    /// jitter just under or just over the tolerance, or chained in steps just
    /// under it (so groups grow transitively across cells), in shuffled order.
    fn awkward_cloud(count: usize, tolerance: f32, seed: u64) -> Vec<[f32; 3]> {
        let mut noise = Noise(seed);
        let mut points = Vec::new();
        while points.len() < count {
            let base: [f32; 3] = std::array::from_fn(|_| (noise.unit() * 40.0).floor() * 0.025);
            points.push(base);
            match (noise.unit() * 5.0) as u32 {
                0 => points.push(base),
                1 => {
                    let d = tolerance * (0.5 + 0.49 * noise.unit());
                    points.push([base[0] + d * 0.6, base[1] - d * 0.8, base[2]]);
                }
                2 => points.push([base[0], base[1], base[2] + tolerance * 1.01]),
                3 => {
                    for step in 1..6 {
                        points.push([base[0] + step as f32 * tolerance * 0.99, base[1], base[2]]);
                    }
                }
                _ => {}
            }
        }
        points[7] = [f32::NAN, 0.0, 0.0];
        points[11] = [0.0, f32::INFINITY, 0.0];
        // Shuffle, so copies are not neighbours in index order.
        for i in (1..points.len()).rev() {
            let j = (noise.unit() * (i + 1) as f32) as usize % (i + 1);
            points.swap(i, j);
        }
        points
    }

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
        assert_eq!(groups(&corners), vec![vec![0, 2, 5], vec![1, 3]]);
        assert_eq!(corners.group_count(), 2);
        assert_eq!(corners.grouped_vertices(), 5);
    }

    #[test]
    fn neighbours_across_a_cell_face_are_found() {
        // 0.4 tolerance-widths apart, straddling the cell boundary at 0.
        let positions = vec![[-0.00002, 0.3, 0.3], [0.00002, 0.3, 0.3]];
        let corners = Corners::build(&positions, 0.0001);
        assert_eq!(groups(&corners), vec![vec![0, 1]]);
    }

    #[test]
    fn neighbours_across_a_cell_edge_and_corner_are_found() {
        // The cell corner at (cell, cell, cell) from the minimum at 0: one
        // pair meets only in the cell below both along x and y, one only in
        // the cell below along all three axes.
        let tolerance = 0.01;
        let corner = tolerance * CELL_IN_TOLERANCES as f32;
        let d = tolerance * 0.25;
        let positions = vec![
            [0.0, 0.0, 0.0],
            [corner + d, corner - d, 0.5],
            [corner - d, corner + d, 0.5],
            [corner + d, corner - d, corner + d],
            [corner - d, corner + d, corner - d],
        ];
        let corners = Corners::build(&positions, tolerance);
        assert_eq!(groups(&corners), vec![vec![1, 2], vec![3, 4]]);
    }

    #[test]
    fn non_finite_positions_are_never_grouped() {
        let positions = vec![[f32::NAN, 0.0, 0.0], [f32::NAN, 0.0, 0.0], [0.0; 3]];
        assert!(groups(&Corners::build(&positions, 0.1)).is_empty());
        assert_eq!(Corners::build(&[[f32::NAN; 3]; 4], 0.1), Corners::default());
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
        assert_eq!(corners.group_count(), (n + 1) * (n + 1) - 4);
        assert_eq!(corners.grouped_vertices(), positions.len() - 4);
    }

    #[test]
    fn groups_are_the_components_of_the_distance_relation() {
        for (seed, tolerance) in [(1, 1e-3), (2, 2e-3), (3, 1e-4)] {
            let positions = awkward_cloud(2500, tolerance, seed);
            let expected = brute_force(&positions, tolerance);
            assert!(expected.iter().any(|g| g.len() > 3), "the cloud has chains");
            assert_eq!(
                groups(&Corners::build(&positions, tolerance)),
                expected,
                "seed {seed}"
            );
            // A zero tolerance groups exact copies only.
            assert_eq!(
                groups(&Corners::build(&positions, 0.0)),
                brute_force(&positions, 0.0)
            );
        }
    }

    #[test]
    fn pairs_across_cell_and_region_borders_in_a_wide_mesh_match_the_definition() {
        // Points on cell faces (and so, some, on region and bucket borders)
        // over a mesh some hundred cells wide, each with a partner within or
        // just beyond the tolerance on the far side of the face, in random order.
        let tolerance = 1e-3;
        let cell = tolerance * CELL_IN_TOLERANCES as f32;
        let mut noise = Noise(11);
        let mut positions = Vec::new();
        for _ in 0..1500 {
            let p: [f32; 3] = std::array::from_fn(|k| {
                let face = (noise.unit() * if k == 2 { 40.0 } else { 400.0 }).floor() * cell;
                face + (noise.unit() - 0.5) * tolerance
            });
            positions.push(p);
            let d = tolerance * (0.9 + 0.2 * noise.unit());
            let k = (noise.unit() * 3.0) as usize % 3;
            let mut q = p;
            q[k] += if noise.unit() < 0.5 { d } else { -d };
            positions.push(q);
        }
        for i in (1..positions.len()).rev() {
            let j = (noise.unit() * (i + 1) as f32) as usize % (i + 1);
            positions.swap(i, j);
        }
        let expected = brute_force(&positions, tolerance);
        assert!(
            expected.len() > 300 && expected.len() < 1400,
            "some pairs close, some not"
        );
        assert_eq!(groups(&Corners::build(&positions, tolerance)), expected);
    }

    #[test]
    fn dense_clusters_and_many_copies_match_the_definition() {
        // Hundreds of points a fraction of the tolerance apart in a few
        // cells, and one position copied many times: runs far longer than
        // the short ones that compare every pair.
        let tolerance = 1e-3;
        let mut noise = Noise(5);
        let mut positions: Vec<[f32; 3]> = (0..600)
            .map(|_| {
                let mut at = || 0.5 + noise.unit() * tolerance * 20.0;
                [at(), at(), 0.5]
            })
            .collect();
        positions.extend(std::iter::repeat_n([0.25, 0.25, 0.25], 50));
        positions.extend((0..30).map(|k| [0.75 + k as f32 * tolerance * 3.0, 0.75, 0.75]));
        positions.push([0.0; 3]);
        positions.push([1.0; 3]);
        let expected = brute_force(&positions, tolerance);
        assert!(expected.iter().any(|g| g.len() == 50));
        assert!(expected.iter().any(|g| g.len() > 100), "the cluster chains");
        assert_eq!(groups(&Corners::build(&positions, tolerance)), expected);
    }

    #[test]
    fn the_result_is_the_same_for_any_thread_count_and_chunk_size() {
        let tolerance = 1e-3;
        let positions = awkward_cloud(60_000, tolerance, 9);
        let bounds = bounds(&positions);
        let reference = Corners::build_in_chunks(&positions, tolerance, bounds, positions.len());
        assert!(reference.group_count() > 1000);
        for threads in [1, 2, 3, 4] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            for chunk in [1000, CHUNK] {
                let corners =
                    pool.install(|| Corners::build_in_chunks(&positions, tolerance, bounds, chunk));
                assert_eq!(corners, reference, "{threads} threads, chunks of {chunk}");
            }
        }
    }
}
