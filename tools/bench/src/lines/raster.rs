//! A small 2-D triangle rasterizer for the strip measurements: one sample
//! at each pixel centre, UVs interpolated affinely (the strips are flat and
//! viewed head-on, so there is no perspective), with the triangle's
//! constant screen derivatives of u and v for mip and area filters.

/// What a shader gets for one covered pixel.
pub struct Fragment {
    /// Pixel index (row-major).
    pub pixel: usize,
    /// Interpolated UV.
    pub uv: [f32; 2],
    /// `[∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]` per pixel.
    pub derivatives: [f32; 4],
}

/// Rasterizes triangles (screen positions in pixels, UVs) onto a `size`²
/// screen, calling `shade` for every covered pixel centre.
pub fn rasterize(
    positions: &[[f64; 2]],
    uvs: &[[f32; 2]],
    indices: &[u32],
    size: usize,
    mut shade: impl FnMut(Fragment),
) {
    for t in indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| positions[t[k] as usize]);
        let [ta, tb, tc] = [0, 1, 2].map(|k| uvs[t[k] as usize]);
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
        if area.abs() < 1e-12 {
            continue;
        }
        // Barycentric weights are affine in x and y: w1 = e1·(p − a) / area etc.
        let grad = |p0: [f64; 2], p1: [f64; 2]| [-(p1[1] - p0[1]) / area, (p1[0] - p0[0]) / area];
        let (g1, g2) = (grad(c, a), grad(a, b));
        let d = |k: usize| {
            let (u1, u2) = (tb[k] - ta[k], tc[k] - ta[k]);
            [
                (g1[0] * u1 as f64 + g2[0] * u2 as f64) as f32,
                (g1[1] * u1 as f64 + g2[1] * u2 as f64) as f32,
            ]
        };
        let (du, dv) = (d(0), d(1));
        let derivatives = [du[0], du[1], dv[0], dv[1]];
        let lo = |k: usize| a[k].min(b[k]).min(c[k]).floor().max(0.0) as usize;
        let hi = |k: usize| (a[k].max(b[k]).max(c[k]).ceil().max(0.0) as usize).min(size);
        for y in lo(1)..hi(1) {
            for x in lo(0)..hi(0) {
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let w1 = g1[0] * (p[0] - c[0]) + g1[1] * (p[1] - c[1]);
                let w2 = g2[0] * (p[0] - a[0]) + g2[1] * (p[1] - a[1]);
                let w0 = 1.0 - w1 - w2;
                if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                    continue;
                }
                let uv = [0, 1]
                    .map(|k| (w0 * ta[k] as f64 + w1 * tb[k] as f64 + w2 * tc[k] as f64) as f32);
                shade(Fragment {
                    pixel: y * size + x,
                    uv,
                    derivatives,
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_covers_its_pixels_once_with_constant_derivatives() {
        let positions = [[2.0, 2.0], [12.0, 2.0], [12.0, 12.0], [2.0, 12.0]];
        let uvs = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let mut hits = vec![0; 16 * 16];
        let mut derivatives = Vec::new();
        rasterize(&positions, &uvs, &[0, 1, 2, 0, 2, 3], 16, |f| {
            hits[f.pixel] += 1;
            derivatives.push(f.derivatives);
        });
        let covered = hits.iter().filter(|&&h| h > 0).count();
        assert_eq!(covered, 100);
        assert!(derivatives
            .iter()
            .all(|d| (d[0] - 0.1).abs() < 1e-6 && d[1].abs() < 1e-6 && (d[3] - 0.1).abs() < 1e-6));
    }
}
