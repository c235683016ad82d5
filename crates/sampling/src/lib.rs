//! Textures shared by celkit's crates. Sampling, for the preview renderer
//! and the line-method measurements: an RGBA texture stored as decoded
//! (8-bit or 16-bit codes, or `f32` when built in code) and read as linear
//! values, nearest and bilinear lookups with glTF's wrap modes, and
//! box-filtered mipmaps, built on first use, with trilinear lookup. And writing: the one deterministic PNG encoder
//! ([`encode_png`]). Sampling follows the GL convention: texel `(x, y)`
//! has its centre at `((x + 0.5) / w, (y + 0.5) / h)` in UV space, and `v`
//! grows downward through the image rows, as glTF's UVs do.
//!
//! ```
//! use cel_sampling::{Texture, Wrap};
//! let t = Texture::from_fn(2, 1, |x, _| [x as f32, 0.0, 0.0, 1.0]);
//! // Halfway between the two texel centres.
//! assert_eq!(t.bilinear([0.5, 0.5], Wrap::Clamp, Wrap::Clamp)[0], 0.5);
//! ```

pub mod distance_line;
pub mod line_filter;
mod mip;
mod png_file;
mod srgb;
mod texels;
mod texture;

pub use mip::{level_of_detail, mip_levels, MipChain};
pub use png_file::{
    encode_png, png_chunk_types, Compression, PngColor, PngDepth, PngError, PngImage,
};
pub use srgb::{linear_to_srgb, srgb_to_linear};
pub use texture::{Taps, TexelCache, Texture};

/// How coordinates outside [0, 1] map back into the texture.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Wrap {
    /// Tile (glTF 10497, the default).
    #[default]
    Repeat,
    /// Clamp to the edge texel (33071).
    Clamp,
    /// Tile with every other copy mirrored (33648).
    Mirror,
}

impl Wrap {
    /// Maps an integer texel coordinate into `0..size`.
    #[inline]
    pub fn texel(self, i: i64, size: u32) -> u32 {
        let n = size as i64;
        if (0..n).contains(&i) {
            // Inside the texture every mode is the identity (and no division runs).
            return i as u32;
        }
        let wrapped = match self {
            Wrap::Repeat => i.rem_euclid(n),
            Wrap::Clamp => i.clamp(0, n - 1),
            Wrap::Mirror => {
                let period = i.rem_euclid(2 * n);
                if period < n {
                    period
                } else {
                    2 * n - 1 - period
                }
            }
        };
        wrapped as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_modes() {
        assert_eq!(Wrap::Repeat.texel(-1, 4), 3);
        assert_eq!(Wrap::Clamp.texel(-1, 4), 0);
        assert_eq!(Wrap::Clamp.texel(9, 4), 3);
        assert_eq!(Wrap::Mirror.texel(4, 4), 3);
        assert_eq!(Wrap::Mirror.texel(-1, 4), 0);
    }

    #[test]
    fn nearest_and_bilinear_hit_texel_centres() {
        let t = Texture::from_fn(4, 4, |x, y| [x as f32, y as f32, 0.0, 1.0]);
        let centre = [(2.0 + 0.5) / 4.0, (1.0 + 0.5) / 4.0];
        assert_eq!(
            t.nearest(centre, Wrap::Clamp, Wrap::Clamp),
            [2.0, 1.0, 0.0, 1.0]
        );
        assert_eq!(
            t.bilinear(centre, Wrap::Clamp, Wrap::Clamp),
            [2.0, 1.0, 0.0, 1.0]
        );
        let between = [3.0 / 4.0, 1.5 / 4.0];
        assert!((t.bilinear(between, Wrap::Clamp, Wrap::Clamp)[0] - 2.5).abs() < 1e-6);
    }
}
