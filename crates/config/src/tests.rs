//! The schema, its errors and the precedence of settings, on configs
//! written in the tests.

use std::path::{Path, PathBuf};

use crate::{Config, ConfigError, Source, Sourced};

const AT: &str = "/project/celkit.toml";

fn config(text: &str) -> Config {
    Config::from_text(Path::new(AT), text).expect("the config parses")
}

fn error(text: &str) -> (usize, String) {
    match Config::from_text(Path::new(AT), text) {
        Err(ConfigError::At { line, message, .. }) => (line, message),
        other => panic!("expected an error at a place, got {other:?}"),
    }
}

fn line(n: usize) -> Source {
    Source::File {
        path: PathBuf::from(AT),
        line: n,
    }
}

#[test]
fn unknown_keys_name_the_key_and_the_line() {
    let (at, message) = error("profile = \"ggxrd\"\nprofil = \"x\"\n");
    assert_eq!(at, 2);
    assert!(message.contains("unknown field `profil`"), "{message}");
    let (at, message) = error("[render]\nssaa = 4\nsiz = \"1x1\"\n");
    assert_eq!(at, 3);
    assert!(message.contains("`siz`"), "{message}");
    let (at, message) = error("[[override]]\npaths = [\"a/**\"]\n[override.rules]\nignor = []\n");
    assert_eq!(at, 4);
    assert!(message.contains("`ignor`"), "{message}");
    let (at, message) = error("\n\n[nope]\n");
    assert_eq!(at, 3);
    assert!(message.contains("`nope`"), "{message}");
}

#[test]
fn wrong_types_and_levels_name_the_line() {
    let (at, message) = error("[render]\n\nssaa = \"four\"\n");
    assert_eq!(at, 3);
    assert!(message.contains("u32"), "{message}");
    let (at, message) = error("[rules]\nseverity = { COLOR_RANGE = \"loud\" }\n");
    assert_eq!(at, 2);
    assert!(message.contains("`loud`"), "{message}");
    let (at, message) = error("[rules]\ndeny = \"errors\"\n");
    assert_eq!(at, 2);
    assert!(message.contains("rules.deny"), "{message}");
    let (at, message) = error("exclude = [\n  \"ok/**\",\n  \"bad[\",\n]\n");
    assert_eq!(at, 3);
    assert!(message.contains("bad["), "{message}");
    // A syntax error is placed too.
    let (at, _) = error("profile = \"ggxrd\"\nroot = \n");
    assert_eq!(at, 2);
}

#[test]
fn unknown_rule_codes_name_the_code_and_the_line() {
    let known = ["COLOR_RANGE", "COLOR_UNPAINTED"];
    let c = config("[rules]\nignore = [\"COLOR_UNPAINTED\"]\n");
    assert!(c.check_rule_codes(&known).is_ok());
    let c = config("[rules]\nignore = [\n  \"color_range\",\n  \"COLOR_UNPAINTD\",\n]\n");
    match c.check_rule_codes(&known) {
        Err(ConfigError::At { line, message, .. }) => {
            assert_eq!(line, 4);
            assert!(message.contains("`COLOR_UNPAINTD`"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    let c = config("[[override]]\npaths = [\"a/\"]\nrules.severity.NOPE = \"info\"\n");
    match c.check_rule_codes(&known) {
        Err(ConfigError::At { line, message, .. }) => {
            assert_eq!(line, 3);
            assert!(message.contains("`NOPE`"), "{message}");
        }
        other => panic!("{other:?}"),
    }
}

const LAYERED: &str = r#"profile = "ggxrd"
root = "assets"
cache = ".cache/celkit"

[rules]
ignore = ["COLOR_UNPAINTED"]
severity = { OUTLINE_BURIED = "info", HULL_CRACK = "error" }

[render]
ssaa = 16

[[override]]
paths = ["props/**"]
profile = "ggxrd-scaled"
rules.ignore = ["THICKNESS_JUMP"]
rules.severity.HULL_CRACK = "hint"

[[override]]
paths = ["props/big/"]
render.ssaa = 1
profile = "studio.json"
"#;

#[test]
fn overrides_win_over_the_top_level_in_order() {
    let c = config(LAYERED);
    let hero = c.settings_for(Path::new("/project/hero.gltf"));
    assert_eq!(
        hero.profile,
        Sourced {
            value: "ggxrd".into(),
            source: line(1)
        }
    );
    assert_eq!(hero.rules.ignore.value, ["COLOR_UNPAINTED"]);
    assert_eq!(hero.render.ssaa.value, 16);
    assert_eq!(hero.render.size.source, Source::Default);

    let prop = c.settings_for(Path::new("/project/props/crate.gltf"));
    assert_eq!(prop.profile.value, "ggxrd-scaled");
    assert_eq!(prop.profile.source, line(14));
    // A list replaces the top level's; levels are one setting per code.
    assert_eq!(prop.rules.ignore.value, ["THICKNESS_JUMP"]);
    assert_eq!(prop.rules.severity["HULL_CRACK"].value, "hint");
    assert_eq!(prop.rules.severity["HULL_CRACK"].source, line(16));
    assert_eq!(prop.rules.severity["OUTLINE_BURIED"].source, line(7));

    let big = c.settings_for(Path::new("/project/props/big/tree.glb"));
    assert_eq!(
        big.render.ssaa,
        Sourced {
            value: 1,
            source: line(20)
        }
    );
    assert_eq!(big.profile.value, "studio.json");
    assert_eq!(big.profile.as_path(), Path::new("/project/studio.json"));
    // `..` is taken by its text: this is a file of the project's top level.
    let up = c.settings_for(Path::new("/project/props/../hero.gltf"));
    assert_eq!(up.profile.value, "ggxrd");
    // Outside the config's folder no override applies.
    let away = c.settings_for(Path::new("/elsewhere/props/crate.gltf"));
    assert_eq!(away.profile.value, "ggxrd");
}

#[test]
fn a_flag_wins_over_everything() {
    let c = config(LAYERED);
    let prop = c.settings_for(Path::new("/project/props/crate.gltf"));
    let profile = prop.profile.or_flag(Some("ggxrd-multiplicative".into()));
    assert_eq!(profile.source, Source::Flag);
    assert_eq!(profile.blame("--profile", "profile"), "--profile");
    let kept = c.settings().profile.or_flag(None);
    assert_eq!(
        kept.blame("--profile", "profile"),
        format!("{AT}:1: profile")
    );
}

#[test]
fn paths_are_relative_to_the_config_folder() {
    let c = config(LAYERED);
    assert_eq!(c.cache_dir(), Some(PathBuf::from("/project/.cache/celkit")));
    let s = c.settings();
    assert_eq!(s.root.value, Some(PathBuf::from("/project/assets")));
    assert_eq!(s.cache.source, line(3));
    assert_eq!(config("").cache_dir(), None);
}

#[test]
fn include_and_exclude_pick_walked_files() {
    let c = config("include = [\"chars/**\", \"*.glb\"]\nexclude = [\"**/wip/**\"]\n");
    let takes = |p: &str| c.takes(Path::new(p));
    assert!(takes("/project/chars/hero.gltf"));
    assert!(takes("/project/top.glb"));
    // `*` stays within a folder.
    assert!(!takes("/project/props/top.glb"));
    assert!(!takes("/project/props/crate.gltf"));
    assert!(!takes("/project/chars/wip/hero.gltf"));
    assert!(takes("/elsewhere/anything.gltf"));
    let none = config("");
    assert!(none.takes(Path::new("/project/any/thing.gltf")));
}

#[test]
fn every_setting_is_listed_with_its_source() {
    let c = config(LAYERED);
    let entries = c.settings_for(Path::new("/project/props/x.gltf")).entries();
    let find = |key: &str| entries.iter().find(|e| e.key == key).expect(key);
    assert_eq!(find("profile").source, line(14));
    assert_eq!(find("rules.severity.HULL_CRACK").source, line(16));
    assert_eq!(find("render.line-filter").source, Source::Default);
    assert_eq!(find("cache").source, line(3));
    let keys: Vec<&str> = entries.iter().map(|e| e.key.as_str()).collect();
    let unique: std::collections::BTreeSet<&str> = keys.iter().copied().collect();
    assert_eq!(keys.len(), unique.len());
}
