//! Decoding image bytes under the memory budget: the format from the
//! signature (or a hint for TGA, which has none), the header's dimensions
//! checked against [`ImageLimits`], the decoded bytes charged to the
//! [`Meter`], and the decoder run with an allocation limit of the decoded
//! size plus as much again for its own buffers.

use std::io::Cursor;

use image::{DynamicImage, ImageDecoder, ImageFormat, ImageReader};

use crate::{Meter, OverBudget};

/// Size limits checked on an image's header, before any pixel decodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ImageLimits {
    /// Largest width or height.
    pub max_side: u32,
    /// Largest `width × height`.
    pub max_texels: u64,
}

impl ImageLimits {
    /// Refuses a `width × height` header with a side of 0 or over the limits.
    pub fn check(self, width: u32, height: u32) -> Result<(), ImageLimitError> {
        if width == 0 || height == 0 {
            return Err(ImageLimitError::Empty { width, height });
        }
        if width > self.max_side
            || height > self.max_side
            || u64::from(width) * u64::from(height) > self.max_texels
        {
            return Err(ImageLimitError::TooLarge {
                width,
                height,
                limits: self,
            });
        }
        Ok(())
    }
}

impl Default for ImageLimits {
    /// 16384 per side, any count within that.
    fn default() -> Self {
        ImageLimits {
            max_side: 16384,
            max_texels: 16384 * 16384,
        }
    }
}

/// Why image bytes were not decoded.
#[derive(Debug, thiserror::Error)]
pub enum ImageLimitError {
    /// Neither the signature nor the hint names a format the build reads.
    #[error("not an image format celkit reads (PNG, JPEG, WebP, TGA, BMP)")]
    UnknownFormat,
    /// The header, which gives the dimensions, does not parse.
    #[error("the image header is unreadable: {0}")]
    Header(image::ImageError),
    /// A side is 0.
    #[error("image is {width}×{height}: a side of 0 texels")]
    Empty {
        /// Declared width.
        width: u32,
        /// Declared height.
        height: u32,
    },
    /// The header's size is over [`ImageLimits`].
    #[error("image is {width}×{height}, over the limit of {} per side or {} texels in all (a corrupt header, or a texture too large to handle)", .limits.max_side, .limits.max_texels)]
    TooLarge {
        /// Declared width.
        width: u32,
        /// Declared height.
        height: u32,
        /// The limits.
        limits: ImageLimits,
    },
    /// The decoded image would pass the memory budget.
    #[error("{0}")]
    OverBudget(OverBudget),
    /// The header is fine but the data does not decode.
    #[error("the image does not decode (truncated or corrupt?): {0}")]
    Corrupt(image::ImageError),
}

/// Decodes `bytes` (PNG, JPEG, WebP, TGA or BMP; `hint` gives the format of
/// bytes without a signature) after checking the header against `limits`
/// and charging the decoded bytes to `meter`, as `what` (a pointer or a
/// file name, for the error). The charge stays: release
/// `image.as_bytes().len()` when the image is dropped.
///
/// ```
/// use cel_limits::{decode_image, ImageLimitError, ImageLimits, MemoryBudget};
/// let mut png = Vec::new();
/// image::RgbaImage::new(64, 64)
///     .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
///     .unwrap();
/// let meter = MemoryBudget::default().meter();
/// let image = decode_image(&png, None, ImageLimits::default(), &meter, "a.png").unwrap();
/// assert_eq!((image.width(), image.height(), meter.used()), (64, 64, 64 * 64 * 4));
/// // 16 KiB of texels, and as much for the decoder, do not fit in 20 000 bytes.
/// let small = MemoryBudget::bytes(20_000).meter();
/// let e = decode_image(&png, None, ImageLimits::default(), &small, "a.png").unwrap_err();
/// assert!(matches!(e, ImageLimitError::OverBudget(_)), "{e}");
/// assert!(e.to_string().starts_with("a.png (64×64 Rgba8, decoding) needs 32 KiB"), "{e}");
/// ```
pub fn decode_image(
    bytes: &[u8],
    hint: Option<ImageFormat>,
    limits: ImageLimits,
    meter: &Meter,
    what: &str,
) -> Result<DynamicImage, ImageLimitError> {
    let mut reader = ImageReader::new(Cursor::new(bytes));
    if let Some(format) = hint {
        reader.set_format(format);
    }
    let mut reader = reader
        .with_guessed_format()
        .map_err(|e| ImageLimitError::Header(image::ImageError::IoError(e)))?;
    if reader.format().is_none() {
        return Err(ImageLimitError::UnknownFormat);
    }
    // The PNG decoder takes its allocation limit when it is made (for the
    // chunks it reads before the pixels): what is left of the budget. The
    // sides are checked here, below, so the error can give them.
    let mut header_limits = image::Limits::no_limits();
    header_limits.max_alloc = Some(meter.budget().max_bytes.saturating_sub(meter.used()));
    reader.limits(header_limits.clone());
    let mut decoder = reader.into_decoder().map_err(ImageLimitError::Header)?;
    let (width, height) = decoder.dimensions();
    limits.check(width, height)?;
    let total = decoder.total_bytes();
    let color = decoder.color_type();
    // The output and, while it decodes, as much again for the decoder's own
    // buffers (rows, planes); the decoder may take a little more than that
    // for fixed-size state (the inflate window, Huffman tables).
    let scratch = total;
    let described = || format!("{what} ({width}×{height} {color:?}, decoding)");
    meter
        .charge(total.saturating_add(scratch), described)
        .map_err(ImageLimitError::OverBudget)?;
    let mut decode_limits = header_limits;
    decode_limits.max_image_width = Some(limits.max_side);
    decode_limits.max_image_height = Some(limits.max_side);
    decode_limits.max_alloc = Some(total.saturating_add(scratch).saturating_add(1 << 20));
    let decoded = decoder
        .set_limits(decode_limits)
        .and_then(|()| DynamicImage::from_decoder(decoder));
    meter.release(scratch);
    decoded.map_err(|e| {
        meter.release(total);
        ImageLimitError::Corrupt(e)
    })
}
