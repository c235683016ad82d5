//! Image bytes and decoding, on request only. The header's dimensions are
//! read first and checked against a cap, and the decoder runs under
//! `image::Limits`, so a hostile image cannot allocate without bound. A
//! tool that needs only an image's size reads its header alone
//! ([`Scene::image_size`], [`Scene::sidecar_size`]).

use std::io::{BufRead, Cursor, Read, Seek};
use std::path::Path;

use crate::asset_root::open_regular;
use crate::{ImageDecodeError, ImageSource, Scene, SceneError};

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

    /// The width and height image `index` declares, read from its header
    /// (for a file, only the header is read), checked as [`decode_image_bytes`]
    /// checks them.
    pub fn image_size(&self, index: usize) -> Result<(u32, u32), SceneError> {
        let image_error = |reason| SceneError::Image {
            path: self.path.clone(),
            pointer: format!("/images/{index}"),
            reason,
        };
        match self.images.get(index).map(|i| &i.source) {
            Some(ImageSource::File(path)) => {
                header_size(regular_reader(path)?).map_err(image_error)
            }
            Some(_) => header_size(Cursor::new(self.image_bytes(index)?)).map_err(image_error),
            None => Err(self.image_error(index, "image does not exist")),
        }
    }

    /// The width and height a sidecar texture (a
    /// [`crate::CelTexture::Sidecar`] path) declares, from its header alone.
    pub fn sidecar_size(&self, path: &Path) -> Result<(u32, u32), SceneError> {
        header_size(regular_reader(path)?).map_err(|reason| SceneError::Io {
            path: path.to_path_buf(),
            source: std::io::Error::other(reason),
        })
    }

    /// Frees the in-memory bytes of every buffer no image is stored in, for
    /// a tool that has decoded the attributes and reads nothing more than
    /// image headers (the lint).
    pub fn release_attribute_buffers(&mut self) {
        let mut keep = vec![false; self.buffers.len()];
        for image in &self.images {
            if let ImageSource::BufferView(view) = image.source {
                let buffer = self
                    .document
                    .pointer(&format!("/bufferViews/{view}/buffer"))
                    .and_then(serde_json::Value::as_u64);
                if let Some(k) = buffer.and_then(|b| keep.get_mut(b as usize)) {
                    *k = true;
                }
            }
        }
        for (bytes, keep) in self.buffers.iter_mut().zip(keep) {
            if !keep {
                *bytes = Vec::new();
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

/// A buffered reader of the regular file at `path` (never a FIFO or a device).
fn regular_reader(path: &Path) -> Result<std::io::BufReader<std::fs::File>, SceneError> {
    open_regular(path)
        .map(std::io::BufReader::new)
        .map_err(|source| SceneError::Io {
            path: path.to_path_buf(),
            source,
        })
}

/// The dimensions in an image header, refused when a side is 0 or over
/// [`MAX_IMAGE_SIDE`].
fn header_size(reader: impl BufRead + Seek) -> Result<(u32, u32), ImageDecodeError> {
    let reader = image::ImageReader::new(reader)
        .with_guessed_format()
        .map_err(ImageDecodeError::Unreadable)?;
    if reader.format().is_none() {
        return Err(ImageDecodeError::UnknownFormat);
    }
    let (width, height) = reader.into_dimensions().map_err(ImageDecodeError::Header)?;
    if width == 0 || height == 0 || width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(ImageDecodeError::Size { width, height });
    }
    Ok((width, height))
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
    let (width, height) = header_size(Cursor::new(bytes))?;
    let mut reader = image::ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(ImageDecodeError::Unreadable)?;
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

    #[test]
    fn an_images_size_comes_from_its_header_alone() {
        let dir = tempfile::tempdir().unwrap();
        // Declares 64 × 32 with no pixel data: the size reads, a decode would not.
        std::fs::write(dir.path().join("header_only.png"), png_header(64, 32)).unwrap();
        std::fs::write(dir.path().join("huge.png"), png_header(40_000, 8)).unwrap();
        let document = serde_json::json!({
            "asset": {"version": "2.0"},
            "images": [{"uri": "header_only.png"}, {"uri": "huge.png"}]
        });
        let path = dir.path().join("m.gltf");
        let scene = Scene::from_document(&path, false, document, None).unwrap();
        assert_eq!(scene.image_size(0).unwrap(), (64, 32));
        let e = scene.image_size(1).unwrap_err();
        assert!(e.to_string().contains("/images/1"), "{e}");
        assert!(scene.image_size(2).is_err());
        let sidecar = dir.path().join("header_only.png");
        assert_eq!(scene.sidecar_size(&sidecar).unwrap(), (64, 32));
        let e = scene
            .sidecar_size(&dir.path().join("missing.png"))
            .unwrap_err();
        assert!(e.to_string().contains("missing.png"), "{e}");
    }

    #[test]
    fn releasing_attribute_buffers_keeps_the_ones_images_live_in() {
        use base64::Engine;
        // Buffer 0 holds attribute bytes, buffer 1 a PNG in a buffer view.
        let png = png_header(16, 8);
        let uri = |bytes: &[u8]| {
            format!(
                "data:application/octet-stream;base64,{}",
                base64::engine::general_purpose::STANDARD.encode(bytes)
            )
        };
        let document = serde_json::json!({
            "asset": {"version": "2.0"},
            "buffers": [
                {"byteLength": 12, "uri": uri(&[0; 12])},
                {"byteLength": png.len(), "uri": uri(&png)}
            ],
            "bufferViews": [{"buffer": 1, "byteLength": png.len()}],
            "images": [{"bufferView": 0, "mimeType": "image/png"}]
        });
        let path = Path::new("embedded.gltf");
        let mut scene = Scene::from_document(path, false, document, None).unwrap();
        scene.release_attribute_buffers();
        assert!(scene.buffers[0].is_empty());
        assert_eq!(scene.buffers[1], png);
        assert_eq!(scene.image_size(0).unwrap(), (16, 8));
    }
}
