//! Shared by the line-check tests: a strip of quads over two ink rows of a
//! small ilm, written as a model whose material names the ilm.

use std::path::{Path, PathBuf};

use super::standard_color;
use cel_scene::{NewAsset, NewColor, NewMaterial, NewMesh, NewTexture};

/// Writes a 64² RGBA ilm whose A carries `ink` texels to `path`.
pub fn write_ilm(path: &Path, ink: &[(u32, u32)]) {
    let mut ilm = image::RgbaImage::from_pixel(64, 64, image::Rgba([128, 128, 128, 255]));
    for &(x, y) in ink {
        ilm.get_pixel_mut(x, y).0[3] = 0;
    }
    ilm.save(path).unwrap();
}

/// A texture reference to `uri` on `TEXCOORD_0`.
pub fn texture(uri: &str) -> NewTexture {
    NewTexture {
        uri: uri.into(),
        texcoord: 0,
        nearest: false,
    }
}

/// Writes `dir/model.gltf`: `mesh` with `material`.
pub fn write_model(dir: &Path, mesh: NewMesh, material: NewMaterial) -> PathBuf {
    write_meshes(dir, vec![mesh], material)
}

/// Writes `dir/model.gltf`: every mesh of `meshes` with `material`.
pub fn write_meshes(dir: &Path, meshes: Vec<NewMesh>, material: NewMaterial) -> PathBuf {
    let asset = NewAsset {
        generator: "test".into(),
        meshes: meshes
            .into_iter()
            .map(|mesh| NewMesh {
                material: Some(0),
                ..mesh
            })
            .collect(),
        materials: vec![NewMaterial {
            name: "skin".into(),
            base_color_factor: [1.0; 4],
            ..material
        }],
    };
    let file = dir.join("model.gltf");
    cel_scene::write_new_asset(&asset, &file).unwrap();
    file
}

/// A one-mesh asset with an RGBA ilm whose A carries `ink` texels, written into `dir`.
pub fn asset_with_ilm(dir: &Path, mesh: NewMesh, ink: &[(u32, u32)]) -> PathBuf {
    write_ilm(&dir.join("ilm.png"), ink);
    let material = NewMaterial {
        ilm: Some(texture("ilm.png")),
        ..Default::default()
    };
    write_model(dir, mesh, material)
}

/// A strip of quads over texel rows 29..33, columns 4..60, of a 64² texture.
pub fn strip_mesh(fold: bool) -> NewMesh {
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for i in 0..=8 {
        let f = i as f32 / 8.0;
        let mut u = (4.0 + 56.0 * f) / 64.0;
        if fold && i == 4 {
            u -= 10.0 / 64.0;
        }
        positions.push([f, 0.02, 0.0]);
        positions.push([f, -0.02, 0.0]);
        uvs.push([u, 29.0 / 64.0]);
        uvs.push([u, 33.0 / 64.0]);
    }
    let mut indices = Vec::new();
    for i in 0..8u32 {
        let (l0, r0, l1, r1) = (2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3);
        indices.extend([r0, r1, l0, l0, r1, l1]);
    }
    NewMesh {
        name: "strip".into(),
        color: Some(NewColor::F32(vec![standard_color(0.5); positions.len()])),
        positions,
        texcoords: vec![uvs],
        indices,
        ..Default::default()
    }
}

/// Two rows of ink along the strip of [`strip_mesh`].
pub fn line_texels() -> Vec<(u32, u32)> {
    (8..56).flat_map(|x| [(x, 30), (x, 31)]).collect()
}
