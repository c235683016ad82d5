//! The models of the render area, made in code: the bundled sample
//! character as it is, subdivided (every triangle cut into nine, edges in
//! thirds, attributes interpolated, vertices on shared edges shared) to
//! about 100k triangles, and with its maps resized to 2048² or its base
//! colour to 8192² RGBA8 (the memory rows). Each is a `.gltf` folder with
//! its textures beside it, so the llvmpipe peer reads the same files.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use cel_scene::{write_new_asset, NewAsset, NewColor, NewMaterial, NewMesh, NewTexture, Scene};

/// The bundled sample character.
pub const SAMPLE: &str = "samples/character.gltf";

/// The sample's textures, as its glTF names them.
const MAPS: [&str; 3] = ["base", "ilm", "sss"];

/// A corner of a subdivided triangle: the source vertices it mixes and
/// their weights in thirds, sorted by vertex, so both triangles of an edge
/// name its points alike.
type GridKey = Vec<(u32, u32)>;

/// Mixes `values` at the key's vertices (in key order, so equal keys give
/// equal bits).
fn mix<const N: usize>(values: &[[f32; N]], key: &GridKey) -> [f32; N] {
    let mut out = [0.0; N];
    for &(v, thirds) in key {
        for (o, x) in out.iter_mut().zip(values[v as usize]) {
            *o += x * thirds as f32 / 3.0;
        }
    }
    out
}

fn normalized(n: [f32; 3]) -> [f32; 3] {
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 {
        n.map(|c| c / len)
    } else {
        n
    }
}

/// One primitive of the sample, every triangle cut into nine.
fn subdivide(p: &cel_scene::Primitive, name: String) -> NewMesh {
    let mut index: HashMap<GridKey, u32> = HashMap::new();
    let mut keys: Vec<GridKey> = Vec::new();
    let mut indices = Vec::new();
    for tri in p.triangles() {
        // Grid point (i, j) of the triangle: weights (3 − i − j, i, j) thirds.
        let mut point = |i: u32, j: u32| -> u32 {
            let mut key: GridKey = [(tri[0], 3 - i - j), (tri[1], i), (tri[2], j)]
                .into_iter()
                .filter(|&(_, w)| w > 0)
                .collect();
            key.sort_unstable();
            let next = keys.len() as u32;
            *index.entry(key.clone()).or_insert_with(|| {
                keys.push(key);
                next
            })
        };
        for j in 0..3 {
            for i in 0..3 - j {
                let (a, b, c) = (point(i, j), point(i + 1, j), point(i, j + 1));
                indices.extend([a, b, c]);
                if i + j < 2 {
                    indices.extend([b, point(i + 1, j + 1), c]);
                }
            }
        }
    }
    let attribute = |values: &Option<Vec<[f32; 3]>>| {
        values
            .as_ref()
            .map(|v| keys.iter().map(|k| normalized(mix(v, k))).collect())
    };
    NewMesh {
        name,
        material: p.material,
        positions: keys.iter().map(|k| mix(&p.positions, k)).collect(),
        normals: attribute(&p.normals),
        texcoords: p
            .texcoords
            .iter()
            .map(|set| keys.iter().map(|k| mix(set, k)).collect())
            .collect(),
        color: p
            .color0()
            .map(|c| NewColor::F32(keys.iter().map(|k| mix(&c.values, k)).collect())),
        outline_normals: attribute(&p.outline_normals),
        indices,
    }
}

/// The sample's materials, reading the maps from `textures/`.
fn materials(scene: &Scene) -> Vec<NewMaterial> {
    let map = |name: &str| {
        Some(NewTexture {
            uri: format!("textures/{name}.png"),
            texcoord: 0,
            nearest: false,
        })
    };
    scene
        .materials
        .iter()
        .map(|m| NewMaterial {
            name: m.name.clone().unwrap_or_default(),
            base_color_factor: m.base_color_factor,
            base_color: map("base"),
            ilm: map("ilm"),
            sss: map("sss"),
            lines: None,
            outline_color: m.outline_color,
            double_sided: m.double_sided,
        })
        .collect()
}

/// Writes the sample's maps into `dir/textures`, each resized to `side`²
/// where `resize` names it (bilinear; RGBA8), else as they are.
fn write_maps(dir: &Path, resize: &[(&str, u32)]) -> Result<()> {
    let textures = dir.join("textures");
    std::fs::create_dir_all(&textures)?;
    for name in MAPS {
        let from = Path::new("samples/textures").join(format!("{name}.png"));
        let to = textures.join(format!("{name}.png"));
        match resize.iter().find(|(n, _)| *n == name) {
            Some(&(_, side)) => {
                let image = image::open(&from).with_context(|| from.display().to_string())?;
                image
                    .resize_exact(side, side, image::imageops::FilterType::Triangle)
                    .into_rgba8()
                    .save(&to)
                    .with_context(|| to.display().to_string())?;
            }
            None => {
                std::fs::copy(&from, &to).with_context(|| from.display().to_string())?;
            }
        }
    }
    Ok(())
}

/// The sample subdivided to about 100k triangles, written once under
/// `out` (its folder is reused when it exists); returns the `.gltf` path.
pub fn subdivided_sample(out: &Path) -> Result<PathBuf> {
    let dir = out.join("character_100k");
    let path = dir.join("character_100k.gltf");
    if path.exists() {
        return Ok(path);
    }
    let scene = Scene::load(Path::new(SAMPLE)).with_context(|| SAMPLE.to_string())?;
    let meshes = scene
        .primitives()
        .map(|p| subdivide(p, format!("mesh{}_{}", p.mesh, p.index)))
        .collect();
    let asset = NewAsset {
        generator: "cel-bench render".into(),
        meshes,
        materials: materials(&scene),
    };
    write_maps(&dir, &[])?;
    write_new_asset(&asset, &path)?;
    Ok(path)
}

/// The sample with the maps of `resize` at their sizes, written once under
/// `out/name`; returns the `.gltf` path.
pub fn resized_sample(out: &Path, name: &str, resize: &[(&str, u32)]) -> Result<PathBuf> {
    let dir = out.join(name);
    let path = dir.join("character.gltf");
    if path.exists() {
        return Ok(path);
    }
    write_maps(&dir, resize)?;
    for file in ["character.gltf", "character.bin"] {
        std::fs::copy(Path::new("samples").join(file), dir.join(file))?;
    }
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subdivision_cuts_each_triangle_into_nine_and_shares_edge_points() {
        let mut p = cel_scene::Primitive::from_positions(vec![
            [0.0, 0.0, 0.0],
            [3.0, 0.0, 0.0],
            [0.0, 3.0, 0.0],
            [3.0, 3.0, 0.0],
        ]);
        p.indices = Some(vec![0, 1, 2, 2, 1, 3]);
        p.texcoords = vec![vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]];
        let mesh = subdivide(&p, "quad".into());
        assert_eq!(mesh.indices.len(), 2 * 9 * 3);
        // A 4×4 grid of points: the shared diagonal's four points once.
        assert_eq!(mesh.positions.len(), 16);
        assert!(mesh.positions.contains(&[1.0, 1.0, 0.0]));
        assert_eq!(mesh.texcoords[0].len(), 16);
    }
}
