//! Expanding the paths of a command line into the files to process
//! (`ignore` crate): folders walked recursively in sorted order, skipping
//! what `.gitignore` (inside a git repository), `.ignore` and
//! `.git/info/exclude` leave out and hidden names, unless `--no-ignore` /
//! `--hidden`; symlinked folders followed under `-L`, with loops reported
//! and skipped; the config's `include`/`exclude` applied to walked files.
//! A folder that cannot be listed is reported and the rest walked; it
//! counts as an unreadable input in the run's summary ([`failures`]).

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use anyhow::{bail, Result};
use cel_config::Config;

use crate::global;

/// Folders of this run that could not be listed, with why.
static FAILED: Mutex<Vec<(PathBuf, String)>> = Mutex::new(Vec::new());

/// The folders this run could not list, in the order met, with the message.
pub fn failures() -> Vec<(PathBuf, String)> {
    FAILED.lock().unwrap_or_else(|e| e.into_inner()).clone()
}

/// Expands files and directories into the list of files to process, in
/// input order: the paths in the order given, each directory walked in
/// sorted order for files whose extension is in `extensions` (lower-case,
/// without the dot); named files are taken as they are. A file met again
/// (the same file by identity, however it is spelled) is dropped after its
/// first appearance.
pub fn collect_inputs(paths: &[PathBuf], extensions: &[&str]) -> Result<Vec<PathBuf>> {
    let has_extension = |path: &Path| {
        path.extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| extensions.contains(&e.to_ascii_lowercase().as_str()))
    };
    let files = collect_matching(paths, &has_extension)?;
    if files.is_empty() {
        bail!(
            "no input files (looked for .{} files)",
            extensions.join(", .")
        );
    }
    Ok(files)
}

/// [`collect_inputs`] for the files that `keep` takes, which may be none.
pub fn collect_matching(paths: &[PathBuf], keep: &dyn Fn(&Path) -> bool) -> Result<Vec<PathBuf>> {
    let config = crate::project::config()?;
    let mut found = Vec::new();
    for path in paths {
        if path.is_dir() {
            walk(path, keep, config, &mut found);
        } else {
            found.push(path.clone());
        }
    }
    // A path that does not resolve (it will be reported unreadable) is known by its text.
    let mut seen = std::collections::HashSet::new();
    Ok(found
        .into_iter()
        .filter(|p| seen.insert(std::fs::canonicalize(p).unwrap_or_else(|_| p.clone())))
        .collect())
}

fn walk(dir: &Path, keep: &dyn Fn(&Path) -> bool, config: Option<&Config>, out: &mut Vec<PathBuf>) {
    let (no_ignore, hidden, follow) = global::walk_flags();
    let mut builder = ignore::WalkBuilder::new(dir);
    builder
        .standard_filters(!no_ignore)
        .hidden(!hidden)
        // Who runs it must not change what a run reads: no per-user excludes.
        .git_global(false)
        .follow_links(follow)
        .sort_by_file_name(|a, b| a.cmp(b));
    for entry in builder.build() {
        let entry = match entry {
            Ok(entry) => entry,
            Err(error) => {
                report(&error, dir);
                continue;
            }
        };
        let path = entry.path();
        if entry.depth() == 0 || path.is_dir() || !keep(path) {
            continue;
        }
        if config.is_some_and(|c| !c.takes(path)) {
            verbose!(
                "celkit: {}: left out by the include/exclude of {}",
                path.display(),
                config
                    .map(|c| c.path().display().to_string())
                    .unwrap_or_default()
            );
            continue;
        }
        out.push(entry.into_path());
    }
}

/// Reports a walking error: a loop as a warning, a folder that cannot be
/// listed as an error the run's exit code shows, anything else (an ignore
/// file that does not parse) as a warning.
fn report(error: &ignore::Error, walked: &Path) {
    let (path, inner) = unwrap(error);
    match inner {
        ignore::Error::Loop { ancestor, child } => log!(
            "celkit: warning: {}: a symlink loop back to {}; not walked again",
            child.display(),
            ancestor.display()
        ),
        ignore::Error::Io(io) => {
            let io = system_error(io);
            let folder = path.unwrap_or(walked).to_path_buf();
            let message = format!("{}: cannot list the folder: {io}", folder.display());
            log!("celkit: error: {message}");
            FAILED
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .push((folder, message));
        }
        _ => log!("celkit: warning: {error}"),
    }
}

/// The system's own error under the walker's wrapping (whose wording
/// repeats the path), or the error as it is.
fn system_error(io: &std::io::Error) -> std::io::Error {
    let mut cause: Option<&(dyn std::error::Error + 'static)> = Some(io);
    while let Some(error) = cause {
        if let Some(code) = error
            .downcast_ref::<std::io::Error>()
            .and_then(|e| e.raw_os_error())
        {
            return std::io::Error::from_raw_os_error(code);
        }
        cause = error.source();
    }
    std::io::Error::new(io.kind(), io.to_string())
}

/// The innermost error and the path it is about.
fn unwrap(error: &ignore::Error) -> (Option<&Path>, &ignore::Error) {
    let mut path = None;
    let mut error = error;
    loop {
        match error {
            ignore::Error::WithPath { path: p, err } => {
                path = Some(p.as_path());
                error = err;
            }
            ignore::Error::WithDepth { err, .. } | ignore::Error::WithLineNumber { err, .. } => {
                error = err;
            }
            other => return (path, other),
        }
    }
}
