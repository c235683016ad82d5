//! The asset root: the one folder that every file a document refers to
//! (buffer and image URIs, sidecar textures the loader finds) must resolve
//! inside, after percent-decoding and after following symlinks, so that an
//! untrusted asset cannot make celkit read `../../etc/passwd`; and the one
//! way those files are opened: regular files only, checked before the open
//! (a FIFO would block the open, a device such as `/dev/zero` never ends)
//! and again on the open file.

use std::fs::File;
use std::path::{Component, Path, PathBuf};

/// The folder the files of an asset must lie in, held as its real path
/// (absolute, symlinks resolved).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AssetRoot {
    dir: PathBuf,
}

impl AssetRoot {
    /// `dir` as the root; it must be an existing folder.
    ///
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// let root = cel_scene::AssetRoot::new(dir.path()).unwrap();
    /// assert!(root.contains(&dir.path().join("model.bin")));
    /// assert!(!root.contains(&dir.path().join("../model.bin")));
    /// assert!(cel_scene::AssetRoot::new(&dir.path().join("missing")).is_err());
    /// ```
    pub fn new(dir: &Path) -> std::io::Result<AssetRoot> {
        let dir = std::fs::canonicalize(dir)?;
        if !dir.is_dir() {
            return Err(std::io::Error::other("not a folder"));
        }
        Ok(AssetRoot { dir })
    }

    /// The root for `input` when none is given: the current working
    /// directory when the input lies inside it (a pipeline runs from its
    /// repository root, and an output in `build/` may refer to `../src/`);
    /// otherwise `walked`, the folder the input was found in, if any;
    /// otherwise the input's own folder.
    pub fn for_input(input: &Path, walked: Option<&Path>) -> AssetRoot {
        let folder = real_path(parent_or_dot(input));
        let cwd = std::env::current_dir().map(|d| real_path(&d));
        let dir = match (cwd, walked) {
            (Ok(cwd), _) if folder.starts_with(&cwd) => cwd,
            (_, Some(walked)) => real_path(walked),
            _ => folder,
        };
        AssetRoot { dir }
    }

    /// The root folder (its real path).
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// True when `path`, with its symlinks followed, lies inside the root.
    pub fn contains(&self, path: &Path) -> bool {
        real_path(path).starts_with(&self.dir)
    }

    /// The real path of `path` when it lies inside the root, else `None`.
    pub(crate) fn resolve(&self, path: &Path) -> Option<PathBuf> {
        let real = real_path(path);
        real.starts_with(&self.dir).then_some(real)
    }
}

impl AssetRoot {
    /// `uri`, found at `pointer` of the file `from` (a curve file, a
    /// document), as a URI for a document written at `to`: a `data:` URI
    /// as it is; a file URI resolved against `from`'s folder like the
    /// loader resolves one, refused when outside the root, and written
    /// relative to `to`'s folder.
    ///
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// let root = cel_scene::AssetRoot::new(dir.path()).unwrap();
    /// let (from, to) = (dir.path().join("curves.json"), dir.path().join("out/strips.gltf"));
    /// assert_eq!(root.rebase_uri("tex/lines.png", &from, &to, "/texture").unwrap(), "../tex/lines.png");
    /// assert!(root.rebase_uri("../../etc/passwd", &from, &to, "/texture").is_err());
    /// ```
    pub fn rebase_uri(
        &self,
        uri: &str,
        from: &Path,
        to: &Path,
        pointer: &str,
    ) -> Result<String, crate::SceneError> {
        if crate::uri::is_data(uri) {
            return Ok(uri.to_string());
        }
        let f = crate::json::Fields::uncharged(from);
        let path =
            crate::uri::file_path(uri, parent_or_dot(from)).map_err(|r| f.invalid(pointer, r))?;
        let target = self
            .resolve(&path)
            .ok_or_else(|| f.outside_root(pointer, uri, self))?;
        let relative = crate::relative_uri::relative_path(&target, &real_path(parent_or_dot(to)));
        Ok(crate::relative_uri::path_to_uri(&relative))
    }
}

/// The folder of `path`, `.` for a bare name.
pub(crate) fn parent_or_dot(path: &Path) -> &Path {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// `path` made absolute with every symlink followed. A path that does not
/// exist (yet) is resolved as far as it exists; the rest, which cannot hold
/// a symlink, is normalised by its text.
pub(crate) fn real_path(path: &Path) -> PathBuf {
    let path = if path.as_os_str().is_empty() {
        Path::new(".")
    } else {
        path
    };
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    if let Ok(real) = std::fs::canonicalize(&absolute) {
        return real;
    }
    let parts: Vec<Component<'_>> = absolute.components().collect();
    for split in (0..parts.len()).rev() {
        let head: PathBuf = parts[..split].iter().collect();
        let Ok(mut real) = std::fs::canonicalize(&head) else {
            continue;
        };
        for part in &parts[split..] {
            match part {
                Component::ParentDir => {
                    real.pop();
                }
                Component::CurDir => {}
                other => real.push(other.as_os_str()),
            }
        }
        return real;
    }
    absolute
}

/// Opens `path` for reading when it is a regular file. The check comes
/// before the open, so a FIFO (whose open blocks until a writer comes) or a
/// device is never opened, and again on the open file.
pub(crate) fn open_regular(path: &Path) -> std::io::Result<File> {
    let not_regular =
        || std::io::Error::other("not a regular file (FIFOs, devices and folders are not read)");
    if !std::fs::metadata(path)?.is_file() {
        return Err(not_regular());
    }
    let file = File::open(path)?;
    if !file.metadata()?.is_file() {
        return Err(not_regular());
    }
    Ok(file)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_paths_resolve_as_far_as_they_exist() {
        let dir = tempfile::tempdir().unwrap();
        let real = std::fs::canonicalize(dir.path()).unwrap();
        assert_eq!(real_path(&dir.path().join("a/b/../c")), real.join("a/c"));
        assert_eq!(
            real_path(&dir.path().join("missing/../../x")),
            real.parent().unwrap().join("x")
        );
    }

    #[test]
    #[cfg(unix)]
    fn symlinks_are_followed_before_the_containment_check() {
        let dir = tempfile::tempdir().unwrap();
        let inner = dir.path().join("inner");
        std::fs::create_dir(&inner).unwrap();
        std::os::unix::fs::symlink(dir.path(), inner.join("up")).unwrap();
        let root = AssetRoot::new(&inner).unwrap();
        assert!(root.contains(&inner.join("x.bin")));
        assert!(!root.contains(&inner.join("up/x.bin")));
        assert!(!root.contains(&inner.join("up/missing/x.bin")));
    }

    #[test]
    #[cfg(unix)]
    fn devices_and_folders_are_not_opened() {
        for path in ["/dev/zero", "/dev/null", "/"] {
            let e = open_regular(Path::new(path)).unwrap_err().to_string();
            assert!(e.contains("not a regular file"), "{path}: {e}");
        }
    }
}
