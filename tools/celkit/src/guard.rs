//! What one run reads and writes, so that no output lands on a file the
//! run reads (a model, its `.bin` and textures, a findings report, a
//! profile, a preset) and no file is written twice in one run. Files are
//! compared by identity, device and inode after following symlinks, not by
//! path text: `same/model.bin` through a symlinked folder, a symlink to the
//! file or a hard link of it are the file. Every output of every command
//! is checked here, through [`claim`] (`common::write_atomic` and the glTF
//! writers call it).
//!
//! The registry is one per process: a celkit process runs one command.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use anyhow::{bail, Result};

/// A file's identity: device and inode on Unix, the real path elsewhere.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
struct FileId {
    #[cfg(unix)]
    dev_ino: (u64, u64),
    #[cfg(not(unix))]
    real: PathBuf,
}

impl FileId {
    /// The identity of the file at `path` (symlinks followed), if it exists.
    fn of(path: &Path) -> Option<FileId> {
        #[cfg(unix)]
        {
            use std::os::unix::fs::MetadataExt;
            let meta = std::fs::metadata(path).ok()?;
            Some(FileId {
                dev_ino: (meta.dev(), meta.ino()),
            })
        }
        #[cfg(not(unix))]
        {
            Some(FileId {
                real: std::fs::canonicalize(path).ok()?,
            })
        }
    }
}

/// A file the run reads.
struct Read {
    id: FileId,
    /// As the run named it, for messages.
    path: PathBuf,
    /// Named on the command line as an input (`--overwrite` may replace it).
    input: bool,
}

struct Registry {
    reads: Vec<Read>,
    /// Inputs `--overwrite` allows an output to replace.
    replaceable: Vec<FileId>,
    /// Outputs claimed so far: the real folder and the file name.
    claimed: Vec<PathBuf>,
    /// The same outputs as the run named them, in the order claimed.
    written: Vec<PathBuf>,
}

static RUN: Mutex<Registry> = Mutex::new(Registry {
    reads: Vec::new(),
    replaceable: Vec::new(),
    claimed: Vec::new(),
    written: Vec::new(),
});

fn registry() -> std::sync::MutexGuard<'static, Registry> {
    // A panic elsewhere cannot leave the lists half-changed.
    RUN.lock().unwrap_or_else(|e| e.into_inner())
}

fn note(path: &Path, input: bool) {
    if let Some(id) = FileId::of(path) {
        registry().reads.push(Read {
            id,
            path: path.to_path_buf(),
            input,
        });
    }
}

/// Notes an input named on the command line as read by this run.
pub fn reading_input(path: &Path) {
    note(path, true);
}

/// Notes a file the run reads (a model's buffer or texture, a report, a
/// profile or preset file).
pub fn reading(path: &Path) {
    note(path, false);
}

/// Notes `name` as read when it names a file (a `--profile` or `--preset`
/// may also be a built-in name).
pub fn reading_if_file(name: &str) {
    let path = Path::new(name);
    if path.is_file() {
        reading(path);
    }
}

/// Lets outputs replace the input `path` (`--overwrite`).
pub fn allow_replacing(path: &Path) {
    if let Some(id) = FileId::of(path) {
        registry().replaceable.push(id);
    }
}

/// `path` as a folder entry: its folder's real path and its file name.
fn entry(path: &Path) -> Result<PathBuf> {
    let Some(name) = path.file_name() else {
        bail!("{}: is a folder; name the output file", path.display());
    };
    let folder = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let folder = std::fs::canonicalize(folder)
        .unwrap_or_else(|_| std::path::absolute(folder).unwrap_or_else(|_| folder.to_path_buf()));
    Ok(folder.join(name))
}

/// True when the outputs `a` and `b` are one folder entry (the same file
/// name in the same real folder), however they are spelled.
pub fn same_output(a: &Path, b: &Path) -> bool {
    matches!((entry(a), entry(b)), (Ok(x), Ok(y)) if x == y)
}

fn refuse(path: &Path, registry: &Registry) -> Result<()> {
    let text = path.as_os_str().to_string_lossy();
    if path.is_dir() || text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR) {
        bail!("{}: is a folder; name the output file", path.display());
    }
    if let Some(id) = FileId::of(path) {
        if !registry.replaceable.contains(&id) {
            if let Some(read) = registry.reads.iter().find(|r| r.id == id) {
                let hint = if read.input {
                    " (pass --overwrite to allow it)"
                } else {
                    ""
                };
                bail!(
                    "{}: refusing to write over {}, which this run reads{hint}",
                    path.display(),
                    read.path.display()
                );
            }
        }
    }
    Ok(())
}

/// The folder entry of `path` when it may be written: not a folder, not a
/// file this run reads (unless [`allow_replacing`] allowed it), not yet
/// written by this run.
fn writable(path: &Path, registry: &Registry) -> Result<PathBuf> {
    refuse(path, registry)?;
    let entry = entry(path)?;
    if registry.claimed.contains(&entry) {
        bail!(
            "{}: refusing to write it twice in one run (two inputs give this output)",
            path.display()
        );
    }
    Ok(entry)
}

/// Checks that `path` may be written (see [`claim`]) without recording
/// it, to refuse a run before its work rather than after.
pub fn check_output(path: &Path) -> Result<()> {
    writable(path, &registry()).map(|_| ())
}

/// Checks that `path` may be written: not a folder, not a file this run
/// reads (unless [`allow_replacing`] allowed it), not yet written by this
/// run; then records it as written, in one step, so two threads cannot
/// both claim it.
pub fn claim(path: &Path) -> Result<()> {
    let mut registry = registry();
    let entry = writable(path, &registry)?;
    registry.claimed.push(entry);
    registry.written.push(path.to_path_buf());
    Ok(())
}

/// What a run read and wrote, for its depfile and its cache entry.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Record {
    /// Every file read, once each (by identity), as first named, minus
    /// those the run also wrote (a bake in place): the inputs named on the
    /// command line in their order, then the rest sorted (models of a
    /// batch load in parallel, so the order they were noted in is not
    /// the same from run to run).
    pub read: Vec<PathBuf>,
    /// Every output written, sorted, with `.bin` files last (a glTF's
    /// buffers after the `.gltf` a build rule names): outputs of a batch
    /// are written in parallel.
    pub written: Vec<PathBuf>,
}

/// The files this run has read and written so far.
pub fn record() -> Record {
    let registry = registry();
    let written_ids: Vec<FileId> = registry
        .written
        .iter()
        .filter_map(|p| FileId::of(p))
        .collect();
    let mut seen = std::collections::BTreeSet::new();
    let (mut named, mut others) = (Vec::new(), Vec::new());
    for r in &registry.reads {
        if written_ids.contains(&r.id) || !seen.insert(&r.id) {
            continue;
        }
        match r.input {
            true => named.push(r.path.clone()),
            false => others.push(r.path.clone()),
        }
    }
    others.sort();
    named.extend(others);
    let mut written = registry.written.clone();
    written.sort_by_key(|p| (p.extension().is_some_and(|e| e == "bin"), p.clone()));
    Record {
        read: named,
        written,
    }
}
