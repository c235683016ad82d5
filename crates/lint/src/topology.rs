//! The mesh as the hull sees it: vertices welded across coincident corners
//! (a UV seam or a hard edge splits a corner, the surface stays closed), and
//! the edges between welded vertices with how many triangle sides lie on
//! each. An edge used by one triangle is an open border.
//!
//! No list of edges is kept: [`Topology::fold_edges`] visits every edge once,
//! in the order of its welded end points, and hands it to the tallies of the
//! rules that read edges ([`EdgeTally`]), which keep only what they report.
//!
//! Linear in the triangles, in parallel, with sequential memory access:
//!
//! 1. Each triangle side is named by its lower welded end `a`. Each chunk
//!    of triangles notes its sides with their buckets (`a` over 4096) in
//!    one reading of its triangles, counts them by bucket and writes their
//!    side ids (triangle · 3 + side) ordered by bucket into its own list, a
//!    counting sort (the distribution pass of a radix sort) done in cache.
//! 2. Bucket by bucket (in parallel, each in cache), the sides are read back
//!    from every chunk, sorted by `a` with a second counting sort, and the
//!    few sides at one vertex sorted by their other end and vertices. Equal
//!    other ends are one edge; its first side is the lowest pair of vertices
//!    (as the triangle names them) on it, so nothing depends on the order in
//!    which the sides were found.
//! 3. Each bucket's tally is merged in bucket order, so a tally sees the
//!    edges in the same order for any thread count.
//!
//! A mesh whose side lists could pass [`MAX_PASS_SIDES`] counts its sides
//! by bucket first and is done in several passes over ranges of buckets,
//! each reading the triangles again, so the memory the pass holds stays
//! bounded.

use rayon::prelude::*;

use crate::corners::Corners;

/// One edge between two welded vertices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Edge {
    /// The welded end points, `a < b`.
    pub a: u32,
    /// See `a`.
    pub b: u32,
    /// The vertices of the first triangle side that lies on this edge (as
    /// the triangle names them, before welding): the lowest such pair.
    pub sides: [u32; 2],
    /// How many triangle sides lie on it: 1 is an open border.
    pub uses: u32,
}

/// What one rule gathers edge by edge in [`Topology::fold_edges`].
pub trait EdgeTally: Send {
    /// Looks at the next edge (edges come in `(a, b)` order).
    fn edge(&mut self, edge: &Edge);
    /// Adds the tally of the edges after this one's.
    fn merge(&mut self, later: Self);
}

/// Welded vertices.
#[derive(Debug, Clone, Default)]
pub struct Topology {
    /// Each vertex's welded representative: the lowest index at its position.
    pub weld: Vec<u32>,
}

/// log2 of the vertices per bucket of the edge pass.
const BUCKET_BITS: u32 = 12;

/// Triangles per chunk of the distribution, at the least; large meshes use
/// larger chunks so that there are at most [`MAX_CHUNKS`] of them.
const MIN_CHUNK: usize = 1 << 15;

/// Chunks of the distribution at most: each keeps a count per bucket.
const MAX_CHUNKS: usize = 256;

/// Side ids one pass of the edge fold holds at most (4 bytes each).
pub const MAX_PASS_SIDES: usize = 1 << 25;

impl Topology {
    /// `n` vertices welded by their coincident corners.
    pub fn of(n: usize, corners: &Corners) -> Topology {
        let mut weld: Vec<u32> = (0..n as u32).into_par_iter().collect();
        for group in corners.groups() {
            for &v in &group[1..] {
                weld[v as usize] = group[0];
            }
        }
        Topology { weld }
    }

    /// True when `v` is its own representative (the lowest index at its position).
    pub fn is_representative(&self, v: u32) -> bool {
        self.weld[v as usize] == v
    }

    /// Every edge of `triangles` (vertex indices below the welded count),
    /// once, handed in `(a, b)` order to tallies made by `new` and merged in
    /// that order; `None` when there are no vertices.
    pub fn fold_edges<T: EdgeTally>(
        &self,
        triangles: &[[u32; 3]],
        new: impl Fn() -> T + Sync,
    ) -> Option<T> {
        self.fold_edges_in(triangles, new, MAX_PASS_SIDES)
    }

    /// Every edge, as a list (for tests and small meshes).
    pub fn edges(&self, triangles: &[[u32; 3]]) -> Vec<Edge> {
        self.fold_edges(triangles, EdgeList::default)
            .map_or_else(Vec::new, |l| l.0)
    }

    fn fold_edges_in<T: EdgeTally>(
        &self,
        triangles: &[[u32; 3]],
        new: impl Fn() -> T + Sync,
        max_pass: usize,
    ) -> Option<T> {
        let weld = self.weld.as_slice();
        let buckets = weld.len().div_ceil(1 << BUCKET_BITS);
        if buckets == 0 {
            return None;
        }
        assert!(
            triangles.len() <= (u32::MAX / 3) as usize,
            "side ids are 32-bit"
        );
        let chunk = MIN_CHUNK.max(triangles.len().div_ceil(MAX_CHUNKS));
        if 3 * triangles.len() <= max_pass {
            // Every side fits one pass: each chunk sorts its own sides, read once.
            let lists = distribute_all(triangles, weld, chunk, buckets);
            return Some(fold_buckets(0..buckets, &lists, triangles, weld, &new));
        }
        // Sides per bucket, per chunk.
        let counts: Vec<Vec<u32>> = triangles
            .par_chunks(chunk)
            .map(|tris| {
                let mut count = vec![0u32; buckets];
                for t in tris {
                    lower_sides(t, weld, |a, _| count[bucket(a)] += 1);
                }
                count
            })
            .collect();
        let totals: Vec<usize> = (0..buckets)
            .map(|b| counts.iter().map(|c| c[b] as usize).sum())
            .collect();
        let mut all: Option<T> = None;
        let mut first = 0;
        while first < buckets {
            // The next range of buckets that fits one pass (at least one bucket).
            let (mut end, mut held) = (first, 0usize);
            while end < buckets && (end == first || held + totals[end] <= max_pass) {
                held += totals[end];
                end += 1;
            }
            let lists = distribute(triangles, weld, chunk, &counts, first..end);
            let part = fold_buckets(first..end, &lists, triangles, weld, &new);
            match &mut all {
                Some(all) => all.merge(part),
                None => all = Some(part),
            }
            first = end;
        }
        all
    }
}

/// The bucket of welded vertex `a`.
#[inline]
fn bucket(a: u32) -> usize {
    (a >> BUCKET_BITS) as usize
}

/// Calls `f(a, k)` for each side `k` of `t` (from corner `k` to the next)
/// whose welded ends differ, `a` the lower welded end.
#[inline]
fn lower_sides(t: &[u32; 3], weld: &[u32], mut f: impl FnMut(u32, u32)) {
    let w = t.map(|v| weld[v as usize]);
    for k in 0..3 {
        let (p, q) = (w[k], w[(k + 1) % 3]);
        if p != q {
            f(p.min(q), k as u32);
        }
    }
}

/// The edges whose lower end lies in `range` of buckets (their sides in
/// `lists`, which start at the range's first bucket), in `(a, b)` order:
/// bucket by bucket in parallel, the tallies merged in bucket order.
fn fold_buckets<T: EdgeTally>(
    range: std::ops::Range<usize>,
    lists: &[ChunkSides],
    triangles: &[[u32; 3]],
    weld: &[u32],
    new: &(impl Fn() -> T + Sync),
) -> T {
    let first = range.start;
    let parts: Vec<T> = range
        .into_par_iter()
        .map_init(Scratch::default, |scratch, b| {
            let mut tally = new();
            let pieces = lists.iter().map(|(sides, starts)| {
                let at = b - first;
                &sides[starts[at] as usize..starts[at + 1] as usize]
            });
            scratch.bucket_edges(b, pieces, triangles, weld, &mut tally);
            tally
        })
        .collect();
    let mut parts = parts.into_iter();
    let mut all = parts.next().unwrap_or_else(new);
    for part in parts {
        all.merge(part);
    }
    all
}

/// Every chunk's side ids, ordered by bucket (all `buckets` of them), found
/// in one reading of the triangles: each chunk notes its sides with their
/// buckets, counts them, then writes them in bucket order.
fn distribute_all(
    triangles: &[[u32; 3]],
    weld: &[u32],
    chunk: usize,
    buckets: usize,
) -> Vec<ChunkSides> {
    triangles
        .par_chunks(chunk)
        .enumerate()
        .map(|(c, tris)| {
            let mut count = vec![0u32; buckets + 1];
            // Bucket in the upper half, side id in the lower.
            let mut found = Vec::with_capacity(3 * tris.len());
            let base = (c * chunk) as u32;
            for (i, t) in tris.iter().enumerate() {
                lower_sides(t, weld, |a, k| {
                    let b = bucket(a);
                    count[b + 1] += 1;
                    found.push((b as u64) << 32 | u64::from(3 * (base + i as u32) + k));
                });
            }
            for b in 1..=buckets {
                count[b] += count[b - 1];
            }
            let starts = count;
            let mut next = starts.clone();
            let mut sides = vec![0u32; found.len()];
            for e in found {
                let slot = &mut next[(e >> 32) as usize];
                sides[*slot as usize] = e as u32;
                *slot += 1;
            }
            (sides, starts)
        })
        .collect()
}

/// One chunk's side ids in `range` of buckets, ordered by bucket, and where
/// each bucket's start (one more than the buckets, the last the end).
type ChunkSides = (Vec<u32>, Vec<u32>);

/// The side ids of every chunk whose lower end lies in `range` of buckets.
fn distribute(
    triangles: &[[u32; 3]],
    weld: &[u32],
    chunk: usize,
    counts: &[Vec<u32>],
    range: std::ops::Range<usize>,
) -> Vec<ChunkSides> {
    triangles
        .par_chunks(chunk)
        .zip(counts)
        .enumerate()
        .map(|(c, (tris, count))| {
            let mut starts = Vec::with_capacity(range.len() + 1);
            let mut at = 0u32;
            for &n in &count[range.clone()] {
                starts.push(at);
                at += n;
            }
            starts.push(at);
            let mut next = starts.clone();
            let mut sides = vec![0u32; at as usize];
            let base = (c * chunk) as u32;
            for (i, t) in tris.iter().enumerate() {
                lower_sides(t, weld, |a, k| {
                    let b = bucket(a);
                    if range.contains(&b) {
                        let slot = &mut next[b - range.start];
                        sides[*slot as usize] = 3 * (base + i as u32) + k;
                        *slot += 1;
                    }
                });
            }
            (sides, starts)
        })
        .collect()
}

/// Scratch space for one bucket (reused across buckets).
#[derive(Default)]
struct Scratch {
    /// The bucket's sides: the lower end (within the bucket), the other
    /// end and the side's two vertices.
    found: Vec<(u32, [u32; 3])>,
    /// The same ordered by lower end, and where each lower end starts.
    sorted: Vec<[u32; 3]>,
    starts: Vec<u32>,
}

impl Scratch {
    /// Hands the edges whose lower end lies in bucket `b` (its sides in
    /// `pieces`) to `tally`, in `(a, b)` order.
    fn bucket_edges<'s>(
        &mut self,
        b: usize,
        pieces: impl Iterator<Item = &'s [u32]>,
        triangles: &[[u32; 3]],
        weld: &[u32],
        tally: &mut impl EdgeTally,
    ) {
        let base = (b << BUCKET_BITS) as u32;
        self.found.clear();
        for &s in pieces.flatten() {
            let t = &triangles[(s / 3) as usize];
            let k = (s % 3) as usize;
            let (p, q) = (t[k], t[(k + 1) % 3]);
            let (wp, wq) = (weld[p as usize], weld[q as usize]);
            self.found.push((wp.min(wq) - base, [wp.max(wq), p, q]));
        }
        if self.found.is_empty() {
            return;
        }
        // Counting sort by lower end.
        self.starts.clear();
        self.starts.resize((1 << BUCKET_BITS) + 1, 0);
        for &(a, _) in &self.found {
            self.starts[a as usize + 1] += 1;
        }
        for i in 1..self.starts.len() {
            self.starts[i] += self.starts[i - 1];
        }
        self.sorted.clear();
        self.sorted.resize(self.found.len(), [0; 3]);
        {
            let mut next = self.starts.clone();
            for &(a, side) in &self.found {
                self.sorted[next[a as usize] as usize] = side;
                next[a as usize] += 1;
            }
        }
        for a in 0..1usize << BUCKET_BITS {
            let at = &mut self.sorted[self.starts[a] as usize..self.starts[a + 1] as usize];
            if at.is_empty() {
                continue;
            }
            // Few sides meet at one vertex: an insertion sort.
            at.sort_unstable();
            let mut i = 0;
            while i < at.len() {
                let [other, p, q] = at[i];
                let mut j = i + 1;
                while j < at.len() && at[j][0] == other {
                    j += 1;
                }
                tally.edge(&Edge {
                    a: base + a as u32,
                    b: other,
                    sides: [p, q],
                    uses: (j - i) as u32,
                });
                i = j;
            }
        }
    }
}

/// Every edge, in order.
#[derive(Debug, Default)]
struct EdgeList(Vec<Edge>);

impl EdgeTally for EdgeList {
    fn edge(&mut self, edge: &Edge) {
        self.0.push(*edge);
    }
    fn merge(&mut self, mut later: Self) {
        self.0.append(&mut later.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::testing::{clean_grid, split_column};

    /// The definition: every triangle side as a packed pair of welded ends,
    /// sorted with its vertices, runs of one pair an edge.
    fn reference_edges(triangles: &[[u32; 3]], weld: &[u32]) -> Vec<Edge> {
        let mut sides: Vec<(u64, [u32; 2])> = Vec::new();
        for t in triangles {
            for (p, q) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                let (a, b) = (weld[p as usize], weld[q as usize]);
                if a != b {
                    sides.push(((a.min(b) as u64) << 32 | a.max(b) as u64, [p, q]));
                }
            }
        }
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
        edges
    }

    fn topology_of(prim: &cel_scene::Primitive) -> (Topology, Vec<[u32; 3]>) {
        let profile = cel_profile::Profile::ggxrd();
        let view = crate::PrimitiveView::new(prim, &profile);
        (
            Topology::of(prim.positions.len(), &view.corners),
            view.triangles.to_vec(),
        )
    }

    #[test]
    fn a_grid_has_its_rim_open_and_a_seam_stays_closed() {
        let (t, triangles) = topology_of(&clean_grid(3));
        let edges = t.edges(&triangles);
        // A 3×3 grid of quads: 12 rim edges, and 33 edges in all.
        assert_eq!(edges.iter().filter(|e| e.uses == 1).count(), 12);
        assert_eq!(edges.len(), 33);
        // The centre-ish vertex 5 has six neighbours (a triangulated grid).
        assert_eq!(edges.iter().filter(|e| e.a == 5 || e.b == 5).count(), 6);
        let mut seamed = clean_grid(3);
        split_column(&mut seamed, 3, 1);
        let (t, triangles) = topology_of(&seamed);
        let edges = t.edges(&triangles);
        assert_eq!(edges.iter().filter(|e| e.uses == 1).count(), 12);
        assert_eq!(edges.len(), 33);
    }

    /// A small deterministic generator (xorshift).
    struct Noise(u64);

    impl Noise {
        fn below(&mut self, n: u32) -> u32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 % n as u64) as u32
        }
    }

    /// A welded mesh whose vertices are welded in random groups and whose
    /// triangles repeat sides in both directions, repeat whole triangles and
    /// collapse (welded ends equal), over several buckets.
    fn awkward_mesh(n: u32, triangles: usize, seed: u64) -> (Topology, Vec<[u32; 3]>) {
        let mut noise = Noise(seed);
        let weld: Vec<u32> = (0..n)
            .map(|v| {
                if v > 0 && noise.below(4) == 0 {
                    noise.below(v)
                } else {
                    v
                }
            })
            .collect();
        // Representatives are the lowest of their group: follow to a root.
        let weld: Vec<u32> = (0..n as usize)
            .map(|mut v| {
                while weld[v] as usize != v {
                    v = weld[v] as usize;
                }
                v as u32
            })
            .collect();
        let mut tris = Vec::with_capacity(triangles);
        while tris.len() < triangles {
            let a = noise.below(n);
            // Mostly local triangles, as meshes are, some far-reaching.
            let near = |noise: &mut Noise| {
                if noise.below(8) == 0 {
                    noise.below(n)
                } else {
                    (a + noise.below(64)).min(n - 1)
                }
            };
            let t = [a, near(&mut noise), near(&mut noise)];
            tris.push(t);
            match noise.below(6) {
                0 => tris.push(t),
                1 => tris.push([t[1], t[0], t[2]]),
                _ => {}
            }
        }
        (Topology { weld }, tris)
    }

    #[test]
    fn the_edge_fold_matches_the_sorted_sides_for_any_pass_size_and_thread_count() {
        for (n, triangles, seed) in [(3000, 9000, 1), (40_000, 120_000, 2), (9, 40, 3)] {
            let (topology, tris) = awkward_mesh(n, triangles, seed);
            let expected = reference_edges(&tris, &topology.weld);
            assert!(expected.iter().any(|e| e.uses > 2), "repeated sides");
            assert!(expected.iter().any(|e| e.uses == 1), "open sides");
            for threads in [1, 2, 3] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                for max_pass in [1, 5000, MAX_PASS_SIDES] {
                    let edges = pool.install(|| {
                        topology
                            .fold_edges_in(&tris, EdgeList::default, max_pass)
                            .unwrap()
                            .0
                    });
                    assert_eq!(
                        edges, expected,
                        "{n} vertices, {threads} threads, passes of {max_pass}"
                    );
                }
            }
        }
    }

    #[test]
    fn no_vertices_no_edges() {
        let t = Topology::default();
        assert!(t.fold_edges(&[], EdgeList::default).is_none());
        assert!(t.edges(&[]).is_empty());
    }
}
