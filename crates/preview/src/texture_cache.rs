//! Every image of a scene decoded once, however many materials and roles
//! use it: the texels are kept as decoded (8-bit, or 16-bit where the source
//! is), shared between a colour view (sRGB) and a data view, and each mip
//! chain is made once per image and view (its levels are built on first use).
//! What the texels and mip chains take is charged to the scene's memory
//! budget before they are made ([`cel_scene::Scene::memory`]).

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use cel_sampling::{MipChain, Texture};
use cel_scene::Meter;
use image::DynamicImage;

/// Where a texture's image comes from.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(crate) enum ImageKey {
    /// glTF image `index`.
    Image(usize),
    /// A sidecar file next to the base colour.
    Sidecar(PathBuf),
}

/// The decoded images of one scene and their views.
#[derive(Default)]
pub(crate) struct TextureCache {
    decoded: HashMap<ImageKey, Texture>,
    views: HashMap<(ImageKey, bool), Arc<Texture>>,
    mips: HashMap<(ImageKey, bool), Arc<MipChain>>,
}

/// Bytes [`stored`] keeps for `image`: 4 a texel, 8 above 8 bits a channel.
fn stored_bytes(image: &DynamicImage) -> u64 {
    let colour = image.color();
    let bits = 8 * colour.bytes_per_pixel() / colour.channel_count().max(1);
    let per_texel = if bits > 8 { 8 } else { 4 };
    u64::from(image.width()) * u64::from(image.height()) * per_texel
}

/// Texels as the image holds them: RGBA8 for 8-bit images, RGBA16 for
/// images with more bits a channel. `None` for an empty image.
fn stored(image: DynamicImage) -> Option<Texture> {
    let (w, h) = (image.width(), image.height());
    let colour = image.color();
    let bits = 8 * colour.bytes_per_pixel() / colour.channel_count().max(1);
    match image {
        DynamicImage::ImageRgba8(rgba) => Texture::from_rgba8_vec(w, h, rgba.into_raw(), false),
        image if bits > 8 => Texture::from_rgba16_vec(w, h, image.into_rgba16().into_raw(), false),
        image => Texture::from_rgba8_vec(w, h, image.into_rgba8().into_raw(), false),
    }
}

impl TextureCache {
    /// The texture of `key` read with or without the sRGB curve, decoding
    /// the image with `decode` the first time any view of it is asked for.
    /// The decoder charges `meter` for the decoded image; converting it to
    /// stored texels charges (or gives back) the difference. `Err` carries
    /// the decoder's reason, the budget's, or "empty image".
    pub(crate) fn view<E: ToString>(
        &mut self,
        meter: &Meter,
        key: &ImageKey,
        srgb: bool,
        decode: impl FnOnce() -> Result<DynamicImage, E>,
    ) -> Result<Arc<Texture>, String> {
        if let Some(view) = self.views.get(&(key.clone(), srgb)) {
            return Ok(view.clone());
        }
        if !self.decoded.contains_key(key) {
            let image = decode().map_err(|e| e.to_string())?;
            let (width, height) = (image.width(), image.height());
            let decoded = image.as_bytes().len() as u64;
            // 8-bit RGBA is stored in the decoded buffer itself, under the
            // decoder's charge; any other layout is converted into a new
            // buffer, charged first, and the decoded image given back.
            let in_place = matches!(image, DynamicImage::ImageRgba8(_));
            let converted = if in_place { 0 } else { stored_bytes(&image) };
            meter
                .charge(converted, || {
                    format!("the render's {width}×{height} texture")
                })
                .map_err(|e| e.to_string())?;
            let texture = stored(image);
            if !in_place {
                meter.release(decoded);
            }
            let Some(texture) = texture else {
                meter.release(if in_place { decoded } else { converted });
                return Err("empty image".to_string());
            };
            self.decoded.insert(key.clone(), texture);
        }
        let view = Arc::new(self.decoded[key].with_srgb(srgb));
        self.views.insert((key.clone(), srgb), view.clone());
        Ok(view)
    }

    /// The mip chain of a view made by [`TextureCache::view`], its levels
    /// (a third of the base's bytes, and a texel row and column a level of
    /// rounding) charged to `meter` when the chain is made.
    pub(crate) fn mips(
        &mut self,
        meter: &Meter,
        key: &ImageKey,
        srgb: bool,
        view: &Texture,
    ) -> Result<Arc<MipChain>, String> {
        if let Some(chain) = self.mips.get(&(key.clone(), srgb)) {
            return Ok(chain.clone());
        }
        let (width, height) = (view.width(), view.height());
        let texel = view.storage_bytes() as u64 / (u64::from(width) * u64::from(height)).max(1);
        let levels =
            view.storage_bytes() as u64 / 3 + (u64::from(width) + u64::from(height) + 64) * texel;
        meter
            .charge(levels, || {
                format!("the mip levels of the render's {width}×{height} texture")
            })
            .map_err(|e| e.to_string())?;
        let chain = Arc::new(MipChain::new(view));
        self.mips.insert((key.clone(), srgb), chain.clone());
        Ok(chain)
    }

    /// How many images were decoded.
    #[cfg(test)]
    pub(crate) fn decoded(&self) -> usize {
        self.decoded.len()
    }
}

/// A sidecar's key.
pub(crate) fn sidecar_key(path: &Path) -> ImageKey {
    ImageKey::Sidecar(path.to_path_buf())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::materials::ShadingMaterial;

    #[test]
    fn materials_sharing_images_decode_each_once_and_share_the_texels() {
        let scene = cel_scene::Scene::load(Path::new("../../samples/character.gltf"))
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(scene.materials.len() >= 2 && scene.images.len() == 3);
        let mut cache = TextureCache::default();
        let materials: Vec<ShadingMaterial> = scene
            .materials
            .iter()
            .map(|m| ShadingMaterial::from_scene(&scene, &mut cache, m, 0).unwrap())
            .collect();
        assert_eq!(cache.decoded(), 3);
        let base = |m: &ShadingMaterial| m.base.as_ref().expect("textured").texture.clone();
        assert!(Arc::ptr_eq(&base(&materials[0]), &base(&materials[1])));
        // Stored as decoded: four bytes a texel, not sixteen.
        let texture = base(&materials[0]);
        let texels = (texture.width() * texture.height()) as usize;
        assert_eq!(texture.storage_bytes(), 4 * texels);
        assert!(texture.is_srgb());
    }
}
