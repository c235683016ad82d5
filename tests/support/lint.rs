//! Shared by the lint and bake integration tests: small glTF assets
//! generated in code (a painted quad grid, clean or with one mistake), and
//! running the built binary.

use std::path::{Path, PathBuf};

pub use super::celkit;
use super::standard_color;
use cel_scene::{write_new_asset, NewAsset, NewColor, NewMesh};

/// A `size`×`size` quad grid, painted with the ggxrd standard values and a
/// gentle taper of A, normals +Z, with A = 0 on its rim (an open border
/// promises no line). Split along the middle column like a UV seam, the
/// copies agreeing on every control.
pub fn grid(size: usize) -> NewMesh {
    let n = size + 1;
    let mut positions = Vec::new();
    let mut colors = Vec::new();
    for y in 0..n {
        for x in 0..n {
            positions.push([x as f32 / size as f32, y as f32 / size as f32, 0.0]);
            let rim = x == 0 || y == 0 || x == size || y == size;
            let a = if rim {
                0.0
            } else {
                0.4 + 0.2 * x as f32 / size as f32
            };
            colors.push(standard_color(a));
        }
    }
    let mut indices = Vec::new();
    for y in 0..size {
        for x in 0..size {
            let i = (y * n + x) as u32;
            let n = n as u32;
            indices.extend([i, i + 1, i + n + 1, i, i + n + 1, i + n]);
        }
    }
    // The seam: copies of the middle column for the triangles right of it.
    let column = size / 2;
    let mut copy_of = std::collections::HashMap::new();
    for y in 0..n {
        let original = y * n + column;
        copy_of.insert(original as u32, positions.len() as u32);
        positions.push(positions[original]);
        colors.push(colors[original]);
    }
    for tri in indices.chunks_exact_mut(3) {
        if tri.iter().all(|&v| v as usize % n >= column) {
            for v in tri.iter_mut() {
                if let Some(&c) = copy_of.get(v) {
                    *v = c;
                }
            }
        }
    }
    NewMesh {
        name: "grid".into(),
        normals: Some(vec![[0.0, 0.0, 1.0]; positions.len()]),
        positions,
        color: Some(NewColor::F32(colors)),
        indices,
        ..NewMesh::default()
    }
}

/// The copies made along the seam of [`grid`]: the last `size + 1` vertices.
pub fn seam_copies(mesh: &NewMesh, size: usize) -> std::ops::Range<usize> {
    mesh.positions.len() - (size + 1)..mesh.positions.len()
}

/// The RGBA values of a float mesh.
pub fn colors_mut(mesh: &mut NewMesh) -> &mut Vec<[f32; 4]> {
    match &mut mesh.color {
        Some(NewColor::F32(v)) => v,
        _ => panic!("grid meshes have float VEC4 colours"),
    }
}

/// Writes `meshes` as one asset at `dir/name`.
pub fn write(dir: &Path, name: &str, meshes: Vec<NewMesh>) -> PathBuf {
    let path = dir.join(name);
    let asset = NewAsset {
        generator: "celkit tests".into(),
        meshes,
        materials: Vec::new(),
    };
    write_new_asset(&asset, &path).expect("write test asset");
    path
}

/// Runs `celkit lint PATH --format json` on one file and returns its exit
/// code and its one report (the output must be an array of one report).
pub fn lint_json(path: &Path, extra: &[&str]) -> (Option<i32>, serde_json::Value) {
    let mut args = vec!["lint", path.to_str().unwrap(), "--format", "json"];
    args.extend_from_slice(extra);
    let out = celkit(&args);
    (out.status.code(), super::report::only_report(&out))
}

/// The `(code, pointer)` pairs of one validator-shaped report at warning level or worse.
pub fn problems(report: &serde_json::Value) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = report["issues"]["messages"]
        .as_array()
        .expect("messages")
        .iter()
        .filter(|m| m["severity"].as_u64().unwrap() <= 1)
        .map(|m| {
            (
                m["code"].as_str().unwrap().to_string(),
                m["pointer"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    out.sort();
    out
}

/// Every code in one report, any severity, sorted.
pub fn codes(report: &serde_json::Value) -> Vec<String> {
    let mut out: Vec<String> = report["issues"]["messages"]
        .as_array()
        .expect("messages")
        .iter()
        .map(|m| m["code"].as_str().unwrap().to_string())
        .collect();
    out.sort();
    out
}
