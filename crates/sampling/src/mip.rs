//! Box-filtered mipmaps with trilinear lookup, the GPU's usual answer to
//! minification and the rival of the area line filter: each level halves
//! the previous one by averaging 2×2 texels; the level of detail is
//! `log2` of the larger screen derivative in texels, as OpenGL specifies.

use std::sync::OnceLock;

use crate::texels::{encode16, encode8, Texels};
use crate::{Texture, Wrap};

/// A mip chain, level 0 first. Levels below 0 are built on first use (a
/// frame that never minifies a texture that far never pays for them), each
/// from the one above, and stored like level 0: `f32` stays `f32`, 8-bit
/// and 16-bit codes are averaged in linear light and coded again (through
/// the sRGB curve for a colour texture), as a GPU stores the mipmaps of an
/// `SRGB8_ALPHA8` texture.
#[derive(Debug, Clone, PartialEq)]
pub struct MipChain {
    base: Texture,
    /// Levels 1, 2, … down to 1×1.
    below: Vec<OnceLock<Texture>>,
}

/// The 2×2 box average of `prev`, stored like it.
fn halve(prev: &Texture) -> Texture {
    let (w, h) = ((prev.width() / 2).max(1), (prev.height() / 2).max(1));
    let mean = |x: u32, y: u32| {
        let mut sum = [0.0; 4];
        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let t = prev.texel(
                (2 * x + dx).min(prev.width() - 1),
                (2 * y + dy).min(prev.height() - 1),
            );
            for c in 0..4 {
                sum[c] += t[c] / 4.0;
            }
        }
        sum
    };
    let srgb = prev.is_srgb();
    // Every texel's mean, each channel coded by `encode` (the sRGB curve on
    // the colour channels of a colour texture).
    fn codes<T>(
        w: u32,
        h: u32,
        mean: impl Fn(u32, u32) -> [f32; 4],
        srgb: bool,
        encode: fn(f32, bool) -> T,
    ) -> Vec<T> {
        (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .flat_map(|(x, y)| {
                let m = mean(x, y);
                (0..4).map(move |c| encode(m[c], srgb && c < 3))
            })
            .collect()
    }
    let storage = match prev.storage() {
        Texels::Float(_) => Texels::Float(
            (0..h)
                .flat_map(|y| (0..w).map(move |x| (x, y)))
                .map(|(x, y)| mean(x, y))
                .collect(),
        ),
        Texels::Unorm8(_) => Texels::Unorm8(codes(w, h, mean, srgb, encode8)),
        Texels::Unorm16(_) => Texels::Unorm16(codes(w, h, mean, srgb, encode16)),
    };
    Texture::from_storage(w, h, storage, srgb)
}

impl MipChain {
    /// The chain of `base` down to 1×1 (levels below 0 built when first read).
    pub fn new(base: &Texture) -> Self {
        let (mut w, mut h, mut count) = (base.width(), base.height(), 0);
        while w > 1 || h > 1 {
            (w, h) = ((w / 2).max(1), (h / 2).max(1));
            count += 1;
        }
        MipChain {
            base: base.clone(),
            below: (0..count).map(|_| OnceLock::new()).collect(),
        }
    }

    /// How many levels the chain has, level 0 included.
    pub fn len(&self) -> usize {
        self.below.len() + 1
    }

    /// A chain always has level 0.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Level `k` (0 is the base), built now if it was not yet.
    pub fn level(&self, k: usize) -> &Texture {
        match k {
            0 => &self.base,
            _ => self.below[k - 1].get_or_init(|| halve(self.level(k - 1))),
        }
    }

    /// How many levels below 0 have been built so far.
    pub fn built(&self) -> usize {
        self.below.iter().filter(|l| l.get().is_some()).count()
    }

    /// Trilinear lookup with screen derivatives `[∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]`.
    pub fn sample(&self, uv: [f32; 2], d: [f32; 4], wrap_s: Wrap, wrap_t: Wrap) -> [f32; 4] {
        let (w, h) = (self.base.width() as f32, self.base.height() as f32);
        let rho_x = ((d[0] * w).powi(2) + (d[2] * h).powi(2)).sqrt();
        let rho_y = ((d[1] * w).powi(2) + (d[3] * h).powi(2)).sqrt();
        let lod = level_of_detail(rho_x.max(rho_y), self.len());
        let l0 = lod.floor() as usize;
        let l1 = (l0 + 1).min(self.len() - 1);
        let f = lod - l0 as f32;
        let a = self.level(l0).bilinear(uv, wrap_s, wrap_t);
        if f == 0.0 {
            // The next level has no weight: its lookup (and its build) is not needed.
            return a;
        }
        let b = self.level(l1).bilinear(uv, wrap_s, wrap_t);
        [0, 1, 2, 3].map(|c| a[c] * (1.0 - f) + b[c] * f)
    }
}

/// The number of levels of the mip chain of a `width × height` texture,
/// halving (rounding down, at least 1) to 1×1.
///
/// ```
/// assert_eq!(cel_sampling::mip_levels(256, 256), 9);
/// assert_eq!(cel_sampling::mip_levels(4, 2), 3);
/// ```
pub fn mip_levels(width: u32, height: u32) -> usize {
    (32 - width.max(height).max(1).leading_zeros()) as usize
}

/// OpenGL's level of detail for a footprint of `texels_per_pixel` (the
/// larger screen derivative in level-0 texels) in a chain of `levels`:
/// `log2`, clamped to the chain. Trilinear filtering reads the levels
/// `floor` and `floor + 1` of it.
///
/// ```
/// assert_eq!(cel_sampling::level_of_detail(0.5, 9), 0.0);
/// assert_eq!(cel_sampling::level_of_detail(4.0, 9), 2.0);
/// assert_eq!(cel_sampling::level_of_detail(1e6, 9), 8.0);
/// ```
pub fn level_of_detail(texels_per_pixel: f32, levels: usize) -> f32 {
    texels_per_pixel
        .max(1e-8)
        .log2()
        .clamp(0.0, levels.saturating_sub(1) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_halve_to_one_texel_and_average_the_one_above() {
        // A 4×2 checker of 0 and 1: every level below averages to 0.5.
        let base = Texture::from_fn(4, 2, |x, y| [((x + y) % 2) as f32, 0.0, 0.0, 1.0]);
        let chain = MipChain::new(&base);
        let sizes: Vec<_> = (0..chain.len())
            .map(|k| (chain.level(k).width(), chain.level(k).height()))
            .collect();
        assert_eq!(sizes, vec![(4, 2), (2, 1), (1, 1)]);
        assert_eq!(chain.level(1).texel(1, 0)[0], 0.5);
        // Magnified (derivatives under a texel): level 0, plain bilinear.
        let uv = [0.3, 0.6];
        let tiny = [0.01, 0.0, 0.0, 0.01];
        assert_eq!(
            chain.sample(uv, tiny, Wrap::Clamp, Wrap::Clamp),
            base.bilinear(uv, Wrap::Clamp, Wrap::Clamp)
        );
        // Minified to the whole texture: the mean.
        let whole = [1.0, 0.0, 0.0, 1.0];
        assert_eq!(chain.sample(uv, whole, Wrap::Clamp, Wrap::Clamp)[0], 0.5);
    }

    #[test]
    fn levels_are_built_when_first_read_and_magnified_lookups_build_none() {
        let base = Texture::from_rgba8_vec(8, 8, vec![200; 8 * 8 * 4], true).expect("8×8");
        let chain = MipChain::new(&base);
        assert_eq!((chain.len(), chain.built()), (4, 0));
        let tiny = [0.01, 0.0, 0.0, 0.01];
        chain.sample([0.5, 0.5], tiny, Wrap::Repeat, Wrap::Repeat);
        assert_eq!(chain.built(), 0);
        // A footprint of 2.5 texels reads levels 1 and 2, and builds no more.
        chain.sample(
            [0.5, 0.5],
            [2.5 / 8.0, 0.0, 0.0, 0.0],
            Wrap::Repeat,
            Wrap::Repeat,
        );
        assert_eq!(chain.built(), 2);
        assert_eq!(chain.level(2).storage_bytes(), 2 * 2 * 4);
    }

    #[test]
    fn eight_bit_srgb_levels_average_in_linear_light_and_keep_eight_bits() {
        // Black and white columns: the mean light is 0.5, sRGB code 188, not 128.
        let rgba: Vec<u8> = (0..2 * 2)
            .flat_map(|i| {
                let v = if i % 2 == 0 { 0 } else { 255 };
                [v, v, v, 255]
            })
            .collect();
        let base = Texture::from_rgba8_vec(2, 2, rgba, true).expect("2×2");
        let chain = MipChain::new(&base);
        let top = chain.level(1);
        assert_eq!(top.storage_bytes(), 4);
        assert!(top.is_srgb());
        assert!((top.texel(0, 0)[0] - crate::srgb_to_linear(188.0 / 255.0)).abs() < 1e-6);
        assert_eq!(top.texel(0, 0)[3], 1.0);
        // Read as data, the same codes average to the code in the middle.
        let data = MipChain::new(&base.with_srgb(false));
        assert_eq!(data.level(1).texel(0, 0)[0], 128.0 / 255.0);
    }
}
