//! A single-channel line mask (1 = paper, 0 = ink), as read from one channel
//! of a texture or made by the generator, and its exact 8-bit greyscale PNG
//! encoding (no gamma, ICC or time chunks, so the same mask gives the same bytes).

use std::borrow::Cow;
use std::path::Path;

use cel_sampling::{encode_png as encode_png_bytes, Compression, PngColor, PngDepth, PngImage};

use cel_limits::{ImageLimitError, ImageLimits, Meter};

use crate::LinesError;

/// Bytes per texel that a line mask and its ink analysis hold: the `f32`
/// value and [`cel_ink::ANALYSIS_BYTES_PER_TEXEL`].
pub const MASK_BYTES_PER_TEXEL: u64 = 4 + cel_ink::ANALYSIS_BYTES_PER_TEXEL;

/// A line mask: row-major values in [0, 1], row 0 at the top (glTF `v = 0`).
#[derive(Debug, Clone, PartialEq)]
pub struct LineMask {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Row-major values.
    pub values: Vec<f32>,
}

impl LineMask {
    /// A mask of `width × height` texels, all `value`.
    pub fn filled(width: u32, height: u32, value: f32) -> Self {
        LineMask {
            width,
            height,
            values: vec![value; width as usize * height as usize],
        }
    }

    /// The value at texel `(x, y)`, both in range.
    pub fn get(&self, x: u32, y: u32) -> f32 {
        self.values[y as usize * self.width as usize + x as usize]
    }

    /// Sets the value at texel `(x, y)`, both in range.
    pub fn set(&mut self, x: u32, y: u32, value: f32) {
        self.values[y as usize * self.width as usize + x as usize] = value;
    }

    /// True where the texel carries ink (`cel_ink::is_ink`); false outside the mask.
    pub fn is_ink(&self, x: i64, y: i64) -> bool {
        x >= 0
            && y >= 0
            && (x as u32) < self.width
            && (y as u32) < self.height
            && cel_ink::is_ink(self.get(x as u32, y as u32))
    }

    /// Which texels are ink.
    pub fn ink(&self) -> cel_ink::InkMap {
        cel_ink::InkMap::from_values(&self.values, self.width, self.height)
    }

    /// The ink's runs and lines.
    pub fn runs(&self) -> cel_ink::Runs {
        cel_ink::Runs::analyse(self.ink())
    }

    /// How many texels of `self` and `other` differ once stored as 8-bit
    /// greyscale (as [`LineMask::png_bytes`] writes them); every texel (at
    /// least one) when the sizes differ.
    ///
    /// ```
    /// let a = cel_lines::LineMask::filled(2, 2, 1.0);
    /// let mut b = a.clone();
    /// b.set(1, 0, 0.999);
    /// assert_eq!(a.texels_differing_in_8_bits(&b), 0);
    /// b.set(1, 1, 0.5);
    /// assert_eq!(a.texels_differing_in_8_bits(&b), 1);
    /// assert_eq!(a.texels_differing_in_8_bits(&cel_lines::LineMask::filled(1, 2, 1.0)), 4);
    /// ```
    pub fn texels_differing_in_8_bits(&self, other: &LineMask) -> usize {
        if (self.width, self.height) != (other.width, other.height) {
            return self.len().max(1);
        }
        let q = |v: f32| (v * 255.0).round() as u8;
        self.values
            .iter()
            .zip(&other.values)
            .filter(|(a, b)| q(**a) != q(**b))
            .count()
    }

    /// Number of texels.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True for a mask without texels.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Takes channel `channel` (0 R … 3 A) of a decoded image as the mask.
    /// A greyscale image without alpha (what `celkit lines texture` writes)
    /// is a mask in every channel, A included; a grey image with alpha has
    /// its grey in R, G and B; an image without alpha reads A as 1. Read
    /// texel by texel, with no RGBA copy of the image.
    pub fn from_image(image: &image::DynamicImage, channel: usize) -> Self {
        let color = image.color();
        let channels = usize::from(color.channel_count());
        let depth = usize::from(color.bytes_per_pixel()) / channels;
        // Which stored channel holds the asked one; `None`: an absent alpha.
        let source = match (channels, channel.min(3)) {
            (1, _) => Some(0),
            (2, 3) => Some(1),
            (2, _) => Some(0),
            (3, 3) => None,
            (_, c) => Some(c),
        };
        let bytes = image.as_bytes();
        let value = |texel: usize| -> f32 {
            let Some(c) = source else { return 1.0 };
            let at = (texel * channels + c) * depth;
            match depth {
                1 => f32::from(bytes[at]) / 255.0,
                2 => f32::from(u16::from_ne_bytes([bytes[at], bytes[at + 1]])) / 65535.0,
                _ => f32::from_ne_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]),
            }
        };
        let (width, height) = (image.width(), image.height());
        LineMask {
            width,
            height,
            values: (0..width as usize * height as usize).map(value).collect(),
        }
    }

    /// [`LineMask::from_image`], with the mask and its ink analysis
    /// ([`MASK_BYTES_PER_TEXEL`]) charged to `meter` first.
    pub fn charged(
        image: &image::DynamicImage,
        channel: usize,
        meter: &Meter,
    ) -> Result<Self, cel_limits::OverBudget> {
        let (width, height) = (image.width(), image.height());
        meter.charge_items(
            u64::from(width) * u64::from(height),
            MASK_BYTES_PER_TEXEL,
            || format!("the {width}×{height} line mask and its ink analysis"),
        )?;
        Ok(Self::from_image(image, channel))
    }

    /// Reads channel `channel` of the image file at `path`, decoded and
    /// analysed under `meter` (see [`LineMask::charged`]).
    pub fn read(path: &Path, channel: usize, meter: &Meter) -> Result<Self, LinesError> {
        let image_error = |source| LinesError::Image {
            path: path.to_path_buf(),
            source,
        };
        let bytes = std::fs::read(path).map_err(|source| LinesError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let hint = image::ImageFormat::from_path(path).ok();
        let image =
            cel_limits::decode_image(&bytes, hint, ImageLimits::default(), meter, "the image")
                .map_err(image_error)?;
        let mask = Self::charged(&image, channel, meter)
            .map_err(|e| image_error(ImageLimitError::OverBudget(e)));
        meter.release(image.as_bytes().len() as u64);
        mask
    }

    /// The mask as 8-bit greyscale (`round(value · 255)`).
    pub fn to_grey8(&self) -> image::GrayImage {
        let bytes = self
            .values
            .iter()
            .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
            .collect();
        image::GrayImage::from_raw(self.width, self.height, bytes)
            .expect("mask sizes match its values")
    }

    /// The 8-bit greyscale PNG bytes of the mask.
    ///
    /// ```
    /// let mask = cel_lines::LineMask::filled(4, 2, 1.0);
    /// let png = mask.png_bytes();
    /// assert_eq!(&png[1..4], b"PNG");
    /// ```
    pub fn png_bytes(&self) -> Vec<u8> {
        encode_png(&image::DynamicImage::ImageLuma8(self.to_grey8()))
    }
}

/// PNG bytes of `image` through celkit's one PNG writer (IHDR, IDAT and
/// IEND only) at the fast level. 8-bit grey and RGB images are written as
/// they are, any other kind as 8-bit RGBA.
pub fn encode_png(image: &image::DynamicImage) -> Vec<u8> {
    let (color, samples) = match image {
        image::DynamicImage::ImageLuma8(grey) => (PngColor::Grey, Cow::Borrowed(grey.as_raw())),
        image::DynamicImage::ImageRgb8(rgb) => (PngColor::Rgb, Cow::Borrowed(rgb.as_raw())),
        other => (PngColor::Rgba, Cow::Owned(other.to_rgba8().into_raw())),
    };
    let png = PngImage {
        width: image.width(),
        height: image.height(),
        color,
        depth: PngDepth::Eight,
        samples: &samples,
    };
    encode_png_bytes(&png, Compression::Fast).expect("an image's samples always match its size")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regression_greyscale_png_is_a_mask_in_channel_a_and_round_trips_exactly() {
        let mut mask = LineMask::filled(5, 3, 1.0);
        mask.set(2, 1, 0.0);
        mask.set(3, 1, 0.25);
        let png = mask.png_bytes();
        assert!(!png
            .windows(4)
            .any(|w| w == b"gAMA" || w == b"tIME" || w == b"iCCP"));
        let back = LineMask::from_image(&image::load_from_memory(&png).unwrap(), 3);
        assert_eq!(back.get(2, 1), 0.0);
        assert_eq!(back.get(3, 1), 64.0 / 255.0);
        assert_eq!(back.get(0, 0), 1.0);
        assert!(back.is_ink(2, 1) && back.is_ink(3, 1) && !back.is_ink(0, 0));
        assert!(!back.is_ink(-1, 0) && !back.is_ink(5, 0));
    }
}
