//! Relative URIs for a document saved into another folder: a file the input
//! named relative to its own folder is re-expressed relative to the output's
//! folder (`..` where needed), with `/` separators and the characters that
//! URIs reserve percent-encoded (RFC 3986 §2.1).

use std::path::{Component, Path, PathBuf};

/// `target` relative to `base`; both must be absolute and normalised (real
/// paths, so that `..` climbs the folders that are really there).
pub(crate) fn relative_path(target: &Path, base: &Path) -> PathBuf {
    let t: Vec<Component<'_>> = target.components().collect();
    let b: Vec<Component<'_>> = base.components().collect();
    let common = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut out = PathBuf::new();
    for _ in common..b.len() {
        out.push("..");
    }
    for c in &t[common..] {
        out.push(c.as_os_str());
    }
    out
}

/// A relative path as a glTF URI.
pub(crate) fn path_to_uri(path: &Path) -> String {
    let mut out = String::new();
    for (i, c) in path.components().enumerate() {
        if i > 0 {
            out.push('/');
        }
        for ch in c.as_os_str().to_string_lossy().chars() {
            match ch {
                ' ' | '%' | '#' | '?' | '"' | '<' | '>' | '\\' => {
                    out.push_str(&format!("%{:02X}", ch as u32))
                }
                _ => out.push(ch),
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn climbs_out_of_the_output_folder() {
        let rel = relative_path(Path::new("/a/models/tex/base.png"), Path::new("/a/out"));
        assert_eq!(path_to_uri(&rel), "../models/tex/base.png");
        let rel = relative_path(Path::new("/a/b c.bin"), Path::new("/a"));
        assert_eq!(path_to_uri(&rel), "b%20c.bin");
    }
}
