//! Why a render could not be made: each error names the file and the place.

use std::path::PathBuf;

/// A render failure.
#[derive(Debug, thiserror::Error)]
pub enum PreviewError {
    /// An option is out of range (the CLI maps the field to its flag).
    #[error("option `{field}`: {reason}")]
    Option {
        /// The [`crate::RenderOptions`] field.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// The scene has nothing to draw.
    #[error("{path}: nothing to render: {reason}")]
    Empty {
        /// The model.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// Geometry that cannot be drawn (NaN positions, …).
    #[error("{path}: {pointer}: {reason}")]
    Geometry {
        /// The model.
        path: PathBuf,
        /// JSON pointer of the accessor.
        pointer: String,
        /// What is wrong, with the vertex.
        reason: String,
    },
    /// Rendering the model would pass its memory budget
    /// ([`cel_scene::Scene::memory`]); nothing was allocated for it.
    #[error("{path}: {reason}")]
    Budget {
        /// The model.
        path: PathBuf,
        /// The charge that was refused.
        reason: cel_scene::OverBudget,
    },
    /// A texture could not be read.
    #[error("{path}: {pointer}: {reason}")]
    Texture {
        /// The model (or the sidecar image).
        path: PathBuf,
        /// JSON pointer of the texture reference.
        pointer: String,
        /// The decoder's message.
        reason: String,
    },
    /// A findings report could not be read.
    #[error("{path}: {pointer}: {reason}")]
    Findings {
        /// The report file.
        path: PathBuf,
        /// JSON pointer inside the report.
        pointer: String,
        /// What is wrong.
        reason: String,
    },
    /// The PNG encoder failed.
    #[error("PNG encoding: {0}")]
    Encode(String),
}
