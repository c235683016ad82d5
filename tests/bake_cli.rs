//! `celkit bake`: the fix makes its finding go away and changes nothing
//! else; shading normals and other data stay; inputs are never overwritten
//! unless asked; the same input bakes to the same bytes.

use std::path::{Path, PathBuf};

use crate::support::lint::{celkit, colors_mut, grid, lint_json, problems, write};
use cel_scene::Scene;

fn mistakes() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("samples/character_mistakes.gltf")
}

/// A copy of the samples in `dir` (so a bake beside the mistakes sample
/// refers to its textures inside the asset root) and the copied sample.
fn mistakes_in(dir: &Path) -> PathBuf {
    crate::support::files::copy_samples(dir).join("character_mistakes.gltf")
}

fn without(list: &[(String, String)], code: &str) -> Vec<(String, String)> {
    list.iter().filter(|(c, _)| c != code).cloned().collect()
}

fn bake(args: &[&str]) -> std::process::Output {
    let mut all = vec!["bake"];
    all.extend_from_slice(args);
    celkit(&all)
}

/// Bakes `input` with `bake` into `out` and checks, by linting before and
/// after, that exactly the findings of `gone` disappeared and no other
/// (code, pointer) changed. Returns the bake's stderr and the new report.
fn bake_removes(
    bake_command: &str,
    input: &Path,
    out: &Path,
    gone: &str,
) -> (String, serde_json::Value) {
    let (_, before) = lint_json(input, &[]);
    let result = bake(&[
        bake_command,
        input.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&result.stderr).into_owned();
    assert!(result.status.success(), "{stderr}");
    let (_, after) = lint_json(out, &[]);
    let before = problems(&before);
    assert!(before.iter().any(|(c, _)| c == gone), "{before:?}");
    assert_eq!(problems(&after), without(&before, gone));
    (stderr, after)
}

#[test]
fn outline_normals_remove_hull_crack_and_nothing_else_changes() {
    let dir = tempfile::tempdir().unwrap();
    let input = mistakes_in(dir.path());
    let out = input.with_file_name("outlined.gltf");
    bake_removes("outline-normals", &input, &out, "HULL_CRACK");
    let original = Scene::load(&mistakes()).unwrap();
    let baked = Scene::load(&out).unwrap();
    for (a, b) in original.primitives().zip(baked.primitives()) {
        assert_eq!(
            a.normals, b.normals,
            "shading normals untouched at {}",
            a.pointer
        );
        assert_eq!(a.colors, b.colors, "colours untouched at {}", a.pointer);
        assert_eq!(a.positions, b.positions);
        let outline = b.outline_normals.as_ref().expect("_OUTLINE_NORMAL written");
        assert!(outline
            .iter()
            .all(|n| ((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() - 1.0).abs() < 1e-4));
    }
}

#[test]
fn fix_srgb_removes_the_suspect_finding_and_restores_the_standard_value() {
    let dir = tempfile::tempdir().unwrap();
    let input = mistakes_in(dir.path());
    let out = input.with_file_name("fixed.gltf");
    let (stderr, after) = bake_removes("fix-srgb", &input, &out, "COLOR_SRGB_SUSPECT");
    assert!(stderr.contains("COLOR_0 channels G"), "{stderr}");
    // The hair cap's G reads the standard 0.5 again (one 8-bit step of slack).
    let g = &after["info"]["primitives"][1]["color"]["channels"]["G"];
    assert!(g["atStandard"].as_f64().unwrap() > 0.9, "{g:#}");
}

#[test]
fn fix_srgb_converts_only_the_named_channels() {
    let dir = tempfile::tempdir().unwrap();
    let mut mesh = grid(4);
    for c in colors_mut(&mut mesh) {
        *c = [0.214, 0.214, 0.214, 0.214];
    }
    let input = write(dir.path(), "in.glb", vec![mesh]);
    let out = dir.path().join("out.glb");
    let result = bake(&[
        "fix-srgb",
        input.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--channels",
        "r,A",
    ]);
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let scene = Scene::load(&out).unwrap();
    let values = &scene.primitives().next().unwrap().colors[0].values;
    for v in values {
        assert!(
            (v[0] - 0.5).abs() < 2e-3 && (v[3] - 0.5).abs() < 2e-3,
            "{v:?}"
        );
        assert_eq!((v[1], v[2]), (0.214, 0.214));
    }
    let result = bake(&[
        "fix-srgb",
        input.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--channels",
        "Q",
    ]);
    assert_eq!(result.status.code(), Some(2));
}

#[test]
fn bakes_refuse_to_overwrite_the_input_unless_asked_and_are_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "in.gltf", vec![grid(4)]);
    let before = std::fs::read(&input).unwrap();
    let result = bake(&[
        "outline-normals",
        input.to_str().unwrap(),
        "-o",
        input.to_str().unwrap(),
    ]);
    assert_eq!(result.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&result.stderr).contains("--overwrite"));
    let result = bake(&["outline-normals", input.to_str().unwrap()]);
    assert_eq!(result.status.code(), Some(2));
    assert_eq!(std::fs::read(&input).unwrap(), before);

    let (a, b) = (dir.path().join("a.glb"), dir.path().join("b.glb"));
    for out in [&a, &b] {
        assert!(bake(&[
            "outline-normals",
            input.to_str().unwrap(),
            "-o",
            out.to_str().unwrap()
        ])
        .status
        .success());
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());

    let result = bake(&["outline-normals", input.to_str().unwrap(), "--overwrite"]);
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    assert!(Scene::load(&input)
        .unwrap()
        .primitives()
        .next()
        .unwrap()
        .outline_normals
        .is_some());
}

#[test]
fn an_unreadable_input_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("broken.gltf");
    std::fs::write(&input, "{ nope").unwrap();
    let out = dir.path().join("out.gltf");
    let result = bake(&[
        "outline-normals",
        input.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(result.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&result.stderr).contains("broken.gltf"));
    assert!(!out.exists());
}

#[test]
fn flat_shaded_monkey_stops_cracking_after_the_bake() {
    let assets = cel_testassets::assets_or_skip!("flat_shaded_monkey_bake");
    let dir = tempfile::tempdir().unwrap();
    let input = assets.join("models/Trimesh_Monkey_FlatShaded/monkey.glb");
    bake_removes(
        "outline-normals",
        &input,
        &dir.path().join("monkey.glb"),
        "HULL_CRACK",
    );
}
