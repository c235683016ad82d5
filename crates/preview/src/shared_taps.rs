//! One bilinear tap computation for the textures of a sample that share a
//! layout: the maps of a character usually have one size, one sampler and
//! one UV set, so the base colour, ilm and SSS lookups of a sample read the
//! same four texel positions with the same weights. Each texture is still
//! read once; only the addressing is shared. Lookups that are not plain
//! bilinear (nearest, mipmaps) go through [`sample_texture`] as before.

use cel_sampling::{Taps, Wrap};
use cel_scene::UvTransform;

use crate::inner_lines::sample_texture;
use crate::materials::BoundTexture;

/// What a bilinear lookup's taps depend on.
#[derive(Clone, Copy, PartialEq)]
struct Layout {
    texcoord: u32,
    transform: Option<UvTransform>,
    size: (u32, u32),
    wrap: (Wrap, Wrap),
}

/// The taps of the last plain lookup of one sample.
#[derive(Default)]
pub(crate) struct SharedTaps {
    last: Option<(Layout, Taps)>,
}

impl SharedTaps {
    /// `bound` at the sample's UV sets, as [`sample_texture`] gives it.
    #[inline]
    pub(crate) fn lookup(
        &mut self,
        bound: &BoundTexture,
        uvs: &[[f32; 2]; 2],
        derivatives: &[[f32; 4]; 2],
    ) -> [f32; 4] {
        if bound.nearest || bound.mips.is_some() {
            return sample_texture(bound, uvs, derivatives);
        }
        let texture = &bound.texture;
        let layout = Layout {
            texcoord: bound.texcoord.min(1),
            transform: bound.transform,
            size: (texture.width(), texture.height()),
            wrap: (bound.wrap_s, bound.wrap_t),
        };
        let taps = match &self.last {
            Some((l, taps)) if *l == layout => *taps,
            _ => {
                let taps = texture.taps(bound.uv(uvs), bound.wrap_s, bound.wrap_t);
                self.last = Some((layout, taps));
                taps
            }
        };
        texture.filter(&taps)
    }
}
