//! Cache keys and content hashes: SHA-256 over a labelled text of the
//! celkit build, the command and its options, and the bytes of the inputs.

use std::io::Read;
use std::path::Path;

use anyhow::{Context, Result};
use sha2::{Digest, Sha256};

use crate::invocation::Invocation;

/// A SHA-256 digest in lower-case hex.
pub type Hash = String;

fn hex(digest: &[u8]) -> Hash {
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

/// The hash of `bytes`.
pub fn of_bytes(bytes: &[u8]) -> Hash {
    hex(&Sha256::digest(bytes))
}

/// The hash of the file at `path`, read in pieces.
pub fn of_file(path: &Path) -> Result<Hash> {
    let mut file =
        std::fs::File::open(path).with_context(|| format!("{}: cannot read", path.display()))?;
    let mut hasher = Sha256::new();
    let mut buffer = vec![0u8; 1 << 16];
    loop {
        let n = file
            .read(&mut buffer)
            .with_context(|| format!("{}: cannot read", path.display()))?;
        if n == 0 {
            break;
        }
        hasher.update(&buffer[..n]);
    }
    Ok(hex(&hasher.finalize()))
}

/// Builds a key from labelled parts; the same parts in the same order give
/// the same key on any machine.
#[derive(Clone)]
pub struct KeyBuilder {
    text: String,
}

impl KeyBuilder {
    /// A key of the celkit `build`, the command of `invocation` and its
    /// options except those in `skip`.
    pub fn new(build: &str, invocation: &Invocation, skip: &[&str]) -> KeyBuilder {
        let mut key = KeyBuilder {
            text: String::new(),
        };
        key.part("build", build);
        key.part("command", &invocation.command);
        for (id, values) in invocation.options_without(skip) {
            key.part(&format!("option {id}"), &values.join("\u{1f}"));
        }
        key
    }

    /// Adds a labelled text.
    pub fn part(&mut self, label: &str, value: &str) {
        // Lengths make the text unambiguous whatever the values hold.
        self.text
            .push_str(&format!("{label} {}:{value}\n", value.len()));
    }

    /// Adds a file: its path as given and the hash of its bytes.
    pub fn file(&mut self, label: &str, path: &Path) -> Result<()> {
        let hash = of_file(path)?;
        self.part(label, &format!("{} {hash}", path.display()));
        Ok(())
    }

    /// The key.
    pub fn finish(&self) -> Hash {
        of_bytes(self.text.as_bytes())
    }
}
