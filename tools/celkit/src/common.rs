//! What every command shares: exit codes, input expansion, parallel runs
//! with `--jobs`, colour detection, checked atomic output files, and the
//! batch summary.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Context, Result};
use cel_scene::SavePlan;

use crate::guard;

/// Exit code: nothing wrong.
pub const EXIT_OK: u8 = 0;
/// Exit code: findings at error level (or warnings under `--deny warnings`).
pub const EXIT_FINDINGS: u8 = 1;
/// Exit code: an input could not be read, or the command could not run.
pub const EXIT_CANNOT_RUN: u8 = 2;

/// Colour on stdout only for a terminal and when `NO_COLOR` is unset.
pub fn use_color_stdout() -> bool {
    std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty()) && std::io::stdout().is_terminal()
}

/// Expands files and directories into the list of files to process, in
/// input order: the paths in the order given, each directory walked
/// recursively in sorted order for files whose extension is in
/// `extensions` (lower-case, without the dot); named files are taken as
/// they are. A file met again (the same file by identity, however it is
/// spelled) is dropped after its first appearance.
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
    let mut found = Vec::new();
    for path in paths {
        if path.is_dir() {
            walk(path, keep, &mut found)
                .with_context(|| format!("{}: cannot list the directory", path.display()))?;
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

fn walk(dir: &Path, keep: &dyn Fn(&Path) -> bool, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut entries: Vec<_> = std::fs::read_dir(dir)?.collect::<std::io::Result<_>>()?;
    entries.sort_by_key(|e| e.path());
    for entry in entries {
        let path = entry.path();
        if entry.file_type()?.is_dir() {
            walk(&path, keep, out)?;
        } else if keep(&path) {
            out.push(path);
        }
    }
    Ok(())
}

/// Runs `job` over `items` on `jobs` threads (0 = one per core), keeping the
/// input order in the result so output never depends on scheduling.
pub fn run_parallel<I, T, F>(items: &[I], jobs: usize, job: F) -> Vec<T>
where
    I: Sync,
    T: Send,
    F: Fn(&I) -> T + Sync + Send,
{
    use rayon::prelude::*;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build();
    match pool {
        Ok(pool) => pool.install(|| items.par_iter().map(&job).collect()),
        Err(_) => items.iter().map(job).collect(),
    }
}

/// Creates the folder `path` goes in, if it is missing.
fn create_parent(path: &Path) -> Result<()> {
    if let Some(dir) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    }
    Ok(())
}

/// Writes `bytes` to `path` through a temporary file in the same folder and
/// a rename, so a failure never leaves a half-written file; creates the
/// folder. Refused when `path` is a folder, a file this run reads, or
/// already written by this run (see [`guard`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    guard::claim(path)?;
    create_parent(path)?;
    cel_scene::write_file_atomic(path, bytes)?;
    Ok(())
}

/// Writes the files of a glTF save (a `.gltf` and its new `.bin`, or a
/// `.glb`), each checked as [`write_atomic`] checks one, the `.gltf` last.
pub fn write_plan(plan: &SavePlan) -> Result<()> {
    for path in plan.paths() {
        guard::claim(path)?;
    }
    if let Some(path) = plan.paths().last() {
        create_parent(path)?;
    }
    plan.write().map_err(|e| anyhow!(e))
}

/// Notes `inputs` (named on the command line) as read by this run, and
/// checks `outputs` against every file noted so far, before the work
/// starts; with `overwrite`, an output may replace one of `inputs`.
pub fn refuse_outputs_over(inputs: &[&Path], outputs: &[&Path], overwrite: bool) -> Result<()> {
    for input in inputs {
        guard::reading_input(input);
        if overwrite {
            guard::allow_replacing(input);
        }
    }
    outputs.iter().try_for_each(|o| guard::check_output(o))
}

/// Writes `text` to `-o FILE` (atomically) or to stdout. A reader that
/// closed stdout early (`celkit lint … | head`) is not an error: the rest is
/// dropped without a message and the exit code stays what the run decided.
pub fn emit(output: Option<&Path>, text: &str) -> Result<()> {
    match output {
        Some(path) => write_atomic(path, text.as_bytes()),
        None => {
            let mut stdout = std::io::stdout().lock();
            match stdout
                .write_all(text.as_bytes())
                .and_then(|_| stdout.flush())
            {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    Err(e).context("cannot write to stdout")
                }
                _ => Ok(()),
            }
        }
    }
}

/// How one file of a batch ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum FileStatus {
    /// Clean.
    Ok,
    /// Findings at a failing level.
    Failed,
    /// Could not be read.
    Unreadable,
}

/// Prints the one summary line of a batch on stderr, failing files sorted,
/// and returns the exit code: 2 if any file was unreadable, 1 if any failed, else 0.
pub fn summarise(results: &[(PathBuf, FileStatus)]) -> ExitCode {
    ExitCode::from(summarise_code(results))
}

/// [`summarise`], with the exit code as a number.
pub fn summarise_code(results: &[(PathBuf, FileStatus)]) -> u8 {
    let failed: Vec<_> = results
        .iter()
        .filter(|(_, s)| *s == FileStatus::Failed)
        .map(|(p, _)| p)
        .collect();
    let unreadable: Vec<_> = results
        .iter()
        .filter(|(_, s)| *s == FileStatus::Unreadable)
        .map(|(p, _)| p)
        .collect();
    if results.len() > 1 {
        log!(
            "celkit: {} file(s): {} clean, {} failed, {} unreadable",
            results.len(),
            results.len() - failed.len() - unreadable.len(),
            failed.len(),
            unreadable.len()
        );
        let mut sorted: Vec<_> = failed.iter().chain(unreadable.iter()).collect();
        sorted.sort();
        for path in sorted {
            log!("  failed: {}", path.display());
        }
    }
    if !unreadable.is_empty() {
        EXIT_CANNOT_RUN
    } else if !failed.is_empty() {
        EXIT_FINDINGS
    } else {
        EXIT_OK
    }
}

/// `name` as a file, when it names one (a `--profile` or `--preset` may
/// also be a built-in name): an input every unit of a cached run reads.
pub fn named_file(name: &str) -> Option<&Path> {
    let path = Path::new(name);
    path.is_file().then_some(path)
}
