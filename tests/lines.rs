//! `celkit lines` driven as a user would: texture, strip and check on files
//! made in each test's own temporary folder.

use std::path::{Path, PathBuf};

use crate::support::lines::{
    asset_with_ilm, line_texels, strip_mesh, texture, write_ilm, write_model,
};
use crate::support::report::{json_reports, only_report, only_report_in, uris};
use crate::support::{celkit, s as path, stderr};
use cel_scene::{NewMaterial, Scene};
use serde_json::Value;

const SPEC: &str = r#"{ "size": [256, 256], "paper": 1.0, "ink": 0.0,
  "segments": [ { "from": [16, 64], "to": [240, 64], "width": 2 },
                { "from": [80, 8],  "to": [80, 120], "width": 3, "ink": 0.25 } ],
  "rects":    [ { "min": [32, 140], "max": [96, 200], "width": 2 } ] }"#;

const CURVES: &str = r#"{ "texture_size": [256, 256], "tolerance": { "pixels": 0.5 }, "texture": "lines.png",
  "curves": [ { "name": "brow", "row": 64, "thickness": 2, "columns": [16, 240],
                "bezier": [[0,0],[0.3,0.2],[0.7,0.2],[1,0]], "width": 0.02 } ],
  "patches": [ { "name": "bulge", "rect": { "min": [32,140], "max": [96,200], "width": 2 },
                 "ellipse": { "center": [0,-0.5], "radii": [0.4,0.25] }, "width": 0.02 } ] }"#;

/// Runs `celkit lines SUB INPUT -o OUTPUT` and expects success.
fn make(sub: &str, input: &Path, output: &Path) {
    let o = celkit(&["lines", sub, path(input), "-o", path(output)]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Writes the spec and curves, runs `texture` and `strip`, returns the folder.
fn textured_strips() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("lines.json"), SPEC).unwrap();
    std::fs::write(dir.path().join("curves.json"), CURVES).unwrap();
    make(
        "texture",
        &dir.path().join("lines.json"),
        &dir.path().join("lines.png"),
    );
    let gltf = dir.path().join("strips.gltf");
    make("strip", &dir.path().join("curves.json"), &gltf);
    (dir, gltf)
}

#[test]
fn texture_is_exact_greyscale_paper_or_ink() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("spec.json"), SPEC).unwrap();
    let png = dir.path().join("out.png");
    let o = celkit(&[
        "lines",
        "texture",
        path(&dir.path().join("spec.json")),
        "-o",
        path(&png),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let image = image::open(&png).unwrap();
    assert_eq!(image.color(), image::ColorType::L8);
    let grey = image.to_luma8();
    let expected = |x: u32, y: u32| -> u8 {
        let rect = (32..96).contains(&x)
            && (140..200).contains(&y)
            && !((34..94).contains(&x) && (142..198).contains(&y));
        // Later items draw over earlier ones: the vertical segment crosses the horizontal one.
        if rect {
            0
        } else if (80..83).contains(&x) && (8..120).contains(&y) {
            64
        } else if (16..240).contains(&x) && (64..66).contains(&y) {
            0
        } else {
            255
        }
    };
    for (x, y, p) in grey.enumerate_pixels() {
        assert_eq!(p.0[0], expected(x, y), "texel ({x}, {y})");
    }
    // Same spec, same bytes.
    let again = dir.path().join("again.png");
    celkit(&[
        "lines",
        "texture",
        path(&dir.path().join("spec.json")),
        "-o",
        path(&again),
    ]);
    assert_eq!(std::fs::read(&png).unwrap(), std::fs::read(&again).unwrap());
}

#[test]
fn refused_specs_exit_2_with_the_reason_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    for (name, spec, words) in [
        (
            "diagonal",
            r#"{ "size": [64, 64], "segments": [ { "from": [0, 0], "to": [20, 10], "width": 1 } ] }"#,
            &["segments[0]", "diagonal", "UV layout"][..],
        ),
        (
            "outside",
            r#"{ "size": [64, 64], "segments": [ { "from": [0, 63], "to": [20, 63], "width": 2 } ] }"#,
            &["outside the 64×64 texture"],
        ),
        (
            "zero",
            r#"{ "size": [64, 64], "rects": [ { "min": [0, 0], "max": [20, 20], "width": 0 } ] }"#,
            &["rects[0].width", "at least 1"],
        ),
        (
            "broken",
            r#"{ "size": [64, 64], "segments": [ "#,
            &["broken.json"],
        ),
    ] {
        let spec_path = dir.path().join(format!("{name}.json"));
        std::fs::write(&spec_path, spec).unwrap();
        let out = dir.path().join(format!("{name}.png"));
        let o = celkit(&["lines", "texture", path(&spec_path), "-o", path(&out)]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        let e = stderr(&o);
        for w in words {
            assert!(e.contains(w), "{name}: `{w}` not in {e}");
        }
        assert!(!e.contains("panicked"), "{e}");
        assert!(!out.exists(), "{name}: output written");
    }
}

fn area2(p: &[[f32; 3]], t: &[u32; 3]) -> f32 {
    let (a, b, c) = (p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]);
    (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
}

#[test]
fn strip_output_is_structurally_valid_gltf_with_standard_colour() {
    let (_dir, gltf) = textured_strips();
    let scene = Scene::load(&gltf).expect("the strip file loads");
    assert_eq!(scene.meshes.len(), 2);
    let doc = &scene.document;
    for prim in scene.primitives() {
        let uv = prim.texcoord(0).expect("TEXCOORD_0");
        assert_eq!(uv.len(), prim.positions.len());
        let color = prim.color0().expect("COLOR_0");
        assert!(
            color.values.iter().all(|c| *c == [1.0, 0.5, 0.0, 0.5]),
            "standard ggxrd COLOR_0"
        );
        // POSITION bounds in the accessor match the data.
        let accessor = &doc["accessors"][prim
            .attributes
            .iter()
            .find(|a| a.name == "POSITION")
            .unwrap()
            .accessor];
        let (min, max) = prim.bounds().unwrap();
        for k in 0..3 {
            assert!((accessor["min"][k].as_f64().unwrap() as f32 - min[k]).abs() < 1e-6);
            assert!((accessor["max"][k].as_f64().unwrap() as f32 - max[k]).abs() < 1e-6);
        }
        // Flat curves face +Z: every triangle counter-clockwise, none degenerate.
        for t in prim.triangles() {
            assert!(
                area2(&prim.positions, &t) > 0.0,
                "{}: flipped or degenerate {t:?}",
                prim.pointer
            );
        }
    }
}

fn summary(curves: &str, dir: &Path) -> Value {
    let file = dir.join("c.json");
    std::fs::write(&file, curves).unwrap();
    let o = celkit(&[
        "lines",
        "strip",
        path(&file),
        "-o",
        path(&dir.join("s.glb")),
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn segment_count_falls_as_the_tolerance_grows() {
    let dir = tempfile::tempdir().unwrap();
    let mut last = u64::MAX;
    for px in ["0.1", "0.5", "2", "8"] {
        let s = summary(
            &CURVES.replace("\"pixels\": 0.5", &format!("\"pixels\": {px}")),
            dir.path(),
        );
        let n = s["meshes"][0]["segments"].as_u64().unwrap();
        assert!(n < last, "{px} px: {n} segments, not fewer than {last}");
        assert!(
            s["meshes"][0]["chordError"].as_f64().unwrap() <= s["toleranceWorld"].as_f64().unwrap()
        );
        last = n;
    }
}

#[test]
fn strips_carrying_their_texture_check_without_errors() {
    let (dir, gltf) = textured_strips();
    let overlay = dir.path().join("overlay.png");
    let o = celkit(&[
        "lines",
        "check",
        path(&gltf),
        "--format",
        "json",
        "--overlay",
        path(&overlay),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let report = only_report(&o);
    let messages = report["issues"]["messages"].as_array().unwrap();
    let codes: Vec<&str> = messages
        .iter()
        .map(|m| m["code"].as_str().unwrap())
        .collect();
    assert!(
        !codes.iter().any(|c| [
            "LINE_OBLIQUE_TOPOLOGY",
            "LINE_SEAM_CUT",
            "LINE_UV_FLIPPED",
            "LINE_UV_DEGENERATE"
        ]
        .contains(c)),
        "{codes:?}"
    );
    // One width finding per line on each mesh: the row on the strip, the box border on the patch.
    assert_eq!(
        codes.iter().filter(|c| **c == "LINE_WIDTH").count(),
        2,
        "{codes:?}"
    );
    assert!(image::open(&overlay).is_ok());
    // The stray vertical segment of the spec is on no mesh, and the texture has no diagonal.
    assert!(!codes.contains(&"LINE_DIAGONAL"));
}

#[test]
fn the_check_applies_the_line_textures_texture_transform() {
    let report = |file: &Path| -> (Option<i32>, Value) {
        let o = celkit(&["lines", "check", path(file), "--format", "json"]);
        let mut v = only_report(&o);
        v["uri"] = Value::Null;
        (o.status.code(), v)
    };
    let clean_dir = tempfile::tempdir().unwrap();
    let clean = asset_with_ilm(clean_dir.path(), strip_mesh(false), &line_texels());
    // The same strip 16 texels lower in UV, moved back by a texture transform.
    let mut moved_mesh = strip_mesh(false);
    for uv in &mut moved_mesh.texcoords[0] {
        uv[1] += 16.0 / 64.0;
    }
    let moved_dir = tempfile::tempdir().unwrap();
    let moved = asset_with_ilm(moved_dir.path(), moved_mesh, &line_texels());
    let (moved_code, moved_report) = report(&moved);
    let mut doc: Value = serde_json::from_str(&std::fs::read_to_string(&moved).unwrap()).unwrap();
    doc["materials"][0]["extras"]["celkit"]["ilmTexture"]["extensions"] =
        serde_json::json!({"KHR_texture_transform": {"offset": [0.0, -0.25]}});
    doc["extensionsUsed"] = serde_json::json!(["KHR_texture_transform"]);
    std::fs::write(&moved, serde_json::to_string(&doc).unwrap()).unwrap();
    let (clean_code, clean_report) = report(&clean);
    let (back_code, back_report) = report(&moved);
    assert_eq!(clean_code, Some(0));
    assert_eq!((back_code, &back_report), (clean_code, &clean_report));
    // Without the transform the moved strip misses the line.
    assert_ne!(moved_report, clean_report, "{moved_code:?}");
}

#[test]
fn folded_layout_fails_and_its_clean_twin_passes() {
    let dir = tempfile::tempdir().unwrap();
    let clean = asset_with_ilm(dir.path(), strip_mesh(false), &line_texels());
    let o = celkit(&["lines", "check", path(&clean), "--deny", "warnings"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        stderr(&o)
    );
    let folded_dir = tempfile::tempdir().unwrap();
    let folded = asset_with_ilm(folded_dir.path(), strip_mesh(true), &line_texels());
    for format in ["human", "json", "sarif"] {
        let o = celkit(&["lines", "check", path(&folded), "--format", format]);
        assert_eq!(o.status.code(), Some(1), "{format}: {}", stderr(&o));
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(out.contains("LINE_UV_FLIPPED"), "{format}: {out}");
        assert!(
            out.contains("/meshes/0/primitives/0/attributes/TEXCOORD_0"),
            "{format}: {out}"
        );
    }
    let o = celkit(&[
        "lines",
        "check",
        path(&folded),
        "--ignore",
        "LINE_UV_FLIPPED,LINE_OBLIQUE_TOPOLOGY,LINE_UV_DEGENERATE",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn diagonal_texels_in_the_material_texture_are_an_error_at_the_texture() {
    let dir = tempfile::tempdir().unwrap();
    let mut ink = line_texels();
    ink.extend((0..6).map(|i| (40 + i, 10 + i)));
    let file = asset_with_ilm(dir.path(), strip_mesh(false), &ink);
    let o = celkit(&["lines", "check", path(&file), "--format", "json"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let report = only_report(&o);
    let diag = report["issues"]["messages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["code"] == "LINE_DIAGONAL")
        .expect("diagonal finding");
    assert_eq!(diag["pointer"], "/textures/0");
}

#[test]
fn texture_flag_and_separate_profile_choose_the_mask() {
    let dir = tempfile::tempdir().unwrap();
    // The ilm's A has no line; a separate file's red channel does.
    let file = asset_with_ilm(dir.path(), strip_mesh(false), &[]);
    let mut lines = image::RgbImage::from_pixel(64, 64, image::Rgb([255, 255, 255]));
    for (x, y) in line_texels() {
        lines.put_pixel(x, y, image::Rgb([0, 255, 255]));
    }
    let lines_png = dir.path().join("mask.png");
    lines.save(&lines_png).unwrap();
    let widths = |args: &[&str]| -> usize {
        let mut all = vec!["lines", "check", path(&file), "--format", "json"];
        all.extend_from_slice(args);
        let o = celkit(&all);
        assert!(o.status.code() == Some(0), "{}", stderr(&o));
        let r = only_report(&o);
        r["issues"]["messages"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|m| m["code"] == "LINE_WIDTH")
            .count()
    };
    assert_eq!(widths(&[]), 0);
    assert_eq!(
        widths(&["--texture", path(&lines_png), "--channel", "r"]),
        1
    );
    assert_eq!(
        widths(&["--texture", path(&lines_png), "--channel", "g"]),
        0
    );
    // A profile that moves the mask to a separate texture the material does not have: exit 2.
    let mut profile: Value = serde_json::from_str(
        &std::fs::read_to_string("crates/profile/profiles/ggxrd.json").unwrap(),
    )
    .unwrap();
    profile["lines"] = serde_json::json!({ "texture": "separate", "channel": "r", "texcoord": 1 });
    let profile_path = dir.path().join("p.json");
    std::fs::write(&profile_path, profile.to_string()).unwrap();
    let o = celkit(&[
        "lines",
        "check",
        path(&file),
        "--profile",
        path(&profile_path),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("lineTexture"), "{}", stderr(&o));
}

#[test]
fn a_sidecar_ilm_next_to_the_base_colour_is_checked_and_named_on_stderr() {
    let dir = tempfile::tempdir().unwrap();
    write_ilm(&dir.path().join("body_ilm.png"), &line_texels());
    image::RgbImage::from_pixel(4, 4, image::Rgb([200, 150, 120]))
        .save(dir.path().join("body.png"))
        .unwrap();
    let material = NewMaterial {
        base_color: Some(texture("body.png")),
        ..Default::default()
    };
    let file = write_model(dir.path(), strip_mesh(false), material);
    let o = celkit(&["lines", "check", path(&file), "--format", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("using the sidecar line texture")
            && stderr(&o).contains("body_ilm.png"),
        "{}",
        stderr(&o)
    );
    let report = only_report(&o);
    assert_eq!(report["info"]["primitivesChecked"], 1);
    let textures = report["info"]["lineTextures"].as_array().unwrap();
    assert_eq!(textures.len(), 1);
    assert!(textures[0]["texture"]
        .as_str()
        .unwrap()
        .ends_with("body_ilm.png"));
    assert_eq!(textures[0]["lines"], 1);
}

#[test]
fn unreadable_input_exits_2_and_the_batch_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let good = asset_with_ilm(dir.path(), strip_mesh(false), &line_texels());
    let bad = dir.path().join("broken.gltf");
    std::fs::write(&bad, "{ not json").unwrap();
    let o = celkit(&["lines", "check", path(dir.path()), "--format", "json"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("broken.gltf") && !e.contains("panicked"), "{e}");
    let reports = json_reports(&o);
    assert_eq!(uris(&reports), [path(&bad), path(&good)]);
    assert_eq!(
        reports[0]["issues"]["messages"][0]["code"], "IO_ERROR",
        "{reports:?}"
    );
}

#[test]
fn demo_stage_generates_texture_strips_and_checks_the_layout() {
    let samples = tempfile::tempdir().unwrap();
    let s = samples.path();
    std::fs::write(s.join("lines.json"), SPEC).unwrap();
    std::fs::write(s.join("curves.json"), CURVES).unwrap();
    std::fs::create_dir_all(s.join("textures")).unwrap();
    make(
        "texture",
        &s.join("lines.json"),
        &s.join("textures/ilm_lines.png"),
    );
    let file = asset_with_ilm(s, strip_mesh(false), &line_texels());
    std::fs::rename(&file, s.join("character.gltf")).unwrap();
    std::fs::rename(s.join("model.bin"), s.join("character.bin")).unwrap();
    let text = std::fs::read_to_string(s.join("character.gltf"))
        .unwrap()
        .replace("model.bin", "character.bin");
    std::fs::write(s.join("character.gltf"), text).unwrap();
    let out = tempfile::tempdir().unwrap();
    let o = celkit(&[
        "lines",
        "demo-stage",
        "--samples",
        path(s),
        "--out",
        path(out.path()),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("matches"), "{}", stderr(&o));
    for name in [
        "ilm_lines.png",
        "strips.gltf",
        "strips.bin",
        "character.lines.json",
        "character.lines-overlay.png",
    ] {
        assert!(out.path().join(name).exists(), "{name} missing");
    }
    let report = only_report_in(&out.path().join("character.lines.json"));
    assert_eq!(report["issues"]["numErrors"], 0);
    // Missing samples: a clear message, exit 2.
    std::fs::remove_file(s.join("curves.json")).unwrap();
    let o = celkit(&[
        "lines",
        "demo-stage",
        "--samples",
        path(s),
        "--out",
        path(out.path()),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("curves.json"), "{}", stderr(&o));
}

#[test]
fn demo_stage_on_the_bundled_samples_matches_the_committed_texture_and_checks_clean() {
    let samples = Path::new(env!("CARGO_MANIFEST_DIR")).join("samples");
    let out = tempfile::tempdir().unwrap();
    let o = celkit(&[
        "lines",
        "demo-stage",
        "--samples",
        path(&samples),
        "--out",
        path(out.path()),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("matches"), "{}", stderr(&o));
    let report = only_report_in(&out.path().join("character.lines.json"));
    assert_eq!(report["issues"]["numErrors"], 0, "{report}");
    assert!(report["info"]["primitivesChecked"].as_u64().unwrap() > 0);
    assert!(out.path().join("character.lines-overlay.png").exists());
    // The bundled curves build, and the strips reload as glTF.
    let strips = Scene::load(&out.path().join("strips.gltf")).expect("demo strips load");
    assert!(!strips.meshes.is_empty());
}
