//! A single-channel line mask (1 = paper, 0 = ink), as read from one channel
//! of a texture or made by the generator, and its exact 8-bit greyscale PNG
//! encoding (no gamma, ICC or time chunks, so the same mask gives the same bytes).

use std::borrow::Cow;
use std::path::Path;

use cel_sampling::{encode_png as encode_png_bytes, Compression, PngColor, PngDepth, PngImage};

use crate::LinesError;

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
    /// is a mask in every channel, A included.
    pub fn from_image(image: &image::DynamicImage, channel: usize) -> Self {
        let grey = !image.color().has_alpha() && !image.color().has_color();
        let channel = if grey { 0 } else { channel };
        let rgba = image.to_rgba32f();
        LineMask {
            width: rgba.width(),
            height: rgba.height(),
            values: rgba.pixels().map(|p| p.0[channel.min(3)]).collect(),
        }
    }

    /// Reads channel `channel` of the image file at `path`.
    pub fn read(path: &Path, channel: usize) -> Result<Self, LinesError> {
        let image = image::open(path).map_err(|source| LinesError::Image {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(Self::from_image(&image, channel))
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
