//! The asset root in the library: what a load may read, typed errors for
//! what it may not, and the list of files a load reads, the same whether
//! the scene is loaded or only its document is looked at.

use std::path::Path;

use cel_scene::{write_new_asset, AssetRoot, LoadOptions, NewAsset, NewMesh, Scene, SceneError};
use serde_json::{json, Value};

fn triangle(path: &Path) {
    let mesh = NewMesh {
        positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        indices: vec![0, 1, 2],
        ..Default::default()
    };
    let asset = NewAsset {
        meshes: vec![mesh],
        ..Default::default()
    };
    write_new_asset(&asset, path).unwrap();
}

fn edit(path: &Path, change: impl FnOnce(&mut Value)) {
    let mut doc: Value = serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap();
    change(&mut doc);
    std::fs::write(path, serde_json::to_vec(&doc).unwrap()).unwrap();
}

fn root(dir: &Path) -> LoadOptions {
    LoadOptions {
        root: Some(AssetRoot::new(dir).unwrap()),
        ..LoadOptions::default()
    }
}

#[test]
fn a_uri_outside_the_root_is_a_typed_error_naming_uri_and_root() {
    let dir = tempfile::tempdir().unwrap();
    let models = dir.path().join("models");
    std::fs::create_dir(&models).unwrap();
    let path = models.join("m.gltf");
    triangle(&path);
    std::fs::rename(models.join("m.bin"), dir.path().join("m.bin")).unwrap();
    edit(&path, |d| d["buffers"][0]["uri"] = json!("..%2Fm.bin"));
    match Scene::load_with(&path, &root(&models)) {
        Err(SceneError::OutsideRoot {
            pointer, uri, root, ..
        }) => {
            assert_eq!(pointer, "/buffers/0/uri");
            assert_eq!(uri, "..%2Fm.bin");
            assert_eq!(root, std::fs::canonicalize(&models).unwrap());
        }
        other => panic!("expected OutsideRoot, got {other:?}"),
    }
    assert!(Scene::load_with(&path, &root(dir.path())).is_ok());
    assert!(Scene::referenced_files(&path, &root(&models)).is_err());
}

#[test]
fn referenced_files_are_the_files_a_load_reads() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.gltf");
    triangle(&path);
    let png = {
        let mut bytes = Vec::new();
        image::RgbaImage::new(2, 2)
            .write_to(
                &mut std::io::Cursor::new(&mut bytes),
                image::ImageFormat::Png,
            )
            .unwrap();
        bytes
    };
    for name in ["base.png", "base_ilm.png"] {
        std::fs::write(dir.path().join(name), &png).unwrap();
    }
    edit(&path, |d| {
        d["images"] = json!([{ "uri": "base.png" }, { "uri": "data:image/png;base64,AAAA" }]);
        d["textures"] = json!([{ "source": 0 }]);
        d["materials"] =
            json!([{ "pbrMetallicRoughness": { "baseColorTexture": { "index": 0 } } }]);
    });
    let options = root(dir.path());
    let scene = Scene::load_with(&path, &options).unwrap();
    let listed = Scene::referenced_files(&path, &options).unwrap();
    assert_eq!(listed, scene.files());
    let real = std::fs::canonicalize(dir.path()).unwrap();
    let names: Vec<_> = listed
        .iter()
        .map(|p| {
            p.strip_prefix(&real)
                .unwrap()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    assert_eq!(names, ["m.gltf", "m.bin", "base.png", "base_ilm.png"]);
    // The sidecar decodes through the scene.
    let Some(cel_scene::CelTexture::Sidecar(sidecar)) = &scene.materials[0].ilm_texture else {
        panic!("the sidecar is found");
    };
    assert_eq!(scene.decode_sidecar(sidecar).unwrap().width(), 2);
}
