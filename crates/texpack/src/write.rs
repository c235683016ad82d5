//! Writing PNGs with the `png` crate directly, so that the file holds
//! exactly IHDR, IDAT and IEND: no gAMA, iCCP, sRGB, cHRM or tIME chunk that
//! would make an engine treat data as colour or make identical inputs give
//! different bytes. The samples are written as given: no premultiplication,
//! no reduction to grey, no palette.

use crate::{ChannelLayout, Depth, Pixels, TexError};

/// PNG compression effort. The `png` crate's levels; [`Compression::default`]
/// is the one celkit uses (see the README for the size and speed measured).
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
    /// Parses `fastest`, `fast`, `balanced` or `high`.
    pub fn parse(text: &str) -> Option<Compression> {
        match text {
            "fastest" => Some(Compression::Fastest),
            "fast" => Some(Compression::Fast),
            "balanced" => Some(Compression::Balanced),
            "high" => Some(Compression::High),
            _ => None,
        }
    }

    /// Every level, fastest first.
    pub const ALL: [Compression; 4] = [
        Compression::Fastest,
        Compression::Fast,
        Compression::Balanced,
        Compression::High,
    ];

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

/// Encodes `pixels` as a PNG file in memory.
///
/// ```
/// use cel_texpack::{encode_png, Compression, Depth, ChannelLayout, Pixels};
/// let px = Pixels { width: 1, height: 1, depth: Depth::Eight, layout: ChannelLayout::Rgba, bytes: vec![1, 2, 3, 4] };
/// let png = encode_png(&px, Compression::default()).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// ```
pub fn encode_png(pixels: &Pixels, compression: Compression) -> Result<Vec<u8>, TexError> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, pixels.width, pixels.height);
    encoder.set_color(match pixels.layout {
        ChannelLayout::Grey => png::ColorType::Grayscale,
        ChannelLayout::Rgb => png::ColorType::Rgb,
        ChannelLayout::Rgba => png::ColorType::Rgba,
    });
    encoder.set_depth(match pixels.depth {
        Depth::Eight => png::BitDepth::Eight,
        Depth::Sixteen => png::BitDepth::Sixteen,
    });
    encoder.set_compression(compression.to_png());
    let encode_error = |e: png::EncodingError| TexError::Encode {
        reason: e.to_string(),
    };
    let mut writer = encoder.write_header().map_err(encode_error)?;
    writer
        .write_image_data(&pixels.bytes)
        .map_err(encode_error)?;
    writer.finish().map_err(encode_error)?;
    Ok(out)
}

/// The chunk types of a PNG file, in order (`IHDR`, `IDAT`, …), for
/// checking what a file carries besides its samples.
///
/// ```
/// use cel_texpack::{encode_png, png_chunk_types, Compression, Depth, ChannelLayout, Pixels};
/// let px = Pixels { width: 1, height: 1, depth: Depth::Eight, layout: ChannelLayout::Grey, bytes: vec![0] };
/// let png = encode_png(&px, Compression::default()).unwrap();
/// assert_eq!(png_chunk_types(&png), ["IHDR", "IDAT", "IEND"]);
/// ```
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

    fn pixels(layout: ChannelLayout, depth: Depth) -> Pixels {
        let n = 3 * 2 * layout.channels() * usize::from(depth.bits() / 8);
        Pixels {
            width: 3,
            height: 2,
            depth,
            layout,
            bytes: (0..n).map(|i| (i * 37) as u8).collect(),
        }
    }

    #[test]
    fn only_ihdr_idat_iend_at_every_level() {
        for level in Compression::ALL {
            let png = encode_png(&pixels(ChannelLayout::Rgba, Depth::Eight), level).unwrap();
            let types = png_chunk_types(&png);
            assert_eq!(types.first().map(String::as_str), Some("IHDR"));
            assert_eq!(types.last().map(String::as_str), Some("IEND"));
            assert!(
                types[1..types.len() - 1].iter().all(|t| t == "IDAT"),
                "{types:?}"
            );
        }
    }

    #[test]
    fn round_trips_through_the_image_crate_for_every_layout_and_depth() {
        for layout in [ChannelLayout::Grey, ChannelLayout::Rgb, ChannelLayout::Rgba] {
            for depth in [Depth::Eight, Depth::Sixteen] {
                let px = pixels(layout, depth);
                let png = encode_png(&px, Compression::default()).unwrap();
                let back = image::load_from_memory(&png).unwrap();
                assert_eq!(back.color().channel_count() as usize, layout.channels());
                let bytes: Vec<u8> = match depth {
                    Depth::Eight => back.as_bytes().to_vec(),
                    Depth::Sixteen => back
                        .as_bytes()
                        .chunks_exact(2)
                        .flat_map(|c| u16::from_ne_bytes([c[0], c[1]]).to_be_bytes())
                        .collect(),
                };
                assert_eq!(bytes, px.bytes, "{layout:?} {depth:?}");
            }
        }
    }

    #[test]
    fn same_pixels_same_bytes() {
        let px = pixels(ChannelLayout::Rgba, Depth::Sixteen);
        assert_eq!(
            encode_png(&px, Compression::default()).unwrap(),
            encode_png(&px, Compression::default()).unwrap()
        );
    }
}
