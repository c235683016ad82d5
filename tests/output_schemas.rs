//! Every JSON document celkit writes carries `schemaVersion` and conforms to
//! its schema in `schemas/` (draft 2020-12, formats checked): `info`, the
//! four checkers' reports, `lines strip`, both bakes and `--version`, run on
//! the bundled samples, on inputs made to fire every rule the samples do not
//! (so each rule's `values` is validated against its declared keys), on an
//! unreadable input, and on the shared third-party assets; and the
//! committed benchmark CSVs, row by row. The checkers' schemas are generated from their rule tables; a test fails when the
//! committed files are stale (`CELKIT_BLESS=1` rewrites them), and the
//! schemas are closed: an undocumented key or code fails validation.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::support::files::{celkit_in, copy_samples};
use crate::support::mistakes;
use crate::support::schema::{assert_conforms, errors_against, schema, schema_errors};
use crate::support::{code, s, samples_dir, stderr};

/// The checkers' schemas: the file in `schemas/` and its content, from the
/// rule tables.
fn checker_schemas() -> Vec<(&'static str, Value)> {
    use cel_report::report_schema;
    vec![
        (
            "lint.schema.json",
            report_schema("lint.schema.json", "lint", cel_lint::RULES, cel_lint::INFO),
        ),
        (
            "texcheck.schema.json",
            report_schema(
                "texcheck.schema.json",
                "texcheck",
                cel_texpack::RULES,
                cel_texpack::INFO,
            ),
        ),
        (
            "lines-check.schema.json",
            report_schema(
                "lines-check.schema.json",
                "lines check",
                cel_lines::RULES,
                cel_lines::INFO,
            ),
        ),
        (
            "sss-derive.schema.json",
            report_schema(
                "sss-derive.schema.json",
                "sss derive",
                cel_texpack::SSS_RULES,
                cel_texpack::SSS_INFO,
            ),
        ),
    ]
}

#[test]
fn the_checker_schemas_are_generated_from_the_rule_tables() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("schemas");
    let bless = std::env::var_os("CELKIT_BLESS").is_some_and(|v| v == "1");
    for (file, generated) in checker_schemas() {
        let text = format!("{}\n", serde_json::to_string_pretty(&generated).unwrap());
        let path = dir.join(file);
        if bless {
            std::fs::write(&path, &text).unwrap();
            continue;
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == text,
            "schemas/{file} is stale: run `CELKIT_BLESS=1 cargo test --test tests output_schemas`"
        );
    }
}

/// Every `*.schema.json` of `schemas/` (the SARIF schema is OASIS's own).
fn celkit_schemas() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("schemas");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".schema.json"))
        .collect();
    names.sort();
    names
}

#[test]
fn every_schema_compiles_and_holds_the_current_schema_version() {
    let names = celkit_schemas();
    for expected in [
        "bake.schema.json",
        "bench-csv.schema.json",
        "config.schema.json",
        "info.schema.json",
        "lines-check.schema.json",
        "lines-strip.schema.json",
        "lint.schema.json",
        "sss-derive.schema.json",
        "texcheck.schema.json",
        "version.schema.json",
    ] {
        assert!(names.iter().any(|n| n == expected), "schemas/{expected}");
    }
    for name in &names {
        let schema = schema(name);
        assert_eq!(
            schema["$schema"], "https://json-schema.org/draft/2020-12/schema",
            "{name}"
        );
        assert_eq!(schema["$id"], cel_report::schema_id(name), "{name}");
        // Compiles (a broken schema panics) and refuses a document of another version.
        let version = schema
            .pointer("/properties/schemaVersion")
            .or_else(|| schema.pointer("/$defs/report/properties/schemaVersion"))
            .unwrap_or_else(|| panic!("{name}: no schemaVersion"));
        assert_eq!(
            version["const"],
            cel_report::SCHEMA_VERSION,
            "{name}: the schemaVersion of this build"
        );
        assert!(
            !schema_errors(name, &serde_json::json!({})).is_empty(),
            "{name}"
        );
    }
}

/// Runs `celkit ARGS` in `dir`, expects exit `codes`, and returns its
/// stdout as JSON after checking it against `schemas/<schema>`.
fn conforming(dir: &Path, args: &[&str], codes: &[i32], schema: &str) -> Value {
    let out = celkit_in(dir, args);
    assert!(
        codes.contains(&code(&out)),
        "{args:?}: exit {} ({codes:?} expected): {}",
        code(&out),
        stderr(&out)
    );
    let doc: Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {}", stderr(&out)));
    assert_conforms(schema, &doc, &format!("{args:?}"));
    doc
}

/// The codes of every message of a checker's reports.
fn codes_of(reports: &Value) -> BTreeSet<String> {
    reports
        .as_array()
        .expect("an array of reports")
        .iter()
        .flat_map(|r| r["issues"]["messages"].as_array().unwrap().clone())
        .map(|m| m["code"].as_str().unwrap().to_string())
        .collect()
}

/// Asserts that every code of `rules` is in `seen`.
fn every_rule_seen<C>(checker: &str, rules: &[cel_report::Rule<C>], seen: &BTreeSet<String>) {
    let missing: Vec<&str> = rules
        .iter()
        .map(|r| r.code)
        .filter(|c| !seen.contains(*c))
        .collect();
    assert!(
        missing.is_empty(),
        "{checker}: no report had {missing:?}, so their values were not validated"
    );
}

#[test]
fn lint_reports_conform_with_every_rule_and_an_unreadable_input() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let mistakes = mistakes::lint_model(dir.path());
    let format = mistakes::color_format_model(dir.path());
    let schema = "lint.schema.json";
    let mut seen = codes_of(&conforming(
        &samples,
        &["lint", ".", "--format", "json"],
        &[1],
        schema,
    ));
    let fixtures = conforming(
        dir.path(),
        &[
            "lint",
            s(&mistakes),
            s(&format),
            "gone.gltf",
            "--format",
            "json",
        ],
        &[2],
        schema,
    );
    assert_eq!(fixtures[2]["issues"]["messages"][0]["code"], "IO_ERROR");
    seen.extend(codes_of(&fixtures));
    every_rule_seen("lint", cel_lint::RULES, &seen);
}

#[test]
fn texcheck_reports_conform_with_every_rule() {
    let dir = tempfile::tempdir().unwrap();
    let schema = "texcheck.schema.json";
    let textures = samples_dir().join("textures");
    let mut seen = codes_of(&conforming(
        &textures,
        &["texcheck", "ilm.png", "ilm_lines.png", "--format", "json"],
        &[0, 1],
        schema,
    ));
    let mut args = vec!["texcheck".to_string()];
    args.extend(mistakes::ilm_textures(dir.path()));
    args.extend(["--format", "json"].map(String::from));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    seen.extend(codes_of(&conforming(dir.path(), &args, &[1], schema)));
    let orm = mistakes::orm_texture(dir.path());
    seen.extend(codes_of(&conforming(
        dir.path(),
        &["texcheck", &orm, "--preset", "orm", "--format", "json"],
        &[1],
        schema,
    )));
    every_rule_seen("texcheck", cel_texpack::RULES, &seen);
}

#[test]
fn lines_check_reports_conform_with_every_rule() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(&dir.path().join("copy"));
    let schema = "lines-check.schema.json";
    let mut seen = codes_of(&conforming(
        &samples,
        &["lines", "check", ".", "--format", "json"],
        &[0],
        schema,
    ));
    let model = mistakes::lines_model(dir.path());
    seen.extend(codes_of(&conforming(
        dir.path(),
        &["lines", "check", s(&model), "--format", "json"],
        &[1],
        schema,
    )));
    every_rule_seen("lines check", cel_lines::RULES, &seen);
}

#[test]
fn sss_derive_reports_conform_with_and_without_a_clamp() {
    let dir = tempfile::tempdir().unwrap();
    let schema = "sss-derive.schema.json";
    let textures = samples_dir().join("textures");
    let out = dir.path().join("sss.png");
    let sample = conforming(
        &textures,
        &[
            "sss",
            "derive",
            "--base",
            "base.png",
            "--shadow",
            "shadow_design.png",
            "--ambient",
            "#8080a0",
            "-o",
            s(&out),
            "--format",
            "json",
        ],
        &[0, 1],
        schema,
    );
    let (base, design) = mistakes::sss_inputs(dir.path());
    let clamped = conforming(
        dir.path(),
        &[
            "sss",
            "derive",
            "--base",
            &base,
            "--shadow",
            &design,
            "--ambient",
            "#ffffff",
            "-o",
            "clamped.png",
            "--format",
            "json",
        ],
        &[1],
        schema,
    );
    let mut seen = codes_of(&sample);
    seen.extend(codes_of(&clamped));
    every_rule_seen("sss derive", cel_texpack::SSS_RULES, &seen);
    assert!(clamped[0]["info"]["clampedTexels"].as_u64().unwrap() > 0);
}

#[test]
fn info_conforms_on_the_samples_and_an_unreadable_input() {
    let doc = conforming(
        &samples_dir(),
        &["info", ".", "gone.glb", "--format", "json"],
        &[2],
        "info.schema.json",
    );
    let assets = doc["assets"].as_array().unwrap();
    assert_eq!(assets.len(), 3, "two samples and the unreadable file");
    assert!(assets[2]["error"].as_str().unwrap().contains("gone.glb"));
}

#[test]
fn lines_strip_summary_conforms() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let doc = conforming(
        &samples,
        &[
            "lines",
            "strip",
            "curves.json",
            "-o",
            "strips.gltf",
            "--format",
            "json",
        ],
        &[0],
        "lines-strip.schema.json",
    );
    assert!(!doc["meshes"].as_array().unwrap().is_empty());
}

#[test]
fn bake_summaries_conform_and_name_what_was_written() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let schema = "bake.schema.json";
    let outline = conforming(
        &samples,
        &[
            "bake",
            "outline-normals",
            "character_mistakes.gltf",
            "-o",
            "out/outlined.gltf",
            "--format",
            "json",
        ],
        &[0],
        schema,
    );
    let written = outline["written"].as_array().unwrap();
    assert_eq!(written.last().unwrap(), "out/outlined.gltf");
    for file in written {
        assert!(samples.join(file.as_str().unwrap()).is_file(), "{file}");
    }
    assert!(outline["edited"]
        .as_array()
        .unwrap()
        .iter()
        .all(|e| e["attribute"] == "_OUTLINE_NORMAL"));
    let srgb = conforming(
        &samples,
        &[
            "bake",
            "fix-srgb",
            "character_mistakes.gltf",
            "-o",
            "out/fixed.gltf",
            "--format",
            "json",
        ],
        &[0],
        schema,
    );
    let edited = srgb["edited"].as_array().unwrap();
    assert!(!edited.is_empty());
    assert!(edited
        .iter()
        .all(|e| !e["channels"].as_array().unwrap().is_empty()));
}

/// The SHA-256 of a file, lowercase hex, by `sha256sum`'s algorithm.
fn sha256_of(path: &Path) -> String {
    use sha2::Digest;
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    sha2::Sha256::digest(&bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// `(name, sha256)` of every `*.json` in `dir`, sorted by name.
fn hashes_in(dir: &Path) -> Vec<(String, String)> {
    let mut all: Vec<(String, String)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            (name, sha256_of(&p))
        })
        .collect();
    all.sort();
    all
}

/// The `(name, sha256)` pairs of a `profiles` or `presets` list, sorted.
fn hashes_listed(list: &Value) -> Vec<(String, String)> {
    let mut all: Vec<(String, String)> = list
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["name"].as_str().unwrap().to_string(),
                e["sha256"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    all.sort();
    all
}

/// The commit of the checkout, if this is one and `git` is installed.
fn checkout_commit() -> Option<String> {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = std::process::Command::new("git")
        .args(["-C", root, "rev-parse", "HEAD"])
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

#[test]
fn version_json_names_the_build_and_hashes_every_built_in() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = conforming(
        root,
        &["--version", "--format", "json"],
        &[0],
        "version.schema.json",
    );
    assert_eq!(doc["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(doc["buildProfile"], "debug", "the tests run a debug build");
    match checkout_commit() {
        Some(commit) => assert_eq!(doc["gitCommit"], commit.as_str()),
        None => eprintln!(
            "not a git checkout: gitCommit {} not compared",
            doc["gitCommit"]
        ),
    }
    assert_eq!(
        hashes_listed(&doc["profiles"]),
        hashes_in(&root.join("crates/profile/profiles"))
    );
    assert_eq!(
        hashes_listed(&doc["presets"]),
        hashes_in(&root.join("crates/texpack/presets"))
    );
    // The plain flag keeps clap's one line, and `--format` alone is refused.
    for flag in ["--version", "-V"] {
        let out = celkit_in(root, &[flag]);
        assert_eq!(code(&out), 0);
        assert_eq!(
            String::from_utf8_lossy(&out.stdout),
            format!("celkit {}\n", env!("CARGO_PKG_VERSION"))
        );
    }
    assert_eq!(code(&celkit_in(root, &["--format", "json"])), 2);
    assert_eq!(code(&celkit_in(root, &[])), 2);
}

#[test]
fn the_schemas_are_closed_an_undocumented_value_key_or_code_fails() {
    let samples = samples_dir();
    let schema = "lint.schema.json";
    let reports = conforming(
        &samples,
        &["lint", "character_mistakes.gltf", "--format", "json"],
        &[1],
        schema,
    );
    let message = "/0/issues/messages/0";
    assert!(reports.pointer(&format!("{message}/values")).is_some());
    let broken = |edit: &dyn Fn(&mut Value)| -> Vec<String> {
        let mut copy = reports.clone();
        edit(copy.pointer_mut(message).unwrap());
        schema_errors(schema, &copy)
    };
    let errors = broken(&|m| m["values"]["undocumented"] = 1.into());
    assert!(
        errors.iter().any(|e| e.contains("undocumented")),
        "an extra value key passed: {errors:?}"
    );
    let errors = broken(&|m| {
        let values = m["values"].as_object_mut().unwrap();
        let first = values.keys().next().unwrap().clone();
        values.remove(&first);
    });
    assert!(!errors.is_empty(), "a missing value key passed");
    assert!(!broken(&|m| m["code"] = "NOT_A_RULE".into()).is_empty());
    assert!(!broken(&|m| m["extra"] = true.into()).is_empty());
    let mut old = reports.clone();
    old[0]["schemaVersion"] = (cel_report::SCHEMA_VERSION + 1).into();
    assert!(
        !schema_errors(schema, &old).is_empty(),
        "another version passed"
    );
    let mut info = reports.clone();
    info[0]["info"]["primitives"][0]["undocumented"] = 1.into();
    assert!(
        !schema_errors(schema, &info).is_empty(),
        "an extra info key passed"
    );
}

/// The models of the shared assets folder, as `(folder, paths)` relative to it.
fn shared_models(assets: &Path) -> (PathBuf, Vec<String>) {
    let models = assets.join("models");
    let mut files = Vec::new();
    let mut stack = vec![models.clone()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "gltf" || e == "glb") {
                let rel = path.strip_prefix(&models).unwrap();
                files.push(rel.to_string_lossy().into_owned());
            }
        }
    }
    files.sort();
    (models, files)
}

#[test]
fn outputs_on_the_shared_assets_conform() {
    let assets =
        cel_testassets::assets_or_skip!("output_schemas::outputs_on_the_shared_assets_conform");
    let (models, files) = shared_models(&assets);
    assert!(files.len() >= 20, "{} models", files.len());
    let run = |command: &[&str], codes: &[i32], schema: &str| -> Value {
        let mut args: Vec<&str> = command.to_vec();
        args.extend(files.iter().map(String::as_str));
        args.extend(["--format", "json"]);
        conforming(&models, &args, codes, schema)
    };
    let info = run(&["info"], &[0, 2], "info.schema.json");
    assert_eq!(info["assets"].as_array().unwrap().len(), files.len());
    let lint = run(&["lint"], &[1, 2], "lint.schema.json");
    assert_eq!(lint.as_array().unwrap().len(), files.len());
    // Most of these models have no line texture: those reports are their error.
    let lines = run(&["lines", "check"], &[0, 1, 2], "lines-check.schema.json");
    assert_eq!(lines.as_array().unwrap().len(), files.len());
    // Their textures, read as ilm and as ORM textures.
    for preset in ["ggxrd-ilm", "orm"] {
        let textures = conforming(
            &models,
            &["texcheck", ".", "--preset", preset, "--format", "json"],
            &[0, 1, 2],
            "texcheck.schema.json",
        );
        assert!(textures.as_array().unwrap().len() >= 10, "{preset}");
    }
}

/// Every `*.csv` below `dir`, sorted.
fn csv_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            found.extend(csv_files(&path));
        } else if path.extension().is_some_and(|e| e == "csv") {
            found.push(path);
        }
    }
    found.sort();
    found
}

/// One CSV cell as the bench schema reads it: null when empty, a number
/// in a numeric column, else the text.
fn cell(text: &str, column: &Value) -> Value {
    let numeric = column["type"]
        .as_array()
        .map_or_else(|| vec![column["type"].clone()], Clone::clone)
        .iter()
        .any(|t| t == "number" || t == "integer")
        || column["const"].is_number();
    match text.parse::<f64>() {
        _ if text.is_empty() => Value::Null,
        Ok(n) if numeric && n.fract() == 0.0 && n.abs() < 1e15 => (n as i64).into(),
        Ok(n) if numeric => n.into(),
        _ => text.into(),
    }
}

#[test]
fn the_committed_bench_csv_files_conform() {
    let bench = schema("bench-csv.schema.json");
    let kinds = bench["$defs"].as_object().unwrap();
    let files = csv_files(&Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/bench"));
    assert!(files.len() >= 8, "{files:?}");
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let (name, row) = kinds
            .iter()
            .find(|(_, def)| def["required"] == serde_json::json!(header))
            .unwrap_or_else(|| panic!("{}: no kind has the header {header:?}", file.display()));
        let mut standalone = row.clone();
        standalone["$schema"] = bench["$schema"].clone();
        for (n, line) in lines.enumerate() {
            let object: serde_json::Map<String, Value> = header
                .iter()
                .zip(line.split(','))
                .map(|(c, t)| (c.to_string(), cell(t, &row["properties"][c])))
                .collect();
            let errors = errors_against(&standalone, name, &Value::Object(object));
            assert!(
                errors.is_empty(),
                "{} row {}: {}",
                file.display(),
                n + 2,
                errors.join("; ")
            );
        }
    }
}

#[test]
fn config_conforms_with_and_without_a_celkit_toml() {
    let dir = crate::support::project();
    // No celkit.toml: every setting is a default, and `config` is null.
    let bare = conforming(
        dir.path(),
        &["config", "--format", "json"],
        &[0],
        "config.schema.json",
    );
    assert_eq!(bare["config"], Value::Null);
    std::fs::write(
        dir.path().join("celkit.toml"),
        "profile = \"ggxrd-scaled\"\n[rules]\nignore = [\"NO_OUTLINE\"]\n[render]\nssaa = 16\n",
    )
    .expect("celkit.toml written");
    let doc = conforming(
        dir.path(),
        &[
            "config",
            "props/crate.gltf",
            "--format",
            "json",
            "--profile",
            "ggxrd",
        ],
        &[0],
        "config.schema.json",
    );
    let source = |key: &str| {
        doc["settings"]
            .as_array()
            .expect("settings")
            .iter()
            .find(|e| e["key"] == key)
            .unwrap_or_else(|| panic!("{key} listed"))
            .clone()
    };
    assert_eq!(source("profile")["source"], "flag");
    assert_eq!(source("render.ssaa")["source"], "file");
    assert_eq!(source("render.ssaa")["line"], 5);
    assert_eq!(
        source("rules.ignore")["value"],
        serde_json::json!(["NO_OUTLINE"])
    );
}
