//! `--depfile FILE`: a Makefile-style depfile of the run, written when it
//! finishes (exit 0 or 1) from the [`guard`]'s record: the outputs it wrote,
//! then every file it read, so make and ninja (`deps = gcc`) rebuild an
//! output exactly when one of its inputs changes. A run that cannot finish
//! (exit 2) leaves no depfile: a stale one is removed, so it never claims a
//! success.

use std::path::{Component, Path, PathBuf};

use anyhow::{bail, Context, Result};

use crate::{common, guard};

/// `path` as a depfile names it: relative to the working directory when it
/// lies inside it (an absolute path from a model's references, say), else
/// as it is.
pub fn relative_to_cwd(path: &Path) -> PathBuf {
    if path.is_relative() {
        return path.to_path_buf();
    }
    let Some(cwd) = std::env::current_dir()
        .ok()
        .and_then(|d| std::fs::canonicalize(d).ok())
    else {
        return path.to_path_buf();
    };
    match path.strip_prefix(&cwd) {
        Ok(rel) if rel.as_os_str().is_empty() => PathBuf::from("."),
        Ok(rel) => rel.to_path_buf(),
        Err(_) => path.to_path_buf(),
    }
}

/// `path` with a leading `./` dropped, as make names a target.
fn tidy(path: &Path) -> PathBuf {
    let mut parts = path.components().peekable();
    while parts.peek() == Some(&Component::CurDir) && path.components().count() > 1 {
        parts.next();
    }
    parts.collect()
}

/// One path escaped for a Makefile rule: `\ ` for a space, `\#` for `#`,
/// `$$` for `$` (what GNU make and ninja's depfile reader both undo).
pub fn escape(path: &Path) -> String {
    let text = tidy(path).to_string_lossy().into_owned();
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            ' ' => out.push_str("\\ "),
            '#' => out.push_str("\\#"),
            '$' => out.push_str("$$"),
            other => out.push(other),
        }
    }
    out
}

/// The depfile text: `out1 out2: in1 in2`, one path a line.
pub fn render(record: &guard::Record) -> String {
    let outputs: Vec<String> = record.written.iter().map(|p| escape(p)).collect();
    let mut text = outputs.join(" ");
    text.push(':');
    for input in &record.read {
        text.push_str(" \\\n  ");
        text.push_str(&escape(&relative_to_cwd(input)));
    }
    text.push('\n');
    text
}

/// Writes the depfile at `path` for a run that finished, from what the run
/// read and wrote (the depfile itself is not one of them).
pub fn write(path: &Path) -> Result<()> {
    let record = guard::record();
    if record.written.is_empty() {
        bail!(
            "--depfile {}: the run wrote no file for it to name (give -o FILE)",
            path.display()
        );
    }
    common::write_atomic(path, render(&record).as_bytes())
        .with_context(|| format!("--depfile {}", path.display()))
}

/// Removes a depfile an earlier run left, so a run that could not finish
/// does not look up to date.
pub fn remove_stale(path: &Path) {
    if path.is_file() {
        let _ = std::fs::remove_file(path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_what_make_reads_specially() {
        assert_eq!(escape(Path::new("my model.gltf")), "my\\ model.gltf");
        assert_eq!(escape(Path::new("a#b$c.png")), "a\\#b$$c.png");
        assert_eq!(escape(Path::new("./out/x.png")), "out/x.png");
    }

    #[test]
    fn names_outputs_then_inputs() {
        let record = guard::Record {
            read: vec![PathBuf::from("m.gltf"), PathBuf::from("tex/a b.png")],
            written: vec![PathBuf::from("out.png"), PathBuf::from("out-lit.png")],
        };
        assert_eq!(
            render(&record),
            "out.png out-lit.png: \\\n  m.gltf \\\n  tex/a\\ b.png\n"
        );
    }
}
