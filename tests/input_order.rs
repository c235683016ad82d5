//! Input order, the same for every command: the arguments in the order
//! given, each folder walked in sorted order, and a file met again (by
//! another spelling, through a folder, or through a symlink) dropped after
//! its first appearance.

use std::path::Path;

use crate::support::files::{celkit_in, symlink};
use crate::support::lint::{grid, write};
use crate::support::report::{json_reports, uris};
use crate::support::texture::rgba8;
use crate::support::{code, stderr};

/// The order every command must follow for [`ARGS`] in the tree [`tree`] builds.
const EXPECTED: [&str; 4] = ["z", "m/a", "m/b", "m/sub/c"];

/// The arguments: a file, a folder, a file of that folder again, the first
/// file again by another spelling and through a symlink.
const ARGS: [&str; 5] = ["z", "m", "m/a", "./z", "link"];

/// `z`, `m/b`, `m/a`, `m/sub/c` and `link` → `z`, each with extension `ext`,
/// written by `make`.
fn tree(dir: &Path, ext: &str, make: impl Fn(&Path, &str)) {
    std::fs::create_dir_all(dir.join("m/sub")).unwrap();
    for name in ["z", "m/b", "m/a", "m/sub/c"] {
        make(dir, &format!("{name}.{ext}"));
    }
    symlink(
        &dir.join(format!("z.{ext}")),
        &dir.join(format!("link.{ext}")),
    );
}

fn with_ext(names: &[&str], ext: &str) -> Vec<String> {
    names
        .iter()
        .map(|n| {
            if *n == "m" {
                n.to_string()
            } else {
                format!("{n}.{ext}")
            }
        })
        .collect()
}

fn strs(args: &[String]) -> Vec<&str> {
    args.iter().map(String::as_str).collect()
}

fn models() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    tree(dir.path(), "gltf", |d, name| {
        write(d, name, vec![grid(2)]);
    });
    dir
}

#[test]
fn info_describes_files_in_input_order() {
    let dir = models();
    let mut args = vec!["info".to_string()];
    args.extend(with_ext(&ARGS, "gltf"));
    args.extend(["--format".into(), "json".into()]);
    let out = celkit_in(dir.path(), &strs(&args));
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let paths: Vec<&str> = doc["assets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a["path"].as_str().unwrap())
        .collect();
    assert_eq!(paths, with_ext(&EXPECTED, "gltf"));
    // The human text follows the same order.
    args.truncate(args.len() - 2);
    let text = String::from_utf8(celkit_in(dir.path(), &strs(&args)).stdout).unwrap();
    let headers: Vec<&str> = text
        .lines()
        .filter_map(|l| l.strip_suffix(" (GLTF)"))
        .collect();
    assert_eq!(headers, with_ext(&EXPECTED, "gltf"));
}

#[test]
fn lint_reports_files_in_input_order() {
    let dir = models();
    let mut args = vec!["lint".to_string()];
    args.extend(with_ext(&ARGS, "gltf"));
    args.extend([
        "--format".into(),
        "json".into(),
        "--jobs".into(),
        "3".into(),
    ]);
    let out = celkit_in(dir.path(), &strs(&args));
    assert_eq!(uris(&json_reports(&out)), with_ext(&EXPECTED, "gltf"));
}

#[test]
fn texcheck_reports_files_in_input_order() {
    let dir = tempfile::tempdir().unwrap();
    tree(dir.path(), "png", |d, name| {
        rgba8(&d.join(name), 8, 8, |_, _| [128, 128, 128, 255]);
    });
    let mut args = vec!["texcheck".to_string()];
    args.extend(with_ext(&ARGS, "png"));
    args.extend(["--format".into(), "json".into()]);
    let out = celkit_in(dir.path(), &strs(&args));
    assert_eq!(uris(&json_reports(&out)), with_ext(&EXPECTED, "png"));
}

#[test]
fn render_renders_files_in_input_order() {
    let dir = models();
    let mut args = vec!["render".to_string()];
    args.extend(with_ext(&ARGS, "gltf"));
    args.extend(["-o".into(), "out".into(), "--size".into(), "16x16".into()]);
    let out = celkit_in(dir.path(), &strs(&args));
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let rendered: Vec<String> = stderr(&out)
        .lines()
        .filter_map(|l| l.split_once(": wrote ").map(|(input, _)| input.to_string()))
        .collect();
    assert_eq!(rendered, with_ext(&EXPECTED, "gltf"));
}
