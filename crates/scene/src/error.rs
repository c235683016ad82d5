//! Load and save errors: each names the file, and the JSON pointer or byte
//! offset where the problem is; and why image bytes did not decode.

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
    #[error("{path}: {pointer}: {reason}")]
    Image {
        /// The file.
        path: PathBuf,
        /// RFC 6901 JSON pointer of the image (`/images/N`).
        pointer: String,
        /// Why it does not decode.
        reason: ImageDecodeError,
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

/// Why encoded image bytes do not decode ([`crate::decode_image_bytes`]).
/// Each message includes its cause, so it reads whole however it is printed.
#[derive(Debug, thiserror::Error)]
pub enum ImageDecodeError {
    /// The bytes could not be read to guess their format.
    #[error("cannot read the image: {0}")]
    Unreadable(std::io::Error),
    /// Not PNG, JPEG, WebP, TGA or BMP.
    #[error("not an image format celkit reads (PNG, JPEG, WebP, TGA, BMP)")]
    UnknownFormat,
    /// The header, which gives the dimensions, does not parse.
    #[error("the image header is unreadable: {0}")]
    Header(image::ImageError),
    /// A side is 0 or larger than [`crate::MAX_IMAGE_SIDE`].
    #[error("image is {width}×{height}; sides must be 1..={max}", max = crate::MAX_IMAGE_SIDE)]
    Size {
        /// Declared width.
        width: u32,
        /// Declared height.
        height: u32,
    },
    /// The header is fine but the data does not decode.
    #[error("the image does not decode (truncated or corrupt?): {0}")]
    Corrupt(image::ImageError),
}
