//! Pixel buffers in memory: a decoded input ([`Raster`], any colour type the
//! `image` crate gives), one channel of it ([`Plane`], integer samples at
//! their own bit depth), and an output in PNG sample order ([`Pixels`]).
//! Samples stay integers end to end so that packing is exact.

use image::DynamicImage;

use crate::preset::Source;

/// Bits per sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Depth {
    /// 8 bits, 0..=255.
    Eight,
    /// 16 bits, 0..=65535.
    Sixteen,
}

impl Depth {
    /// The largest sample value.
    pub fn max(self) -> u16 {
        match self {
            Depth::Eight => 255,
            Depth::Sixteen => 65535,
        }
    }

    /// Parses `8` or `16`.
    pub fn parse(text: &str) -> Option<Depth> {
        match text {
            "8" => Some(Depth::Eight),
            "16" => Some(Depth::Sixteen),
            _ => None,
        }
    }

    /// 8 or 16.
    pub fn bits(self) -> u8 {
        match self {
            Depth::Eight => 8,
            Depth::Sixteen => 16,
        }
    }
}

/// Converts one sample between depths: 8→16 is `v·257` (exact), 16→8
/// rounds `v / 257` to the nearest integer.
///
/// ```
/// use cel_texpack::{convert_sample, Depth};
/// assert_eq!(convert_sample(128, Depth::Eight, Depth::Sixteen), 128 * 257);
/// assert_eq!(convert_sample(128 * 257 + 128, Depth::Sixteen, Depth::Eight), 128);
/// assert_eq!(convert_sample(128 * 257 + 129, Depth::Sixteen, Depth::Eight), 129);
/// ```
pub fn convert_sample(v: u16, from: Depth, to: Depth) -> u16 {
    match (from, to) {
        (Depth::Eight, Depth::Sixteen) => v * 257,
        (Depth::Sixteen, Depth::Eight) => ((u32::from(v) * 2 + 257) / 514) as u16,
        _ => v,
    }
}

/// One channel of an image: `width × height` samples, row-major, top row first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plane {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Bit depth of the samples.
    pub depth: Depth,
    /// The samples, `0..=depth.max()`.
    pub values: Vec<u16>,
}

impl Plane {
    /// A plane filled with one sample value.
    pub fn filled(width: u32, height: u32, depth: Depth, value: u16) -> Plane {
        Plane {
            width,
            height,
            depth,
            values: vec![value; width as usize * height as usize],
        }
    }

    /// The same plane at another depth (see [`convert_sample`]).
    pub fn to_depth(mut self, depth: Depth) -> Plane {
        if depth != self.depth {
            let from = self.depth;
            for v in &mut self.values {
                *v = convert_sample(*v, from, depth);
            }
            self.depth = depth;
        }
        self
    }

    /// `max − v` for every sample.
    pub fn invert(mut self) -> Plane {
        let max = self.depth.max();
        for v in &mut self.values {
            *v = max - *v;
        }
        self
    }

    /// The samples as numbers in [0, 1].
    pub fn normalized(&self) -> Vec<f32> {
        let max = f32::from(self.depth.max());
        self.values.iter().map(|&v| f32::from(v) / max).collect()
    }
}

/// How the channels of a [`Pixels`] buffer are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChannelLayout {
    /// One grey channel.
    Grey,
    /// Red, green, blue.
    Rgb,
    /// Red, green, blue, alpha.
    Rgba,
}

impl ChannelLayout {
    /// Channels per texel.
    pub fn channels(self) -> usize {
        match self {
            ChannelLayout::Grey => 1,
            ChannelLayout::Rgb => 3,
            ChannelLayout::Rgba => 4,
        }
    }
}

/// An output image in PNG sample order: interleaved, 8-bit samples as bytes,
/// 16-bit samples big-endian.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pixels {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Bit depth.
    pub depth: Depth,
    /// Channel layout.
    pub layout: ChannelLayout,
    /// The sample bytes.
    pub bytes: Vec<u8>,
}

impl Pixels {
    /// Interleaves planes of one size and depth (1, 3 or 4 of them).
    pub fn interleave(planes: &[&Plane], layout: ChannelLayout) -> Pixels {
        assert_eq!(planes.len(), layout.channels(), "one plane per channel");
        let first = planes[0];
        let (width, height, depth) = (first.width, first.height, first.depth);
        debug_assert!(planes
            .iter()
            .all(|p| p.width == width && p.height == height && p.depth == depth));
        let n = planes.len();
        let texels = first.values.len();
        let bytes = match depth {
            Depth::Eight => {
                let mut out = vec![0u8; texels * n];
                for (c, plane) in planes.iter().enumerate() {
                    for (dst, &v) in out[c..].iter_mut().step_by(n).zip(&plane.values) {
                        *dst = v as u8;
                    }
                }
                out
            }
            Depth::Sixteen => {
                let mut out = vec![0u8; texels * n * 2];
                for (c, plane) in planes.iter().enumerate() {
                    for (dst, &v) in out.chunks_exact_mut(2 * n).zip(&plane.values) {
                        dst[2 * c..2 * c + 2].copy_from_slice(&v.to_be_bytes());
                    }
                }
                out
            }
        };
        Pixels {
            width,
            height,
            depth,
            layout,
            bytes,
        }
    }
}

/// A decoded input image, in whatever colour type and depth it was stored.
#[derive(Debug, Clone)]
pub struct Raster {
    image: DynamicImage,
}

impl Raster {
    /// Wraps a decoded image. The reader refuses floating-point images; one
    /// given here directly is quantised to 16-bit RGBA so that every channel
    /// query has integer samples.
    pub fn new(image: DynamicImage) -> Raster {
        let image = if Raster::has_integer_samples(&image) {
            image
        } else {
            DynamicImage::ImageRgba16(image.to_rgba16())
        };
        Raster { image }
    }

    /// True for the images a raster holds as they are: 8- or 16-bit integer samples.
    pub fn has_integer_samples(image: &DynamicImage) -> bool {
        use DynamicImage as D;
        matches!(
            image,
            D::ImageLuma8(_)
                | D::ImageLumaA8(_)
                | D::ImageRgb8(_)
                | D::ImageRgba8(_)
                | D::ImageLuma16(_)
                | D::ImageLumaA16(_)
                | D::ImageRgb16(_)
                | D::ImageRgba16(_)
        )
    }

    /// The decoded image.
    pub fn into_image(self) -> DynamicImage {
        self.image
    }

    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.image.width()
    }

    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.image.height()
    }

    /// The sample depth as stored.
    pub fn depth(&self) -> Depth {
        if self.image.color().bits_per_pixel() / u16::from(self.image.color().channel_count()) > 8 {
            Depth::Sixteen
        } else {
            Depth::Eight
        }
    }

    /// True for grey and grey+alpha images.
    pub fn is_grey(&self) -> bool {
        !self.image.color().has_color()
    }

    /// True when the image has an alpha channel.
    pub fn has_alpha(&self) -> bool {
        self.image.color().has_alpha()
    }

    /// The number of stored channels (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA).
    pub fn channel_count(&self) -> usize {
        usize::from(self.image.color().channel_count())
    }

    /// One channel as a plane; `None` for `a` on an image without alpha.
    pub fn plane(&self, source: Source) -> Option<Plane> {
        let n = self.channel_count();
        let grey = self.is_grey();
        let pick = match source {
            Source::A if !self.has_alpha() => return None,
            Source::A => Pick::One(n - 1),
            Source::R | Source::G | Source::B if grey => Pick::One(0),
            Source::R => Pick::One(0),
            Source::G => Pick::One(1),
            Source::B => Pick::One(2),
            Source::Luma if grey => Pick::One(0),
            Source::Luma => Pick::Luma,
        };
        let values = match &self.image {
            DynamicImage::ImageLuma8(i) => extract(i.as_raw(), n, pick),
            DynamicImage::ImageLumaA8(i) => extract(i.as_raw(), n, pick),
            DynamicImage::ImageRgb8(i) => extract(i.as_raw(), n, pick),
            DynamicImage::ImageRgba8(i) => extract(i.as_raw(), n, pick),
            DynamicImage::ImageLuma16(i) => extract(i.as_raw(), n, pick),
            DynamicImage::ImageLumaA16(i) => extract(i.as_raw(), n, pick),
            DynamicImage::ImageRgb16(i) => extract(i.as_raw(), n, pick),
            DynamicImage::ImageRgba16(i) => extract(i.as_raw(), n, pick),
            _ => return None,
        };
        Some(Plane {
            width: self.width(),
            height: self.height(),
            depth: self.depth(),
            values,
        })
    }
}

#[derive(Clone, Copy)]
enum Pick {
    One(usize),
    Luma,
}

fn extract<T: Copy + Into<u32>>(samples: &[T], n: usize, pick: Pick) -> Vec<u16> {
    match pick {
        Pick::One(c) => samples
            .chunks_exact(n)
            .map(|t| t[c].into() as u16)
            .collect(),
        // Rec. 709 weights in ten-thousandths; they sum to 10000, so R = G = B
        // gives that value back exactly.
        Pick::Luma => samples
            .chunks_exact(n)
            .map(|t| {
                let (r, g, b) = (t[0].into(), t[1].into(), t[2].into());
                ((2126 * r + 7152 * g + 722 * b + 5000) / 10000) as u16
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::{ImageBuffer, Luma, LumaA, Rgb, Rgba};

    #[test]
    fn sixteen_to_eight_rounds_every_value_to_nearest() {
        for v in 0..=u16::MAX {
            let expected = (f64::from(v) / 257.0).round() as u16;
            assert_eq!(
                convert_sample(v, Depth::Sixteen, Depth::Eight),
                expected,
                "{v}"
            );
        }
    }

    #[test]
    fn eight_to_sixteen_and_back_is_exact() {
        for v in 0..=255u16 {
            let up = convert_sample(v, Depth::Eight, Depth::Sixteen);
            assert_eq!(convert_sample(up, Depth::Sixteen, Depth::Eight), v);
        }
    }

    #[test]
    fn grey_answers_r_g_b_and_luma_with_its_value_but_not_a() {
        let img = ImageBuffer::from_fn(3, 1, |x, _| Luma([x as u8 * 100]));
        let r = Raster::new(DynamicImage::ImageLuma8(img));
        for s in [Source::R, Source::G, Source::B, Source::Luma] {
            assert_eq!(r.plane(s).unwrap().values, vec![0, 100, 200]);
        }
        assert!(r.plane(Source::A).is_none());
    }

    #[test]
    fn grey_alpha_alpha_is_the_second_channel() {
        let img = ImageBuffer::from_fn(2, 1, |x, _| LumaA([7u16, 1000 + x as u16]));
        let r = Raster::new(DynamicImage::ImageLumaA16(img));
        assert_eq!(r.depth(), Depth::Sixteen);
        assert_eq!(r.plane(Source::A).unwrap().values, vec![1000, 1001]);
        assert_eq!(r.plane(Source::R).unwrap().values, vec![7, 7]);
    }

    #[test]
    fn rgb_channels_and_luma_weights() {
        let img = ImageBuffer::from_pixel(1, 1, Rgb([255u8, 0, 0]));
        let r = Raster::new(DynamicImage::ImageRgb8(img));
        assert_eq!(r.plane(Source::G).unwrap().values, vec![0]);
        assert_eq!(r.plane(Source::Luma).unwrap().values, vec![54]); // 0.2126·255
        let img = ImageBuffer::from_pixel(1, 1, Rgba([1u8, 2, 3, 4]));
        let r = Raster::new(DynamicImage::ImageRgba8(img));
        assert_eq!(r.plane(Source::B).unwrap().values, vec![3]);
        assert_eq!(r.plane(Source::A).unwrap().values, vec![4]);
    }

    #[test]
    fn float_images_are_quantised_not_a_panic() {
        let img = image::Rgb32FImage::from_pixel(1, 1, Rgb([1.0, 0.0, 0.5]));
        let r = Raster::new(DynamicImage::ImageRgb32F(img));
        assert_eq!(r.depth(), Depth::Sixteen);
        assert_eq!(r.plane(Source::R).unwrap().values, vec![65535]);
        assert_eq!(r.plane(Source::A).unwrap().values, vec![65535]);
    }

    #[test]
    fn interleave_sixteen_is_big_endian() {
        let a = Plane::filled(1, 1, Depth::Sixteen, 0x0102);
        let b = Plane::filled(1, 1, Depth::Sixteen, 0x0304);
        let c = Plane::filled(1, 1, Depth::Sixteen, 0x0506);
        let px = Pixels::interleave(&[&a, &b, &c], ChannelLayout::Rgb);
        assert_eq!(px.bytes, vec![1, 2, 3, 4, 5, 6]);
    }

    #[test]
    fn invert_is_its_own_inverse() {
        let p = Plane {
            width: 3,
            height: 1,
            depth: Depth::Eight,
            values: vec![0, 17, 255],
        };
        assert_eq!(p.clone().invert().values, vec![255, 238, 0]);
        assert_eq!(p.clone().invert().invert(), p);
    }
}
