//! Box-filtered mipmaps with trilinear lookup, the GPU's usual answer to
//! minification and the rival of the area line filter: each level halves
//! the previous one by averaging 2×2 texels; the level of detail is
//! `log2` of the larger screen derivative in texels, as OpenGL specifies.

use crate::{Texture, Wrap};

/// A mip chain, level 0 first.
#[derive(Debug, Clone, PartialEq)]
pub struct MipChain {
    levels: Vec<Texture>,
}

impl MipChain {
    /// Builds the chain of `base` down to 1×1.
    pub fn new(base: &Texture) -> Self {
        let mut levels = vec![base.clone()];
        while levels
            .last()
            .is_some_and(|t| t.width() > 1 || t.height() > 1)
        {
            let prev = levels.last().expect("at least one level");
            let (w, h) = ((prev.width() / 2).max(1), (prev.height() / 2).max(1));
            let next = Texture::from_fn(w, h, |x, y| {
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
            });
            levels.push(next);
        }
        MipChain { levels }
    }

    /// Trilinear lookup with screen derivatives `[∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]`.
    pub fn sample(&self, uv: [f32; 2], d: [f32; 4], wrap_s: Wrap, wrap_t: Wrap) -> [f32; 4] {
        let base = &self.levels[0];
        let (w, h) = (base.width() as f32, base.height() as f32);
        let rho_x = ((d[0] * w).powi(2) + (d[2] * h).powi(2)).sqrt();
        let rho_y = ((d[1] * w).powi(2) + (d[3] * h).powi(2)).sqrt();
        let lod = level_of_detail(rho_x.max(rho_y), self.levels.len());
        let l0 = lod.floor() as usize;
        let l1 = (l0 + 1).min(self.levels.len() - 1);
        let f = lod - l0 as f32;
        let a = self.levels[l0].bilinear(uv, wrap_s, wrap_t);
        let b = self.levels[l1].bilinear(uv, wrap_s, wrap_t);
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
        let sizes: Vec<_> = chain
            .levels
            .iter()
            .map(|l| (l.width(), l.height()))
            .collect();
        assert_eq!(sizes, vec![(4, 2), (2, 1), (1, 1)]);
        assert_eq!(chain.levels[1].texel(1, 0)[0], 0.5);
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
}
