//! The checkers' text for people: a finding's place in words (the mesh by
//! the name samples/README.md gives it, the primitive, how many of how many
//! vertices) with the first places and the values as small tables, never
//! raw JSON; the JSON keeps its shape; `--format html` writes a page.

use crate::support::samples_readme::{mesh_name, mesh_of, seeded_mistakes};
use crate::support::{celkit, code, sample, stdout};

/// The human output of the finding `rule` at `pointer`: its first line
/// (`URI: severity[RULE]: …`) and the indented lines under it.
fn block(text: &str, rule: &str, pointer: &str) -> String {
    let mut blocks: Vec<String> = Vec::new();
    for line in text.lines() {
        if line.starts_with(' ') {
            if let Some(last) = blocks.last_mut() {
                last.push_str(line);
                last.push('\n');
            }
        } else {
            blocks.push(format!("{line}\n"));
        }
    }
    blocks
        .into_iter()
        .find(|b| b.contains(&format!("[{rule}]: ")) && b.contains(&format!("--> {pointer}\n")))
        .unwrap_or_else(|| panic!("no {rule} at {pointer} in:\n{text}"))
}

#[test]
fn lint_says_where_in_words_and_values_in_tables() {
    let run = celkit(&["lint", &sample("character_mistakes.gltf")]);
    assert_eq!(code(&run), 1);
    let text = stdout(&run);
    let lint_codes: Vec<&str> = cel_lint::RULES.iter().map(|r| r.code).collect();
    let mut checked = 0;
    for (rule, pointer) in seeded_mistakes() {
        if !lint_codes.contains(&rule.as_str()) {
            continue;
        }
        let found = block(&text, &rule, &pointer);
        let mesh = mesh_of(&pointer).expect("a mesh pointer");
        let attribute = pointer.rsplit('/').next().unwrap();
        let words = format!(
            "   = where: mesh \u{201c}{}\u{201d} (mesh {mesh}), primitive 0, {attribute}",
            mesh_name(mesh)
        );
        assert!(found.contains(&words), "{rule}: no `{words}` in\n{found}");
        checked += 1;
    }
    assert!(checked >= 5);
    assert!(!text.contains("values: {"), "raw JSON in:\n{text}");
    // Channel names come with their controls, places as a table.
    let range = block(
        &text,
        "COLOR_RANGE",
        "/meshes/0/primitives/0/attributes/COLOR_0",
    );
    assert!(range.contains("R (shadow offset)"), "{range}");
    assert!(range.contains("       vertex "), "{range}");
    assert!(range.contains(" of 1153 vertices"), "{range}");
}

#[test]
fn lines_check_names_the_mesh_of_a_line_and_its_widths_in_a_table() {
    let run = celkit(&["lines", "check", &sample("character.gltf")]);
    assert_eq!(code(&run), 0);
    let text = stdout(&run);
    assert!(
        text.contains(&format!(
            "   = where: mesh \u{201c}{}\u{201d} (mesh 0), primitive 0, TEXCOORD_0: ",
            mesh_name(0)
        )),
        "{text}"
    );
    assert!(text.contains("       #  distance"), "{text}");
    assert!(!text.contains("values: {"), "{text}");
}

#[test]
fn the_json_keeps_its_shape_without_the_names() {
    let run = celkit(&[
        "lint",
        &sample("character_mistakes.gltf"),
        "--format",
        "json",
    ]);
    let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let report = if json.is_array() { &json[0] } else { &json };
    assert!(report.get("names").is_none());
    let message = &report["issues"]["messages"][0];
    let keys: Vec<&str> = message
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys,
        ["code", "message", "severity", "pointer", "location", "values", "hint"]
    );
}

#[test]
fn checkers_write_a_page_with_format_html() {
    let json = celkit(&[
        "lint",
        &sample("character_mistakes.gltf"),
        "--format",
        "json",
    ]);
    let json: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    let report = if json.is_array() { &json[0] } else { &json };
    let run = celkit(&[
        "lint",
        &sample("character_mistakes.gltf"),
        "--format",
        "html",
    ]);
    assert_eq!(code(&run), 1);
    let page = stdout(&run);
    assert!(page.starts_with("<!DOCTYPE html>"), "{page}");
    for message in report["issues"]["messages"].as_array().unwrap() {
        let rule = message["code"].as_str().unwrap();
        assert!(
            page.contains(&format!("data-rule=\"{rule}\"")),
            "{rule} missing"
        );
    }
    assert!(
        !page.contains("<img"),
        "no pictures without `celkit report`"
    );
    assert!(
        page.contains("<svg class=\"chart\""),
        "the COLOR_0 histograms"
    );
    let again = celkit(&[
        "lint",
        &sample("character_mistakes.gltf"),
        "--format",
        "html",
    ]);
    assert_eq!(run.stdout, again.stdout);
    let texture = celkit(&["texcheck", &sample("textures/ilm.png"), "--format", "html"]);
    assert_eq!(code(&texture), 0);
    assert!(stdout(&texture).contains("no findings"));
}
