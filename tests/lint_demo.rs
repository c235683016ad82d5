//! `celkit demo` end to end: every file it lists exists, one per stage is
//! checked by name; the lint and bake stages in detail (both samples'
//! reports in every format, and the baked mistakes sample without the two
//! findings the bakes fix); the report page has both samples.

use crate::support::lint::{celkit, codes};
use crate::support::report::only_report_in;
use crate::support::schema::assert_conforms;

/// The schema of a JSON file the demo writes, by its name.
fn demo_schema(name: &str) -> &'static str {
    match name {
        "info.json" => "info.schema.json",
        "sss.derive.json" => "sss-derive.schema.json",
        n if n.ends_with(".lint.json") => "lint.schema.json",
        n if n.ends_with(".lines.json") => "lines-check.schema.json",
        n if n.ends_with(".texcheck.json") => "texcheck.schema.json",
        n => panic!("the demo wrote {n}: give it a schema"),
    }
}

#[test]
fn demo_writes_lint_reports_and_the_bakes_remove_their_findings() {
    let dir = tempfile::tempdir().unwrap();
    let samples = concat!(env!("CARGO_MANIFEST_DIR"), "/samples");
    let out = celkit(&[
        "demo",
        "--out",
        dir.path().to_str().unwrap(),
        "--samples",
        samples,
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let read = |name: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(dir.path().join(name)).unwrap()).unwrap()
    };
    let report = |name: &str| only_report_in(&dir.path().join(name));
    let clean = report("character.lint.json");
    assert_eq!(clean["issues"]["numErrors"], 0);
    assert_eq!(clean["issues"]["numWarnings"], 0);
    let before = codes(&report("character_mistakes.lint.json"));
    let after = codes(&report("character_mistakes_baked.lint.json"));
    assert!(before.contains(&"HULL_CRACK".to_string()));
    assert!(before.contains(&"COLOR_SRGB_SUSPECT".to_string()));
    let expected: Vec<String> = before
        .iter()
        .filter(|c| *c != "HULL_CRACK" && *c != "COLOR_SRGB_SUSPECT")
        .cloned()
        .collect();
    assert_eq!(after, expected);
    let sarif = read("character_mistakes.lint.sarif");
    assert_eq!(sarif["version"], "2.1.0");
    assert!(
        std::fs::read_to_string(dir.path().join("character_mistakes.lint.txt"))
            .unwrap()
            .contains("error[COLOR_MISSING]")
    );
    assert!(
        stderr.contains("gone after bake: COLOR_SRGB_SUSPECT, HULL_CRACK"),
        "{stderr}"
    );
    let page = std::fs::read_to_string(dir.path().join("report.html")).unwrap();
    for model in ["character.gltf", "character_mistakes.gltf"] {
        assert!(
            page.contains(&format!("{model}</a></td>")),
            "{model} in the index"
        );
    }
    assert!(page.matches("<article class=\"finding").count() >= 10);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let listed: Vec<&str> = stdout.lines().skip(1).map(str::trim).collect();
    assert!(
        stdout.starts_with(&format!("celkit demo wrote {} file(s):", listed.len())),
        "{stdout}"
    );
    for file in &listed {
        let len = std::fs::metadata(file).map(|m| m.len()).unwrap_or(0);
        assert!(len > 0, "{file} listed but missing or empty");
    }
    // Every JSON document it writes conforms to its schema.
    let json: Vec<&&str> = listed.iter().filter(|f| f.ends_with(".json")).collect();
    assert!(json.len() >= 6, "{json:?}");
    for file in json {
        let name = std::path::Path::new(file)
            .file_name()
            .unwrap()
            .to_str()
            .unwrap();
        let doc: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
        assert_conforms(demo_schema(name), &doc, file);
    }
    for name in [
        "info.json",
        "ilm_packed.png",
        "strips.gltf",
        "render_character.png",
        "render_character_sheet.png",
        "render_mistakes-findings.png",
        "report.html",
    ] {
        assert!(
            listed.iter().any(|f| f.ends_with(name)),
            "{name} not written: {stdout}"
        );
    }
}
