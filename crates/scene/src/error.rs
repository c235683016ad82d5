//! Load and save errors: each names the file, and the JSON pointer or byte
//! offset where the problem is.

use std::path::PathBuf;

/// Why a glTF asset could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The file (or a file it references) could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The GLB container is malformed.
    #[error("{path}: GLB byte {offset}: {reason}")]
    Glb {
        /// The file.
        path: PathBuf,
        /// Byte offset of the problem.
        offset: u64,
        /// What is wrong.
        reason: String,
    },
    /// The JSON does not parse.
    #[error("{path}: JSON line {line}, column {column}: {reason}")]
    Json {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// serde's message.
        reason: String,
    },
    /// The document parses but is not usable glTF at `pointer`.
    #[error("{path}: {pointer}: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// RFC 6901 JSON pointer.
        pointer: String,
        /// What is wrong.
        reason: String,
    },
    /// The image at `pointer` does not decode.
    #[error("{path}: {}{reason}", place(pointer))]
    Image {
        /// The file.
        path: PathBuf,
        /// RFC 6901 JSON pointer of the image (`/images/N`); empty for an
        /// image file beside the asset (a sidecar texture).
        pointer: String,
        /// Why it does not decode.
        reason: cel_limits::ImageLimitError,
    },
    /// Reading what is at `pointer` would pass the memory budget
    /// ([`crate::LoadOptions::memory`]); nothing was allocated for it.
    #[error("{path}: {}{source}", place(pointer))]
    OverBudget {
        /// The file.
        path: PathBuf,
        /// RFC 6901 JSON pointer of what was being read (empty for the
        /// document itself).
        pointer: String,
        /// The charge that was refused.
        source: cel_limits::OverBudget,
    },
    /// A file the document refers to (a buffer or image URI, a sidecar
    /// texture) resolves outside the asset root, so it is not read.
    #[error("{path}: {pointer}: `{uri}` resolves outside the asset root {root}")]
    OutsideRoot {
        /// The file.
        path: PathBuf,
        /// RFC 6901 JSON pointer of the URI (or of the material, for a sidecar).
        pointer: String,
        /// The URI as written (or the sidecar's file name).
        uri: String,
        /// The asset root.
        root: PathBuf,
    },
    /// A required extension that celkit cannot read.
    #[error("{path}: /extensionsRequired: extension `{extension}` is required but not supported")]
    UnsupportedExtension {
        /// The file.
        path: PathBuf,
        /// The extension name.
        extension: String,
    },
}

/// `pointer: ` for a message, or nothing for an empty pointer (a file
/// beside the asset rather than a place in it).
fn place(pointer: &str) -> String {
    if pointer.is_empty() {
        String::new()
    } else {
        format!("{pointer}: ")
    }
}
