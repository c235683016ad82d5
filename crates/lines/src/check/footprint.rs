//! Which triangles sample line ink: each triangle's UVs are taken to texel
//! space (`x = u·W`, `y = v·H`, repeat wrap) and every texel whose centre is
//! inside the triangle, or within half a texel of it (bilinear filtering
//! reaches that far), is collected. Also the per-triangle UV-to-model
//! Jacobian that width and minification rules use.

use cel_scene::Primitive;

use crate::curve::{norm, sub};
use cel_ink::Runs;

/// One triangle of a primitive with what it samples.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleInk {
    /// Triangle index in `Primitive::triangles()`.
    pub index: usize,
    /// Vertex indices.
    pub vertices: [u32; 3],
    /// Corners in texel space.
    pub texel: [[f64; 2]; 3],
    /// Corners on the model.
    pub position: [[f64; 3]; 3],
    /// Ink texels with their centre inside the triangle.
    pub inside: Vec<[u32; 2]>,
    /// Ink texels within half a texel of the triangle (includes `inside`).
    pub near: Vec<[u32; 2]>,
}

impl TriangleInk {
    /// Twice the signed area in texel space (positive: counter-clockwise with y down… as stored).
    pub fn uv_area2(&self) -> f64 {
        let [a, b, c] = self.texel;
        (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
    }

    /// Twice the area on the model.
    pub fn world_area2(&self) -> f64 {
        let [a, b, c] = self.position;
        norm(crate::curve::cross(sub(b, a), sub(c, a)))
    }

    /// Model-space distance between neighbouring texel columns and between
    /// neighbouring texel rows on this triangle, `(column spacing, row
    /// spacing)`: the reciprocal gradients `1/|∇x|`, `1/|∇y|` of the texel
    /// coordinates, so shear does not inflate them. `None` for a degenerate
    /// UV or model triangle.
    pub fn texel_spacing(&self) -> Option<(f64, f64)> {
        let [a, b, c] = self.texel;
        let (t1, t2) = ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]);
        let det = t1[0] * t2[1] - t2[0] * t1[1];
        if det.abs() < 1e-9 {
            return None;
        }
        let [pa, pb, pc] = self.position;
        let (e1, e2) = (sub(pb, pa), sub(pc, pa));
        // [e1 e2] = J [t1 t2]  =>  J = [e1 e2] · inv([t1 t2]).
        let inv = [[t2[1] / det, -t2[0] / det], [-t1[1] / det, t1[0] / det]];
        let col = |j: usize| [0, 1, 2].map(|k| e1[k] * inv[0][j] + e2[k] * inv[1][j]);
        let (px, py) = (col(0), col(1));
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let (gxx, gyy, gxy) = (dot(px, px), dot(py, py), dot(px, py));
        let det = gxx * gyy - gxy * gxy;
        if det <= 0.0 || gxx <= 0.0 || gyy <= 0.0 {
            return None;
        }
        Some(((det / gyy).sqrt(), (det / gxx).sqrt()))
    }

    /// The centroid on the model, as `f32` for findings.
    pub fn centroid(&self) -> [f32; 3] {
        let p = self.position;
        [0, 1, 2].map(|k| ((p[0][k] + p[1][k] + p[2][k]) / 3.0) as f32)
    }
}

fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1]];
    let l2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let d = [p[0] - a[0] - t * ab[0], p[1] - a[1] - t * ab[1]];
    (d[0] * d[0] + d[1] * d[1]).sqrt()
}

fn contains(t: &[[f64; 2]; 3], p: [f64; 2]) -> bool {
    let side =
        |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    let (s0, s1, s2) = (side(t[0], t[1]), side(t[1], t[2]), side(t[2], t[0]));
    (s0 >= 0.0 && s1 >= 0.0 && s2 >= 0.0) || (s0 <= 0.0 && s1 <= 0.0 && s2 <= 0.0)
}

/// Texel places the scan of one primitive may visit in all: 64 times the
/// texture and 1024 per triangle. Real layouts cover each texel a few
/// times at most (mirrored halves, shared atlases); a layout past this
/// repeats the texture over and over, and checking it would take work out
/// of all proportion to the data.
pub fn scan_limit(runs: &Runs, triangles: usize) -> u64 {
    64 * u64::from(runs.width) * u64::from(runs.height) + 1024 * triangles as u64
}

/// A UV layout whose triangles cover more texel places than
/// [`scan_limit`] allows.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("the UV triangles cover {scanned} texel places in all, more than the {limit} checked over a {width}×{height} texture: the layout repeats the texture far beyond what a line texture allows")]
pub struct LayoutTooLarge {
    /// Texel places the triangles' bounding boxes hold in all (at least).
    pub scanned: u64,
    /// [`scan_limit`].
    pub limit: u64,
    /// Texture width.
    pub width: u32,
    /// Texture height.
    pub height: u32,
}

/// A triangle in texel space and on the model, and the texel places its
/// scan visits: its bounding box grown by a texel, at most one texture
/// period (and a margin) on each axis, as `[x0, x1) × [y0, y1)`.
struct Corners {
    texel: [[f64; 2]; 3],
    position: [[f64; 3]; 3],
    scan: [i64; 4],
}

impl Corners {
    fn of(primitive: &Primitive, uvs: &[[f32; 2]], tri: [u32; 3], runs: &Runs) -> Option<Corners> {
        let (w, h) = (runs.width as f64, runs.height as f64);
        let mut corners = [[0.0f32; 2]; 3];
        for (c, &v) in corners.iter_mut().zip(&tri) {
            *c = *uvs.get(v as usize)?;
        }
        let texel = [0, 1, 2].map(|k| [corners[k][0] as f64 * w, corners[k][1] as f64 * h]);
        let position = [0, 1, 2].map(|k| primitive.positions[tri[k] as usize].map(|c| c as f64));
        if texel
            .iter()
            .flatten()
            .chain(position.iter().flatten())
            .any(|c| !c.is_finite())
        {
            return None;
        }
        let lo = |k: usize| texel.iter().map(|t| t[k]).fold(f64::INFINITY, f64::min);
        let hi = |k: usize| texel.iter().map(|t| t[k]).fold(f64::NEG_INFINITY, f64::max);
        // Repeat wrap: a box wider than the texture visits every column once
        // within one period; the clamps keep far-off boxes near the texture.
        let range = |lo: f64, hi: f64, size: f64| {
            let start = (lo - 1.0).floor().clamp(-size, 2.0 * size);
            let end = (hi + 1.0)
                .ceil()
                .clamp(-size, 2.0 * size)
                .min(start + size + 3.0);
            (start as i64, end.max(start) as i64)
        };
        let (x0, x1) = range(lo(0), hi(0), w);
        let (y0, y1) = range(lo(1), hi(1), h);
        Some(Corners {
            texel,
            position,
            scan: [x0, x1, y0, y1],
        })
    }

    fn places(&self) -> u64 {
        let [x0, x1, y0, y1] = self.scan;
        (x1 - x0) as u64 * (y1 - y0) as u64
    }
}

/// Every triangle of `primitive` (UV set `texcoord`), with the ink it samples.
/// Triangles with non-finite UVs or positions are skipped. Refused when the
/// triangles cover more texel places than [`scan_limit`] allows.
pub fn triangles(
    primitive: &Primitive,
    texcoord: usize,
    runs: &Runs,
) -> Result<Vec<TriangleInk>, LayoutTooLarge> {
    let Some(uvs) = primitive.texcoord(texcoord) else {
        return Ok(Vec::new());
    };
    let tris = primitive.triangles();
    let limit = scan_limit(runs, tris.len());
    let corners: Vec<(usize, [u32; 3], Corners)> = tris
        .into_iter()
        .enumerate()
        .filter_map(|(index, tri)| Some((index, tri, Corners::of(primitive, uvs, tri, runs)?)))
        .collect();
    let scanned = corners
        .iter()
        .fold(0u64, |sum, (_, _, c)| sum.saturating_add(c.places()));
    if scanned > limit {
        return Err(LayoutTooLarge {
            scanned,
            limit,
            width: runs.width,
            height: runs.height,
        });
    }
    let mut out = Vec::with_capacity(corners.len());
    for (index, tri, corners) in corners {
        let Corners {
            texel,
            position,
            scan: [x0, x1, y0, y1],
        } = corners;
        let (mut inside, mut near) = (Vec::new(), Vec::new());
        for y in y0..y1 {
            for x in x0..x1 {
                let (tx, ty) = (
                    x.rem_euclid(runs.width as i64) as u32,
                    y.rem_euclid(runs.height as i64) as u32,
                );
                if !runs.is_ink(tx, ty) {
                    continue;
                }
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let is_inside = contains(&texel, p);
                let d = (0..3)
                    .map(|k| distance_to_segment(p, texel[k], texel[(k + 1) % 3]))
                    .fold(f64::INFINITY, f64::min);
                if is_inside {
                    inside.push([tx, ty]);
                }
                if is_inside || d <= 0.5 {
                    near.push([tx, ty]);
                }
            }
        }
        out.push(TriangleInk {
            index,
            vertices: tri,
            texel,
            position,
            inside,
            near,
        });
    }
    Ok(out)
}
