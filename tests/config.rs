//! celkit.toml as a user writes it: found by walking up from where celkit
//! runs (stopping at the repository's root), or named with `--config` /
//! `CELKIT_CONFIG`, or refused with its file, line and key; its settings
//! and per-folder overrides changing verdicts, with flags over them; and
//! `celkit config` saying where each value came from. Every run is from
//! the project's folder with relative paths.

use std::path::Path;

use crate::support::{
    celkit_env, code, codes_per_report, copy_mistakes_with_textures, project, stderr, stdout,
};

fn write(path: &Path, text: &str) {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).expect("a folder");
    }
    std::fs::write(path, text).expect("written");
}

/// The codes of the one report of `celkit lint PATH --format json` run in `dir`.
fn lint_codes(dir: &Path, path: &str, extra: &[&str]) -> (i32, Vec<String>) {
    let mut args = vec!["lint", path, "--format", "json"];
    args.extend(extra);
    let out = celkit_env(dir, &args, &[]);
    assert_ne!(code(&out), 2, "{}", stderr(&out));
    let reports = codes_per_report(&stdout(&out));
    (code(&out), reports[0].1.iter().cloned().collect())
}

#[test]
fn discovery_walks_up_from_the_working_directory() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(&root.join("a/b"));
    let (_, before) = lint_codes(&root.join("a/b"), "character_mistakes.gltf", &[]);
    assert!(before.contains(&"COLOR_UNPAINTED".to_string()));
    write(
        &root.join("celkit.toml"),
        "[rules]\nignore = [\"COLOR_UNPAINTED\", \"OUTLINE_BURIED\"]\n",
    );
    let (_, after) = lint_codes(&root.join("a/b"), "character_mistakes.gltf", &[]);
    let mut expected = before.clone();
    expected.retain(|c| c != "COLOR_UNPAINTED" && c != "OUTLINE_BURIED");
    assert_eq!(after, expected);
    // `celkit config` names the file it found, two folders up.
    let out = celkit_env(&root.join("a/b"), &["config"], &[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let real = std::fs::canonicalize(root).expect("the project");
    let text = stdout(&out);
    assert!(
        text.starts_with(&format!("config: {}", real.join("celkit.toml").display())),
        "{text}"
    );
    // A nearer celkit.toml wins over the one above.
    write(&root.join("a/celkit.toml"), "profile = \"ggxrd-scaled\"\n");
    let (_, nearer) = lint_codes(&root.join("a/b"), "character_mistakes.gltf", &[]);
    assert!(nearer.contains(&"COLOR_UNPAINTED".to_string()));
}

#[test]
fn discovery_stops_at_the_repository_root() {
    // The project's own `.git` bounds the search: a celkit.toml above it
    // (here an invalid one, which would stop every run) is not read.
    let outer = tempfile::tempdir().expect("a folder");
    write(&outer.path().join("celkit.toml"), "not a key = 1\n");
    let repo = outer.path().join("repo");
    std::fs::create_dir_all(repo.join(".git")).expect("a .git folder");
    copy_mistakes_with_textures(&repo.join("sub"));
    let out = celkit_env(&repo.join("sub"), &["config"], &[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(
        stdout(&out).starts_with("config: none\n"),
        "{}",
        stdout(&out)
    );
    let (status, _) = lint_codes(&repo.join("sub"), "character_mistakes.gltf", &[]);
    assert_eq!(status, 1);
    // Without the `.git`, the same search reaches it, and refuses it.
    std::fs::remove_dir(repo.join(".git")).expect("removed");
    let out = celkit_env(&repo.join("sub"), &["lint", "character_mistakes.gltf"], &[]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("celkit.toml:1:"), "{}", stderr(&out));
}

#[test]
fn config_flag_environment_and_no_config() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(root);
    write(
        &root.join("celkit.toml"),
        "[rules]\nonly = [\"COLOR_UNPAINTED\"]\n",
    );
    write(
        &root.join("ci/strict.toml"),
        "[rules]\nonly = [\"HULL_CRACK\"]\n",
    );
    let only = |extra: &[&str], env: &[(&str, &str)]| {
        let mut args = vec!["lint", "character_mistakes.gltf", "--format", "json"];
        args.extend(extra);
        let out = celkit_env(root, &args, env);
        assert_ne!(code(&out), 2, "{}", stderr(&out));
        codes_per_report(&stdout(&out))[0].1.clone()
    };
    let found = only(&[], &[]);
    assert_eq!(found.iter().collect::<Vec<_>>(), ["COLOR_UNPAINTED"]);
    let named = only(&["--config", "ci/strict.toml"], &[]);
    assert_eq!(named.iter().collect::<Vec<_>>(), ["HULL_CRACK"]);
    let by_env = only(&[], &[("CELKIT_CONFIG", "ci/strict.toml")]);
    assert_eq!(by_env, named);
    let none = only(&["--no-config"], &[("CELKIT_CONFIG", "ci/strict.toml")]);
    assert!(none.len() > 5, "{none:?}");
    let out = celkit_env(
        root,
        &["lint", "character_mistakes.gltf", "--config", "nope.toml"],
        &[],
    );
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("--config nope.toml: no such file"),
        "{}",
        stderr(&out)
    );
    let out = celkit_env(root, &["config"], &[("CELKIT_CONFIG", "gone.toml")]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("CELKIT_CONFIG=gone.toml"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn an_unknown_key_is_an_error_naming_it_and_its_line() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(root);
    write(
        &root.join("celkit.toml"),
        "profile = \"ggxrd\"\n\n[render]\nssaa = 4\noutlines = \"post\"\n",
    );
    for args in [
        &["lint", "character_mistakes.gltf"][..],
        &["render", "character_mistakes.gltf", "-o", "out.png"],
        &["config"],
    ] {
        let out = celkit_env(root, args, &[]);
        assert_eq!(code(&out), 2, "{args:?}");
        let err = stderr(&out);
        assert!(
            err.contains("celkit.toml:5:1: unknown field `outlines`"),
            "{err}"
        );
        assert!(stdout(&out).is_empty());
    }
    assert!(!root.join("out.png").exists());
    // A rule code no checker has is named with its line, as is a bad level.
    write(
        &root.join("celkit.toml"),
        "[rules]\nignore = [\n  \"HULL_CRACK\",\n  \"COLOUR_RANGE\",\n]\n",
    );
    let out = celkit_env(root, &["lint", "character_mistakes.gltf"], &[]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("celkit.toml:4:3: rules.ignore: unknown rule code `COLOUR_RANGE`"),
        "{}",
        stderr(&out)
    );
    write(
        &root.join("celkit.toml"),
        "[rules.severity]\nHULL_CRACK = \"fatal\"\n",
    );
    let out = celkit_env(root, &["texcheck", "textures/ilm.png"], &[]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("celkit.toml:2:14: rules.severity.HULL_CRACK: unknown level `fatal`"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_per_folder_override_changes_a_verdict() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(&root.join("chars"));
    copy_mistakes_with_textures(&root.join("props"));
    write(
        &root.join("celkit.toml"),
        r#"[rules]
only = ["COLOR_UNPAINTED"]

[[override]]
paths = ["props/**"]
rules.severity.COLOR_UNPAINTED = "error"
"#,
    );
    let (chars, _) = lint_codes(root, "chars/character_mistakes.gltf", &[]);
    let (props, codes) = lint_codes(root, "props/character_mistakes.gltf", &[]);
    assert_eq!((chars, props), (0, 1));
    assert_eq!(codes, ["COLOR_UNPAINTED"]);
    // One batch: each file gets its own settings.
    let out = celkit_env(root, &["lint", ".", "--format", "json"], &[]);
    assert_eq!(code(&out), 1);
    let reports: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON");
    let errors: Vec<u64> = reports
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["issues"]["numErrors"].as_u64().unwrap())
        .collect();
    assert_eq!(errors, [0, 1]);
    // From inside the folder, with a path relative to it, the override still applies.
    let (inside, _) = lint_codes(&root.join("props"), "character_mistakes.gltf", &[]);
    assert_eq!(inside, 1);
    // An override's profile is checked before any file is read.
    write(
        &root.join("celkit.toml"),
        "[[override]]\npaths = [\"props/\"]\nprofile = \"studio.json\"\n",
    );
    let out = celkit_env(root, &["lint", "chars"], &[]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("celkit.toml:3: profile: "),
        "{}",
        stderr(&out)
    );
}

#[test]
fn severity_from_the_config_changes_the_exit_code_and_a_flag_wins() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(root);
    let only = [
        "lint",
        "character_mistakes.gltf",
        "--only",
        "COLOR_UNPAINTED",
    ];
    assert_eq!(code(&celkit_env(root, &only, &[])), 0);
    write(
        &root.join("celkit.toml"),
        "[rules]\nseverity = { COLOR_UNPAINTED = \"error\" }\n",
    );
    assert_eq!(code(&celkit_env(root, &only, &[])), 1);
    let mut flagged = only.to_vec();
    flagged.extend(["--severity", "COLOR_UNPAINTED=warning"]);
    assert_eq!(code(&celkit_env(root, &flagged, &[])), 0);
    // `deny = "warnings"` is `--deny warnings`.
    write(&root.join("celkit.toml"), "[rules]\ndeny = \"warnings\"\n");
    assert_eq!(code(&celkit_env(root, &only, &[])), 1);
}

#[test]
fn include_and_exclude_choose_the_walked_files() {
    let dir = project();
    let root = dir.path();
    for folder in ["chars", "chars/wip", "props"] {
        copy_mistakes_with_textures(&root.join(folder));
    }
    let uris = |extra: &[&str]| -> Vec<String> {
        let mut args = vec!["lint", ".", "--format", "json", "--only", "COLOR_UNPAINTED"];
        args.extend(extra);
        let out = celkit_env(root, &args, &[]);
        assert_ne!(code(&out), 2, "{}", stderr(&out));
        codes_per_report(&stdout(&out))
            .into_iter()
            .map(|r| r.0)
            .collect()
    };
    assert_eq!(uris(&[]).len(), 3);
    write(
        &root.join("celkit.toml"),
        "include = [\"chars/**\"]\nexclude = [\"**/wip/**\"]\n",
    );
    assert_eq!(uris(&[]), ["./chars/character_mistakes.gltf"]);
    // A file named on the command line is taken whatever the globs say.
    let out = celkit_env(
        root,
        &["lint", "chars/wip/character_mistakes.gltf", "props"],
        &[],
    );
    assert_eq!(code(&out), 1, "{}", stderr(&out));
    let out = celkit_env(
        root,
        &[
            "lint",
            "chars/wip/character_mistakes.gltf",
            "--format",
            "json",
        ],
        &[],
    );
    assert_eq!(codes_per_report(&stdout(&out)).len(), 1);
    // -v says what the globs left out.
    let out = celkit_env(root, &["-v", "lint", ".", "--only", "COLOR_UNPAINTED"], &[]);
    let err = stderr(&out);
    assert!(
        err.contains("props/character_mistakes.gltf: left out by the include/exclude"),
        "{err}"
    );
    assert!(err.contains("celkit: config: "), "{err}");
}

#[test]
fn render_defaults_and_their_overrides() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(root);
    copy_mistakes_with_textures(&root.join("props"));
    write(
        &root.join("celkit.toml"),
        r#"[render]
size = "48x32"
ssaa = 1
view = "three-quarter"

[[override]]
paths = ["props/"]
render.size = "40x24"
"#,
    );
    let size_of = |png: &Path| -> (u32, u32) {
        let decoder = png::Decoder::new(std::io::BufReader::new(
            std::fs::File::open(png).expect("the PNG"),
        ));
        let info = decoder.read_info().expect("a PNG").info().clone();
        (info.width, info.height)
    };
    let render = |args: &[&str]| {
        let out = celkit_env(root, args, &[]);
        assert_eq!(code(&out), 0, "{}", stderr(&out));
    };
    render(&["render", "character_mistakes.gltf", "-o", "a.png"]);
    assert_eq!(size_of(&root.join("a.png")), (48, 32));
    render(&["render", "props/character_mistakes.gltf", "-o", "b.png"]);
    assert_eq!(size_of(&root.join("b.png")), (40, 24));
    render(&[
        "render",
        "props/character_mistakes.gltf",
        "-o",
        "c.png",
        "--size",
        "20x20",
    ]);
    assert_eq!(size_of(&root.join("c.png")), (20, 20));
    // The config's view is the flag's view: the same bytes.
    render(&[
        "render",
        "character_mistakes.gltf",
        "-o",
        "d.png",
        "--no-config",
        "--size",
        "48x32",
        "--ssaa",
        "1",
        "--view",
        "3/4",
    ]);
    assert_eq!(
        std::fs::read(root.join("a.png")).unwrap(),
        std::fs::read(root.join("d.png")).unwrap()
    );
    // A bad value names its line.
    write(&root.join("celkit.toml"), "[render]\nview = \"top\"\n");
    let out = celkit_env(
        root,
        &["render", "character_mistakes.gltf", "-o", "e.png"],
        &[],
    );
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains(
            "celkit.toml:2: render.view: `top` is not one of front, side, back, three-quarter"
        ),
        "{}",
        stderr(&out)
    );
}

#[test]
fn the_config_root_confines_what_a_model_reads() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(&root.join("models"));
    // The model's buffer lies outside `root = "models/textures"`.
    write(&root.join("celkit.toml"), "root = \"models/textures\"\n");
    let out = celkit_env(root, &["info", "models/character_mistakes.gltf"], &[]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("outside the asset root"),
        "{}",
        stderr(&out)
    );
    // `--root` wins over it.
    let out = celkit_env(
        root,
        &["info", "models/character_mistakes.gltf", "--root", "models"],
        &[],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    write(&root.join("celkit.toml"), "root = \"missing\"\n");
    let out = celkit_env(root, &["info", "models/character_mistakes.gltf"], &[]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("celkit.toml:1: root "),
        "{}",
        stderr(&out)
    );
}

#[test]
fn presets_by_name_from_the_config_folders() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(root);
    write(
        &root.join("tools/presets/studio.json"),
        r#"{ "name": "studio", "description": "height and three constants",
  "slots": {
    "r": { "name": "height", "source": "r", "range": [0, 1] },
    "g": { "name": "zero_g", "source": "r", "range": [0, 0], "constant": 0 },
    "b": { "name": "zero_b", "source": "r", "range": [0, 0], "constant": 0 },
    "a": { "name": "one", "source": "r", "range": [1, 1], "constant": 1 } } }"#,
    );
    write(
        &root.join("celkit.toml"),
        "[pack]\npreset = \"studio\"\npreset-dirs = [\"tools/presets\"]\n",
    );
    let out = celkit_env(root, &["unpack", "textures/ilm.png", "-o", "maps"], &[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let mut written: Vec<String> = std::fs::read_dir(root.join("maps"))
        .expect("maps/")
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(
        written,
        ["height.png", "one.png", "zero_b.png", "zero_g.png"]
    );
    let out = celkit_env(
        root,
        &["pack", "--r", "maps/height.png", "-o", "packed.png"],
        &[],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    // A built-in name still means the built-in; a flag wins over the config.
    let out = celkit_env(
        root,
        &["unpack", "textures/ilm.png", "-o", "orm", "--preset", "orm"],
        &[],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(root.join("orm/occlusion.png").exists());
    write(
        &root.join("celkit.toml"),
        "[pack]\npreset = \"nowhere\"\npreset-dirs = [\"tools/presets\"]\n",
    );
    let out = celkit_env(root, &["texcheck", "textures/ilm.png"], &[]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("celkit.toml:2: pack.preset"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn celkit_config_says_where_each_value_came_from() {
    let dir = project();
    let root = dir.path();
    write(
        &root.join("celkit.toml"),
        r#"profile = "ggxrd-scaled"
cache = ".cache/celkit"

[render]
ssaa = 16

[[override]]
paths = ["props/**"]
render.ssaa = 1
"#,
    );
    let real = std::fs::canonicalize(root).expect("the project");
    let file = real.join("celkit.toml");
    let out = celkit_env(
        root,
        &[
            "config",
            "props/crate.gltf",
            "--format",
            "json",
            "--root",
            ".",
        ],
        &[],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON");
    assert_eq!(doc["config"], file.display().to_string());
    let setting = |key: &str| -> serde_json::Value {
        doc["settings"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["key"] == key)
            .cloned()
            .unwrap_or_else(|| panic!("{key} listed"))
    };
    assert_eq!(setting("profile")["line"], 1);
    assert_eq!(setting("profile")["value"], "ggxrd-scaled");
    assert_eq!(setting("render.ssaa")["value"], 1);
    assert_eq!(setting("render.ssaa")["line"], 9);
    assert_eq!(setting("root")["source"], "flag");
    assert_eq!(setting("render.size")["source"], "default");
    assert_eq!(
        setting("cache")["value"],
        real.join(".cache/celkit").display().to_string()
    );
    assert_eq!(setting("cache")["line"], 2);
    // Human text: one line per setting, its value and its source.
    let out = celkit_env(root, &["config"], &[]);
    let text = stdout(&out);
    let line = |key: &str| {
        text.lines()
            .find(|l| l.split_whitespace().next() == Some(key))
            .unwrap_or_else(|| panic!("{key} in {text}"))
            .to_string()
    };
    assert!(line("render.ssaa").contains("16"), "{text}");
    assert!(
        line("render.ssaa").ends_with(&format!("{}:5", file.display())),
        "{text}"
    );
    assert!(line("render.view").ends_with("default"), "{text}");
}

/// The README's section, its example celkit.toml, and the text of a fenced
/// block that starts with `first_line`.
fn readme_section() -> String {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .expect("README.md");
    let start = readme
        .find("## Project configuration (celkit.toml)")
        .expect("the README's section");
    let end = readme[start + 3..]
        .find("\n## ")
        .map_or(readme.len(), |e| start + 3 + e);
    readme[start..end].to_string()
}

fn fenced_block(section: &str, opening: &str) -> String {
    let start = section.find(opening).expect("the block") + opening.len();
    let end = section[start..].find("```").expect("its end") + start;
    section[start..end].to_string()
}

#[test]
fn the_readme_example_is_what_celkit_reads_and_prints() {
    let section = readme_section();
    let example = fenced_block(&section, "```toml\n");
    let dir = project();
    let root = dir.path();
    std::fs::create_dir_all(root.join("assets")).unwrap();
    std::fs::create_dir_all(root.join("tools/presets")).unwrap();
    write(&root.join("celkit.toml"), &example);
    let real = std::fs::canonicalize(root).unwrap().display().to_string();
    let out = celkit_env(root, &["config", "assets/props/crate.gltf"], &[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let printed = fenced_block(
        &section,
        "For the example above, at `/srv/assets`:\n\n```\n",
    );
    // Compared word by word: the columns' widths follow the folder's name.
    let words = |text: &str| -> Vec<Vec<String>> {
        let lines = text.lines();
        lines
            .map(|l| l.split_whitespace().map(String::from).collect())
            .collect()
    };
    assert_eq!(
        words(&stdout(&out).replace(&real, "/srv/assets")),
        words(&printed)
    );
    // The two errors it shows, from the two misspellings it names.
    let errors = fenced_block(&section, "spelt `NO_OUTLINES`:\n\n```\n");
    let mut shown = String::new();
    for (from, to) in [
        ("line-filter = \"distance\"", "line_filter = \"distance\""),
        ("ignore = [\"NO_OUTLINE\"]", "ignore = [\"NO_OUTLINES\"]"),
    ] {
        assert!(example.contains(from), "{from}");
        write(&root.join("celkit.toml"), &example.replacen(from, to, 1));
        let out = celkit_env(root, &["lint", "assets"], &[]);
        assert_eq!(code(&out), 2);
        shown.push_str(&stderr(&out).replace(&real, "/srv/assets"));
    }
    assert_eq!(shown, errors);
}
