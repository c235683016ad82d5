//! The bundled samples: regenerating them gives the committed bytes, they
//! stay small, their glTF files hold the attribute formats the other stages
//! rely on, and the README's seeded-mistake table points at real accessors.

use std::collections::BTreeMap;
use std::path::Path;

use crate::support::{mistake_table, samples_dir};
use serde_json::Value;

/// Every file under `dir`, by path relative to it.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let rel = path
                    .strip_prefix(dir)
                    .unwrap()
                    .to_string_lossy()
                    .replace('\\', "/");
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    out
}

#[test]
fn regenerating_gives_the_committed_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    cel_samplegen::generate(tmp.path()).unwrap();
    let fresh = files(tmp.path());
    let committed = files(&samples_dir());
    let hint = "regenerate with `cargo run -p cel-samplegen -- samples` and commit";
    assert_eq!(
        fresh.keys().collect::<Vec<_>>(),
        committed.keys().collect::<Vec<_>>(),
        "file list differs; {hint}"
    );
    for (name, bytes) in &fresh {
        assert!(&committed[name] == bytes, "{name} differs; {hint}");
    }
}

#[test]
fn generating_twice_gives_the_same_bytes() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    cel_samplegen::generate(a.path()).unwrap();
    cel_samplegen::generate(b.path()).unwrap();
    assert_eq!(files(a.path()), files(b.path()));
}

#[test]
fn samples_total_under_two_megabytes() {
    let total: usize = files(&samples_dir()).values().map(Vec::len).sum();
    assert!(total < 2 * 1024 * 1024, "samples are {total} bytes");
    assert!(
        total > 100 * 1024,
        "samples are suspiciously small: {total} bytes"
    );
}

fn document(name: &str) -> (Value, Vec<u8>) {
    let dir = samples_dir();
    let doc: Value = serde_json::from_slice(&std::fs::read(dir.join(name)).unwrap()).unwrap();
    let bin = std::fs::read(dir.join(doc["buffers"][0]["uri"].as_str().unwrap())).unwrap();
    (doc, bin)
}

/// (componentType, normalized, type) of an attribute, or `None` when absent.
fn format(doc: &Value, mesh: usize, attribute: &str) -> Option<(u64, bool, String)> {
    let index = doc["meshes"][mesh]["primitives"][0]["attributes"][attribute].as_u64()?;
    let a = &doc["accessors"][index as usize];
    Some((
        a["componentType"].as_u64().unwrap(),
        a["normalized"].as_bool().unwrap_or(false),
        a["type"].as_str().unwrap().to_string(),
    ))
}

const FLOAT: u64 = 5126;
const UBYTE: u64 = 5121;

#[test]
fn clean_sample_has_vec4_colours_normals_uvs_and_outline_normals_on_hard_edged_meshes() {
    let (doc, _) = document("character.gltf");
    let meshes = doc["meshes"].as_array().unwrap();
    assert_eq!(meshes.len(), 10);
    for (m, mesh) in meshes.iter().enumerate() {
        let name = mesh["name"].as_str().unwrap();
        let color = format(&doc, m, "COLOR_0").unwrap_or_else(|| panic!("{name}: no COLOR_0"));
        let expected = if name == "head" {
            (FLOAT, false, "VEC4".to_string())
        } else {
            (UBYTE, true, "VEC4".to_string())
        };
        assert_eq!(color, expected, "{name}");
        assert_eq!(
            format(&doc, m, "NORMAL"),
            Some((FLOAT, false, "VEC3".into())),
            "{name}"
        );
        assert_eq!(
            format(&doc, m, "TEXCOORD_0"),
            Some((FLOAT, false, "VEC2".into())),
            "{name}"
        );
        let hard = matches!(name, "torso" | "arm_left" | "arm_right");
        assert_eq!(format(&doc, m, "_OUTLINE_NORMAL").is_some(), hard, "{name}");
    }
}

#[test]
fn mistakes_sample_changes_formats_only_where_the_readme_says() {
    let (doc, _) = document("character_mistakes.gltf");
    assert_eq!(
        format(&doc, 7, "COLOR_0"),
        Some((FLOAT, false, "VEC3".into()))
    );
    assert_eq!(format(&doc, 8, "COLOR_0"), None);
    assert_eq!(format(&doc, 5, "_OUTLINE_NORMAL"), None);
    assert!(format(&doc, 4, "_OUTLINE_NORMAL").is_some());
    assert!(format(&doc, 6, "_OUTLINE_NORMAL").is_some());
    let (clean, _) = document("character.gltf");
    for m in 0..7 {
        assert_eq!(
            format(&doc, m, "COLOR_0"),
            format(&clean, m, "COLOR_0"),
            "mesh {m}"
        );
    }
}

#[test]
fn accessors_fit_their_buffer_and_materials_name_existing_textures() {
    for name in ["character.gltf", "character_mistakes.gltf"] {
        let (doc, bin) = document(name);
        assert_eq!(
            doc["buffers"][0]["byteLength"].as_u64().unwrap() as usize,
            bin.len()
        );
        for view in doc["bufferViews"].as_array().unwrap() {
            let end = view["byteOffset"].as_u64().unwrap() + view["byteLength"].as_u64().unwrap();
            assert!(end as usize <= bin.len(), "{name}: {view}");
        }
        let textures = doc["textures"].as_array().unwrap();
        for material in doc["materials"].as_array().unwrap() {
            let cel = &material["extras"]["celkit"];
            for info in [
                &material["pbrMetallicRoughness"]["baseColorTexture"],
                &cel["ilmTexture"],
                &cel["sssTexture"],
            ] {
                let texture = &textures[info["index"].as_u64().unwrap() as usize];
                let image = &doc["images"][texture["source"].as_u64().unwrap() as usize];
                let uri = image["uri"].as_str().unwrap();
                assert!(samples_dir().join(uri).is_file(), "{name}: {uri}");
            }
        }
    }
}

#[test]
fn readme_mistake_table_points_at_distinct_existing_places() {
    let rows = mistake_table();
    assert!(rows.len() >= 7, "{rows:?}");
    let (doc, _) = document("character_mistakes.gltf");
    let mut places = std::collections::BTreeSet::new();
    let mut meshes = std::collections::BTreeSet::new();
    for [code, command, pointer, what] in &rows {
        assert!(
            code.chars().all(|c| c.is_ascii_uppercase() || c == '_'),
            "{code}"
        );
        assert!(
            ["lint", "lines check"].contains(&command.as_str()),
            "{command}"
        );
        assert!(!what.is_empty());
        assert!(
            places.insert((command.clone(), pointer.clone())),
            "{pointer} twice"
        );
        meshes.insert(pointer.split('/').nth(2).unwrap().parse::<usize>().unwrap());
        if code == "COLOR_MISSING" {
            let (attributes, name) = pointer.rsplit_once('/').unwrap();
            assert!(
                doc.pointer(attributes).is_some_and(Value::is_object),
                "{pointer}"
            );
            assert!(doc.pointer(pointer).is_none(), "{pointer} is present");
            assert_eq!(name, "COLOR_0");
        } else {
            let accessor = doc.pointer(pointer).and_then(Value::as_u64);
            assert!(accessor.is_some(), "{code}: {pointer} is not an accessor");
        }
    }
    for code in [
        "COLOR_NO_ALPHA",
        "COLOR_SRGB_SUSPECT",
        "CONTROL_SEAM",
        "THICKNESS_JUMP",
        "OUTLINE_BURIED",
        "HULL_CRACK",
        "OUTLINE_OPEN_BORDER",
        "COLOR_UNPAINTED",
        "TEXTURE_BLEED",
        "LINE_STOPS_AT_SEAM",
    ] {
        assert!(rows.iter().any(|r| r[0] == code), "{code} not seeded");
    }
    // Every mesh carries a mistake.
    assert_eq!(meshes.len(), doc["meshes"].as_array().unwrap().len());
}

#[test]
fn samples_load_with_the_expected_attribute_formats() {
    use cel_scene::{CelTexture, ComponentType, Dimensions, Scene};
    let dir = samples_dir();
    let clean = Scene::load(&dir.join("character.gltf")).unwrap();
    let bad = Scene::load(&dir.join("character_mistakes.gltf")).unwrap();
    assert_eq!(clean.meshes.len(), 10);
    for (scene, vec3_mesh, missing_mesh) in [(&clean, None, None), (&bad, Some(7), Some(8))] {
        for mesh in &scene.meshes {
            let prim = &mesh.primitives[0];
            let name = mesh.name.as_deref().unwrap_or("?");
            assert!(
                prim.normals.is_some() && prim.texcoord(0).is_some(),
                "{name}"
            );
            if Some(mesh.index) == missing_mesh {
                assert!(prim.color0().is_none(), "{name}");
                continue;
            }
            let color = prim
                .color0()
                .unwrap_or_else(|| panic!("{name}: no COLOR_0"));
            assert_eq!(color.values.len(), prim.vertex_count(), "{name}");
            let expected = if Some(mesh.index) == vec3_mesh {
                (ComponentType::F32, false, Dimensions::Vec3)
            } else if name == "head" {
                (ComponentType::F32, false, Dimensions::Vec4)
            } else {
                (ComponentType::U8, true, Dimensions::Vec4)
            };
            let f = color.format;
            assert_eq!(
                (f.component, f.normalized, f.dimensions),
                expected,
                "{name}"
            );
        }
    }
    let g: Vec<f32> = clean.meshes[4].primitives[0]
        .color0()
        .unwrap()
        .values
        .iter()
        .map(|c| c[1])
        .collect();
    assert!(g.iter().all(|&v| (v - 128.0 / 255.0).abs() < 1e-6));
    for scene in [&clean, &bad] {
        assert_eq!(scene.materials.len(), 3);
        for m in &scene.materials {
            assert!(m.base_color_texture.is_some());
            assert!(matches!(m.ilm_texture, Some(CelTexture::Extras(_))));
            assert!(matches!(m.sss_texture, Some(CelTexture::Extras(_))));
        }
    }
    let hard: Vec<bool> = clean
        .meshes
        .iter()
        .map(|m| m.primitives[0].outline_normals.is_some())
        .collect();
    assert_eq!(
        hard,
        [false, false, false, false, true, true, true, false, false, false]
    );
    assert!(bad.meshes[5].primitives[0].outline_normals.is_none());
}
