//! The rendered picture: 8-bit sRGB RGBA, encoded as a PNG by celkit's one
//! PNG writer (no timestamp, gamma or text chunk, so the same picture is the
//! same bytes); and contact sheets that lay several pictures out on a grid.

use cel_sampling::{encode_png, Compression, PngColor, PngDepth, PngImage};

use crate::PreviewError;

/// An 8-bit sRGB RGBA image, row 0 at the top.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major RGBA bytes.
    pub rgba: Vec<u8>,
}

impl Image {
    /// A `width`×`height` image of one colour.
    pub fn filled(width: u32, height: u32, rgba: [u8; 4]) -> Image {
        Image {
            width,
            height,
            rgba: rgba.repeat(width as usize * height as usize),
        }
    }

    /// Pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }

    /// PNG bytes (RGBA8, deterministic).
    ///
    /// ```
    /// let png = cel_preview::Image::filled(2, 2, [255, 0, 0, 255]).to_png().unwrap();
    /// assert_eq!(&png[1..4], b"PNG");
    /// ```
    pub fn to_png(&self) -> Result<Vec<u8>, PreviewError> {
        let image = PngImage {
            width: self.width,
            height: self.height,
            color: PngColor::Rgba,
            depth: PngDepth::Eight,
            samples: &self.rgba,
        };
        encode_png(&image, Compression::Fast).map_err(|e| PreviewError::Encode(e.to_string()))
    }

    /// Lays `images` (all one size) out left to right, top to bottom,
    /// `columns` across, on `background`.
    pub fn sheet(images: &[Image], columns: u32, background: [u8; 4]) -> Image {
        let Some(first) = images.first() else {
            return Image::filled(1, 1, background);
        };
        let columns = columns.clamp(1, images.len() as u32);
        let rows = (images.len() as u32).div_ceil(columns);
        let (cw, ch) = (first.width, first.height);
        let mut sheet = Image::filled(cw * columns, ch * rows, background);
        for (k, image) in images.iter().enumerate() {
            let (ox, oy) = ((k as u32 % columns) * cw, (k as u32 / columns) * ch);
            for y in 0..ch.min(image.height) {
                let src = (y * image.width) as usize * 4;
                let dst = (((oy + y) * sheet.width) + ox) as usize * 4;
                let len = cw.min(image.width) as usize * 4;
                sheet.rgba[dst..dst + len].copy_from_slice(&image.rgba[src..src + len]);
            }
        }
        sheet
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sheet_places_views_in_reading_order() {
        let a = Image::filled(2, 1, [1, 1, 1, 255]);
        let b = Image::filled(2, 1, [2, 2, 2, 255]);
        let c = Image::filled(2, 1, [3, 3, 3, 255]);
        let s = Image::sheet(&[a, b, c], 2, [0, 0, 0, 0]);
        assert_eq!((s.width, s.height), (4, 2));
        assert_eq!(s.pixel(2, 0)[0], 2);
        assert_eq!(s.pixel(0, 1)[0], 3);
        assert_eq!(s.pixel(3, 1), [0, 0, 0, 0]);
    }

    #[test]
    fn png_is_deterministic() {
        let a = Image::filled(3, 3, [9, 8, 7, 255]);
        assert_eq!(a.to_png().unwrap(), a.clone().to_png().unwrap());
    }
}
