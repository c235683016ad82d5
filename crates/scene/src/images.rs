//! Image bytes and decoding, on request only, through
//! [`cel_limits::decode_image`]: the header's dimensions are read first and
//! checked against a cap, the decoded bytes are charged to the scene's
//! memory budget, and the decoder runs under `image::Limits`, so a hostile
//! image cannot allocate without bound. A tool that needs only an image's
//! size reads its header alone ([`Scene::image_size`], [`Scene::sidecar_size`]).

use std::io::{BufRead, Cursor, Read, Seek};
use std::path::Path;

use cel_limits::{ImageLimitError, ImageLimits, Meter};

use crate::asset_root::open_regular;
use crate::{CelTexture, ImageSource, Scene, SceneError};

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
fn header_size(reader: impl BufRead + Seek) -> Result<(u32, u32), ImageLimitError> {
    let reader = image::ImageReader::new(reader)
        .with_guessed_format()
        .map_err(|e| ImageLimitError::Header(image::ImageError::IoError(e)))?;
    if reader.format().is_none() {
        return Err(ImageLimitError::UnknownFormat);
    }
    let (width, height) = reader.into_dimensions().map_err(ImageLimitError::Header)?;
    image_limits().check(width, height)?;
    Ok((width, height))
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
