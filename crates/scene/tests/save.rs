//! `Scene::save` round trips: the document stays equal (as parsed JSON)
//! apart from the edited attributes and what carries their bytes; the output
//! loads, its relative URIs resolve from its own folder, the bytes are
//! deterministic, and no input file is written over.

use std::path::Path;

use cel_scene::{
    write_new_asset, AssetRoot, AttributeData, AttributeEdit, LoadOptions, NewAsset, NewMesh,
    Primitive, Scene,
};
use cel_testassets::assets_or_skip;
use serde_json::Value;

fn read_document(path: &Path) -> Value {
    let bytes = std::fs::read(path).unwrap();
    if bytes.starts_with(b"glTF") {
        let len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        serde_json::from_slice(&bytes[20..20 + len]).unwrap()
    } else {
        serde_json::from_slice(&bytes).unwrap()
    }
}

/// `doc` without what a save may change: accessors and views past the
/// original counts, buffer sizes and URIs, image URIs, the edited attributes.
fn without_changes(doc: &Value, original: &Value, edits: &[AttributeEdit]) -> Value {
    let mut d = doc.clone();
    for key in ["accessors", "bufferViews"] {
        let n = original[key].as_array().map_or(0, Vec::len);
        if let Some(list) = d[key].as_array_mut() {
            list.truncate(n);
        }
    }
    let n = original["buffers"].as_array().map_or(0, Vec::len);
    if let Some(list) = d["buffers"].as_array_mut() {
        list.truncate(n);
        for b in list {
            b.as_object_mut().unwrap().remove("byteLength");
            b.as_object_mut().unwrap().remove("uri");
        }
    }
    for img in d["images"].as_array_mut().into_iter().flatten() {
        img.as_object_mut().unwrap().remove("uri");
    }
    for e in edits {
        let attrs = d["meshes"][e.mesh]["primitives"][e.primitive]["attributes"]
            .as_object_mut()
            .unwrap();
        if original["meshes"][e.mesh]["primitives"][e.primitive]["attributes"]
            .get(&e.name)
            .is_none()
        {
            attrs.remove(&e.name);
        } else {
            attrs.insert(
                e.name.clone(),
                original["meshes"][e.mesh]["primitives"][e.primitive]["attributes"][&e.name]
                    .clone(),
            );
        }
    }
    d
}

fn strip_uris(doc: &Value) -> Value {
    without_changes(doc, doc, &[])
}

/// The first JSON pointer where `a` and `b` differ, for a readable failure.
fn first_difference(a: &Value, b: &Value, at: &str) -> Option<String> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys: std::collections::BTreeSet<_> = x.keys().chain(y.keys()).collect();
            keys.into_iter().find_map(|k| match (x.get(k), y.get(k)) {
                (Some(p), Some(q)) => first_difference(p, q, &format!("{at}/{k}")),
                _ => Some(format!("{at}/{k} present on one side only")),
            })
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (p, q))| first_difference(p, q, &format!("{at}/{i}"))),
        _ => (a != b).then(|| format!("{at}: {a} != {b}")),
    }
}

fn assert_same_document(saved: &Value, original: &Value, edits: &[AttributeEdit]) {
    let left = without_changes(saved, original, edits);
    let right = strip_uris(original);
    if let Some(diff) = first_difference(&left, &right, "") {
        panic!("documents differ at {diff}");
    }
}

fn outline_edit(scene: &Scene, mesh: usize) -> AttributeEdit {
    let prim = &scene.meshes[mesh].primitives[0];
    AttributeEdit {
        mesh,
        primitive: 0,
        name: "_OUTLINE_NORMAL".into(),
        data: AttributeData::F32x3(prim.positions.iter().map(|p| [p[0], -p[1], 0.5]).collect()),
    }
}

#[test]
fn gltf_saved_elsewhere_keeps_the_document_and_resolves_its_uris() {
    let dir = assets_or_skip!("gltf_saved_elsewhere_keeps_the_document_and_resolves_its_uris");
    let input = dir.join("models/Cube/glTF/Cube.gltf");
    let scene = Scene::load(&input).unwrap();
    let colour = AttributeEdit {
        mesh: 0,
        primitive: 0,
        name: "COLOR_0".into(),
        data: AttributeData::U8x4Norm(vec![[255, 0, 128, 255]; first(&scene).vertex_count()]),
    };
    let edits = [outline_edit(&scene, 0), colour];
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("nested/cube_baked.gltf");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    scene.save(&edits, &out).unwrap();

    let saved = read_document(&out);
    assert_same_document(&saved, &scene.document, &edits);
    let bin = content_named_bin(&tmp.path().join("nested"), "cube_baked");
    assert_eq!(saved["buffers"][1]["uri"], bin);
    // The output refers back into the asset folder: a root holding both.
    let both = LoadOptions {
        root: Some(AssetRoot::new(Path::new("/")).unwrap()),
        ..LoadOptions::default()
    };
    let baked = Scene::load_with(&out, &both).unwrap_or_else(|e| panic!("{e}"));
    let (a, b) = (&first(&scene), &first(&baked));
    assert_eq!(a.positions, b.positions);
    assert_eq!(a.indices, b.indices);
    assert_eq!(
        b.outline_normals.as_ref().unwrap()[3],
        [a.positions[3][0], -a.positions[3][1], 0.5]
    );
    assert_eq!(
        b.color0().unwrap().values[0],
        [1.0, 0.0, 128.0 / 255.0, 1.0]
    );
    // The images still resolve, from the output's folder.
    for i in 0..baked.images.len() {
        assert_eq!(baked.image_bytes(i).unwrap(), scene.image_bytes(i).unwrap());
    }
}

#[test]
fn glb_with_meshopt_round_trips_to_glb_deterministically() {
    let dir = assets_or_skip!("glb_with_meshopt_round_trips_to_glb_deterministically");
    let input = dir.join("models/VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb");
    let scene = Scene::load(&input).unwrap();
    let edits = [outline_edit(&scene, 0)];
    let tmp = tempfile::tempdir().unwrap();
    let (one, two) = (tmp.path().join("one.glb"), tmp.path().join("two.glb"));
    scene.save(&edits, &one).unwrap();
    scene.save(&edits, &two).unwrap();
    assert_eq!(
        std::fs::read(&one).unwrap(),
        std::fs::read(&two).unwrap(),
        "same input, same bytes"
    );
    let saved = read_document(&one);
    assert_same_document(&saved, &scene.document, &edits);
    let baked = Scene::load(&one).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(baked.triangle_count(), scene.triangle_count());
    assert_eq!(
        first(&baked).outline_normals.as_ref().unwrap().len(),
        first(&scene).vertex_count()
    );
    assert_eq!(baked.extensions_required, scene.extensions_required);
    assert!(
        baked.decode_texture(0).is_ok(),
        "images in the BIN chunk kept"
    );
}

/// The one `<stem>.<16 hex digits>.bin` in `dir`.
fn content_named_bin(dir: &Path, stem: &str) -> String {
    let names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| {
            let hash = n
                .strip_prefix(&format!("{stem}."))
                .and_then(|r| r.strip_suffix(".bin"));
            hash.is_some_and(|h| h.len() == 16 && h.chars().all(|c| c.is_ascii_hexdigit()))
        })
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    names[0].clone()
}

/// Primitive 0 of mesh 0.
fn first(scene: &Scene) -> &Primitive {
    &scene.meshes[0].primitives[0]
}

fn small_asset(path: &Path) {
    let mesh = NewMesh {
        name: "tri".into(),
        positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        indices: vec![0, 1, 2],
        ..Default::default()
    };
    write_new_asset(
        &NewAsset {
            generator: "test".into(),
            meshes: vec![mesh],
            ..Default::default()
        },
        path,
    )
    .unwrap();
}

#[test]
fn saving_over_the_input_never_overwrites_its_buffer_file() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("a.gltf");
    small_asset(&path);
    let original_bin = std::fs::read(tmp.path().join("a.bin")).unwrap();
    let scene = Scene::load(&path).unwrap();
    let edits = [AttributeEdit {
        mesh: 0,
        primitive: 0,
        name: "TEXCOORD_0".into(),
        data: AttributeData::F32x2(vec![[0.25, 0.75]; 3]),
    }];
    scene.save(&edits, &path).unwrap();
    assert_eq!(
        std::fs::read(tmp.path().join("a.bin")).unwrap(),
        original_bin
    );
    let bin = content_named_bin(tmp.path(), "a");
    assert_eq!(read_document(&path)["buffers"][1]["uri"], bin);
    let again = Scene::load(&path).unwrap();
    assert_eq!(first(&again).texcoord(0).unwrap(), &[[0.25, 0.75]; 3]);
    assert_eq!(first(&again).positions, first(&scene).positions);
}

#[test]
fn glb_saved_as_gltf_carries_the_bin_chunk_into_a_file() {
    let tmp = tempfile::tempdir().unwrap();
    let glb = tmp.path().join("t.glb");
    small_asset(&glb);
    let scene = Scene::load(&glb).unwrap();
    let out = tmp.path().join("t.gltf");
    scene.save(&[], &out).unwrap();
    let back = Scene::load(&out).unwrap();
    assert!(!back.binary);
    assert_eq!(first(&back).positions, first(&scene).positions);
    // And a .gltf saved as .glb puts the new bytes in a BIN chunk.
    let edits = [AttributeEdit {
        mesh: 0,
        primitive: 0,
        name: "COLOR_0".into(),
        data: AttributeData::U16x4Norm(vec![[0, 65535, 0, 65535]; 3]),
    }];
    let glb2 = tmp.path().join("t2.glb");
    back.save(&edits, &glb2).unwrap();
    let again = Scene::load(&glb2).unwrap();
    assert_eq!(
        first(&again).color0().unwrap().values[1],
        [0.0, 1.0, 0.0, 1.0]
    );
    assert_eq!(first(&again).positions, first(&scene).positions);
}

#[test]
fn an_edit_with_the_wrong_length_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("a.glb");
    small_asset(&path);
    let scene = Scene::load(&path).unwrap();
    let edits = [AttributeEdit {
        mesh: 0,
        primitive: 0,
        name: "COLOR_0".into(),
        data: AttributeData::F32x4(vec![[1.0; 4]; 2]),
    }];
    let out = tmp.path().join("b.glb");
    let e = scene.save(&edits, &out).unwrap_err().to_string();
    assert!(
        e.contains("/meshes/0/primitives/0/attributes/COLOR_0")
            && e.contains("2 values for 3 vertices"),
        "{e}"
    );
    assert!(!out.exists(), "nothing half-written");
}

#[test]
fn a_glb_changed_after_loading_is_not_saved_from_stale_offsets() {
    let tmp = tempfile::tempdir().unwrap();
    let glb = tmp.path().join("t.glb");
    small_asset(&glb);
    let scene = Scene::load(&glb).unwrap();
    // The BIN chunk is not kept in memory; the writer reads it again.
    assert!(scene.buffers[0].is_empty());
    assert_eq!(scene.buffer(0).unwrap().len() as u64, scene.buffer_len(0));
    let mut bytes = std::fs::read(&glb).unwrap();
    let last = bytes.len() - 1;
    bytes[last] ^= 0xFF;
    std::fs::write(&glb, &bytes).unwrap();
    let out = tmp.path().join("out.glb");
    let e = scene.save(&[], &out).unwrap_err().to_string();
    assert!(
        e.contains("t.glb: the file changed after it was loaded"),
        "{e}"
    );
    assert!(!out.exists());
}

#[test]
fn the_new_bin_is_written_first_and_removed_when_the_document_cannot_be() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("a.gltf");
    small_asset(&path);
    let scene = Scene::load(&path).unwrap();
    let edits = [AttributeEdit {
        mesh: 0,
        primitive: 0,
        name: "TEXCOORD_0".into(),
        data: AttributeData::F32x2(vec![[0.5, 0.5]; 3]),
    }];
    let out = tmp.path().join("b.gltf");
    let plan = scene.save_plan(&edits, &out).unwrap();
    let paths: Vec<&Path> = plan.paths().collect();
    assert_eq!(paths.len(), 2);
    assert!(paths[0].to_string_lossy().ends_with(".bin"), "{paths:?}");
    assert_eq!(paths[1], out);
    // A folder where the document goes: the save fails and leaves no .bin.
    std::fs::create_dir(&out).unwrap();
    let before: Vec<_> = std::fs::read_dir(tmp.path()).unwrap().collect();
    assert!(scene.save(&edits, &out).is_err());
    let after: Vec<_> = std::fs::read_dir(tmp.path()).unwrap().collect();
    assert_eq!(before.len(), after.len(), "no stray .bin or temporary file");
}
