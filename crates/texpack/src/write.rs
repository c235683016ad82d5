//! Writing texpack's [`Pixels`] as PNG through celkit's one PNG writer,
//! [`cel_sampling::encode_png`]: IHDR, IDAT and IEND only, the samples as
//! given (no premultiplication, no reduction to grey, no palette).

use cel_sampling::{PngColor, PngDepth, PngImage};

pub use cel_sampling::{png_chunk_types, Compression};

use crate::{ChannelLayout, Depth, Pixels, TexError};

/// Encodes `pixels` as a PNG file in memory.
///
/// ```
/// use cel_texpack::{encode_png, png_chunk_types, ChannelLayout, Compression, Depth, Pixels};
/// let px = Pixels { width: 1, height: 1, depth: Depth::Eight, layout: ChannelLayout::Rgba, bytes: vec![1, 2, 3, 4] };
/// let png = encode_png(&px, Compression::default()).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// assert_eq!(png_chunk_types(&png), ["IHDR", "IDAT", "IEND"]);
/// ```
pub fn encode_png(pixels: &Pixels, compression: Compression) -> Result<Vec<u8>, TexError> {
    let image = PngImage {
        width: pixels.width,
        height: pixels.height,
        color: match pixels.layout {
            ChannelLayout::Grey => PngColor::Grey,
            ChannelLayout::Rgb => PngColor::Rgb,
            ChannelLayout::Rgba => PngColor::Rgba,
        },
        depth: match pixels.depth {
            Depth::Eight => PngDepth::Eight,
            Depth::Sixteen => PngDepth::Sixteen,
        },
        samples: &pixels.bytes,
    };
    cel_sampling::encode_png(&image, compression).map_err(|e| TexError::Encode {
        reason: e.to_string(),
    })
}

// The chunk list and determinism are tested with the writer, in cel-sampling.
// The chunk list and determinism are tested with the writer, in cel-sampling.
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
}
