//! A synthetic grid asset of any size with every attribute kind celkit
//! reads (positions, normals, two UV sets, u8 vertex colours, u32 indices),
//! for load benchmarks and tests that need a big file made in code.

use crate::{NewAsset, NewColor, NewMesh};

/// A `side × side` vertex grid (side = ⌈√vertices⌉), two triangles per cell.
///
/// ```
/// let asset = cel_scene::synthetic_grid(100);
/// assert_eq!(asset.meshes[0].positions.len(), 100);
/// assert_eq!(asset.meshes[0].indices.len(), 9 * 9 * 6);
/// ```
pub fn synthetic_grid(vertices: usize) -> NewAsset {
    let side = (vertices as f64).sqrt().ceil().max(2.0) as usize;
    let n = side * side;
    let mut positions = Vec::with_capacity(n);
    let mut normals = Vec::with_capacity(n);
    let mut uv = Vec::with_capacity(n);
    let mut colours = Vec::with_capacity(n);
    for y in 0..side {
        for x in 0..side {
            let (u, v) = (x as f32 / (side - 1) as f32, y as f32 / (side - 1) as f32);
            positions.push([u, (u * 7.0).sin() * (v * 5.0).cos() * 0.1, v]);
            normals.push([0.0, 1.0, 0.0]);
            uv.push([u, v]);
            colours.push([255, (u * 255.0) as u8, (v * 255.0) as u8, 128]);
        }
    }
    let mut indices = Vec::with_capacity((side - 1) * (side - 1) * 6);
    for y in 0..side - 1 {
        for x in 0..side - 1 {
            let i = (y * side + x) as u32;
            let s = side as u32;
            indices.extend_from_slice(&[i, i + s, i + 1, i + 1, i + s, i + s + 1]);
        }
    }
    NewAsset {
        generator: "celkit synthetic grid".into(),
        meshes: vec![NewMesh {
            name: "grid".into(),
            texcoords: vec![uv.clone(), uv],
            positions,
            normals: Some(normals),
            color: Some(NewColor::U8(colours)),
            indices,
            ..Default::default()
        }],
        materials: Vec::new(),
    }
}
