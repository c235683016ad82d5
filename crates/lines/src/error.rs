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
    #[error("{origin}: {source}")]
    Parse {
        /// The document, as the caller named it.
        origin: String,
        /// serde's reason.
        source: serde_json::Error,
    },
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// An image could not be read or decoded.
    #[error("{}: {source}", path.display())]
    Image {
        /// The file.
        path: PathBuf,
        /// The decoder's reason.
        source: cel_limits::ImageLimitError,
    },
    /// The scene could not give what the check needs (a texture's image).
    #[error(transparent)]
    Scene(#[from] cel_scene::SceneError),
    /// No primitive of the scene has a line texture to check against.
    #[error("{}: no line texture: no material names one (extras.celkit.{field})", path.display())]
    NoLineTexture {
        /// The scene's file.
        path: PathBuf,
        /// The material extras field that would name it (`ilmTexture` or `lineTexture`).
        field: &'static str,
    },
    /// The UV layout of a primitive covers the texture so many times over
    /// that checking it would take work out of all proportion to the data.
    #[error("{}: {pointer}: {source}", path.display())]
    LayoutTooLarge {
        /// The scene's file.
        path: PathBuf,
        /// JSON pointer of the `TEXCOORD_n` attribute.
        pointer: String,
        /// How far over.
        source: crate::check::footprint::LayoutTooLarge,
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
