//! A report's file name as a URI reference (RFC 3986), as SARIF's
//! `artifactLocation.uri` requires: an absolute path becomes a `file://`
//! URI, a relative one a relative reference, each byte outside the path
//! characters percent-encoded (spaces, `#`, `%`, `?`, non-ASCII as UTF-8).

use std::path::Path;

use percent_encoding::{utf8_percent_encode, AsciiSet, CONTROLS};

/// Bytes a path segment may not hold as they are: controls, space, and
/// ASCII outside unreserved, sub-delims, `:`, `@` (and `/`, the separator).
const NOT_IN_PATH: &AsciiSet = &CONTROLS
    .add(b' ')
    .add(b'"')
    .add(b'#')
    .add(b'%')
    .add(b'<')
    .add(b'>')
    .add(b'?')
    .add(b'[')
    .add(b'\\')
    .add(b']')
    .add(b'^')
    .add(b'`')
    .add(b'{')
    .add(b'|')
    .add(b'}');

/// A relative reference whose first segment held a `:` would read as a
/// scheme (`c:model.gltf`), so relative paths encode it too.
const NOT_IN_RELATIVE_PATH: &AsciiSet = &NOT_IN_PATH.add(b':');

/// `path` (as the user named it) as a URI reference: `file:///abs/a%20b.gltf`
/// for an absolute path, `models/a%20b.gltf` for a relative one.
pub fn artifact_uri(path: &str) -> String {
    let slashed = if cfg!(windows) {
        path.replace('\\', "/")
    } else {
        path.to_string()
    };
    if Path::new(path).is_absolute() {
        // A Windows drive path (`C:/x`) gets the leading slash of `file:///C:/x`.
        let rooted = if slashed.starts_with('/') {
            slashed
        } else {
            format!("/{slashed}")
        };
        format!("file://{}", utf8_percent_encode(&rooted, NOT_IN_PATH))
    } else {
        utf8_percent_encode(&slashed, NOT_IN_RELATIVE_PATH).to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths_stay_relative_and_are_encoded() {
        assert_eq!(artifact_uri("models/hero.gltf"), "models/hero.gltf");
        assert_eq!(artifact_uri("../a b/#1.gltf"), "../a%20b/%231.gltf");
        assert_eq!(artifact_uri("c:hero.gltf"), "c%3Ahero.gltf");
        assert_eq!(
            artifact_uri("キャラ/100%.glb"),
            "%E3%82%AD%E3%83%A3%E3%83%A9/100%25.glb"
        );
    }

    #[cfg(unix)]
    #[test]
    fn absolute_paths_become_file_uris() {
        assert_eq!(
            artifact_uri("/srv/assets/hero model.gltf"),
            "file:///srv/assets/hero%20model.gltf"
        );
        assert_eq!(artifact_uri("/tmp/é?.glb"), "file:///tmp/%C3%A9%3F.glb");
    }
}
