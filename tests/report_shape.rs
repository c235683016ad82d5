//! The one JSON shape of every checker (`lint`, `texcheck`, `lines check`):
//! `--format json` is an array with one validator-shaped report per input,
//! in input order, for one input as for many, and an input that cannot be
//! read is a report whose one message is its read error (`IO_ERROR`).

use std::path::Path;

use crate::support::files::celkit_in;
use crate::support::report::{json_reports, uris};
use crate::support::{code, samples_dir, stderr};

/// Runs `celkit CHECKER INPUTS --format json` in `dir` and checks the shape
/// against `INPUTS`, where `missing` names the one that does not exist.
fn one_report_per_input(dir: &Path, checker: &[&str], inputs: &[&str], missing: &str) {
    let mut args = checker.to_vec();
    args.extend_from_slice(inputs);
    args.extend_from_slice(&["--format", "json"]);
    let out = celkit_in(dir, &args);
    assert_eq!(code(&out), 2, "{checker:?}: {}", stderr(&out));
    let reports = json_reports(&out);
    assert_eq!(uris(&reports), inputs, "{checker:?}");
    let gone = &reports[inputs.iter().position(|i| *i == missing).unwrap()];
    let messages = gone["issues"]["messages"].as_array().unwrap();
    assert_eq!(messages.len(), 1, "{checker:?}: {gone}");
    assert_eq!(messages[0]["code"], "IO_ERROR");
    assert_eq!(messages[0]["severity"], 0);
    assert_eq!(gone["issues"]["numErrors"], 1);
    let text = messages[0]["message"].as_str().unwrap();
    assert!(text.starts_with(&format!("{missing}: ")), "{text}");
    assert!(text.contains("No such file"), "{text}");
    // The same read error is the one sentence on stderr.
    assert!(stderr(&out).contains(&format!("celkit: error: {text}")));

    // One input: still an array, of one report.
    let mut args = checker.to_vec();
    args.extend_from_slice(&[inputs[0], "--format", "json"]);
    let one = json_reports(&celkit_in(dir, &args));
    assert_eq!(uris(&one), [inputs[0]], "{checker:?}");
}

#[test]
fn lint_prints_one_report_per_input_in_input_order() {
    one_report_per_input(
        &samples_dir(),
        &["lint"],
        &["character_mistakes.gltf", "missing.gltf", "character.gltf"],
        "missing.gltf",
    );
}

#[test]
fn texcheck_prints_one_report_per_input_in_input_order() {
    one_report_per_input(
        &samples_dir().join("textures"),
        &["texcheck", "--preset", "ggxrd-ilm"],
        &["ilm_lines.png", "ilm.png", "gone.png"],
        "gone.png",
    );
}

#[test]
fn lines_check_prints_one_report_per_input_in_input_order() {
    one_report_per_input(
        &samples_dir(),
        &["lines", "check"],
        &["gone.glb", "character.gltf"],
        "gone.glb",
    );
}

#[test]
fn a_file_that_is_not_gltf_is_a_report_of_its_error_and_the_others_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("broken.gltf"), "{ not json").unwrap();
    let good = samples_dir().join("character.gltf");
    let out = celkit_in(
        dir.path(),
        &[
            "lint",
            "broken.gltf",
            good.to_str().unwrap(),
            "--format",
            "json",
        ],
    );
    assert_eq!(code(&out), 2);
    let reports = json_reports(&out);
    assert_eq!(reports.len(), 2);
    let message = &reports[0]["issues"]["messages"][0];
    assert_eq!(message["code"], "IO_ERROR");
    assert!(
        message["message"]
            .as_str()
            .unwrap()
            .starts_with("broken.gltf: JSON line 1"),
        "{message}"
    );
    assert_eq!(reports[1]["issues"]["numErrors"], 0, "{}", reports[1]);
    // Human text leaves the unreadable file to its line on stderr.
    let out = celkit_in(dir.path(), &["lint", "broken.gltf", good.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("broken.gltf"), "{text}");
    assert!(text.contains("character.gltf: 0 error(s)"), "{text}");
}
