//! Triangle rasterization into a visibility buffer (depth + triangle id per
//! sample), after Pineda, "A parallel algorithm for polygon rasterization"
//! (SIGGRAPH 1988) and the Direct3D rules as Fabian Giesen describes them in
//! "Triangle rasterization in practice" (2013):
//!
//! - vertices snapped to 1/256 of a sample, edge functions in exact integers;
//! - the top-left fill rule, so a sample on an edge shared by two triangles
//!   belongs to exactly one of them (watertight, never twice);
//! - depth is NDC z, affine in screen space, compared strictly-less, so of
//!   two equal depths the earlier triangle wins whatever the thread count;
//! - the frame is cut into bands of rows rasterized in parallel; each band
//!   draws its triangles in submission order, so the bytes never depend on
//!   scheduling.
//!
//! Perspective-correct barycentrics for shading come from the same integer
//! edge functions ([`ScreenTriangle::barycentrics`]).

use glam::Vec4;
use rayon::prelude::*;

use crate::clip::{clip_triangle, inside, ClipVertex};

/// Sub-sample precision: 8 bits.
const SUBPIXEL: i64 = 256;
/// Rows per band.
pub const BAND_ROWS: usize = 32;
/// No triangle covers the sample.
pub const EMPTY: u32 = u32::MAX;

/// Which faces a triangle drops.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cull {
    /// Keep both sides.
    None,
    /// Drop back faces (clockwise on screen).
    Back,
    /// Drop front faces (the inverted hull).
    Front,
}

/// A triangle set up for rasterization, in sample space (x right, y down).
///
/// Laid out by use in two cache lines: the first holds what shading a
/// sample reads (barycentric planes, source, facing) and what the hull's
/// block test reads, the second what the rasterizer's loop reads. The
/// source weights of a clipped piece, rarely needed, are kept aside
/// ([`ClipWeights`]), so a frame's triangles take 128 bytes each.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub struct ScreenTriangle {
    /// Per corner, the plane `c + dx·u + dy·v` of its screen barycentric
    /// divided by w, with `(u, v)` the sample centre relative to corner 0.
    planes: [[f32; 3]; 3],
    /// Corner 0 in samples.
    origin: [f32; 2],
    /// Index of the source triangle.
    pub source: u32,
    /// Nearest NDC depth of the corners.
    z_min: f32,
    /// The source triangle faces the camera.
    pub front: bool,
    /// Fill-rule bias per edge (0 inclusive, −1 exclusive).
    bias: [i8; 3],
    /// Fixed-point x of the corners (1/256 sample; the guard band keeps
    /// them within ±2²⁴).
    fx: [i32; 3],
    /// Fixed-point y of the corners.
    fy: [i32; 3],
    /// Sample bounds `[x0, y0, x1, y1)`, clamped to the frame.
    bounds: [i32; 4],
    /// Depth plane: `z = z0 + dzdx·(x − x0) + dzdy·(y − y0)` in sample units from corner 0.
    depth: [f32; 3],
    /// For a piece of a clipped triangle, the index of its corners'
    /// source weights in the frame's [`ClipWeights`]; [`NOT_CLIPPED`] or
    /// [`SWAPPED`] for a triangle drawn whole.
    clip: u32,
}

/// [`ScreenTriangle::clip`] of a triangle drawn whole, corners in order.
const NOT_CLIPPED: u32 = u32::MAX;
/// [`ScreenTriangle::clip`] of a triangle drawn whole with corners 1 and 2
/// swapped (to wind it one way): the weights of corners 1 and 2 trade places.
const SWAPPED: u32 = u32::MAX - 1;
/// The source weights of a [`SWAPPED`] triangle's corners.
const SWAPPED_WEIGHTS: [[f32; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]];

/// The source weights of the corners of a triangle drawn whole.
const IDENTITY: [[f32; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Per clipped piece, the source-triangle barycentrics of its corners.
pub type ClipWeights = Vec<[[f32; 3]; 3]>;

const _: () = assert!(std::mem::size_of::<ScreenTriangle>() == 128);

/// Orientation of `p` against the edge `a → b` (twice the signed area).
fn orient(ax: i64, ay: i64, bx: i64, by: i64, px: i64, py: i64) -> i64 {
    (bx - ax) * (py - ay) - (by - ay) * (px - ax)
}

/// The sample grid a frame is rasterized on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Grid {
    /// Samples across.
    pub width: u32,
    /// Samples down.
    pub height: u32,
}

impl Grid {
    /// Guard-band factor: screen coordinates stay within 16384 samples of the frame.
    pub fn guard(&self) -> f32 {
        1.0 + 2.0 * 16384.0 / self.width.max(self.height) as f32
    }
}

/// Clips, culls and sets up one source triangle; pushes 0 or more pieces
/// to `out`, and the source weights of clipped pieces to `clipped`.
pub fn setup_triangle(
    grid: Grid,
    corners: [Vec4; 3],
    cull: Cull,
    source: u32,
    (out, clipped): (&mut Vec<ScreenTriangle>, &mut ClipWeights),
) {
    let guard = grid.guard();
    if inside(&corners, guard) {
        let vertices = [0, 1, 2].map(|i| ClipVertex {
            clip: corners[i],
            weights: IDENTITY[i],
        });
        setup_piece(grid, vertices, cull, source, (out, clipped));
        return;
    }
    let polygon = clip_triangle(&corners, guard);
    for i in 1..polygon.len().saturating_sub(1) {
        setup_piece(
            grid,
            [polygon[0], polygon[i], polygon[i + 1]],
            cull,
            source,
            (&mut *out, &mut *clipped),
        );
    }
}

/// `v.round() as i64` (half away from zero) without the library call that
/// `f32::round` is on baseline x86-64: in f64 the sum is exact, so the
/// truncation rounds exactly like `round`. Out-of-range values saturate, as
/// the cast does.
#[inline]
fn round_to_i64(v: f32) -> i64 {
    let v = v as f64;
    (v + 0.5f64.copysign(v)) as i64
}

fn setup_piece(
    grid: Grid,
    mut v: [ClipVertex; 3],
    cull: Cull,
    source: u32,
    (out, clipped): (&mut Vec<ScreenTriangle>, &mut ClipWeights),
) {
    let (w, h) = (grid.width as f32, grid.height as f32);
    let snap = |c: Vec4| {
        let inv = 1.0 / c.w;
        let x = (c.x * inv + 1.0) * 0.5 * w;
        let y = (1.0 - c.y * inv) * 0.5 * h;
        (
            round_to_i64(x * SUBPIXEL as f32),
            round_to_i64(y * SUBPIXEL as f32),
            c.z * inv,
            inv,
        )
    };
    let mut s = v.map(|c| snap(c.clip));
    let mut area = orient(s[0].0, s[0].1, s[1].0, s[1].1, s[2].0, s[2].1);
    if area == 0 {
        return;
    }
    // y points down, so a counter-clockwise (front) triangle has negative area here.
    let front = area < 0;
    if (cull == Cull::Back && !front) || (cull == Cull::Front && front) {
        return;
    }
    if area < 0 {
        s.swap(1, 2);
        v.swap(1, 2);
        area = -area;
    }
    let fx = [s[0].0, s[1].0, s[2].0];
    let fy = [s[0].1, s[1].1, s[2].1];
    let lo = |a: i64, b: i64, c: i64| a.min(b).min(c);
    let hi = |a: i64, b: i64, c: i64| a.max(b).max(c);
    // Samples whose centre (k + 0.5) may lie inside.
    let first = |m: i64| ((m - SUBPIXEL / 2 + SUBPIXEL - 1).div_euclid(SUBPIXEL)) as i32;
    let last = |m: i64| ((m - SUBPIXEL / 2).div_euclid(SUBPIXEL) + 1) as i32;
    let bounds = [
        first(lo(fx[0], fx[1], fx[2])).max(0),
        first(lo(fy[0], fy[1], fy[2])).max(0),
        last(hi(fx[0], fx[1], fx[2])).min(grid.width as i32),
        last(hi(fy[0], fy[1], fy[2])).min(grid.height as i32),
    ];
    if bounds[0] >= bounds[2] || bounds[1] >= bounds[3] {
        return;
    }
    // Edge i is opposite corner i: from corner i+1 to corner i+2.
    let mut bias = [0i8; 3];
    for (i, b) in bias.iter_mut().enumerate() {
        let (a, c) = ((i + 1) % 3, (i + 2) % 3);
        let (dx, dy) = (fx[c] - fx[a], fy[c] - fy[a]);
        let top_left = dy < 0 || (dy == 0 && dx > 0);
        *b = if top_left { 0 } else { -1 };
    }
    // Depth plane from the snapped corners.
    let p = |i: usize| {
        (
            fx[i] as f32 / SUBPIXEL as f32,
            fy[i] as f32 / SUBPIXEL as f32,
        )
    };
    let (p0, p1, p2) = (p(0), p(1), p(2));
    let (e1x, e1y, e1z) = (p1.0 - p0.0, p1.1 - p0.1, s[1].2 - s[0].2);
    let (e2x, e2y, e2z) = (p2.0 - p0.0, p2.1 - p0.1, s[2].2 - s[0].2);
    let det = e1x * e2y - e2x * e1y;
    let dzdx = (e1z * e2y - e2z * e1y) / det;
    let dzdy = (e2z * e1x - e1z * e2x) / det;
    // Barycentric planes: corner i's weight is edge i's function over the area.
    let area_f = area as f64 / (SUBPIXEL * SUBPIXEL) as f64;
    let mut planes = [[0f32; 3]; 3];
    for (i, plane) in planes.iter_mut().enumerate() {
        let (a, c) = ((i + 1) % 3, (i + 2) % 3);
        let q = |k: usize| {
            (
                fx[k] as f64 / SUBPIXEL as f64,
                fy[k] as f64 / SUBPIXEL as f64,
            )
        };
        let (pa, pc, p0) = (q(a), q(c), q(0));
        // E(p) = (c.x − a.x)(p.y − a.y) − (c.y − a.y)(p.x − a.x), with p = p0 + (u, v).
        let dx = -(pc.1 - pa.1);
        let dy = pc.0 - pa.0;
        let c0 = (pc.0 - pa.0) * (p0.1 - pa.1) - (pc.1 - pa.1) * (p0.0 - pa.0);
        let inv_w = s[i].3 as f64 / area_f;
        *plane = [
            (c0 * inv_w) as f32,
            (dx * inv_w) as f32,
            (dy * inv_w) as f32,
        ];
    }
    out.push(ScreenTriangle {
        fx: fx.map(|v| v as i32),
        fy: fy.map(|v| v as i32),
        bounds,
        depth: [s[0].2, dzdx, dzdy],
        z_min: s[0].2.min(s[1].2).min(s[2].2),
        bias,
        planes,
        origin: [p0.0, p0.1],
        clip: match [v[0].weights, v[1].weights, v[2].weights] {
            w if w == IDENTITY => NOT_CLIPPED,
            w if w == SWAPPED_WEIGHTS => SWAPPED,
            w => {
                clipped.push(w);
                clipped.len() as u32 - 1
            }
        },
        source,
        front,
    });
}

impl ScreenTriangle {
    /// Sample bounds `[x0, y0, x1, y1)`.
    pub fn bounds(&self) -> [i32; 4] {
        self.bounds
    }

    fn edges_at(&self, x: i64, y: i64) -> [i64; 3] {
        let (fx, fy) = (self.fx.map(i64::from), self.fy.map(i64::from));
        [
            orient(fx[1], fy[1], fx[2], fy[2], x, y),
            orient(fx[2], fy[2], fx[0], fy[0], x, y),
            orient(fx[0], fy[0], fx[1], fy[1], x, y),
        ]
    }

    /// This piece's weights at index `clip` of its frame's [`ClipWeights`]
    /// (after a list of them was moved to start at `offset`).
    pub fn move_clip_weights(&mut self, offset: u32) {
        if self.clip < SWAPPED {
            self.clip += offset;
        }
    }

    /// Perspective-correct barycentrics of the source triangle at sample
    /// `(x, y)`; `clipped` holds the source weights of the frame's clipped
    /// pieces. Kept out of line: inlined into the per-sample loops of the
    /// post outline and the debug views it made them slower (measured);
    /// runs of samples use [`ScreenTriangle::barycentrics_run`].
    #[inline(never)]
    pub fn barycentrics(&self, x: u32, y: u32, clipped: &[[[f32; 3]; 3]]) -> [f32; 3] {
        let u = x as f32 + 0.5 - self.origin[0];
        let v = y as f32 + 0.5 - self.origin[1];
        let p = &self.planes;
        let b = [
            p[0][0] + p[0][1] * u + p[0][2] * v,
            p[1][0] + p[1][1] * u + p[1][2] * v,
            p[2][0] + p[2][1] * u + p[2][2] * v,
        ];
        let inv = 1.0 / (b[0] + b[1] + b[2]);
        self.source_weights([b[0] * inv, b[1] * inv, b[2] * inv], clipped)
    }

    /// [`ScreenTriangle::barycentrics`] of the `N` samples `(x0 + k, y)`
    /// of a row, worked out side by side (lane by lane the same
    /// operations in the same order, so the same floats).
    #[inline]
    pub fn barycentrics_run<const N: usize>(
        &self,
        x0: u32,
        y: u32,
        clipped: &[[[f32; 3]; 3]],
    ) -> [[f32; 3]; N] {
        let v = y as f32 + 0.5 - self.origin[1];
        let p = &self.planes;
        let mut u = [0f32; N];
        for (k, u) in u.iter_mut().enumerate() {
            *u = (x0 + k as u32) as f32 + 0.5 - self.origin[0];
        }
        let mut b = [[0f32; N]; 3];
        for (b, p) in b.iter_mut().zip(p) {
            for (b, u) in b.iter_mut().zip(&u) {
                *b = p[0] + p[1] * u + p[2] * v;
            }
        }
        let mut inv = [0f32; N];
        for (k, inv) in inv.iter_mut().enumerate() {
            *inv = 1.0 / (b[0][k] + b[1][k] + b[2][k]);
        }
        let mut out = [[0f32; 3]; N];
        for (k, out) in out.iter_mut().enumerate() {
            let w = [b[0][k] * inv[k], b[1][k] * inv[k], b[2][k] * inv[k]];
            *out = self.source_weights(w, clipped);
        }
        out
    }

    /// The source triangle's weights of a sample whose weights on this
    /// piece are `b`.
    #[inline]
    fn source_weights(&self, b: [f32; 3], clipped: &[[[f32; 3]; 3]]) -> [f32; 3] {
        let weights = match self.clip {
            NOT_CLIPPED => return b,
            SWAPPED => {
                // The sums below with their zero terms: exactly b + 0 for
                // finite weights (a −0 becomes +0).
                let out = [b[0] + 0.0, b[2] + 0.0, b[1] + 0.0];
                if out.iter().all(|w| w.is_finite()) {
                    return out;
                }
                &SWAPPED_WEIGHTS
            }
            at => &clipped[at as usize],
        };
        let mut out = [0f32; 3];
        for (bi, weights) in b.iter().zip(weights) {
            for (o, w) in out.iter_mut().zip(weights) {
                *o += bi * w;
            }
        }
        out
    }

    /// NDC depth at sample `(x, y)`.
    pub fn depth_at(&self, x: u32, y: u32) -> f32 {
        let x0 = self.fx[0] as f32 / SUBPIXEL as f32;
        let y0 = self.fy[0] as f32 / SUBPIXEL as f32;
        self.depth[0]
            + self.depth[1] * (x as f32 + 0.5 - x0)
            + self.depth[2] * (y as f32 + 0.5 - y0)
    }

    /// Draws the triangle's samples in rows `[row0, row0 + rows)` of the
    /// band buffers (`width` samples a row), id `id`, depth test strictly-less.
    fn draw(
        &self,
        id: u32,
        width: usize,
        row0: i32,
        rows: i32,
        depth: &mut [f32],
        ids: &mut [u32],
    ) {
        let y_start = self.bounds[1].max(row0);
        let y_end = self.bounds[3].min(row0 + rows);
        if y_start >= y_end {
            return;
        }
        let (x_start, x_end) = (self.bounds[0], self.bounds[2]);
        let px = x_start as i64 * SUBPIXEL + SUBPIXEL / 2;
        let py = y_start as i64 * SUBPIXEL + SUBPIXEL / 2;
        let e = self.edges_at(px, py);
        let mut row = [0, 1, 2].map(|k| e[k] + self.bias[k] as i64);
        // Steps of one sample in x and y for each edge.
        let step_x = [0, 1, 2].map(|i| {
            let (a, c) = ((i + 1) % 3, (i + 2) % 3);
            -(self.fy[c] as i64 - self.fy[a] as i64) * SUBPIXEL
        });
        let step_y = [0, 1, 2].map(|i| {
            let (a, c) = ((i + 1) % 3, (i + 2) % 3);
            (self.fx[c] as i64 - self.fx[a] as i64) * SUBPIXEL
        });
        let x0 = self.fx[0] as f32 / SUBPIXEL as f32;
        let y0 = self.fy[0] as f32 / SUBPIXEL as f32;
        let [z0, dzdx, dzdy] = self.depth;
        for y in y_start..y_end {
            let mut e = row;
            let line = (y - row0) as usize * width;
            let zy = z0 + dzdy * (y as f32 + 0.5 - y0);
            // A row of a triangle is one run of samples (the edge functions
            // are linear in x): find where it starts, draw it, stop at its end.
            let mut x = x_start;
            while x < x_end && (e[0] | e[1] | e[2]) < 0 {
                e[0] += step_x[0];
                e[1] += step_x[1];
                e[2] += step_x[2];
                x += 1;
            }
            while x < x_end && (e[0] | e[1] | e[2]) >= 0 {
                let z = zy + dzdx * (x as f32 + 0.5 - x0);
                let i = line + x as usize;
                if z < depth[i] {
                    depth[i] = z;
                    ids[i] = id;
                }
                e[0] += step_x[0];
                e[1] += step_x[1];
                e[2] += step_x[2];
                x += 1;
            }
            row[0] += step_y[0];
            row[1] += step_y[1];
            row[2] += step_y[2];
        }
    }
}

/// The visibility buffer: per sample, NDC depth and the id of the covering
/// [`ScreenTriangle`] (or [`EMPTY`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Visibility {
    /// The grid.
    pub grid: Grid,
    /// Row-major depth.
    pub depth: Vec<f32>,
    /// Row-major triangle ids.
    pub ids: Vec<u32>,
}

/// Side of the square blocks whose farthest depth culls late triangles.
const BLOCK: usize = 8;

/// The farthest depth of each `BLOCK`×`BLOCK` block of a band (infinite where any sample is empty).
fn block_far_depth(depth: &[f32], width: usize) -> Vec<f32> {
    let rows = depth.len() / width;
    let (bx, by) = (width.div_ceil(BLOCK), rows.div_ceil(BLOCK));
    let mut far = vec![f32::NEG_INFINITY; bx * by];
    for y in 0..rows {
        for x in 0..width {
            let b = (y / BLOCK) * bx + x / BLOCK;
            far[b] = far[b].max(depth[y * width + x]);
        }
    }
    far
}

/// The triangles (ids, in order) whose bounds touch each band of rows.
pub fn bin_by_band(grid: Grid, triangles: &[ScreenTriangle]) -> Vec<Vec<u32>> {
    let bands = (grid.height as usize).div_ceil(BAND_ROWS);
    let mut bins: Vec<Vec<u32>> = vec![Vec::new(); bands];
    for (id, t) in triangles.iter().enumerate() {
        let first = t.bounds[1] as usize / BAND_ROWS;
        let last = (t.bounds[3] as usize - 1) / BAND_ROWS;
        for bin in &mut bins[first..=last] {
            bin.push(id as u32);
        }
    }
    bins
}

/// Rasterizes band `band` (rows from `band · BAND_ROWS`) of the triangles
/// in `bin` into `depth` and `ids`, the band's rows of `width` samples
/// (reset here). Triangles from index `late` on (the hull) are first tested
/// against the farthest depth of the blocks they touch and skipped when
/// wholly behind: the same result as drawing them, as no sample of theirs
/// could pass the depth test, at a fraction of the cost.
pub fn draw_band(
    width: usize,
    band: usize,
    triangles: &[ScreenTriangle],
    bin: &[u32],
    late: usize,
    depth: &mut [f32],
    ids: &mut [u32],
) {
    depth.fill(f32::INFINITY);
    ids.fill(EMPTY);
    let row0 = (band * BAND_ROWS) as i32;
    let rows = (depth.len() / width) as i32;
    let split = bin.partition_point(|&id| (id as usize) < late);
    for &id in &bin[..split] {
        triangles[id as usize].draw(id, width, row0, rows, depth, ids);
    }
    if split == bin.len() {
        return;
    }
    let far = block_far_depth(depth, width);
    let bx = width.div_ceil(BLOCK);
    for &id in &bin[split..] {
        let t = &triangles[id as usize];
        let [x0, y0, x1, y1] = t.bounds;
        let (y0, y1) = (
            (y0.max(row0) - row0) as usize,
            (y1.min(row0 + rows) - row0) as usize,
        );
        if y0 >= y1 {
            continue;
        }
        let (x0, x1) = (x0 as usize, x1 as usize);
        let hidden = (y0 / BLOCK..=(y1 - 1) / BLOCK)
            .all(|b| (x0 / BLOCK..=(x1 - 1) / BLOCK).all(|a| t.z_min > far[b * bx + a] + 1e-5));
        if !hidden {
            t.draw(id, width, row0, rows, depth, ids);
        }
    }
}

/// Rasterizes `triangles` (in order) onto `grid`, bands in parallel, into
/// one visibility buffer for the whole frame (see [`draw_band`]).
pub fn rasterize(grid: Grid, triangles: &[ScreenTriangle], late: usize) -> Visibility {
    let width = grid.width as usize;
    let bins = bin_by_band(grid, triangles);
    let samples = width * grid.height as usize;
    // Zeroed allocations are untouched pages until `draw_band` fills them.
    let mut depth = vec![0.0f32; samples];
    let mut ids = vec![0u32; samples];
    depth
        .par_chunks_mut(BAND_ROWS * width)
        .zip(ids.par_chunks_mut(BAND_ROWS * width))
        .zip(bins.par_iter())
        .enumerate()
        .for_each(|(band, ((depth, ids), bin))| {
            draw_band(width, band, triangles, bin, late, depth, ids);
        });
    Visibility { grid, depth, ids }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ndc(x: f32, y: f32) -> Vec4 {
        Vec4::new(x, y, 0.0, 1.0)
    }

    #[test]
    fn a_square_of_many_triangles_covers_every_sample_exactly_once() {
        // A 7×5 grid of quads with irregular inner vertices, split both ways.
        let grid = Grid {
            width: 61,
            height: 47,
        };
        let (nx, ny) = (7, 5);
        let point = |i: usize, j: usize| {
            let jitter = |k: usize| {
                if k == 0 || k == nx.max(ny) {
                    0.0
                } else {
                    0.037 * ((k * 7919) % 13) as f32 / 13.0
                }
            };
            let x = if i == 0 || i == nx {
                i as f32 / nx as f32
            } else {
                i as f32 / nx as f32 + jitter(i + j)
            };
            let y = if j == 0 || j == ny {
                j as f32 / ny as f32
            } else {
                j as f32 / ny as f32 + jitter(i * 3 + j)
            };
            ndc(x * 1.6 - 0.8, y * 1.6 - 0.8)
        };
        let mut triangles = Vec::new();
        let mut source = 0;
        for j in 0..ny {
            for i in 0..nx {
                let (a, b, c, d) = (
                    point(i, j),
                    point(i + 1, j),
                    point(i + 1, j + 1),
                    point(i, j + 1),
                );
                let pair = if (i + j) % 2 == 0 {
                    [[a, b, c], [a, c, d]]
                } else {
                    [[a, b, d], [b, c, d]]
                };
                for t in pair {
                    setup_triangle(
                        grid,
                        t,
                        Cull::Back,
                        source,
                        (&mut triangles, &mut Vec::new()),
                    );
                    source += 1;
                }
            }
        }
        let mut count = vec![0u32; (grid.width * grid.height) as usize];
        for (id, t) in triangles.iter().enumerate() {
            let mut depth = vec![f32::INFINITY; count.len()];
            let mut ids = vec![EMPTY; count.len()];
            t.draw(
                id as u32,
                grid.width as usize,
                0,
                grid.height as i32,
                &mut depth,
                &mut ids,
            );
            for (c, i) in count.iter_mut().zip(&ids) {
                *c += (*i != EMPTY) as u32;
            }
        }
        // Samples whose centre is strictly inside the square: exactly once each.
        let mut inside = 0;
        for y in 0..grid.height {
            for x in 0..grid.width {
                let sx = (x as f32 + 0.5) / grid.width as f32 * 2.0 - 1.0;
                let sy = 1.0 - (y as f32 + 0.5) / grid.height as f32 * 2.0;
                let c = count[(y * grid.width + x) as usize];
                if sx.abs() < 0.79 && sy.abs() < 0.79 {
                    assert_eq!(c, 1, "sample ({x}, {y}) covered {c} times");
                    inside += 1;
                } else if sx.abs() > 0.81 || sy.abs() > 0.81 {
                    assert_eq!(c, 0, "sample ({x}, {y}) outside covered");
                }
            }
        }
        assert!(inside > 1500);
    }

    #[test]
    fn late_triangles_culled_by_blocks_give_the_same_buffer() {
        let grid = Grid {
            width: 100,
            height: 70,
        };
        let quad = |z: f32, s: f32| {
            let v = |x: f32, y: f32| Vec4::new(x * s, y * s, z, 1.0);
            [
                [v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0)],
                [v(-1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0)],
            ]
        };
        let mut triangles = Vec::new();
        // Near small quad, then (late) a far big one and a nearer tiny one.
        let quads = quad(0.2, 0.5)
            .into_iter()
            .chain(quad(0.6, 0.9))
            .chain(quad(0.1, 0.2));
        for (source, t) in quads.enumerate() {
            setup_triangle(
                grid,
                t,
                Cull::Back,
                source as u32,
                (&mut triangles, &mut Vec::new()),
            );
        }
        let all = rasterize(grid, &triangles, triangles.len());
        let culled = rasterize(grid, &triangles, 2);
        assert_eq!(all, culled);
        assert!(culled.ids.contains(&2) && culled.ids.contains(&4));
    }

    #[test]
    fn snapping_rounds_like_f32_round() {
        let mut v = -3000.0f32;
        while v < 3000.0 {
            for x in [v, v + 0.5, v - 0.5, f32::from_bits(v.to_bits() + 1)] {
                assert_eq!(round_to_i64(x), x.round() as i64, "{x}");
            }
            v += 0.37;
        }
        for x in [
            0.49999997f32,
            -0.49999997,
            2.5,
            -2.5,
            8388607.5,
            1e30,
            -1e30,
            f32::NAN,
        ] {
            assert_eq!(round_to_i64(x), x.round() as i64, "{x}");
        }
    }

    #[test]
    fn back_faces_are_culled_and_front_faces_kept() {
        let grid = Grid {
            width: 8,
            height: 8,
        };
        let ccw = [ndc(-1.0, -1.0), ndc(1.0, -1.0), ndc(-1.0, 1.0)];
        let cw = [ccw[0], ccw[2], ccw[1]];
        let mut out = Vec::new();
        setup_triangle(grid, ccw, Cull::Back, 0, (&mut out, &mut Vec::new()));
        assert_eq!(out.len(), 1);
        assert!(out[0].front);
        setup_triangle(grid, cw, Cull::Back, 1, (&mut out, &mut Vec::new()));
        assert_eq!(out.len(), 1);
        setup_triangle(grid, cw, Cull::Front, 2, (&mut out, &mut Vec::new()));
        assert_eq!(out.len(), 2);
    }

    #[test]
    fn barycentrics_of_a_run_are_those_of_each_sample() {
        let grid = Grid {
            width: 64,
            height: 64,
        };
        // Whole, wound the other way (corners swapped), and clipped by the
        // near plane into pieces with their own source weights.
        let whole = [
            Vec4::new(-0.9, -0.8, 0.1, 1.0),
            Vec4::new(0.7, -0.6, 0.3, 1.3),
            Vec4::new(-0.2, 0.9, 0.5, 2.0),
        ];
        let swapped = [whole[0], whole[2], whole[1]];
        let clipped = [
            Vec4::new(-0.9, -0.8, -1.5, 0.5),
            Vec4::new(0.7, -0.6, 0.3, 1.3),
            Vec4::new(-0.2, 0.9, 0.5, 2.0),
        ];
        let (mut out, mut weights) = (Vec::new(), Vec::new());
        for t in [whole, swapped, clipped] {
            setup_triangle(grid, t, Cull::None, 0, (&mut out, &mut weights));
        }
        assert!(out.len() >= 4 && !weights.is_empty());
        for t in &out {
            let [x0, y0, x1, y1] = t.bounds();
            for y in y0 as u32..y1 as u32 {
                for x in (x0 as u32..x1 as u32).step_by(3) {
                    let run: [[f32; 3]; 8] = t.barycentrics_run(x, y, &weights);
                    for (k, b) in run.iter().enumerate() {
                        let one = t.barycentrics(x + k as u32, y, &weights);
                        assert_eq!(
                            b.map(f32::to_bits),
                            one.map(f32::to_bits),
                            "({x} + {k}, {y})"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn barycentrics_are_perspective_correct() {
        // Corner 2 is twice as far (w = 2): halfway on screen is 1/3 of the way in attribute.
        let grid = Grid {
            width: 64,
            height: 64,
        };
        let tri = [
            Vec4::new(-1.0, -1.0, 0.0, 1.0),
            Vec4::new(1.0, -1.0, 0.0, 1.0),
            Vec4::new(-2.0, 2.0, 0.0, 2.0),
        ];
        let mut out = Vec::new();
        setup_triangle(grid, tri, Cull::None, 0, (&mut out, &mut Vec::new()));
        // Screen midpoint of the edge corner0 → corner2 is x = -1, y = 0: sample (0, 31.5).
        let b = out[0].barycentrics(0, 32, &[]);
        let expected_c2 =
            (0.5 - 0.5 / 64.0) / 2.0 / ((0.5 + 0.5 / 64.0) + (0.5 - 0.5 / 64.0) / 2.0);
        assert!((b[2] - expected_c2).abs() < 0.02, "{b:?} vs {expected_c2}");
        assert!((b.iter().sum::<f32>() - 1.0).abs() < 1e-5);
    }
}
