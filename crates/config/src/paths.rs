//! Paths as the user wrote them, made absolute without touching the disk.

use std::path::{Component, Path, PathBuf};

/// `path` made absolute against the working directory, with `.` and `..`
/// taken by their text (symlinks are not followed).
pub fn lexical_absolute(path: &Path) -> PathBuf {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut out = PathBuf::new();
    for part in absolute.components() {
        match part {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    out
}
