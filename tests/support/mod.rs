//! What every integration test shares: running the built binary, reading
//! its output, finding the bundled samples, and the standard vertex colour.
//! Area-specific helpers live in the submodules.

pub mod build;
pub mod files;
pub mod lines;
pub mod lint;
pub mod mistakes;
pub mod report;
pub mod samples_readme;
pub mod schema;
pub mod texture;

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use cel_profile::{Profile, VertexColor};

/// Runs the built `celkit` with `args` (colour off) and waits for it.
pub fn celkit<S: AsRef<OsStr>>(args: &[S]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_celkit"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("celkit runs")
}

/// The exit code of a finished run.
pub fn code(output: &Output) -> i32 {
    output.status.code().expect("exited")
}

/// Standard error of a run, as text.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Standard output of a run, as text.
pub fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// A path as `&str` (test paths are UTF-8).
pub fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// The bundled `samples/` folder.
pub fn samples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("samples")
}

/// Copies the bundled mistakes sample into `dir` as `name`, with the buffer
/// it refers to, for tests that need it under other names.
pub fn copy_mistakes_sample(dir: &Path, name: &str) {
    let samples = samples_dir();
    let bin = "character_mistakes.bin";
    std::fs::copy(samples.join(bin), dir.join(bin)).expect("copy the sample buffer");
    std::fs::copy(samples.join("character_mistakes.gltf"), dir.join(name))
        .expect("copy the sample");
}

/// The rows of the "## Seeded mistakes" table of `samples/README.md`:
/// `[code, command, pointer, what]`.
pub fn mistake_table() -> Vec<[String; 4]> {
    let readme =
        std::fs::read_to_string(samples_dir().join("README.md")).expect("samples/README.md");
    let section = readme
        .split("## Seeded mistakes")
        .nth(1)
        .expect("a Seeded mistakes section");
    section
        .lines()
        .skip_while(|l| !l.starts_with("| code"))
        .skip(2) // header and rule
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            let cells: Vec<String> = l
                .trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect();
            [
                cells[0].clone(),
                cells[1].clone(),
                cells[2].clone(),
                cells[3].clone(),
            ]
        })
        .collect()
}

/// A file in `samples/`, as a string argument.
pub fn sample(name: &str) -> String {
    samples_dir().join(name).to_string_lossy().into_owned()
}

/// `COLOR_0` at the ggxrd profile's standard values, with outline thickness
/// `outline_thickness` (the standard one is 0.5).
pub fn standard_color(outline_thickness: f32) -> [f32; 4] {
    let layout = Profile::ggxrd().vertex_color;
    let color = VertexColor {
        outline_thickness,
        ..VertexColor::standard(&layout)
    };
    color.to_rgba(&layout)
}

/// Adds `light` as `extras.celkit.light` on the object at JSON pointer `at`
/// (the scene or a node) of the `.gltf` at `path`.
pub fn store_light(path: &Path, at: &str, light: serde_json::Value) {
    let mut doc: serde_json::Value =
        serde_json::from_slice(&std::fs::read(path).expect("the glTF reads")).expect("JSON");
    doc.pointer_mut(at).expect("the object exists")["extras"] =
        serde_json::json!({ "celkit": { "light": light } });
    std::fs::write(path, serde_json::to_vec(&doc).expect("JSON writes")).expect("written");
}

/// Runs the built `celkit` in `dir` with `args` (relative paths are from
/// there), colour off and no `CELKIT_CONFIG` from the test's own
/// environment, plus `env`; for the tests of celkit.toml, walking and the
/// global flags.
pub fn celkit_env<S: AsRef<OsStr>>(dir: &Path, args: &[S], env: &[(&str, &str)]) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_celkit"));
    command
        .current_dir(dir)
        .args(args)
        .env("NO_COLOR", "1")
        .env_remove("CELKIT_CONFIG")
        .env_remove("CLICOLOR_FORCE")
        .env_remove("CLICOLOR");
    for (key, value) in env {
        match *value {
            "" => command.env_remove(key),
            v => command.env(key, v),
        };
    }
    command.output().expect("celkit runs")
}

/// A project folder for celkit.toml tests: a temporary folder with an
/// empty `.git/`, so that looking for celkit.toml stops at it whatever
/// lies above the temporary folder.
pub fn project() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary folder");
    std::fs::create_dir(dir.path().join(".git")).expect("a .git folder");
    dir
}

/// Copies the bundled mistakes sample, with its buffer and textures, into
/// `dir` (created), as `character_mistakes.gltf`.
pub fn copy_mistakes_with_textures(dir: &Path) {
    std::fs::create_dir_all(dir.join("textures")).expect("a folder");
    copy_mistakes_sample(dir, "character_mistakes.gltf");
    for entry in std::fs::read_dir(samples_dir().join("textures")).expect("samples/textures") {
        let path = entry.expect("an entry").path();
        std::fs::copy(&path, dir.join("textures").join(path.file_name().unwrap()))
            .expect("copy a texture");
    }
}

/// The distinct finding codes of each report of a JSON array, in order.
pub fn codes_per_report(json: &str) -> Vec<(String, std::collections::BTreeSet<String>)> {
    let reports: serde_json::Value = serde_json::from_str(json).expect("a JSON array");
    reports
        .as_array()
        .expect("an array")
        .iter()
        .map(|r| {
            let codes = r["issues"]["messages"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|m| m["code"].as_str().unwrap_or_default().to_string())
                .collect();
            (r["uri"].as_str().unwrap_or_default().to_string(), codes)
        })
        .collect()
}
