//! Deterministic 8-bit PNG writing with the `png` crate: no gAMA, iCCP, sRGB
//! or tIME chunks, fixed compression, so the same pixels give the same bytes.

use std::path::Path;

use crate::SampleError;

/// Pixel layout of an 8-bit image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// One grey channel.
    Grey,
    /// RGB.
    Rgb,
    /// RGBA.
    Rgba,
}

impl Layout {
    fn channels(self) -> usize {
        match self {
            Layout::Grey => 1,
            Layout::Rgb => 3,
            Layout::Rgba => 4,
        }
    }
}

/// Encodes `pixels` (row-major, `layout` channels per pixel) as PNG bytes.
pub fn encode(
    path: &Path,
    size: u32,
    layout: Layout,
    pixels: &[u8],
) -> Result<Vec<u8>, SampleError> {
    assert_eq!(
        pixels.len(),
        (size * size) as usize * layout.channels(),
        "pixel buffer size"
    );
    let mut bytes = Vec::new();
    let err = |source| SampleError::Png {
        path: path.to_path_buf(),
        source,
    };
    {
        let mut encoder = png::Encoder::new(&mut bytes, size, size);
        encoder.set_color(match layout {
            Layout::Grey => png::ColorType::Grayscale,
            Layout::Rgb => png::ColorType::Rgb,
            Layout::Rgba => png::ColorType::Rgba,
        });
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::High);
        let mut writer = encoder.write_header().map_err(err)?;
        writer.write_image_data(pixels).map_err(err)?;
        writer.finish().map_err(err)?;
    }
    Ok(bytes)
}

/// Writes a PNG through a temporary file and a rename.
pub fn write(path: &Path, size: u32, layout: Layout, pixels: &[u8]) -> Result<(), SampleError> {
    let bytes = encode(path, size, layout, pixels)?;
    cel_scene::write_file_atomic(path, &bytes)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_colour_space_or_time_chunks() {
        let bytes = encode(Path::new("t.png"), 4, Layout::Rgba, &[7; 64]).unwrap();
        for chunk in [b"gAMA", b"iCCP", b"sRGB", b"tIME", b"cHRM"] {
            assert!(!bytes.windows(4).any(|w| w == chunk), "{chunk:?}");
        }
        assert_eq!(
            bytes,
            encode(Path::new("t.png"), 4, Layout::Rgba, &[7; 64]).unwrap()
        );
    }
}
