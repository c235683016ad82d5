//! `--cache DIR`: a content-addressed cache of celkit's outputs, in the
//! manner of ccache's direct mode. A unit of work (one model of a batch, or
//! a whole run of a one-input command) is keyed by the hash of the celkit
//! build, the command and the options that decide its outputs, the files
//! every unit of the run reads (profile, preset) and the bytes of the
//! unit's own input. Its manifest lists every file the unit read with the
//! hash of its bytes, and every output as the hash of its content, kept as
//! a blob. A later unit with the same key whose listed files all hash the
//! same restores the outputs byte for byte and replays what the unit
//! printed; anything else (a changed texture, a missing or corrupt blob, an
//! unreadable manifest) runs the unit again and replaces the entry.
//!
//! Every file in the cache is written through a temporary file and a
//! rename, so runs sharing a cache folder see whole entries or none.

mod key;
mod unit;

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

pub use unit::{whole_run, Done, Reads, Replay, Units};

/// A file and the hash of its bytes.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct FileHash {
    path: PathBuf,
    sha256: key::Hash,
}

/// One unit's entry.
#[derive(Debug, Serialize, Deserialize)]
struct Manifest {
    key: key::Hash,
    inputs: Vec<FileHash>,
    outputs: Vec<FileHash>,
    payload: serde_json::Value,
}

/// A valid entry: its outputs' bytes, verified, and what the unit returned.
pub struct Hit {
    /// Every file the unit read.
    pub inputs: Vec<PathBuf>,
    /// Each output and its bytes.
    pub outputs: Vec<(PathBuf, Vec<u8>)>,
    /// What the unit returned.
    pub payload: serde_json::Value,
}

/// A cache folder.
pub struct Cache {
    dir: PathBuf,
}

impl Cache {
    /// Opens (creating it if missing) the cache in `dir`.
    pub fn open(dir: &Path) -> Result<Cache> {
        let cache = Cache {
            dir: dir.to_path_buf(),
        };
        for sub in ["manifests", "blobs"] {
            let path = cache.dir.join(sub);
            std::fs::create_dir_all(&path)
                .with_context(|| format!("--cache {}: cannot create the folder", path.display()))?;
        }
        Ok(cache)
    }

    /// The folder, as given.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The celkit build: its version and the hash of its own executable, so
    /// a rebuilt binary never reuses an older build's outputs. The hash is
    /// kept in the cache by the executable's path, size, time and inode
    /// (as ccache checks a compiler), so a run hashes its 50 MB only once.
    pub fn build_identity(&self) -> String {
        let version = env!("CARGO_PKG_VERSION");
        let Ok(exe) = std::env::current_exe() else {
            return format!("celkit {version}");
        };
        let stamp = std::fs::metadata(&exe).ok().map(|meta| {
            let modified = meta
                .modified()
                .ok()
                .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok());
            #[cfg(unix)]
            let inode = std::os::unix::fs::MetadataExt::ino(&meta);
            #[cfg(not(unix))]
            let inode = 0u64;
            key::of_bytes(
                format!("{}\n{}\n{modified:?}\n{inode}", exe.display(), meta.len()).as_bytes(),
            )
        });
        let memo = stamp.map(|s| self.dir.join("builds").join(s));
        let known = memo
            .as_ref()
            .and_then(|m| std::fs::read_to_string(m).ok())
            .filter(|h| h.len() == 64 && h.bytes().all(|b| b.is_ascii_hexdigit()));
        let hash = match known {
            Some(hash) => hash,
            None => {
                let hash = key::of_file(&exe).unwrap_or_default();
                if let (Some(memo), false) = (&memo, hash.is_empty()) {
                    let _ = write_file(memo, hash.as_bytes());
                }
                hash
            }
        };
        format!("celkit {version} {hash}")
    }

    fn manifest_path(&self, key: &str) -> PathBuf {
        self.dir
            .join("manifests")
            .join(&key[..2])
            .join(format!("{key}.json"))
    }

    fn blob_path(&self, hash: &str) -> PathBuf {
        self.dir.join("blobs").join(&hash[..2]).join(hash)
    }

    /// The entry of `key`, when every file it lists still hashes as it did
    /// and every blob is whole; `None` for a miss.
    pub fn lookup(&self, key: &str) -> Option<Hit> {
        let text = std::fs::read(self.manifest_path(key)).ok()?;
        let manifest: Manifest = serde_json::from_slice(&text).ok()?;
        if manifest.key != key {
            return None;
        }
        for input in &manifest.inputs {
            if key::of_file(&input.path).ok()? != input.sha256 {
                return None;
            }
        }
        let mut outputs = Vec::new();
        for output in &manifest.outputs {
            let bytes = std::fs::read(self.blob_path(&output.sha256)).ok()?;
            if key::of_bytes(&bytes) != output.sha256 {
                return None;
            }
            outputs.push((output.path.clone(), bytes));
        }
        Some(Hit {
            inputs: manifest.inputs.into_iter().map(|f| f.path).collect(),
            outputs,
            payload: manifest.payload,
        })
    }

    /// Stores the entry of `key`: the unit read `inputs` and wrote
    /// `outputs`, and returned `payload`. Not stored when an input changed
    /// after the unit `started` (its outputs may be of the older bytes).
    pub fn store(
        &self,
        key: &str,
        inputs: &[PathBuf],
        outputs: &[PathBuf],
        payload: serde_json::Value,
        started: SystemTime,
    ) -> Result<bool> {
        let mut listed = Vec::new();
        for input in inputs {
            let modified = std::fs::metadata(input)
                .and_then(|m| m.modified())
                .with_context(|| format!("{}: cannot read", input.display()))?;
            if modified > started {
                return Ok(false);
            }
            listed.push(FileHash {
                path: crate::depfile::relative_to_cwd(input),
                sha256: key::of_file(input)?,
            });
        }
        let mut stored = Vec::new();
        for output in outputs {
            let bytes = std::fs::read(output)
                .with_context(|| format!("{}: cannot read back", output.display()))?;
            let hash = key::of_bytes(&bytes);
            let blob = self.blob_path(&hash);
            // A blob already there is kept only when it is whole.
            if key::of_file(&blob).ok().as_ref() != Some(&hash) {
                write_file(&blob, &bytes)?;
            }
            stored.push(FileHash {
                path: output.clone(),
                sha256: hash,
            });
        }
        let manifest = Manifest {
            key: key.to_string(),
            inputs: listed,
            outputs: stored,
            payload,
        };
        write_file(
            &self.manifest_path(key),
            &serde_json::to_vec_pretty(&manifest)?,
        )?;
        Ok(true)
    }
}

/// Writes a file of the cache: its folder created, through a temporary
/// file and a rename.
fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    }
    cel_scene::write_file_atomic(path, bytes)?;
    Ok(())
}
