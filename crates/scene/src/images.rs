//! Image bytes and decoding, on request only.

use crate::{Scene, SceneError};

impl Scene {
    /// The encoded bytes of image `index` (file, data URI or buffer view).
    pub fn image_bytes(&self, index: usize) -> Result<Vec<u8>, SceneError> {
        Err(SceneError::Invalid {
            path: self.path.clone(),
            pointer: format!("/images/{index}"),
            reason: "not written yet".into(),
        })
    }

    /// Decodes image `index`.
    pub fn decode_image(&self, index: usize) -> Result<image::DynamicImage, SceneError> {
        let _ = self.image_bytes(index)?;
        unreachable!()
    }

    /// Decodes the image behind glTF texture `texture`.
    pub fn decode_texture(&self, texture: usize) -> Result<image::DynamicImage, SceneError> {
        let source = self
            .textures
            .get(texture)
            .and_then(|t| t.source)
            .ok_or_else(|| SceneError::Invalid {
                path: self.path.clone(),
                pointer: format!("/textures/{texture}"),
                reason: "texture has no image source".into(),
            })?;
        self.decode_image(source)
    }
}
