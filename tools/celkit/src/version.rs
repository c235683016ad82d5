//! `celkit --version`: the version line, or with `--format json` the build
//! as a document: version, git commit, build profile, and the SHA-256 of
//! every built-in profile and pack preset as compiled in, so a pipeline can
//! tell whether two builds judge assets by the same conventions.

use std::process::ExitCode;

use anyhow::Result;
use cel_profile::Profile;
use cel_texpack::Preset;
use serde_json::{json, Value};
use sha2::{Digest, Sha256};

use crate::common;

/// `--format` of `celkit --version`.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum VersionFormat {
    /// `celkit 0.1.0`.
    Human,
    /// The build as one JSON document.
    Json,
}

/// The lowercase hex SHA-256 of `text`.
fn sha256(text: &str) -> String {
    Sha256::digest(text.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Each `(name, source)` as `{name, sha256}`, in the order given.
fn hashed(sources: &[(&str, &str)]) -> Vec<Value> {
    sources
        .iter()
        .map(|(name, text)| json!({ "name": name, "sha256": sha256(text) }))
        .collect()
}

/// The document of `celkit --version --format json`.
pub fn document() -> Value {
    json!({
        "schemaVersion": cel_report::SCHEMA_VERSION,
        "name": env!("CARGO_PKG_NAME"),
        "version": env!("CARGO_PKG_VERSION"),
        "gitCommit": env!("CELKIT_GIT_COMMIT"),
        "buildProfile": env!("CELKIT_BUILD_PROFILE"),
        "profiles": hashed(Profile::builtin_sources()),
        "presets": hashed(Preset::builtin_sources()),
    })
}

/// Prints the version in `format`.
pub fn run(format: VersionFormat) -> Result<ExitCode> {
    let text = match format {
        VersionFormat::Human => {
            format!("{} {}\n", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION"))
        }
        VersionFormat::Json => {
            let mut text = serde_json::to_string_pretty(&document())?;
            text.push('\n');
            text
        }
    };
    common::emit(None, &text)?;
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hash_is_sha256_of_the_compiled_text() {
        // SHA-256 of "abc" (FIPS 180-2, appendix B.1).
        assert_eq!(
            sha256("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        let doc = document();
        assert_eq!(
            doc["profiles"].as_array().unwrap().len(),
            Profile::builtin_names().len()
        );
        assert_eq!(doc["presets"][0]["name"], Preset::builtin_names()[0]);
    }
}
