//! glTF URIs (glTF 2.0 spec §3.9 "URIs"): `data:` URIs with base64
//! payloads, and file references — relative paths and `file://` URIs,
//! percent-decoded, resolved against the folder of the glTF file, and
//! accepted only when they resolve inside the asset root.

use std::path::{Path, PathBuf};

use base64::Engine;

use crate::asset_root::{parent_or_dot, AssetRoot};
use crate::json::Fields;
use crate::SceneError;

/// Where a URI points.
pub(crate) enum Resolved {
    /// The bytes of a `data:` URI.
    Data(Vec<u8>),
    /// A file inside the asset root, by its real path.
    File(PathBuf),
}

/// True for a `data:` URI.
pub(crate) fn is_data(uri: &str) -> bool {
    uri.starts_with("data:")
}

/// The path a file URI names, against `base_dir`; `file://` URIs give their
/// absolute path, other schemes are refused. Errors are plain reasons.
pub(crate) fn file_path(uri: &str, base_dir: &Path) -> Result<PathBuf, String> {
    if let Some(rest) = uri.strip_prefix("file://") {
        // file:///abs/path or file://localhost/abs/path (RFC 8089).
        let path = rest.strip_prefix("localhost").unwrap_or(rest);
        if !path.starts_with('/') {
            return Err(format!(
                "URI `{uri}` names another host (remote files are not read)"
            ));
        }
        return Ok(PathBuf::from(percent_decode(path)));
    }
    if uri.contains("://") {
        return Err(format!(
            "URI `{uri}` is not a relative path (remote files are not read)"
        ));
    }
    Ok(base_dir.join(percent_decode(uri)))
}

/// Resolves `uri`, found at `at` in the document `f` reads, against the
/// document's folder: the bytes of a `data:` URI, or the real path of a
/// file inside `root` (anything else is refused, naming the URI and root).
pub(crate) fn resolve(
    f: Fields<'_>,
    at: &str,
    uri: &str,
    root: &AssetRoot,
) -> Result<Resolved, SceneError> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (header, payload) = rest
            .split_once(',')
            .ok_or_else(|| f.invalid(at, "data URI has no `,` before its payload"))?;
        if !header.ends_with(";base64") {
            return Err(f.invalid(at, format!("data URI `data:{header},…` is not base64")));
        }
        let payload = payload.trim_end();
        f.charge(at, base64::decoded_len_estimate(payload.len()) as u64, 1)?;
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(payload)
            .map_err(|e| f.invalid(at, format!("data URI payload is not valid base64: {e}")))?;
        return Ok(Resolved::Data(bytes));
    }
    let path = file_path(uri, parent_or_dot(f.path)).map_err(|r| f.invalid(at, r))?;
    root.resolve(&path)
        .map(Resolved::File)
        .ok_or_else(|| f.outside_root(at, uri, root))
}

/// Decodes `%XX` escapes; malformed escapes are kept as they are.
pub(crate) fn percent_decode(uri: &str) -> String {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let (Some(h), Some(l)) = (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_uris_decode() {
        let f = Fields::for_tests("a.gltf");
        let root = AssetRoot::for_input(Path::new("a.gltf"), None);
        match resolve(
            f,
            "/buffers/0/uri",
            "data:application/octet-stream;base64,AQID",
            &root,
        ) {
            Ok(Resolved::Data(b)) => assert_eq!(b, vec![1, 2, 3]),
            _ => panic!("expected data"),
        }
        assert!(resolve(f, "/buffers/0/uri", "data:text/plain,abc", &root).is_err());
    }

    #[test]
    fn paths_are_percent_decoded_and_relative() {
        assert_eq!(
            file_path("my%20file.bin", Path::new("dir")).unwrap(),
            Path::new("dir/my file.bin")
        );
        assert_eq!(
            file_path("file:///a/b%20c.bin", Path::new("dir")).unwrap(),
            Path::new("/a/b c.bin")
        );
        assert_eq!(
            file_path("file://localhost/a.bin", Path::new("dir")).unwrap(),
            Path::new("/a.bin")
        );
        assert!(file_path("file://server/a.bin", Path::new("dir")).is_err());
        assert!(file_path("https://example.com/a.bin", Path::new("dir")).is_err());
        assert_eq!(percent_decode("a%2"), "a%2");
        assert_eq!(percent_decode("%"), "%");
        assert_eq!(percent_decode("%2E%2E/x"), "../x");
    }
}
