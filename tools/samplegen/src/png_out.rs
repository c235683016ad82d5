//! Writing the sample textures: square 8-bit images through celkit's one PNG
//! writer ([`cel_sampling::encode_png`]: no gAMA, iCCP, sRGB or tIME chunks)
//! at the highest compression, so the same pixels give the same bytes.

use std::path::Path;

use cel_sampling::{Compression, PngColor, PngDepth, PngImage};

use crate::SampleError;

/// Encodes `pixels` (a `size`×`size` image, row-major, `color` samples per
/// pixel) as PNG bytes.
pub fn encode(
    path: &Path,
    size: u32,
    color: PngColor,
    pixels: &[u8],
) -> Result<Vec<u8>, SampleError> {
    assert_eq!(
        pixels.len(),
        (size * size) as usize * color.channels(),
        "pixel buffer size"
    );
    let image = PngImage {
        width: size,
        height: size,
        color,
        depth: PngDepth::Eight,
        samples: pixels,
    };
    cel_sampling::encode_png(&image, Compression::High).map_err(|source| SampleError::Png {
        path: path.to_path_buf(),
        source,
    })
}

/// Writes a PNG through a temporary file and a rename.
pub fn write(path: &Path, size: u32, color: PngColor, pixels: &[u8]) -> Result<(), SampleError> {
    let bytes = encode(path, size, color, pixels)?;
    cel_scene::write_file_atomic(path, &bytes)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_colour_space_or_time_chunks() {
        let bytes = encode(Path::new("t.png"), 4, PngColor::Rgba, &[7; 64]).unwrap();
        for chunk in [b"gAMA", b"iCCP", b"sRGB", b"tIME", b"cHRM"] {
            assert!(!bytes.windows(4).any(|w| w == chunk), "{chunk:?}");
        }
        assert_eq!(
            bytes,
            encode(Path::new("t.png"), 4, PngColor::Rgba, &[7; 64]).unwrap()
        );
    }
}
