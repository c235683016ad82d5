//! `docs/RULES.md` is generated from the rule tables of every checker
//! (`cel_report::RulesDoc` over `cel_lint::RULES`, `cel_texpack::RULES`,
//! `cel_lines::RULES` and `cel_texpack::SSS_RULES`, with the keys of each
//! rule's `values` and each checker's `info`). This test fails when the
//! committed file is stale; `CELKIT_BLESS=1` rewrites it. `--explain` prints
//! the same entries, for every code of every checker.

use std::path::Path;

use cel_report::{Rule, RulesDoc};

use crate::support::{celkit, code, stderr, stdout};

const PREAMBLE: &str = "# celkit rules\n\n\
    Every finding code of celkit's checkers, with its default severity, what it finds, \
    why it matters and how to fix it. `--explain CODE` on a checker prints one entry, \
    `--explain` all of them, each with the keys of its findings' `values` in the JSON \
    report (validated by `schemas/<checker>.schema.json`, see the README's \
    [Machine output](../README.md#machine-output)). Generated from the checkers' rule \
    tables; do not edit by hand (`CELKIT_BLESS=1 cargo test --test tests rules_doc` \
    regenerates it).\n\n\
    Renamed codes (one code per fault in every checker):\n\n\
    | was | is | checker |\n|---|---|---|\n\
    | `LINE_TEXEL_DIAGONAL` | `LINE_DIAGONAL` | `celkit lines check` (`celkit texcheck` gives the same code) |\n";

fn rules_md() -> String {
    RulesDoc::new(PREAMBLE)
        .checker(
            "celkit lint",
            "Vertex-colour conventions and outline geometry of glTF assets. \
             Rule table: `crates/lint/src/table.rs`.",
            cel_lint::RULES,
            cel_lint::INFO,
        )
        .checker(
            "celkit texcheck",
            "Channel-packed textures against their preset, and the Motomura lines of a \
             line channel. Rule table: `crates/texpack/src/check/rules.rs`.",
            cel_texpack::RULES,
            cel_texpack::INFO,
        )
        .checker(
            "celkit lines check",
            "UV layouts against their line texture, and the line texture itself. \
             Rule table: `crates/lines/src/check/rules.rs`.",
            cel_lines::RULES,
            cel_lines::INFO,
        )
        .checker(
            "celkit sss derive",
            "The SSS texture derived from a colour designer's shadow colours (no \
             `--explain`). Rule table: `crates/texpack/src/sss.rs`.",
            cel_texpack::SSS_RULES,
            cel_texpack::SSS_INFO,
        )
        .finish()
}

#[test]
fn rules_md_matches_the_rule_tables() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/RULES.md");
    let expected = rules_md();
    if std::env::var_os("CELKIT_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(&path, &expected).expect("write docs/RULES.md");
        return;
    }
    let actual = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        actual == expected,
        "docs/RULES.md is stale: run `CELKIT_BLESS=1 cargo test --test tests rules_doc`"
    );
    for code in cel_lint::RULES
        .iter()
        .map(|r| r.code)
        .chain(cel_texpack::RULES.iter().map(|r| r.code))
        .chain(cel_lines::RULES.iter().map(|r| r.code))
    {
        assert!(actual.contains(&format!("### `{code}`")), "{code}");
    }
}

/// Runs `command --explain CODE` (the code in lower case) for every rule.
fn explains_every_rule<C>(command: &[&str], rules: &[Rule<C>]) {
    for rule in rules {
        let lower = rule.code.to_ascii_lowercase();
        let out = celkit(&[command, &["--explain", &lower]].concat());
        assert_eq!(code(&out), 0, "{command:?} {}: {}", rule.code, stderr(&out));
        assert_eq!(
            stdout(&out),
            rule.to_markdown(),
            "{command:?} {}",
            rule.code
        );
    }
}

#[test]
fn explain_prints_every_code_of_every_checker() {
    explains_every_rule(&["lint"], cel_lint::RULES);
    explains_every_rule(&["texcheck"], cel_texpack::RULES);
    explains_every_rule(&["lines", "check"], cel_lines::RULES);
}

#[test]
fn the_diagonal_fault_has_one_code_in_both_checkers() {
    assert!(cel_report::rule(cel_texpack::RULES, "LINE_DIAGONAL").is_some());
    assert!(cel_report::rule(cel_lines::RULES, "LINE_DIAGONAL").is_some());
    for command in [&["texcheck"][..], &["lines", "check"]] {
        let out = celkit(&[command, &["--explain", "LINE_TEXEL_DIAGONAL"]].concat());
        assert_eq!(code(&out), 2, "{command:?}");
    }
}

#[test]
fn explain_prints_one_rule_and_rejects_unknown_codes() {
    let out = celkit(&["lint", "--explain", "hull_crack"]);
    assert_eq!(code(&out), 0);
    let text = stdout(&out);
    assert!(text.starts_with("### `HULL_CRACK` (warning)"), "{text}");
    assert!(text.contains("bake outline-normals"));
    let out = celkit(&["lint", "--explain", "NOPE"]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("unknown rule code `NOPE`"));
}

/// GitHub's heading anchor: lower case, punctuation but `-` and `_`
/// dropped, spaces as `-`.
fn github_anchor(heading: &str) -> String {
    heading
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The `helpUri` of every rule in the SARIF output lands on its entry.
fn help_links_land_on_their_entries<C>(anchors: &[String], rules: &[Rule<C>]) {
    for rule in rules {
        let uri = rule.help_uri();
        let (page, anchor) = uri.split_once('#').expect("a fragment");
        assert!(page.ends_with("/blob/main/docs/RULES.md"), "{uri}");
        let entries = anchors.iter().filter(|a| *a == anchor).count();
        assert_eq!(entries, 1, "{uri}: not one heading with that anchor");
    }
}

#[test]
fn every_rules_help_link_lands_on_its_entry() {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/RULES.md"))
        .unwrap();
    let anchors: Vec<String> = doc
        .lines()
        .filter_map(|l| {
            l.strip_prefix("#")
                .map(|h| h.trim_start_matches('#').trim())
        })
        .map(github_anchor)
        .collect();
    help_links_land_on_their_entries(&anchors, cel_lint::RULES);
    help_links_land_on_their_entries(&anchors, cel_texpack::RULES);
    help_links_land_on_their_entries(&anchors, cel_lines::RULES);
    help_links_land_on_their_entries(&anchors, cel_texpack::SSS_RULES);
}
