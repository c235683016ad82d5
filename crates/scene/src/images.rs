//! Image bytes and decoding, on request only. The header's dimensions are
//! read first and checked against a cap, and the decoder runs under
//! `image::Limits`, so a hostile image cannot allocate without bound.

use std::io::{Cursor, Read};
use std::path::Path;

use crate::asset_root::open_regular;
use crate::{CelTexture, ImageDecodeError, ImageSource, Scene, SceneError};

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

    /// Decodes image `index` (PNG, JPEG, WebP, TGA, BMP).
    pub fn decode_image(&self, index: usize) -> Result<image::DynamicImage, SceneError> {
        let bytes = self.image_bytes(index)?;
        decode_image_bytes(&bytes).map_err(|reason| SceneError::Image {
            path: self.path.clone(),
            pointer: format!("/images/{index}"),
            reason,
        })
    }

    /// Decodes a sidecar texture the loader found (a
    /// [`crate::CelTexture::Sidecar`] path), read the way image files are.
    pub fn decode_sidecar(&self, path: &Path) -> Result<image::DynamicImage, SceneError> {
        let bytes = read_regular(path)?;
        decode_image_bytes(&bytes).map_err(|reason| SceneError::Io {
            path: path.to_path_buf(),
            source: std::io::Error::other(reason),
        })
    }

    /// The encoded bytes of a material's celkit texture (ilm, SSS, line
    /// mask) and where they are, for people: the file it was read from, or
    /// `MODEL#/images/N` for an image inside the model.
    pub fn cel_texture_bytes(&self, texture: &CelTexture) -> Result<(String, Vec<u8>), SceneError> {
        match texture {
            CelTexture::Sidecar(path) => Ok((
                self.beside_model(path).display().to_string(),
                read_regular(path)?,
            )),
            CelTexture::Extras(reference) => {
                let image = self
                    .textures
                    .get(reference.texture)
                    .and_then(|t| t.source)
                    .ok_or_else(|| SceneError::Invalid {
                        path: self.path.clone(),
                        pointer: reference.pointer.clone(),
                        reason: format!("texture {} has no image source", reference.texture),
                    })?;
                let label = match self.images.get(image).map(|i| &i.source) {
                    Some(ImageSource::File(path)) => self.beside_model(path).display().to_string(),
                    _ => format!("{}#/images/{image}", self.path.display()),
                };
                Ok((label, self.image_bytes(image)?))
            }
        }
    }

    /// A file the model refers to (held as its real path) as reached from
    /// the model's path as given: `samples/textures/ilm.png` rather than
    /// `/home/…/samples/textures/ilm.png`; the real path where it lies
    /// outside the model's folder.
    fn beside_model(&self, path: &Path) -> std::path::PathBuf {
        let folder = self.path.parent().unwrap_or(Path::new(""));
        let real = std::fs::canonicalize(if folder.as_os_str().is_empty() {
            Path::new(".")
        } else {
            folder
        });
        match real
            .ok()
            .and_then(|r| path.strip_prefix(r).ok().map(|p| p.to_path_buf()))
        {
            Some(inside) => folder.join(inside),
            None => path.to_path_buf(),
        }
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

/// Decodes encoded image bytes after checking the header's dimensions.
///
/// ```
/// let mut png = Vec::new();
/// image::RgbaImage::new(2, 3)
///     .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
///     .unwrap();
/// let img = cel_scene::decode_image_bytes(&png).unwrap();
/// assert_eq!((img.width(), img.height()), (2, 3));
/// assert!(cel_scene::decode_image_bytes(&png[..20]).is_err());
/// ```
pub fn decode_image_bytes(bytes: &[u8]) -> Result<image::DynamicImage, ImageDecodeError> {
    let guess = || {
        image::ImageReader::new(Cursor::new(bytes))
            .with_guessed_format()
            .map_err(ImageDecodeError::Unreadable)
    };
    let reader = guess()?;
    if reader.format().is_none() {
        return Err(ImageDecodeError::UnknownFormat);
    }
    let (width, height) = reader.into_dimensions().map_err(ImageDecodeError::Header)?;
    if width == 0 || height == 0 || width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(ImageDecodeError::Size { width, height });
    }
    let mut reader = guess()?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_IMAGE_SIDE);
    limits.max_image_height = Some(MAX_IMAGE_SIDE);
    limits.max_alloc = Some(u64::from(width) * u64::from(height) * 16 + (1 << 20));
    reader.limits(limits);
    reader.decode().map_err(ImageDecodeError::Corrupt)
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
        let e = decode_image_bytes(&png_header(40_000, 40_000)).unwrap_err();
        assert!(
            matches!(
                e,
                ImageDecodeError::Size {
                    width: 40_000,
                    height: 40_000
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("40000×40000"), "{e}");
        // A plausible header with no data fails as truncated, not by allocation.
        let e = decode_image_bytes(&png_header(64, 64)).unwrap_err();
        assert!(matches!(e, ImageDecodeError::Corrupt(_)), "{e}");
        assert!(e.to_string().contains("does not decode"), "{e}");
    }
}
