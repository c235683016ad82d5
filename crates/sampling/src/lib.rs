//! Textures shared by celkit's crates. Sampling, for the preview renderer
//! and the line-method measurements: a linear `f32` RGBA texture, nearest
//! and bilinear lookups with glTF's wrap modes, and box-filtered mipmaps with
//! trilinear lookup. And writing: the one deterministic PNG encoder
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

pub use mip::{level_of_detail, mip_levels, MipChain};
pub use png_file::{
    encode_png, png_chunk_types, Compression, PngColor, PngDepth, PngError, PngImage,
};
pub use srgb::{linear_to_srgb, srgb_to_linear};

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
    pub fn texel(self, i: i64, size: u32) -> u32 {
        let n = size as i64;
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

/// A linear RGBA texture of `f32` texels, row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    width: u32,
    height: u32,
    texels: Vec<[f32; 4]>,
}

impl Texture {
    /// A texture from row-major texels; `None` if the sizes disagree or are zero.
    pub fn new(width: u32, height: u32, texels: Vec<[f32; 4]>) -> Option<Self> {
        (width > 0 && height > 0 && texels.len() == width as usize * height as usize).then_some(
            Texture {
                width,
                height,
                texels,
            },
        )
    }

    /// A texture whose texel `(x, y)` is `f(x, y)`.
    pub fn from_fn(width: u32, height: u32, f: impl Fn(u32, u32) -> [f32; 4]) -> Self {
        assert!(width > 0 && height > 0, "texture sizes must be positive");
        let texels = (0..height)
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .map(|(x, y)| f(x, y))
            .collect();
        Texture {
            width,
            height,
            texels,
        }
    }

    /// A 1×1 texture of one value (the default when a material has no texture).
    pub fn constant(value: [f32; 4]) -> Self {
        Texture {
            width: 1,
            height: 1,
            texels: vec![value],
        }
    }

    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Row-major texels.
    pub fn texels(&self) -> &[[f32; 4]] {
        &self.texels
    }

    /// Texel `(x, y)`, both in range.
    pub fn texel(&self, x: u32, y: u32) -> [f32; 4] {
        self.texels[y as usize * self.width as usize + x as usize]
    }

    /// Nearest-texel lookup at `uv`.
    pub fn nearest(&self, uv: [f32; 2], wrap_s: Wrap, wrap_t: Wrap) -> [f32; 4] {
        let x = (uv[0] * self.width as f32).floor() as i64;
        let y = (uv[1] * self.height as f32).floor() as i64;
        self.texel(wrap_s.texel(x, self.width), wrap_t.texel(y, self.height))
    }

    /// Bilinear lookup at `uv` between the four nearest texel centres.
    pub fn bilinear(&self, uv: [f32; 2], wrap_s: Wrap, wrap_t: Wrap) -> [f32; 4] {
        let fx = uv[0] * self.width as f32 - 0.5;
        let fy = uv[1] * self.height as f32 - 0.5;
        let (x0, y0) = (fx.floor(), fy.floor());
        let (tx, ty) = (fx - x0, fy - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let xs = [
            wrap_s.texel(x0, self.width),
            wrap_s.texel(x0 + 1, self.width),
        ];
        let ys = [
            wrap_t.texel(y0, self.height),
            wrap_t.texel(y0 + 1, self.height),
        ];
        let mut out = [0.0; 4];
        for (j, &y) in ys.iter().enumerate() {
            let wy = if j == 0 { 1.0 - ty } else { ty };
            for (i, &x) in xs.iter().enumerate() {
                let w = wy * if i == 0 { 1.0 - tx } else { tx };
                let t = self.texel(x, y);
                for c in 0..4 {
                    out[c] += w * t[c];
                }
            }
        }
        out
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
