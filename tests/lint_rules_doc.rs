//! `docs/RULES.md` is generated from the lint's rule table. This test fails
//! when the committed file is stale; `CELKIT_BLESS=1` rewrites it.

use std::path::Path;

#[test]
fn rules_md_matches_the_rule_table() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/RULES.md");
    let expected = cel_lint::rules_markdown();
    if std::env::var_os("CELKIT_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(&path, &expected).expect("write docs/RULES.md");
        return;
    }
    let actual = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        actual == expected,
        "docs/RULES.md is stale: run `CELKIT_BLESS=1 cargo test --test tests lint_rules_doc`"
    );
    for rule in cel_lint::RULES {
        assert!(actual.contains(&format!("### `{}`", rule.code)));
    }
}

#[test]
fn explain_prints_one_rule_and_rejects_unknown_codes() {
    let bin = env!("CARGO_BIN_EXE_celkit");
    let out = std::process::Command::new(bin)
        .args(["lint", "--explain", "hull_crack"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("### `HULL_CRACK` (warning)"), "{text}");
    assert!(text.contains("bake outline-normals"));
    let out = std::process::Command::new(bin)
        .args(["lint", "--explain", "NOPE"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown rule code `NOPE`"));
}
