//! The bundled samples: the seeded-mistake copy gives exactly the mistakes
//! its README lists (code and pointer, warning level or worse) and no other;
//! the clean sample lints clean.

use std::path::{Path, PathBuf};

use crate::support::lint::{lint_json, problems};

fn samples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("samples")
}

/// The `| code | pointer | what |` table under "## Seeded mistakes".
fn seeded_mistakes() -> Vec<(String, String)> {
    let readme = std::fs::read_to_string(samples().join("README.md")).expect("samples/README.md");
    let section = readme
        .split("## Seeded mistakes")
        .nth(1)
        .expect("a Seeded mistakes section");
    let mut rows: Vec<(String, String)> = section
        .lines()
        .skip_while(|l| !l.starts_with("| code"))
        .skip(2) // header and rule
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            (cells[1].to_string(), cells[2].to_string())
        })
        .collect();
    rows.sort();
    rows
}

#[test]
fn the_mistakes_sample_gives_exactly_its_seeded_mistakes() {
    let expected = seeded_mistakes();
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
