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

/// Every triangle of `primitive` (UV set `texcoord`), with the ink it samples.
/// Triangles with non-finite UVs or positions are skipped.
pub fn triangles(primitive: &Primitive, texcoord: usize, runs: &Runs) -> Vec<TriangleInk> {
    let Some(uvs) = primitive.texcoord(texcoord) else {
        return Vec::new();
    };
    let (w, h) = (runs.width as f64, runs.height as f64);
    let mut out = Vec::new();
    for (index, tri) in primitive.triangles().into_iter().enumerate() {
        let Some(corners) = tri
            .iter()
            .map(|&v| uvs.get(v as usize).copied())
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        let texel = [0, 1, 2].map(|k| [corners[k][0] as f64 * w, corners[k][1] as f64 * h]);
        let position = [0, 1, 2].map(|k| primitive.positions[tri[k] as usize].map(|c| c as f64));
        if texel
            .iter()
            .flatten()
            .chain(position.iter().flatten())
            .any(|c| !c.is_finite())
        {
            continue;
        }
        let lo = |k: usize| texel.iter().map(|t| t[k]).fold(f64::INFINITY, f64::min);
        let hi = |k: usize| texel.iter().map(|t| t[k]).fold(f64::NEG_INFINITY, f64::max);
        let x0 = (lo(0) - 1.0).floor().max(-w) as i64;
        let x1 = (hi(0) + 1.0).ceil().min(2.0 * w) as i64;
        let y0 = (lo(1) - 1.0).floor().max(-h) as i64;
        let y1 = (hi(1) + 1.0).ceil().min(2.0 * h) as i64;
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
    out
}
