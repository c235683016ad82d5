//! Reading `.gltf` / `.glb` into a [`Scene`].

use std::path::Path;

use crate::{Scene, SceneError};

impl Scene {
    /// Reads a `.gltf` (external or `data:` buffers) or `.glb` file.
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        Err(SceneError::Invalid {
            path: path.to_path_buf(),
            pointer: String::new(),
            reason: "loader not written yet".into(),
        })
    }
}
