//! Meshes built in code for tests and benchmarks: a UV sphere laid out the
//! way `../shared/peers/make_big_mesh.py` lays out its benchmark sphere
//! (seam column repeated, one vertex per pole column, one triangle per pole
//! quad, counter-clockwise seen from outside, optional bump
//! `r = 1 + bump·sin(6φ)·sin(5θ)`, `COLOR_0` = (1, 0.5, 0, 0.5 + 0.25·sin(4φ + 3θ))),
//! so the same triangle count is timed against the llvmpipe rival.

use cel_profile::{Profile, VertexColor};
use cel_scene::{ColorSet, Primitive};

/// A sphere of `radius` with smooth normals and `COLOR_0` at the ggxrd
/// standard values (1, 0.5, 0, 0.5).
pub fn uv_sphere(segments: u32, rings: u32, radius: f32) -> Primitive {
    let mut p = bumpy_sphere(segments, rings, 0.0);
    for v in &mut p.positions {
        *v = v.map(|c| c * radius);
    }
    let layout = Profile::ggxrd().vertex_color;
    let standard = VertexColor::standard(&layout).to_rgba(&layout);
    if let Some(c) = p.colors.first_mut() {
        c.values.iter_mut().for_each(|v| *v = standard);
    }
    p
}

/// The benchmark sphere: `2·segments·(rings − 1)` triangles; `(250, 201, 0.04)` is the 100k one.
pub fn bumpy_sphere(segments: u32, rings: u32, bump: f32) -> Primitive {
    use std::f64::consts::PI;
    let cols = segments as usize + 1;
    let mut positions = Vec::with_capacity((rings as usize + 1) * cols);
    let mut colours = Vec::with_capacity(positions.capacity());
    for r in 0..=rings {
        let th = PI * r as f64 / rings as f64;
        for s in 0..=segments {
            let ph = 2.0 * PI * s as f64 / segments as f64;
            let rad = 1.0 + bump as f64 * (6.0 * ph).sin() * (5.0 * th).sin();
            let mut p = [
                rad * th.sin() * ph.sin(),
                rad * th.cos(),
                rad * th.sin() * ph.cos(),
            ];
            if r == 0 {
                p = [0.0, 1.0, 0.0];
            } else if r == rings {
                p = [0.0, -1.0, 0.0];
            }
            positions.push(p.map(|c| c as f32));
            colours.push([
                1.0,
                0.5,
                0.0,
                (0.5 + 0.25 * (4.0 * ph + 3.0 * th).sin()) as f32,
            ]);
        }
    }
    let vid = |r: usize, s: usize| (r * cols + s) as u32;
    let mut indices = Vec::new();
    // (a, b, c) for every quad row but the last (south pole), then (a, c, d) for every row but the first.
    for r in 0..rings as usize - 1 {
        for s in 0..segments as usize {
            indices.extend([vid(r, s), vid(r + 1, s), vid(r + 1, s + 1)]);
        }
    }
    for r in 1..rings as usize {
        for s in 0..segments as usize {
            indices.extend([vid(r, s), vid(r + 1, s + 1), vid(r, s + 1)]);
        }
    }
    // Smooth area-weighted normals, welded over the seam column and the poles.
    let weld = |i: usize| {
        let (r, s) = (i / cols, i % cols);
        if r == 0 {
            0
        } else if r == rings as usize || s == segments as usize {
            r * cols
        } else {
            i
        }
    };
    let mut acc = vec![[0.0f64; 3]; positions.len()];
    for t in indices.chunks_exact(3) {
        let p = |k: usize| positions[t[k] as usize].map(|c| c as f64);
        let (a, b, c) = (p(0), p(1), p(2));
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        for &k in t {
            let w = weld(k as usize);
            for c in 0..3 {
                acc[w][c] += n[c];
            }
        }
    }
    let normals = (0..positions.len())
        .map(|i| {
            let n = acc[weld(i)];
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-30);
            n.map(|c| (c / len) as f32)
        })
        .collect();
    let mut p = Primitive::from_positions(positions);
    p.normals = Some(normals);
    p.indices = Some(indices);
    p.colors = vec![ColorSet::float_rgba(&p, colours)];
    p
}

/// A square `[-1, 1]²` in the z = 0 plane, facing +Z, cut into `n`×`n` quads of two triangles.
pub fn tessellated_square(n: u32) -> Primitive {
    let side = n as usize + 1;
    let mut positions = Vec::with_capacity(side * side);
    for j in 0..side {
        for i in 0..side {
            positions.push([
                -1.0 + 2.0 * i as f32 / n as f32,
                -1.0 + 2.0 * j as f32 / n as f32,
                0.0,
            ]);
        }
    }
    let mut indices = Vec::new();
    for j in 0..n as usize {
        for i in 0..n as usize {
            let v = |a: usize, b: usize| ((j + b) * side + i + a) as u32;
            indices.extend([v(0, 0), v(1, 0), v(1, 1), v(0, 0), v(1, 1), v(0, 1)]);
        }
    }
    let count = positions.len();
    let mut p = Primitive::from_positions(positions);
    p.normals = Some(vec![[0.0, 0.0, 1.0]; count]);
    p.indices = Some(indices);
    p
}

/// [`tessellated_square`] with UVs: `u` from 0 at the left to 1 at the
/// right, `v` from 0 at the top to 1 at the bottom (texture rows run across
/// the screen, row 0 at the top, seen from +Z).
pub fn textured_square(n: u32) -> Primitive {
    let mut p = tessellated_square(n);
    p.texcoords = vec![p
        .positions
        .iter()
        .map(|q| [(q[0] + 1.0) / 2.0, (1.0 - q[1]) / 2.0])
        .collect()];
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn benchmark_sphere_has_the_peer_triangle_count() {
        let s = bumpy_sphere(250, 201, 0.04);
        assert_eq!(s.triangles().len(), 100_000);
        assert_eq!(s.positions.len(), 202 * 251);
    }

    #[test]
    fn sphere_faces_outwards() {
        let s = uv_sphere(16, 8, 1.0);
        for t in s.triangles() {
            let p = t.map(|i| glam::Vec3::from(s.positions[i as usize]));
            let n = (p[1] - p[0]).cross(p[2] - p[0]);
            assert!(n.dot(p[0] + p[1] + p[2]) > 0.0);
        }
    }
}
