//! The one PNG writer every celkit output goes through (packed and unpacked
//! textures, SSS maps, line masks and overlays, renders, the bundled
//! samples). It uses the `png` crate directly, so that a file holds exactly
//! IHDR, IDAT and IEND: no gAMA, iCCP, sRGB, cHRM or tIME chunk that would
//! make an engine treat data as colour or make identical pixels give
//! different bytes. The samples are written as given: no premultiplication,
//! no reduction to grey, no palette.
//!
//! It lives here, in the texture crate the feature crates already share,
//! because texpack, lines and preview must not depend on each other.

/// How the samples of one pixel are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PngColor {
    /// One grey sample.
    Grey,
    /// Red, green, blue.
    Rgb,
    /// Red, green, blue, alpha.
    Rgba,
}

impl PngColor {
    /// Samples per pixel.
    pub fn channels(self) -> usize {
        match self {
            PngColor::Grey => 1,
            PngColor::Rgb => 3,
            PngColor::Rgba => 4,
        }
    }
}

/// Bits per sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PngDepth {
    /// One byte per sample.
    Eight,
    /// Two bytes per sample, big-endian as PNG stores them.
    Sixteen,
}

/// PNG compression effort: the `png` crate's levels. [`Compression::default`]
/// is the one celkit's texture commands use (see the README for the size
/// and speed measured).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Compression {
    /// fdeflate with the Up filter: fastest, largest.
    Fastest,
    /// fdeflate with adaptive filtering: very fast, within a few percent of zlib's size.
    #[default]
    Fast,
    /// zlib level 6 with adaptive filtering.
    Balanced,
    /// zlib level 9 with adaptive filtering: slowest, smallest.
    High,
}

impl Compression {
    /// Every level, fastest first.
    pub const ALL: [Compression; 4] = [
        Compression::Fastest,
        Compression::Fast,
        Compression::Balanced,
        Compression::High,
    ];

    /// Parses `fastest`, `fast`, `balanced` or `high`.
    pub fn parse(text: &str) -> Option<Compression> {
        Compression::ALL.into_iter().find(|c| c.name() == text)
    }

    /// The lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Compression::Fastest => "fastest",
            Compression::Fast => "fast",
            Compression::Balanced => "balanced",
            Compression::High => "high",
        }
    }

    fn to_png(self) -> png::Compression {
        match self {
            Compression::Fastest => png::Compression::Fastest,
            Compression::Fast => png::Compression::Fast,
            Compression::Balanced => png::Compression::Balanced,
            Compression::High => png::Compression::High,
        }
    }
}

/// Pixels to encode: `samples` row-major, top row first, `color` samples
/// per pixel of `depth` bits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PngImage<'a> {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Sample layout.
    pub color: PngColor,
    /// Sample depth.
    pub depth: PngDepth,
    /// The samples.
    pub samples: &'a [u8],
}

/// The encoder refused the image (a zero size, or a sample buffer that
/// does not match the size).
#[derive(Debug, thiserror::Error)]
#[error(transparent)]
pub struct PngError(#[from] png::EncodingError);

/// Encodes `image` as PNG bytes: IHDR, IDAT and IEND only, so the same
/// pixels at the same `compression` always give the same bytes.
///
/// ```
/// use cel_sampling::{encode_png, png_chunk_types, Compression, PngColor, PngDepth, PngImage};
/// let image = PngImage { width: 1, height: 1, color: PngColor::Grey, depth: PngDepth::Eight, samples: &[0] };
/// let png = encode_png(&image, Compression::default()).unwrap();
/// assert_eq!(png_chunk_types(&png), ["IHDR", "IDAT", "IEND"]);
/// ```
pub fn encode_png(image: &PngImage, compression: Compression) -> Result<Vec<u8>, PngError> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, image.width, image.height);
    encoder.set_color(match image.color {
        PngColor::Grey => png::ColorType::Grayscale,
        PngColor::Rgb => png::ColorType::Rgb,
        PngColor::Rgba => png::ColorType::Rgba,
    });
    encoder.set_depth(match image.depth {
        PngDepth::Eight => png::BitDepth::Eight,
        PngDepth::Sixteen => png::BitDepth::Sixteen,
    });
    encoder.set_compression(compression.to_png());
    let mut writer = encoder.write_header()?;
    writer.write_image_data(image.samples)?;
    writer.finish()?;
    Ok(out)
}

/// The chunk types of a PNG file, in order (`IHDR`, `IDAT`, …), for
/// checking what a file carries besides its samples.
pub fn png_chunk_types(png: &[u8]) -> Vec<String> {
    let mut types = Vec::new();
    let mut at = 8;
    while at + 8 <= png.len() {
        let len = u32::from_be_bytes([png[at], png[at + 1], png[at + 2], png[at + 3]]) as usize;
        types.push(String::from_utf8_lossy(&png[at + 4..at + 8]).into_owned());
        at = at.saturating_add(12).saturating_add(len);
    }
    types
}

#[cfg(test)]
mod tests {
    use super::*;

    fn samples(color: PngColor, depth: PngDepth) -> Vec<u8> {
        let bytes = match depth {
            PngDepth::Eight => 1,
            PngDepth::Sixteen => 2,
        };
        (0..3 * 2 * color.channels() * bytes)
            .map(|i| (i * 37) as u8)
            .collect()
    }

    #[test]
    fn only_ihdr_idat_iend_at_every_level_layout_and_depth() {
        for compression in Compression::ALL {
            for color in [PngColor::Grey, PngColor::Rgb, PngColor::Rgba] {
                for depth in [PngDepth::Eight, PngDepth::Sixteen] {
                    let samples = samples(color, depth);
                    let image = PngImage {
                        width: 3,
                        height: 2,
                        color,
                        depth,
                        samples: &samples,
                    };
                    let png = encode_png(&image, compression).unwrap();
                    let types = png_chunk_types(&png);
                    assert_eq!(types.first().map(String::as_str), Some("IHDR"));
                    assert_eq!(types.last().map(String::as_str), Some("IEND"));
                    assert!(
                        types[1..types.len() - 1].iter().all(|t| t == "IDAT"),
                        "{types:?}"
                    );
                    assert_eq!(png, encode_png(&image, compression).unwrap());
                }
            }
        }
    }

    #[test]
    fn a_buffer_of_the_wrong_size_is_an_error() {
        let image = PngImage {
            width: 2,
            height: 2,
            color: PngColor::Rgba,
            depth: PngDepth::Eight,
            samples: &[0; 15],
        };
        assert!(encode_png(&image, Compression::Fast).is_err());
    }

    #[test]
    fn levels_parse_by_name() {
        for level in Compression::ALL {
            assert_eq!(Compression::parse(level.name()), Some(level));
        }
        assert_eq!(Compression::parse("best"), None);
    }
}
