//! `--format sarif` of every checker conforms to the OASIS SARIF 2.1.0
//! schema (`schemas/sarif-schema-2.1.0.json`, formats checked): file names
//! with spaces and non-ASCII letters, relative and absolute, become proper
//! URI references; unreadable inputs are tool execution notifications; each
//! rule carries its help and a link to its documentation.

use std::path::Path;

use serde_json::Value;

use crate::support::files::celkit_in;
use crate::support::schema::schema_errors;
use crate::support::texture::rgba8;
use crate::support::{code, copy_mistakes_sample, samples_dir, stderr};

const SCHEMA: &str = "sarif-schema-2.1.0.json";

fn sarif_of(dir: &Path, args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.extend_from_slice(&["--format", "sarif"]);
    let out = celkit_in(dir, &all);
    assert_ne!(code(&out), 0, "{args:?}: findings or an unreadable file");
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: {e}: {}", stderr(&out)))
}

fn assert_valid(log: &Value) {
    let errors = schema_errors(SCHEMA, log);
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}

/// The artifact URIs of every result and notification, deduplicated in order.
fn artifact_uris(log: &Value) -> Vec<String> {
    let run = &log["runs"][0];
    let locations = run["results"]
        .as_array()
        .unwrap()
        .iter()
        .chain(
            run["invocations"][0]["toolExecutionNotifications"]
                .as_array()
                .unwrap(),
        )
        .map(|r| {
            r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
                .as_str()
                .unwrap()
                .to_string()
        });
    let mut uris: Vec<String> = Vec::new();
    for uri in locations {
        if !uris.contains(&uri) {
            uris.push(uri);
        }
    }
    uris
}

#[test]
fn lint_sarif_with_awkward_file_names_conforms_to_the_schema() {
    let dir = tempfile::tempdir().unwrap();
    copy_mistakes_sample(dir.path(), "hero model #1.gltf");
    copy_mistakes_sample(dir.path(), "キャラ 100%.gltf");
    let absolute = dir.path().join("hero model #1.gltf");
    let log = sarif_of(
        dir.path(),
        &[
            "lint",
            "キャラ 100%.gltf",
            absolute.to_str().unwrap(),
            "gone.gltf",
        ],
    );
    assert_valid(&log);
    let absolute_uri = format!(
        "file://{}/hero%20model%20%231.gltf",
        dir.path().to_str().unwrap()
    );
    assert_eq!(
        artifact_uris(&log),
        [
            "%E3%82%AD%E3%83%A3%E3%83%A9%20100%25.gltf".to_string(),
            absolute_uri,
            "gone.gltf".to_string(),
        ]
    );
    let run = &log["runs"][0];
    let invocation = &run["invocations"][0];
    assert_eq!(invocation["executionSuccessful"], false);
    let notes = invocation["toolExecutionNotifications"].as_array().unwrap();
    assert_eq!(notes.len(), 1);
    assert_eq!(notes[0]["descriptor"]["id"], "IO_ERROR");
    assert!(notes[0]["message"]["text"]
        .as_str()
        .unwrap()
        .starts_with("gone.gltf: "));
    let driver = &run["tool"]["driver"];
    assert!(driver["informationUri"]
        .as_str()
        .unwrap()
        .starts_with("https://"));
    let rules = driver["rules"].as_array().unwrap();
    assert_eq!(rules.len(), cel_lint::RULES.len());
    for (rule, info) in rules.iter().zip(cel_lint::RULES) {
        assert_eq!(rule["helpUri"], info.help_uri());
        assert_eq!(rule["help"]["text"], info.explanation);
        assert!(rule["help"]["markdown"]
            .as_str()
            .unwrap()
            .contains(info.summary));
    }
}

#[test]
fn a_clean_run_is_a_successful_invocation_without_notifications() {
    let log = sarif_of(
        &samples_dir(),
        &["lint", "character_mistakes.gltf", "character.gltf"],
    );
    assert_valid(&log);
    let invocation = &log["runs"][0]["invocations"][0];
    assert_eq!(invocation["executionSuccessful"], true);
    assert_eq!(
        invocation["toolExecutionNotifications"],
        serde_json::json!([])
    );
}

#[test]
fn texcheck_and_lines_check_sarif_conform_to_the_schema() {
    let dir = tempfile::tempdir().unwrap();
    // A line that touches only at a corner: a texture finding.
    rgba8(&dir.path().join("ilm à b.png"), 16, 16, |x, y| {
        let ink = (x == 4 && y == 4) || (x == 5 && y == 5);
        [128, 128, 128, if ink { 0 } else { 255 }]
    });
    let log = sarif_of(dir.path(), &["texcheck", "ilm à b.png", "gone.png"]);
    assert_valid(&log);
    assert_eq!(artifact_uris(&log), ["ilm%20%C3%A0%20b.png", "gone.png"]);
    let samples = samples_dir();
    let log = sarif_of(&samples, &["lines", "check", "character.gltf", "gone.glb"]);
    assert_valid(&log);
    assert_eq!(artifact_uris(&log), ["character.gltf", "gone.glb"]);
}

#[test]
fn the_schema_check_rejects_a_bare_path_as_an_artifact_uri() {
    // The check that the tests above rely on: with formats checked, a path
    // with a space is not a URI reference, and a missing invocation field
    // is caught.
    let mut log = sarif_of(&samples_dir(), &["lint", "character_mistakes.gltf"]);
    assert_valid(&log);
    log["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] =
        Value::from("hero model.gltf");
    let errors = schema_errors(SCHEMA, &log);
    assert!(
        errors.iter().any(|e| e.contains("uri-reference")),
        "{errors:?}"
    );
    log["runs"][0]["invocations"][0]
        .as_object_mut()
        .unwrap()
        .remove("executionSuccessful");
    assert!(schema_errors(SCHEMA, &log).len() >= 2);
}
