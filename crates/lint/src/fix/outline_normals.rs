//! The outline-normal bake: for every vertex, `_OUTLINE_NORMAL` is the
//! angle-weighted average of the normals of its coincident corners, so the
//! split copies at a hard edge share one hull direction and the inverted hull
//! stays closed. Based on the angle-weighted pseudo-normal (Thürmer & Wüthrich
//! 1998; Bærentzen & Aanæs 2005): each corner's shading normal is weighted by
//! the sum of the triangle angles at that corner. The shading normals are
//! read, never changed; where a corner has no usable normal, its
//! angle-weighted face normal stands in. Sums run in ascending vertex order,
//! so the result is the same on every run and thread count.

use cel_profile::Profile;
use cel_scene::{AttributeData, AttributeEdit, Primitive, Scene};

use crate::view::usable_normal;
use crate::PrimitiveView;

/// The `_OUTLINE_NORMAL` of every vertex of `prim` (unit length).
pub fn outline_normals(prim: &Primitive, profile: &Profile) -> Vec<[f32; 3]> {
    let view = PrimitiveView::new(prim, profile);
    let n = prim.positions.len();
    let mut weight = vec![0f32; n];
    let mut face = vec![[0f32; 3]; n];
    for t in view.triangles.iter() {
        let p = t.map(|v| prim.positions[v as usize]);
        let normal = normalize(cross(sub(p[1], p[0]), sub(p[2], p[0])));
        for k in 0..3 {
            let angle = angle_between(sub(p[(k + 1) % 3], p[k]), sub(p[(k + 2) % 3], p[k]));
            if angle.is_finite() {
                let v = t[k] as usize;
                weight[v] += angle;
                face[v] = add(face[v], scale(normal, angle));
            }
        }
    }
    let corner_normal = |v: usize| -> [f32; 3] {
        match prim.normals.as_ref().and_then(|ns| ns.get(v)) {
            Some(s) if usable_normal(s) => normalize(*s),
            _ => normalize(face[v]),
        }
    };
    let mut out: Vec<[f32; 3]> = (0..n).map(corner_normal).collect();
    for group in view.corners.groups() {
        let mut sum = [0f32; 3];
        for &v in group {
            let w = if weight[v as usize] > 0.0 {
                weight[v as usize]
            } else {
                f32::EPSILON
            };
            sum = add(sum, scale(corner_normal(v as usize), w));
        }
        let avg = normalize(sum);
        let avg = if usable_normal(&avg) {
            avg
        } else {
            corner_normal(group[0] as usize)
        };
        for &v in group {
            out[v as usize] = avg;
        }
    }
    for o in &mut out {
        if !usable_normal(o) {
            *o = [0.0, 0.0, 1.0];
        }
    }
    out
}

/// One `_OUTLINE_NORMAL` edit per triangle primitive of `scene`.
pub fn bake_outline_normals(scene: &Scene, profile: &Profile) -> Vec<AttributeEdit> {
    scene
        .primitives()
        .filter(|p| p.mode.is_triangles() && !p.positions.is_empty())
        .map(|p| AttributeEdit {
            mesh: p.mesh,
            primitive: p.index,
            name: "_OUTLINE_NORMAL".into(),
            data: AttributeData::F32x3(outline_normals(p, profile)),
        })
        .collect()
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: [f32; 3], s: f32) -> [f32; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalize(a: [f32; 3]) -> [f32; 3] {
    let len = dot(a, a).sqrt();
    if len > 0.0 && len.is_finite() {
        scale(a, 1.0 / len)
    } else {
        [0.0; 3]
    }
}

fn angle_between(a: [f32; 3], b: [f32; 3]) -> f32 {
    let la = dot(a, a).sqrt();
    let lb = dot(b, b).sqrt();
    if la == 0.0 || lb == 0.0 {
        return 0.0;
    }
    (dot(a, b) / (la * lb)).clamp(-1.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_1_SQRT_2;

    /// Two faces of a cube corner region: a flat-shaded "roof" of two quads
    /// meeting at a 90° ridge along x, each face with its own vertices.
    fn ridge() -> Primitive {
        let mut positions = Vec::new();
        let mut normals = Vec::new();
        let mut indices = Vec::new();
        let faces = [
            (
                [
                    [0.0, 0.0, 0.0],
                    [1.0, 0.0, 0.0],
                    [1.0, 1.0, -1.0],
                    [0.0, 1.0, -1.0],
                ],
                [0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2],
            ),
            (
                [
                    [0.0, 0.0, 0.0],
                    [0.0, -1.0, -1.0],
                    [1.0, -1.0, -1.0],
                    [1.0, 0.0, 0.0],
                ],
                [0.0, -FRAC_1_SQRT_2, FRAC_1_SQRT_2],
            ),
        ];
        for (corners, normal) in faces {
            let base = positions.len() as u32;
            positions.extend(corners);
            normals.extend([normal; 4]);
            indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
        let mut prim = Primitive::from_positions(positions);
        prim.normals = Some(normals);
        prim.indices = Some(indices);
        prim
    }

    #[test]
    fn ridge_copies_share_the_bisector_and_shading_normals_stay() {
        let prim = ridge();
        let out = outline_normals(&prim, &Profile::ggxrd());
        // Vertex 0 and 4 are one ridge corner; 1 and 7 the other.
        assert_eq!(out[0], out[4]);
        assert_eq!(out[1], out[7]);
        assert!((out[0][2] - 1.0).abs() < 1e-5, "{:?}", out[0]);
        // Corners that are not shared keep their shading normal.
        assert!((out[2][1] - FRAC_1_SQRT_2).abs() < 1e-5);
        assert_eq!(
            prim.normals.as_ref().unwrap()[0],
            [0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2]
        );
    }

    #[test]
    fn weights_follow_corner_angles() {
        // Drop one triangle of the first face: its angle at the shared corner
        // shrinks, so the average tilts towards the second face.
        let mut prim = ridge();
        prim.indices = Some(vec![0, 1, 2, 4, 5, 6, 4, 6, 7]);
        let out = outline_normals(&prim, &Profile::ggxrd());
        // Face 1 contributes about 55° at vertex 0, face 2 contributes 90° at vertex 4.
        assert!(out[0][1] < 0.0, "{:?}", out[0]);
    }

    #[test]
    fn deterministic_and_unit_length() {
        let prim = ridge();
        let a = outline_normals(&prim, &Profile::ggxrd());
        let b = outline_normals(&prim, &Profile::ggxrd());
        assert_eq!(a, b);
        for n in a {
            assert!((dot(n, n) - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn missing_normals_fall_back_to_face_normals() {
        let mut prim = ridge();
        prim.normals = None;
        let out = outline_normals(&prim, &Profile::ggxrd());
        assert!((out[0][2] - 1.0).abs() < 1e-5, "{:?}", out[0]);
    }
}
