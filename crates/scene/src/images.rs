//! Image bytes and decoding, on request only, through
//! [`cel_limits::decode_image`]: the header's dimensions are read first and
//! checked against a cap, the decoded bytes are charged to the scene's
//! memory budget, and the decoder runs under `image::Limits`, so a hostile
//! image cannot allocate without bound.

use std::io::Read;
use std::path::Path;

use cel_limits::{ImageLimitError, ImageLimits, Meter};

use crate::asset_root::open_regular;
use crate::{ImageSource, Scene, SceneError};

/// Largest width or height decoded.
pub const MAX_IMAGE_SIDE: u32 = 16384;

impl Scene {
    fn image_error(&self, index: usize, reason: impl Into<String>) -> SceneError {
        SceneError::Invalid {
            path: self.path.clone(),
            pointer: format!("/images/{index}"),
            reason: reason.into(),
        }
    }

    /// The encoded bytes of image `index` (file, data URI or buffer view).
    pub fn image_bytes(&self, index: usize) -> Result<Vec<u8>, SceneError> {
        let image = self
            .images
            .get(index)
            .ok_or_else(|| self.image_error(index, "image does not exist"))?;
        match &image.source {
            ImageSource::File(path) => read_regular(path),
            ImageSource::Embedded(bytes) => Ok(bytes.clone()),
            ImageSource::BufferView(view) => {
                let v = self
                    .document
                    .pointer(&format!("/bufferViews/{view}"))
                    .ok_or_else(|| {
                        self.image_error(index, format!("buffer view {view} does not exist"))
                    })?;
                let get = |k: &str| v.get(k).and_then(serde_json::Value::as_u64);
                let (buffer, offset, length) = (
                    get("buffer").unwrap_or(0) as usize,
                    get("byteOffset").unwrap_or(0),
                    get("byteLength").unwrap_or(0),
                );
                let have = self.buffer_len(buffer);
                let end = offset.saturating_add(length);
                if end > have {
                    return Err(self.image_error(
                        index,
                        format!(
                            "buffer view {view} needs bytes {offset}..{end} of buffer {buffer}, which has {have} bytes"
                        ),
                    ));
                }
                match self.buffer_sources.get(buffer) {
                    Some(Some(source)) => source.read_range(offset, length),
                    _ => Ok(self.buffers[buffer][offset as usize..end as usize].to_vec()),
                }
            }
        }
    }

    /// Decodes image `index` (PNG, JPEG, WebP, TGA, BMP) under the
    /// scene's memory budget ([`Scene::memory`], which keeps the decoded
    /// bytes charged: give them back with [`Scene::release_image`]).
    pub fn decode_image(&self, index: usize) -> Result<image::DynamicImage, SceneError> {
        let bytes = self.image_bytes(index)?;
        decode_image_bytes(&bytes, &self.memory).map_err(|reason| SceneError::Image {
            path: self.path.clone(),
            pointer: format!("/images/{index}"),
            reason,
        })
    }

    /// Decodes an image file that goes with the scene (a sidecar texture
    /// the loader found, a [`crate::CelTexture::Sidecar`] path, or a line
    /// texture given for it): read the way image files are (regular files
    /// only) and decoded as [`Scene::decode_image`] decodes the asset's own.
    pub fn decode_sidecar(&self, path: &Path) -> Result<image::DynamicImage, SceneError> {
        let bytes = read_regular(path)?;
        let hint = image::ImageFormat::from_path(path).ok();
        cel_limits::decode_image(&bytes, hint, image_limits(), &self.memory, "the image").map_err(
            |reason| SceneError::Image {
                path: path.to_path_buf(),
                pointer: String::new(),
                reason,
            },
        )
    }

    /// Gives back to the memory budget what a decoded `image` was charged,
    /// once it is dropped.
    pub fn release_image(&self, image: &image::DynamicImage) {
        self.memory.release(image.as_bytes().len() as u64);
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

/// The bytes of the regular file at `path` (never a FIFO or a device).
fn read_regular(path: &Path) -> Result<Vec<u8>, SceneError> {
    let io = |source| SceneError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut bytes = Vec::new();
    open_regular(path)
        .and_then(|mut f| f.read_to_end(&mut bytes))
        .map_err(io)?;
    Ok(bytes)
}

fn image_limits() -> ImageLimits {
    ImageLimits {
        max_side: MAX_IMAGE_SIDE,
        max_texels: u64::from(MAX_IMAGE_SIDE) * u64::from(MAX_IMAGE_SIDE),
    }
}

/// Decodes encoded image bytes after checking the header's dimensions
/// (at most [`MAX_IMAGE_SIDE`] a side) and charging the decoded bytes to
/// `meter`.
///
/// ```
/// let mut png = Vec::new();
/// image::RgbaImage::new(2, 3)
///     .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
///     .unwrap();
/// let meter = cel_scene::MemoryBudget::default().meter();
/// let img = cel_scene::decode_image_bytes(&png, &meter).unwrap();
/// assert_eq!((img.width(), img.height()), (2, 3));
/// assert!(cel_scene::decode_image_bytes(&png[..20], &meter).is_err());
/// ```
pub fn decode_image_bytes(
    bytes: &[u8],
    meter: &Meter,
) -> Result<image::DynamicImage, ImageLimitError> {
    cel_limits::decode_image(bytes, None, image_limits(), meter, "the image")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A PNG declaring `w × h` RGBA with no image data (the `png` crate
    /// writes the signature, IHDR and an empty IDAT).
    fn png_header(w: u32, h: u32) -> Vec<u8> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgba);
        let mut writer = encoder.write_header().expect("header written to memory");
        writer
            .write_chunk(png::chunk::IDAT, &[])
            .expect("chunk written to memory");
        drop(writer);
        out
    }

    #[test]
    fn absurd_dimensions_are_refused_before_decoding() {
        let meter = cel_limits::MemoryBudget::default().meter();
        let e = decode_image_bytes(&png_header(40_000, 40_000), &meter).unwrap_err();
        assert!(matches!(e, ImageLimitError::TooLarge { .. }), "{e}");
        assert!(e.to_string().contains("16384 per side"), "{e}");
        // A plausible header with no data fails as truncated, not by allocation.
        let e = decode_image_bytes(&png_header(64, 64), &meter).unwrap_err();
        assert!(matches!(e, ImageLimitError::Corrupt(_)), "{e}");
        assert!(e.to_string().contains("does not decode"), "{e}");
        assert_eq!(meter.used(), 0, "a failed decode keeps no charge");
    }

    #[test]
    fn an_image_over_the_budget_is_refused_before_it_decodes() {
        // 8192² RGBA8: 256 MiB decoded, from a PNG header alone.
        let meter = cel_limits::MemoryBudget::bytes(256 << 20).meter();
        let e = decode_image_bytes(&png_header(8192, 8192), &meter).unwrap_err();
        assert!(matches!(e, ImageLimitError::OverBudget(_)), "{e}");
        assert!(
            e.to_string()
                .contains("(8192×8192 Rgba8, decoding) needs 512 MiB"),
            "{e}"
        );
    }
}
