//! The bundled samples: the seeded-mistake copy gives exactly the mistakes
//! its README lists (code and pointer, warning level or worse) and no other,
//! to `celkit lint` and to `celkit lines check`; the clean sample passes both.

use std::path::{Path, PathBuf};

use crate::support::lint::{lint_json, problems};
use crate::support::mistake_table;

fn samples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("samples")
}

/// The (code, pointer) pairs of the seeded-mistake table for `command`, sorted.
fn seeded_mistakes(command: &str) -> Vec<(String, String)> {
    let mut rows: Vec<(String, String)> = mistake_table()
        .into_iter()
        .filter(|[_, c, _, _]| c == command)
        .map(|[code, _, pointer, _]| (code, pointer))
        .collect();
    rows.sort();
    rows
}

/// Runs `celkit lines check PATH --format json`: the exit code and its one report.
fn lines_check_json(path: &Path, extra: &[&str]) -> (Option<i32>, serde_json::Value) {
    let mut args = vec!["lines", "check", path.to_str().unwrap(), "--format", "json"];
    args.extend_from_slice(extra);
    let out = crate::support::celkit(&args);
    (out.status.code(), crate::support::report::only_report(&out))
}

#[test]
fn the_mistakes_sample_gives_exactly_its_seeded_mistakes() {
    let expected = seeded_mistakes("lint");
    assert!(expected.len() >= 5, "{expected:?}");
    let (code, report) = lint_json(&samples().join("character_mistakes.gltf"), &[]);
    assert_eq!(code, Some(1));
    assert_eq!(problems(&report), expected);
}

#[test]
fn the_clean_sample_lints_clean_even_denying_warnings() {
    let (code, report) = lint_json(&samples().join("character.gltf"), &["--deny", "warnings"]);
    assert_eq!(code, Some(0), "{report:#}");
    assert_eq!(problems(&report), Vec::<(String, String)>::new());
    // Every primitive of the document was linted.
    let gltf: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(samples().join("character.gltf")).unwrap())
            .unwrap();
    let primitives: usize = gltf["meshes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["primitives"].as_array().unwrap().len())
        .sum();
    assert_eq!(
        report["info"]["primitives"].as_array().unwrap().len(),
        primitives
    );
}

#[test]
fn the_mistakes_sample_gives_exactly_its_seeded_line_mistakes() {
    let expected = seeded_mistakes("lines check");
    assert_eq!(expected.len(), 1, "{expected:?}");
    let (code, report) = lines_check_json(&samples().join("character_mistakes.gltf"), &[]);
    assert_eq!(code, Some(0), "{report:#}");
    assert_eq!(problems(&report), expected);
}

#[test]
fn the_clean_samples_line_layout_checks_clean_even_denying_warnings() {
    let (code, report) =
        lines_check_json(&samples().join("character.gltf"), &["--deny", "warnings"]);
    assert_eq!(code, Some(0), "{report:#}");
    assert_eq!(problems(&report), Vec::<(String, String)>::new());
}

#[test]
fn the_open_border_is_the_left_cuffs_end_ring_and_nowhere_else() {
    let only = ["--only", "OUTLINE_OPEN_BORDER"];
    let (_, clean) = lint_json(&samples().join("character.gltf"), &only);
    assert_eq!(problems(&clean), Vec::<(String, String)>::new());
    let path = samples().join("character_mistakes.gltf");
    let (_, report) = lint_json(&path, &only);
    let messages = report["issues"]["messages"].as_array().unwrap();
    let pointers: Vec<&str> = messages
        .iter()
        .map(|m| m["pointer"].as_str().unwrap())
        .collect();
    assert_eq!(pointers, ["/meshes/5/primitives/0/attributes/COLOR_0"]);
    // The listed edges close one ring (each welded vertex on two of them)
    // in one plane across the arm: the end of the cuff, not a crack elsewhere.
    let scene = cel_scene::Scene::load(&path).unwrap();
    assert_eq!(scene.meshes[5].name.as_deref(), Some("arm_left"));
    let positions = &scene.meshes[5].primitives[0].positions;
    let edges = messages[0]["values"]["edges"].as_array().unwrap();
    assert!(edges.len() >= 8, "{edges:?}");
    let mut ends = std::collections::BTreeMap::new();
    let mut points = Vec::new();
    for e in edges {
        for v in e.as_array().unwrap() {
            let p = positions[v.as_u64().unwrap() as usize];
            *ends.entry(p.map(f32::to_bits)).or_insert(0) += 1;
            points.push(glam::Vec3::from(p));
        }
    }
    assert!(
        ends.values().all(|&n| n == 2),
        "not one closed ring: {ends:?}"
    );
    let centre = points.iter().sum::<glam::Vec3>() / points.len() as f32;
    let normal = (points[0] - centre)
        .cross(points[points.len() / 3] - centre)
        .normalize();
    let radius = (points[0] - centre).length();
    for p in &points {
        assert!(
            (*p - centre).dot(normal).abs() < 0.01 * radius,
            "{p} off the ring's plane"
        );
        assert!(
            ((*p - centre).length() / radius - 1.0).abs() < 0.1,
            "{p} off the ring"
        );
    }
}
