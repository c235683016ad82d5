//! Reading input images safely: the header is read first and its size
//! checked against [`ReadLimits`] before any pixel is decoded, the decoder
//! runs under the `image` crate's memory limits, and every failure becomes a
//! [`TexError`] naming the file. PNG colour-space chunks (sRGB, iCCP, gAMA)
//! are read too, for the texture check; they never change the samples.

use std::io::Cursor;
use std::path::{Path, PathBuf};

use cel_limits::{ImageLimitError, ImageLimits, MemoryBudget};
use image::{ImageError, ImageFormat, ImageReader};

use crate::{Raster, TexError};

/// Size limits checked on the header, before decoding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadLimits {
    /// Largest width or height.
    pub max_side: u32,
    /// Largest `width × height`.
    pub max_texels: u64,
    /// The memory budget of each image read: its decoded bytes, and the
    /// decoder's buffers while it runs.
    pub memory: MemoryBudget,
}

impl Default for ReadLimits {
    /// 16384 per side, 8192² texels in all, the default memory budget.
    fn default() -> Self {
        ReadLimits {
            max_side: 16384,
            max_texels: 8192 * 8192,
            memory: MemoryBudget::default(),
        }
    }
}

/// The colour-space tags a PNG carries. Engines and image tools read these
/// to decide whether a texture is sRGB colour.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ColorTags {
    /// An `sRGB` chunk is present.
    pub srgb: bool,
    /// An `iCCP` chunk is present (an embedded ICC profile).
    pub icc: bool,
    /// The `gAMA` chunk's gamma, if present (0.45455 is sRGB-like, 1.0 is linear).
    pub gamma: Option<f32>,
}

/// A decoded input: the samples, the file's format and its colour tags.
#[derive(Debug, Clone)]
pub struct Decoded {
    /// The samples.
    pub raster: Raster,
    /// The file format found.
    pub format: ImageFormat,
    /// Colour-space tags (PNG only; empty for other formats).
    pub tags: ColorTags,
}

/// Reads and decodes an image file.
pub fn read_image(path: &Path, limits: ReadLimits) -> Result<Decoded, TexError> {
    // No image within the limits is stored larger than its raw RGBA16 samples
    // plus container overhead; refuse bigger files before reading them.
    let max_bytes = limits.max_texels * 8 + (1 << 20);
    let meta = std::fs::metadata(path).map_err(|e| TexError::io(path, e))?;
    // A FIFO would block the read and a device never ends: regular files only.
    if !meta.is_file() {
        let reason = "not a regular file (FIFOs, devices and folders are not read)";
        return Err(TexError::io(path, std::io::Error::other(reason)));
    }
    let size = meta.len();
    if size > max_bytes {
        return Err(TexError::FileTooLarge {
            path: path.to_path_buf(),
            bytes: size,
            max_bytes,
        });
    }
    let bytes = std::fs::read(path).map_err(|e| TexError::io(path, e))?;
    decode_image(&bytes, path, limits)
}

/// Decodes image bytes; `path` names the file in errors and gives the
/// format of files without a signature (TGA) by extension.
pub fn decode_image(bytes: &[u8], path: &Path, limits: ReadLimits) -> Result<Decoded, TexError> {
    let hint = ImageFormat::from_path(path).ok();
    let format = ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .ok()
        .and_then(|r| r.format())
        .or(hint);
    let size = ImageLimits {
        max_side: limits.max_side,
        max_texels: limits.max_texels,
    };
    let meter = limits.memory.meter();
    let image = cel_limits::decode_image(bytes, hint, size, &meter, "the image")
        .map_err(|e| limit_error(path, e))?;
    let format = format.expect("a decoded image has a format");
    if !Raster::has_integer_samples(&image) {
        return Err(TexError::Unsupported {
            path: path.to_path_buf(),
            reason: format!(
                "{:?} samples; only 8- and 16-bit integer images are packed",
                image.color()
            ),
        });
    }
    let tags = if format == ImageFormat::Png {
        png_tags(bytes)
    } else {
        ColorTags::default()
    };
    Ok(Decoded {
        raster: Raster::new(image),
        format,
        tags,
    })
}

/// The colour chunks of a PNG, read from the chunks before the image data.
fn png_tags(bytes: &[u8]) -> ColorTags {
    let decoder = png::Decoder::new(Cursor::new(bytes));
    match decoder.read_info() {
        Ok(reader) => {
            let info = reader.info();
            ColorTags {
                srgb: info.srgb.is_some(),
                icc: info.icc_profile.is_some(),
                gamma: info.gama_chunk.map(|g| g.into_value()),
            }
        }
        Err(_) => ColorTags::default(),
    }
}

fn limit_error(path: &Path, error: ImageLimitError) -> TexError {
    let path = path.to_path_buf();
    match error {
        ImageLimitError::UnknownFormat => TexError::Unsupported {
            path,
            reason: "neither the file signature nor the extension names a known format".into(),
        },
        ImageLimitError::Empty { width, height } => TexError::ZeroSize {
            path,
            width,
            height,
        },
        ImageLimitError::TooLarge {
            width,
            height,
            limits,
        } => TexError::TooLarge {
            path,
            width,
            height,
            max_side: limits.max_side,
            max_texels: limits.max_texels,
        },
        ImageLimitError::OverBudget(source) => TexError::OverBudget { path, source },
        ImageLimitError::Header(e) | ImageLimitError::Corrupt(e) => image_error(path, e),
    }
}

fn image_error(path: PathBuf, error: ImageError) -> TexError {
    match error {
        ImageError::Limits(e) => TexError::Corrupt {
            path,
            reason: format!("over the memory limit ({e})"),
        },
        ImageError::Unsupported(e) => TexError::Unsupported {
            path,
            reason: e.to_string(),
        },
        ImageError::IoError(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => {
            TexError::Corrupt {
                path,
                reason: "the file ends early (truncated)".into(),
            }
        }
        other => TexError::Corrupt {
            path,
            reason: other.to_string(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::write::{encode_png, Compression};
    use crate::{ChannelLayout, Depth, Pixels};

    fn grey_png(width: u32, height: u32) -> Vec<u8> {
        let px = Pixels {
            width,
            height,
            depth: Depth::Eight,
            layout: ChannelLayout::Grey,
            bytes: (0..width * height).map(|i| i as u8).collect(),
        };
        encode_png(&px, Compression::Fast).unwrap()
    }

    #[test]
    fn truncated_png_is_corrupt_not_a_panic() {
        let bytes = grey_png(64, 64);
        let cut = &bytes[..bytes.len() / 2];
        let e = decode_image(cut, Path::new("cut.png"), ReadLimits::default()).unwrap_err();
        assert!(matches!(e, TexError::Corrupt { .. }), "{e}");
        assert!(e.to_string().starts_with("cut.png"), "{e}");
    }

    #[test]
    fn absurd_header_size_is_refused_before_decoding() {
        // A valid 100000×4 grey PNG: over the per-side limit.
        let mut bytes = Vec::new();
        let mut writer = png::Encoder::new(&mut bytes, 100_000, 4)
            .write_header()
            .unwrap();
        writer.write_image_data(&vec![0; 400_000]).unwrap();
        writer.finish().unwrap();
        let e = decode_image(&bytes, Path::new("big.png"), ReadLimits::default()).unwrap_err();
        assert!(
            matches!(e, TexError::TooLarge { width: 100_000, .. }),
            "{e}"
        );
    }

    #[test]
    fn small_limits_apply() {
        let bytes = grey_png(64, 64);
        let limits = ReadLimits {
            max_side: 32,
            max_texels: 1 << 20,
            ..ReadLimits::default()
        };
        let e = decode_image(&bytes, Path::new("a.png"), limits).unwrap_err();
        assert!(matches!(e, TexError::TooLarge { .. }), "{e}");
    }

    #[test]
    fn file_larger_than_any_allowed_image_is_refused_unread() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("big.png");
        std::fs::write(&path, vec![0u8; 2 << 20]).unwrap();
        let limits = ReadLimits {
            max_side: 16,
            max_texels: 16,
            ..ReadLimits::default()
        };
        let e = read_image(&path, limits).unwrap_err();
        assert!(matches!(e, TexError::FileTooLarge { .. }), "{e}");
    }

    #[test]
    fn garbage_is_unsupported() {
        let e =
            decode_image(b"hello world", Path::new("a.xyz"), ReadLimits::default()).unwrap_err();
        assert!(matches!(e, TexError::Unsupported { .. }), "{e}");
    }

    #[test]
    fn our_pngs_carry_no_colour_tags() {
        let d = decode_image(&grey_png(4, 4), Path::new("a.png"), ReadLimits::default()).unwrap();
        assert_eq!(d.tags, ColorTags::default());
    }
}
