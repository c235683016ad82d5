//! Finding `celkit.toml`: the working directory, then each folder above
//! it, up to and including the first one that holds `.git` (a repository's
//! root: a config above it belongs to something else) or the filesystem root.

use std::path::{Path, PathBuf};

/// The config file's name.
pub const FILE_NAME: &str = "celkit.toml";

/// The nearest `celkit.toml` at or above `start`, stopping at the first
/// folder that holds `.git` (checked there, not above) or at the root.
pub fn discover(start: &Path) -> Option<PathBuf> {
    for dir in start.ancestors() {
        let candidate = dir.join(FILE_NAME);
        if candidate.is_file() {
            return Some(candidate);
        }
        if dir.join(".git").exists() {
            return None;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_nearest_config_above() {
        let dir = tempfile::tempdir().unwrap();
        let deep = dir.path().join("a/b/c");
        std::fs::create_dir_all(&deep).unwrap();
        std::fs::write(dir.path().join(FILE_NAME), "").unwrap();
        std::fs::write(dir.path().join("a").join(FILE_NAME), "").unwrap();
        assert_eq!(discover(&deep), Some(dir.path().join("a").join(FILE_NAME)));
        assert_eq!(discover(dir.path()), Some(dir.path().join(FILE_NAME)));
    }

    #[test]
    fn stops_at_a_repository_root() {
        let dir = tempfile::tempdir().unwrap();
        let repo = dir.path().join("repo");
        std::fs::create_dir_all(repo.join(".git")).unwrap();
        std::fs::create_dir_all(repo.join("sub")).unwrap();
        std::fs::write(dir.path().join(FILE_NAME), "").unwrap();
        assert_eq!(discover(&repo.join("sub")), None);
        // A worktree or submodule has a `.git` file: the same boundary.
        std::fs::remove_dir(repo.join(".git")).unwrap();
        std::fs::write(repo.join(".git"), "gitdir: elsewhere").unwrap();
        assert_eq!(discover(&repo.join("sub")), None);
        std::fs::write(repo.join(FILE_NAME), "").unwrap();
        assert_eq!(discover(&repo.join("sub")), Some(repo.join(FILE_NAME)));
    }
}
