//! What every command shares: exit codes, input expansion (`crate::walk`),
//! parallel runs with `--jobs`, colour detection (`crate::global`), checked
//! atomic output files, and the batch summary.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, Context, Result};
use cel_scene::SavePlan;

use crate::guard;

/// Exit code: nothing wrong.
pub const EXIT_OK: u8 = 0;
/// Exit code: findings at error level (or warnings under `--deny warnings`).
pub const EXIT_FINDINGS: u8 = 1;
/// Exit code: an input could not be read, or the command could not run.
pub const EXIT_CANNOT_RUN: u8 = 2;

pub use crate::global::use_color_stdout;
pub use crate::walk::{collect_inputs, collect_matching};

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
/// and returns the exit code: 2 if any file (or a folder walked for files,
/// [`crate::walk::failures`]) was unreadable, 1 if any failed, else 0.
pub fn summarise(results: &[(PathBuf, FileStatus)]) -> ExitCode {
    ExitCode::from(summarise_code(results))
}

/// [`summarise`], with the exit code as a number.
pub fn summarise_code(results: &[(PathBuf, FileStatus)]) -> u8 {
    let mut results = results.to_vec();
    for (folder, _) in crate::walk::failures() {
        results.push((folder, FileStatus::Unreadable));
    }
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
        info!(
            "celkit: {} file(s): {} clean, {} failed, {} unreadable",
            results.len(),
            results.len() - failed.len() - unreadable.len(),
            failed.len(),
            unreadable.len()
        );
        let mut sorted: Vec<_> = failed.iter().chain(unreadable.iter()).collect();
        sorted.sort();
        for path in sorted {
            info!("  failed: {}", path.display());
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
