//! `celkit info` on the real models and on generated assets: counts, formats,
//! materials and their celkit textures, batches with an unreadable file.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Output;

use crate::support::celkit;
use cel_scene::{write_new_asset, NewAsset, NewColor, NewMaterial, NewMesh, NewTexture};
use cel_testassets::assets_or_skip;
use serde_json::Value;

/// Triangle counts per model file, from `../shared/assets/README.md`
/// (section "A. Models", the validator's counts).
const README_TRIANGLES: &[(&str, usize)] = &[
    (
        "AnimatedMorphSphere/glTF-Binary/AnimatedMorphSphere.glb",
        960,
    ),
    (
        "AssetGenerator_Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_00.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_01.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_02.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_03.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_04.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_05.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_00.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_01.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_02.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_03.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_04.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_05.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_06.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_07.gltf",
        2,
    ),
    (
        "AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_08.gltf",
        2,
    ),
    ("Box/glTF-Binary/Box.glb", 12),
    ("Box/glTF-Embedded/Box.gltf", 12),
    ("Box/glTF/Box.gltf", 12),
    ("BoxVertexColors/glTF-Binary/BoxVertexColors.glb", 12),
    ("BoxVertexColors/glTF/BoxVertexColors.gltf", 12),
    ("CesiumMan/glTF-Binary/CesiumMan.glb", 4_672),
    ("Cube/glTF/Cube.gltf", 12),
    ("Fox/glTF-Binary/Fox.glb", 576),
    ("Kenney_PlatformerCharacter/models/character.glb", 550),
    ("MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf", 16),
    ("MultiUVTest/glTF-Binary/MultiUVTest.glb", 12),
    ("NegativeScaleTest/glTF-Binary/NegativeScaleTest.glb", 3_884),
    ("RiggedFigure/glTF-Binary/RiggedFigure.glb", 256),
    ("RiggedSimple/glTF-Binary/RiggedSimple.glb", 188),
    ("SimpleSkin/glTF-Embedded/SimpleSkin.gltf", 8),
    ("Suzanne/glTF/Suzanne.gltf", 3_936),
    (
        "TextureCoordinateTest/glTF-Binary/TextureCoordinateTest.glb",
        10,
    ),
    ("ThreeVRM_MToonCube/cube.gltf", 12),
    ("Trimesh_CubeVertexColor/cubevc.glb", 48),
    ("Trimesh_Monkey_FlatShaded/monkey.glb", 968),
    ("TwoSidedPlane/glTF/TwoSidedPlane.gltf", 2),
    (
        "VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb",
        58_724,
    ),
    ("VertexColorTest/glTF-Binary/VertexColorTest.glb", 36),
    ("VertexColorTest/glTF/VertexColorTest.gltf", 36),
];

fn json_of(out: &Output) -> Value {
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not JSON ({e}): {}",
            String::from_utf8_lossy(&out.stdout)
        )
    })
}

/// `celkit info PATHS --format json`, asserting the exit code; returns the JSON and stderr.
fn info_json(paths: &[&Path], code: i32) -> (Value, String) {
    let mut args: Vec<&std::ffi::OsStr> = vec!["info".as_ref()];
    args.extend(paths.iter().map(|p| p.as_os_str()));
    args.extend::<[&std::ffi::OsStr; 2]>(["--format".as_ref(), "json".as_ref()]);
    let out = celkit(&args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(code), "{stderr}");
    (json_of(&out), stderr)
}

#[test]
fn every_model_loads_and_info_reports_the_readme_triangle_count() {
    let dir = assets_or_skip!("every_model_loads_and_info_reports_the_readme_triangle_count");
    let models = dir.join("models");
    let (doc, _) = info_json(&[&models], 0);
    let got: BTreeMap<String, u64> = doc["assets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| {
            let path = Path::new(a["path"].as_str().unwrap());
            let rel = path
                .strip_prefix(&models)
                .unwrap()
                .to_string_lossy()
                .into_owned();
            (
                rel,
                a["triangles"].as_u64().unwrap_or_else(|| panic!("{a}")),
            )
        })
        .collect();
    for (file, triangles) in README_TRIANGLES {
        assert_eq!(got.get(*file), Some(&(*triangles as u64)), "{file}");
    }
    assert_eq!(
        got.len(),
        README_TRIANGLES.len(),
        "a model file the table does not list: {got:?}"
    );
}

#[test]
fn human_output_lists_attribute_formats_and_extensions() {
    let dir = assets_or_skip!("human_output_lists_attribute_formats_and_extensions");
    let colour = dir
        .join("models/AssetGenerator_Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_04.gltf");
    let avatar = dir.join("models/VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb");
    let out = celkit(&[
        "info".as_ref(),
        colour.as_os_str(),
        avatar.as_os_str(),
        "--jobs".as_ref(),
        "2".as_ref(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("COLOR_0          VEC4 UNSIGNED_BYTE normalized"),
        "{text}"
    );
    assert!(
        text.contains("POSITION         VEC3 SHORT normalized"),
        "{text}"
    );
    assert!(text.contains(
        "extensions required: EXT_texture_webp, KHR_mesh_quantization, EXT_meshopt_compression"
    ));
    assert!(text.contains("58724 triangles"), "{text}");
    // Input order is kept whatever the thread count.
    assert!(text.find("Mesh_PrimitiveVertexColor_04").unwrap() < text.find("Hispanic").unwrap());
}

fn textured_asset(dir: &Path, with_extras: bool) -> std::path::PathBuf {
    let tex = |uri: &str| NewTexture {
        uri: uri.into(),
        texcoord: 0,
        nearest: false,
    };
    let asset = NewAsset {
        generator: "test".into(),
        meshes: vec![NewMesh {
            name: "tri".into(),
            positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            texcoords: vec![vec![[0.0; 2]; 3]],
            color: Some(NewColor::U16(vec![[65535, 0, 0, 65535]; 3])),
            indices: vec![0, 1, 2],
            material: Some(0),
            ..Default::default()
        }],
        materials: vec![NewMaterial {
            name: "skin".into(),
            base_color_factor: [1.0; 4],
            base_color: Some(tex("body.png")),
            ilm: with_extras.then(|| tex("body_ilm_packed.png")),
            sss: with_extras.then(|| tex("body_sss_tint.png")),
            ..Default::default()
        }],
    };
    let path = dir.join(if with_extras {
        "extras.gltf"
    } else {
        "sidecar.glb"
    });
    write_new_asset(&asset, &path).unwrap();
    path
}

#[test]
fn materials_show_ilm_and_sss_from_extras_or_sidecar_files() {
    let tmp = tempfile::tempdir().unwrap();
    let extras = textured_asset(tmp.path(), true);
    let sidecar = textured_asset(tmp.path(), false);
    std::fs::write(tmp.path().join("body_ilm.png"), b"not read by info").unwrap();
    let (doc, _) = info_json(&[&extras, &sidecar], 0);
    let m = &doc["assets"][0]["materials"][0];
    assert_eq!(m["ilmTexture"]["image"], "body_ilm_packed.png");
    assert_eq!(m["ilmTexture"]["from"], "extras");
    assert_eq!(m["sssTexture"]["image"], "body_sss_tint.png");
    assert_eq!(m["baseColorTexture"]["image"], "body.png");
    let attrs = &doc["assets"][0]["meshes"][0]["primitives"][0]["attributes"];
    assert!(attrs
        .as_array()
        .unwrap()
        .iter()
        .any(|a| a["format"] == "VEC4 UNSIGNED_SHORT normalized"));
    let s = &doc["assets"][1];
    assert_eq!(s["container"], "glb");
    assert_eq!(s["materials"][0]["ilmTexture"]["from"], "sidecar");
    assert_eq!(s["materials"][0]["ilmTexture"]["image"], "body_ilm.png");
    assert!(s["materials"][0]["sssTexture"].is_null());
    assert!(s["notes"][0].as_str().unwrap().contains("sidecar"), "{s}");
}

#[test]
fn an_unreadable_file_exits_2_and_the_rest_of_the_batch_is_described() {
    let tmp = tempfile::tempdir().unwrap();
    let good = textured_asset(tmp.path(), true);
    let bad = tmp.path().join("broken.glb");
    std::fs::write(&bad, b"glTF\x02\0\0\0\x10\0\0\0\0\0\0\0").unwrap();
    let (doc, stderr) = info_json(&[tmp.path()], 2);
    let assets = doc["assets"].as_array().unwrap();
    assert_eq!(assets.len(), 2);
    assert!(
        assets[0]["error"]
            .as_str()
            .unwrap()
            .contains("broken.glb: GLB byte"),
        "{}",
        assets[0]
    );
    assert_eq!(assets[1]["path"], good.display().to_string());
    assert_eq!(assets[1]["triangles"], 1);
    assert!(
        stderr.contains("1 unreadable")
            && stderr.contains("failed: ")
            && stderr.contains("broken.glb"),
        "{stderr}"
    );
}

#[test]
fn the_bundled_sample_names_its_ilm_and_sss_textures_in_extras() {
    let sample = Path::new(env!("CARGO_MANIFEST_DIR")).join("samples/character.gltf");
    let (doc, _) = info_json(&[&sample], 0);
    let asset = &doc["assets"][0];
    assert!(asset["triangles"].as_u64().unwrap() > 1000, "{asset}");
    let materials = asset["materials"].as_array().unwrap();
    assert!(!materials.is_empty());
    for m in materials {
        assert_eq!(m["ilmTexture"]["from"], "extras", "{m}");
        assert_eq!(m["ilmTexture"]["image"], "ilm.png", "{m}");
        assert_eq!(m["sssTexture"]["image"], "sss.png", "{m}");
    }
}

#[test]
fn a_stored_light_is_shown_with_where_it_was_read() {
    let tmp = tempfile::tempdir().unwrap();
    let lit = textured_asset(tmp.path(), true);
    let light = serde_json::json!({ "direction": [0.0, 1.0, 0.5], "color": [1.0, 0.9, 0.8] });
    crate::support::store_light(&lit, "/nodes/0", light);
    let (doc, _) = info_json(&[&lit], 0);
    let l = &doc["assets"][0]["light"];
    assert_eq!(l["pointer"], "/nodes/0/extras/celkit/light");
    assert_eq!(l["direction"], serde_json::json!([0.0, 1.0, 0.5]));
    assert_eq!(l["color"], serde_json::json!([1.0, 0.9, 0.8]));
    let out = celkit(&["info".as_ref(), lit.as_os_str()]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("light: direction [0.0,1.0,0.5], colour [1.0,0.9,0.8] (/nodes/0/extras/celkit/light; render uses it without --light)"),
        "{text}"
    );
    // Without one, the JSON says null and the text says nothing.
    let plain = textured_asset(tmp.path(), false);
    let (doc, _) = info_json(&[&plain], 0);
    assert!(doc["assets"][0]["light"].is_null());
}
