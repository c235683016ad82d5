//! `celkit lint` on real third-party files (../shared/assets): the findings a
//! technical artist would expect, and no panic on the malformed corpus.

use std::path::{Path, PathBuf};

use crate::support::lint::{celkit, codes, lint_json};
use crate::support::report::json_reports;

fn model(assets: &Path, rel: &str) -> PathBuf {
    assets.join("models").join(rel)
}

#[test]
fn asset_generator_vec3_colours_give_color_no_alpha_and_vec4_do_not() {
    let assets = cel_testassets::assets_or_skip!("asset_generator_vec3_colours");
    let dir = model(&assets, "AssetGenerator_Mesh_PrimitiveVertexColor");
    let mut vec3 = 0;
    let mut vec4 = 0;
    for i in 0..6 {
        let path = dir.join(format!("Mesh_PrimitiveVertexColor_0{i}.gltf"));
        let (code, report) = lint_json(&path, &[]);
        let format = report["info"]["primitives"][0]["color"]["format"]
            .as_str()
            .unwrap()
            .to_string();
        let has = codes(&report).contains(&"COLOR_NO_ALPHA".to_string());
        assert_eq!(has, format.starts_with("VEC3"), "{path:?}: {format}");
        if has {
            vec3 += 1;
            assert_eq!(code, Some(1));
        } else {
            vec4 += 1;
        }
    }
    assert_eq!((vec3, vec4), (3, 3));
}

#[test]
fn flat_shaded_monkey_gives_hull_crack_on_its_normals() {
    let assets = cel_testassets::assets_or_skip!("flat_shaded_monkey");
    let (_, report) = lint_json(&model(&assets, "Trimesh_Monkey_FlatShaded/monkey.glb"), &[]);
    let crack = report["issues"]["messages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["code"] == "HULL_CRACK")
        .expect("HULL_CRACK");
    assert_eq!(crack["pointer"], "/meshes/0/primitives/0/attributes/NORMAL");
    assert!(
        crack["values"]["corners"].as_u64().unwrap() > 100,
        "{crack:#}"
    );
    // The smooth Suzanne does not crack.
    let (_, smooth) = lint_json(&model(&assets, "Suzanne/glTF/Suzanne.gltf"), &[]);
    assert!(!codes(&smooth).contains(&"HULL_CRACK".to_string()));
}

#[test]
fn models_without_colours_give_color_missing_per_primitive() {
    let assets = cel_testassets::assets_or_skip!("models_without_colours");
    for rel in [
        "Box/glTF-Binary/Box.glb",
        "CesiumMan/glTF-Binary/CesiumMan.glb",
        "Fox/glTF-Binary/Fox.glb",
        "Suzanne/glTF/Suzanne.gltf",
    ] {
        let (code, report) = lint_json(&model(&assets, rel), &[]);
        assert_eq!(code, Some(1), "{rel}");
        let prims = report["info"]["primitives"].as_array().unwrap();
        let uncoloured = prims.iter().filter(|p| p.get("color").is_none()).count();
        let missing = codes(&report)
            .iter()
            .filter(|c| *c == "COLOR_MISSING")
            .count();
        assert!(uncoloured > 0, "{rel}");
        assert_eq!(missing, uncoloured, "{rel}");
    }
}

#[test]
fn colors_non_clamped_gives_color_range() {
    let assets = cel_testassets::assets_or_skip!("colors_non_clamped");
    let path =
        assets.join("invalid/glTF-Validator/test/base/data/mesh_data/colors_non_clamped.gltf");
    let (code, report) = lint_json(&path, &[]);
    assert_eq!(code, Some(1));
    let range = report["issues"]["messages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["code"] == "COLOR_RANGE")
        .expect("COLOR_RANGE");
    assert_eq!(range["values"]["channels"]["R"]["min"], -0.5);
    assert_eq!(range["values"]["channels"]["R"]["max"], 1.5);
}

#[test]
fn every_model_lints_without_a_panic_and_reads() {
    let assets = cel_testassets::assets_or_skip!("every_model_lints");
    let out = celkit(&[
        "lint",
        assets.join("models").to_str().unwrap(),
        "--format",
        "json",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(stderr.contains("0 unreadable"), "{stderr}");
    let reports = json_reports(&out);
    assert!(reports.len() >= 30);
    // The vertex-colour test models carry colours as colour, not data: the
    // lint says so, at least by the missing alpha of VEC3 files.
    let vc = reports
        .iter()
        .find(|r| r["uri"].as_str().unwrap().ends_with("BoxVertexColors.glb"))
        .unwrap();
    assert!(codes(vc).contains(&"COLOR_NO_ALPHA".to_string()));
}

#[test]
fn malformed_files_exit_2_with_one_message_and_never_panic() {
    let assets = cel_testassets::assets_or_skip!("malformed_corpus");
    let mut files: Vec<PathBuf> = Vec::new();
    for dir in [
        "invalid/glTF-SDK/GLTFSDK.Test/Resources/glb",
        "invalid/glTF-Validator/test/base/data/glb",
        "invalid/glTF-Validator/test/base/data/json",
    ] {
        for entry in std::fs::read_dir(assets.join(dir)).unwrap() {
            let path = entry.unwrap().path();
            if matches!(
                path.extension().and_then(|e| e.to_str()),
                Some("glb" | "gltf")
            ) {
                files.push(path);
            }
        }
    }
    files.sort();
    let mut unreadable = 0;
    for path in &files {
        let out = celkit(&["lint", path.to_str().unwrap()]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{path:?}: {stderr}");
        match out.status.code() {
            Some(2) => {
                unreadable += 1;
                let name = path.file_name().unwrap().to_str().unwrap();
                assert!(stderr.contains(name), "{path:?}: {stderr}");
                assert_eq!(stderr.lines().count(), 1, "{stderr}");
            }
            // A few of the validator's GLB cases only break rules the loader tolerates.
            Some(0 | 1) => {}
            other => panic!("{path:?}: exit {other:?}"),
        }
    }
    assert!(unreadable >= 20, "{unreadable} of {}", files.len());
}
