//! Writing a loaded [`Scene`] back with some attributes replaced or added,
//! every other part of the document kept as it was.

use std::path::Path;

use crate::{AttributeEdit, Scene, SceneError};

impl Scene {
    /// Writes the scene to `out` (`.gltf` or `.glb`) with `edits` applied.
    pub fn save(&self, edits: &[AttributeEdit], out: &Path) -> Result<(), SceneError> {
        let _ = edits;
        Err(SceneError::Invalid {
            path: out.to_path_buf(),
            pointer: String::new(),
            reason: "writer not written yet".into(),
        })
    }
}
