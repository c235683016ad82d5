//! Clipping of one triangle in homogeneous clip space against the near plane
//! (`z + w ≥ 0`, OpenGL) and a guard band of four side planes that keeps
//! screen coordinates in range of the rasterizer's fixed-point arithmetic
//! (Sutherland–Hodgman, "Reentrant polygon clipping", 1974). Each output
//! vertex carries its barycentric weights in the source triangle, so
//! attributes of a clipped piece interpolate exactly as in the whole.

use glam::Vec4;

/// A clipped vertex: clip-space position and weights of the source corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClipVertex {
    /// Homogeneous clip-space position.
    pub clip: Vec4,
    /// Barycentric weights of the source triangle's corners.
    pub weights: [f32; 3],
}

/// The planes, as `dot(plane, clip) ≥ 0` means inside.
fn planes(guard: f32) -> [Vec4; 5] {
    [
        Vec4::new(0.0, 0.0, 1.0, 1.0),
        Vec4::new(-1.0, 0.0, 0.0, guard),
        Vec4::new(1.0, 0.0, 0.0, guard),
        Vec4::new(0.0, -1.0, 0.0, guard),
        Vec4::new(0.0, 1.0, 0.0, guard),
    ]
}

/// True when no plane cuts the triangle (the fast path).
pub fn inside(corners: &[Vec4; 3], guard: f32) -> bool {
    planes(guard)
        .iter()
        .all(|p| corners.iter().all(|c| p.dot(*c) >= 0.0))
}

/// Clips a triangle against the near plane and the guard band `|x|, |y| ≤ guard·w`;
/// returns the convex polygon left (0, or 3 to 8 vertices).
pub fn clip_triangle(corners: &[Vec4; 3], guard: f32) -> Vec<ClipVertex> {
    let mut polygon: Vec<ClipVertex> = (0..3)
        .map(|i| {
            let mut weights = [0.0; 3];
            weights[i] = 1.0;
            ClipVertex {
                clip: corners[i],
                weights,
            }
        })
        .collect();
    for plane in planes(guard) {
        if polygon.is_empty() {
            break;
        }
        let mut out = Vec::with_capacity(polygon.len() + 2);
        for i in 0..polygon.len() {
            let a = polygon[i];
            let b = polygon[(i + 1) % polygon.len()];
            let (da, db) = (plane.dot(a.clip), plane.dot(b.clip));
            if da >= 0.0 {
                out.push(a);
            }
            if (da >= 0.0) != (db >= 0.0) {
                let t = da / (da - db);
                let mut weights = [0.0; 3];
                for (k, w) in weights.iter_mut().enumerate() {
                    *w = a.weights[k] + (b.weights[k] - a.weights[k]) * t;
                }
                out.push(ClipVertex {
                    clip: a.clip + (b.clip - a.clip) * t,
                    weights,
                });
            }
        }
        polygon = out;
    }
    polygon
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangle_through_the_near_plane_becomes_a_quad() {
        // One corner behind the eye (z + w < 0).
        let tri = [
            Vec4::new(0.0, 0.0, 0.5, 1.0),
            Vec4::new(1.0, 0.0, 0.5, 1.0),
            Vec4::new(0.0, 1.0, -3.0, -1.0),
        ];
        assert!(!inside(&tri, 4.0));
        let poly = clip_triangle(&tri, 4.0);
        assert_eq!(poly.len(), 4);
        for v in &poly {
            assert!(v.clip.z + v.clip.w >= -1e-6);
            let sum: f32 = v.weights.iter().sum();
            assert!((sum - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn a_triangle_behind_the_eye_vanishes() {
        let tri = [Vec4::new(0.0, 0.0, -3.0, -1.0); 3];
        assert!(clip_triangle(&tri, 4.0).is_empty());
    }
}
