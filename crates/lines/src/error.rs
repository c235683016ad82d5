//! Why a line texture, curve file or layout could not be used. Each error
//! names the file (when there is one) and the place inside it.

use std::path::PathBuf;

/// Errors of the line tools.
#[derive(Debug, thiserror::Error)]
pub enum LinesError {
    /// A value in a texture spec or curve file that cannot be used; `place`
    /// is a JSON path such as `segments[1].width`.
    #[error("{place}: {reason}")]
    Spec {
        /// Where in the document.
        place: String,
        /// What is wrong and what to do.
        reason: String,
    },
    /// The JSON does not parse into the expected shape (serde names the key, line and column).
    #[error("{0}")]
    Parse(String),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// An image could not be decoded or encoded.
    #[error("{path}: {reason}")]
    Image {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
    /// The triangulation of a closed patch failed.
    #[error("{place}: triangulation failed: {reason}")]
    Triangulation {
        /// The patch.
        place: String,
        /// spade's reason.
        reason: String,
    },
}

impl LinesError {
    /// Shorthand for a [`LinesError::Spec`].
    pub fn spec(place: impl Into<String>, reason: impl Into<String>) -> Self {
        LinesError::Spec {
            place: place.into(),
            reason: reason.into(),
        }
    }
}
