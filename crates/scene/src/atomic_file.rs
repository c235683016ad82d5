//! Atomic file writes: the bytes go to a temporary file in the target's
//! folder, which is renamed over the target, so a reader sees the old file
//! or the new one and never a part. The temporary file is named for its
//! target (`.<name>.<random>.celkit-tmp`) and locked while it is written;
//! a writer first removes the temporary files of its target that a killed
//! writer left (old enough, and not locked by a live one).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

use crate::SceneError;

const TEMP_SUFFIX: &str = ".celkit-tmp";

/// A temporary file younger than this may not be locked yet by its writer.
const STALE_AFTER: Duration = Duration::from_secs(2);

/// Writes `bytes` to `path` through a temporary file and a rename.
pub fn write_file_atomic(path: &Path, bytes: &[u8]) -> Result<(), SceneError> {
    write_atomic(path, bytes, false)
}

/// [`write_file_atomic`], with the file's data synced to disk before the
/// rename when `sync` is set (for a file that a later rename will refer to).
pub(crate) fn write_atomic(path: &Path, bytes: &[u8], sync: bool) -> Result<(), SceneError> {
    let io = |source| SceneError::Io {
        path: path.to_path_buf(),
        source,
    };
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    let prefix = format!(".{name}.");
    remove_stale_temporaries(dir);
    let mut tmp = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(TEMP_SUFFIX)
        .tempfile_in(dir)
        .map_err(io)?;
    // Held until the file is closed: a live writer's file is never swept.
    // Where the file system has no locks, nobody's file is swept.
    tmp.as_file().lock().ok();
    tmp.write_all(bytes).map_err(io)?;
    // A temporary file is created private (0600); the output is an ordinary
    // file, so give it the permissions of the file it replaces, or 0644.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(path)
            .map(|m| m.permissions().mode() & 0o7777)
            .unwrap_or(0o644);
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(mode))
            .map_err(io)?;
    }
    if sync {
        tmp.as_file().sync_data().map_err(io)?;
    }
    tmp.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}

/// The folders swept by this process so far.
static SWEPT: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Removes the temporary files in `dir` that killed writers left, once
/// per process and folder: regular files `.….celkit-tmp` older than
/// [`STALE_AFTER`] that no process holds locked (a lock ends with its
/// process, however it ends).
fn remove_stale_temporaries(dir: &Path) {
    {
        let mut swept = SWEPT.lock().unwrap_or_else(|e| e.into_inner());
        if swept.iter().any(|d| d == dir) {
            return;
        }
        swept.push(dir.to_path_buf());
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if !name.starts_with('.') || !name.ends_with(TEMP_SUFFIX) {
            continue;
        }
        // The entry itself, not a symlink's target.
        let Ok(meta) = entry.metadata() else { continue };
        let age = meta.modified().ok().and_then(|m| m.elapsed().ok());
        if !meta.is_file() || age.is_none_or(|a| a <= STALE_AFTER) {
            continue;
        }
        let unlocked = std::fs::File::open(entry.path()).is_ok_and(|f| f.try_lock().is_ok());
        if unlocked {
            std::fs::remove_file(entry.path()).ok();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn atomic_writes_are_not_left_private() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.bin");
        write_file_atomic(&path, b"x").unwrap();
        assert_eq!(
            std::fs::metadata(&path).unwrap().permissions().mode() & 0o777,
            0o644
        );
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o664)).unwrap();
        write_file_atomic(&path, b"y").unwrap();
        assert_eq!(
            std::fs::metadata(&path).unwrap().permissions().mode() & 0o777,
            0o664
        );
    }

    #[test]
    fn a_killed_writers_temporary_file_is_removed_a_live_ones_is_not() {
        let dir = tempfile::tempdir().unwrap();
        let old = |name: &str| {
            let path = dir.path().join(name);
            let file = std::fs::File::create(&path).unwrap();
            let past = std::time::SystemTime::now() - Duration::from_secs(60);
            file.set_modified(past).unwrap();
            (path, file)
        };
        let (dead, _) = old(".out.png.abc123.celkit-tmp");
        let (live, held) = old(".out.png.def456.celkit-tmp");
        held.lock().unwrap();
        let (other, _) = old(".other.png.abc123.celkit-tmp");
        let (unrelated, _) = old(".hidden-notes");
        let fresh = dir.path().join(".out.png.ghi789.celkit-tmp");
        std::fs::write(&fresh, b"").unwrap();
        write_file_atomic(&dir.path().join("out.png"), b"png").unwrap();
        assert!(!dead.exists(), "left by a killed writer");
        assert!(live.exists(), "a live writer holds it");
        assert!(!other.exists(), "another output's, left by a killed writer");
        assert!(unrelated.exists(), "not a temporary file");
        assert!(fresh.exists(), "too young to judge");
        assert_eq!(std::fs::read(dir.path().join("out.png")).unwrap(), b"png");
    }
}
