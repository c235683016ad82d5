//! glTF URIs (glTF 2.0 spec §3.9 "URIs"): `data:` URIs with base64 payloads,
//! and relative paths, percent-decoded and resolved against the folder of
//! the glTF file.

use std::path::{Path, PathBuf};

use base64::Engine;

/// Where a URI points.
pub(crate) enum Resolved {
    /// The bytes of a `data:` URI.
    Data(Vec<u8>),
    /// A file path.
    File(PathBuf),
}

/// Resolves `uri` against `base_dir`. Errors are plain reasons; the caller names the pointer.
pub(crate) fn resolve(uri: &str, base_dir: &Path) -> Result<Resolved, String> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (header, payload) = rest
            .split_once(',')
            .ok_or_else(|| "data URI has no `,` before its payload".to_string())?;
        if !header.ends_with(";base64") {
            return Err(format!("data URI `data:{header},…` is not base64"));
        }
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(payload.trim_end())
            .map_err(|e| format!("data URI payload is not valid base64: {e}"))?;
        return Ok(Resolved::Data(bytes));
    }
    if uri.contains("://") {
        return Err(format!(
            "URI `{uri}` is not a relative path (remote files are not read)"
        ));
    }
    Ok(Resolved::File(base_dir.join(percent_decode(uri))))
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
        match resolve("data:application/octet-stream;base64,AQID", Path::new(".")).unwrap() {
            Resolved::Data(b) => assert_eq!(b, vec![1, 2, 3]),
            Resolved::File(_) => panic!("expected data"),
        }
        assert!(resolve("data:text/plain,abc", Path::new(".")).is_err());
    }

    #[test]
    fn paths_are_percent_decoded_and_relative() {
        match resolve("my%20file.bin", Path::new("dir")).unwrap() {
            Resolved::File(p) => assert_eq!(p, Path::new("dir/my file.bin")),
            Resolved::Data(_) => panic!("expected a file"),
        }
        assert_eq!(percent_decode("a%2"), "a%2");
        assert_eq!(percent_decode("%"), "%");
    }
}
