//! The one error type of the crate: every variant names the file (or preset,
//! or slot) it is about, so the CLI can print one clear sentence.

use std::path::PathBuf;

/// Why a texture could not be read, packed, unpacked, checked or written.
#[derive(Debug, thiserror::Error)]
pub enum TexError {
    /// The file could not be opened, read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The file is not an image this tool reads (unknown or disabled format).
    #[error("{}: unsupported image format ({reason})", path.display())]
    Unsupported {
        /// The file.
        path: PathBuf,
        /// What was found.
        reason: String,
    },
    /// The header says zero width or height.
    #[error("{}: the image is {width}×{height} texels; zero is not a size", path.display())]
    ZeroSize {
        /// The file.
        path: PathBuf,
        /// Header width.
        width: u32,
        /// Header height.
        height: u32,
    },
    /// The header asks for more than the limits allow (checked before decoding).
    #[error(
        "{}: the header says {width}×{height} texels, over the limit of {max_side} per side \
         or {max_texels} texels in all (a corrupt header, or a texture too large to handle)",
        path.display()
    )]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Header width.
        width: u32,
        /// Header height.
        height: u32,
        /// The per-side limit.
        max_side: u32,
        /// The total texel limit.
        max_texels: u64,
    },
    /// The file is larger than any image within the limits could be.
    #[error("{}: the file is {bytes} bytes, more than an image within the size limits can take ({max_bytes})", path.display())]
    FileTooLarge {
        /// The file.
        path: PathBuf,
        /// Its size.
        bytes: u64,
        /// The largest size accepted.
        max_bytes: u64,
    },
    /// Decoding the image would pass the memory budget
    /// ([`crate::ReadLimits::memory`]); nothing was decoded.
    #[error("{}: {source}", path.display())]
    OverBudget {
        /// The file.
        path: PathBuf,
        /// The charge that was refused.
        source: cel_limits::OverBudget,
    },
    /// The pixel data is truncated or corrupt.
    #[error("{}: cannot decode the image: {reason}", path.display())]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// The decoder's message.
        reason: String,
    },
    /// A preset file or built-in name that cannot be used.
    #[error("preset {origin}: {reason}")]
    Preset {
        /// The preset name or file.
        origin: String,
        /// What is wrong, naming the key.
        reason: String,
    },
    /// A slot source asks for a channel the image does not have.
    #[error("{}: slot {slot} reads channel `{channel}`, but the image has no {channel} channel", path.display())]
    MissingChannel {
        /// The file.
        path: PathBuf,
        /// The output slot (`r`, `g`, `b`, `a`).
        slot: char,
        /// The channel asked for.
        channel: String,
    },
    /// A slot with neither an input file nor a constant.
    #[error("slot {slot} ({name}) has no input and the preset gives no constant; pass a file or a constant for it")]
    EmptySlot {
        /// The output slot.
        slot: char,
        /// The slot's name in the preset.
        name: String,
    },
    /// A constant outside [0, 1] or not a number.
    #[error("slot {slot}: constant {value} is not a number in [0, 1]")]
    BadConstant {
        /// The output slot.
        slot: char,
        /// The value given.
        value: f32,
    },
    /// Inputs of different sizes without a resize filter.
    #[error(
        "{}: {width}×{height} texels, but {} is {expected_width}×{expected_height}; \
         give inputs of one size or pass a resize filter",
        path.display(), reference.display()
    )]
    SizeMismatch {
        /// The odd input.
        path: PathBuf,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// The first input, whose size is the target.
        reference: PathBuf,
        /// Target width.
        expected_width: u32,
        /// Target height.
        expected_height: u32,
    },
    /// No slot has an input file, so there is no size to pack at.
    #[error("every slot is a constant; give at least one input file, or a size")]
    NoSize,
    /// An option value that is not allowed.
    #[error("{field}: {reason}")]
    BadOption {
        /// The option field.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// A job-file entry that cannot be used.
    #[error("{origin}{}: {reason}", if pointer.is_empty() { String::new() } else { format!(" at {pointer}") })]
    Job {
        /// The job file.
        origin: String,
        /// RFC 6901 pointer to the entry or key.
        pointer: String,
        /// What is wrong.
        reason: String,
    },
    /// The PNG encoder failed.
    #[error("cannot encode the PNG: {reason}")]
    Encode {
        /// The encoder's message.
        reason: String,
    },
}

impl TexError {
    /// Wraps an I/O error with its file.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        TexError::Io {
            path: path.into(),
            source,
        }
    }
}
