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

    /// The square of side `side` at `(x, y)` (top left, moved inside the
    /// image where it would leave it), scaled to `size`×`size` with a
    /// triangle filter.
    pub fn crop_square(&self, x: i64, y: i64, side: u32, size: u32) -> Image {
        let side = side.clamp(1, self.width.min(self.height));
        let x = x.clamp(0, i64::from(self.width - side)) as u32;
        let y = y.clamp(0, i64::from(self.height - side)) as u32;
        let whole = image::RgbaImage::from_raw(self.width, self.height, self.rgba.clone())
            .expect("an image's bytes match its size");
        let square = image::imageops::crop_imm(&whole, x, y, side, side).to_image();
        let scaled =
            image::imageops::resize(&square, size, size, image::imageops::FilterType::Triangle);
        Image {
            width: size,
            height: size,
            rgba: scaled.into_raw(),
        }
    }

    /// Draws a ring of `radius` pixels round `(cx, cy)`: white, with a dark
    /// edge on both sides so it shows on any colour.
    pub fn ring(&mut self, cx: f32, cy: f32, radius: f32) {
        let reach = radius + 2.5;
        let (x0, x1) = ((cx - reach).floor().max(0.0), (cx + reach).ceil());
        let (y0, y1) = ((cy - reach).floor().max(0.0), (cy + reach).ceil());
        let (x1, y1) = (
            x1.min(self.width as f32 - 1.0),
            y1.min(self.height as f32 - 1.0),
        );
        if x0 > x1 || y0 > y1 {
            return;
        }
        for y in y0 as u32..=y1 as u32 {
            for x in x0 as u32..=x1 as u32 {
                let d = ((x as f32 + 0.5 - cx).powi(2) + (y as f32 + 0.5 - cy).powi(2)).sqrt();
                let off = (d - radius).abs();
                let colour = if off <= 1.0 {
                    [255, 255, 255, 255]
                } else if off <= 2.0 {
                    [20, 20, 24, 255]
                } else {
                    continue;
                };
                let i = (y as usize * self.width as usize + x as usize) * 4;
                self.rgba[i..i + 4].copy_from_slice(&colour);
            }
        }
    }

    /// Scaled to `width`×`height` with a triangle filter.
    pub fn resized(&self, width: u32, height: u32) -> Image {
        let whole = image::RgbaImage::from_raw(self.width, self.height, self.rgba.clone())
            .expect("an image's bytes match its size");
        let scaled =
            image::imageops::resize(&whole, width, height, image::imageops::FilterType::Triangle);
        Image {
            width,
            height,
            rgba: scaled.into_raw(),
        }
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
    fn a_square_crop_stays_inside_and_scales() {
        let mut a = Image::filled(8, 8, [0, 0, 0, 255]);
        a.rgba[(7 * 8 + 7) * 4] = 255;
        // Asked to start past the corner: moved back inside, the corner pixel kept.
        let c = a.crop_square(6, 6, 2, 4);
        assert_eq!((c.width, c.height), (4, 4));
        assert_eq!(c.pixel(3, 3)[0], 255);
        assert_eq!(c.pixel(0, 0)[0], 0);
    }

    #[test]
    fn a_ring_is_white_on_its_radius_and_leaves_the_centre() {
        let mut a = Image::filled(32, 32, [9, 9, 9, 255]);
        a.ring(16.0, 16.0, 6.0);
        assert_eq!(a.pixel(16, 16), [9, 9, 9, 255]);
        assert_eq!(a.pixel(22, 16), [255, 255, 255, 255]);
        assert_eq!(a.pixel(16, 23), [20, 20, 24, 255]);
        assert_eq!(a.pixel(0, 0), [9, 9, 9, 255]);
    }

    #[test]
    fn png_is_deterministic() {
        let a = Image::filled(3, 3, [9, 8, 7, 255]);
        assert_eq!(a.to_png().unwrap(), a.clone().to_png().unwrap());
    }
}
