//! One bilinear tap computation for the textures of a sample that share a
//! layout: the maps of a character usually have one size, one sampler and
//! one UV set, so the base colour, ilm and SSS lookups of a sample read the
//! same four texel positions with the same weights. Each texture is still
//! read once; only the addressing is shared. Lookups that are not plain
//! bilinear (nearest, mipmaps) go through [`sample_texture`] as before.

use cel_sampling::{Taps, TexelCache, Wrap};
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

impl Layout {
    /// The layout of a plain bilinear lookup (`None` for nearest or mipmaps).
    fn of(bound: &BoundTexture) -> Option<Layout> {
        (!bound.nearest && bound.mips.is_none()).then(|| Layout {
            texcoord: bound.texcoord.min(1),
            transform: bound.transform,
            size: (bound.texture.width(), bound.texture.height()),
            wrap: (bound.wrap_s, bound.wrap_t),
        })
    }
}

/// For the lookups of a sample in the order made (ilm, base colour, SSS):
/// whether each can reuse the taps of the plain lookup before it.
pub(crate) fn plan(lookups: [&Option<BoundTexture>; 3]) -> [bool; 3] {
    let mut previous: Option<Layout> = None;
    lookups.map(|bound| match bound.as_ref().and_then(Layout::of) {
        Some(layout) => {
            let shares = previous == Some(layout);
            previous = Some(layout);
            shares
        }
        None => false,
    })
}

/// The lookup of `bound` is the plain bilinear one (no nearest sampler,
/// no mipmaps), whose taps [`first_taps`] gives.
pub(crate) fn plain_bilinear(bound: &BoundTexture) -> bool {
    Layout::of(bound).is_some()
}

/// The taps of a plain bilinear lookup of `bound` at the UV sets `uvs`.
#[inline]
pub(crate) fn first_taps(bound: &BoundTexture, uvs: &[[f32; 2]; 2]) -> Taps {
    bound
        .texture
        .taps(bound.uv(uvs), bound.wrap_s, bound.wrap_t)
}

/// The taps of the last plain lookup of one sample.
#[derive(Default)]
pub(crate) struct SharedTaps {
    last: Option<Taps>,
}

impl SharedTaps {
    /// The taps of a sample whose first plain lookup's taps are `taps`,
    /// where they were worked out already.
    pub(crate) fn starting_with(taps: Option<Taps>) -> SharedTaps {
        SharedTaps { last: taps }
    }

    /// `bound` at the sample's UV sets, as [`sample_texture`] gives it;
    /// `shares` (from [`plan`]) reuses the last plain lookup's taps, and
    /// `texels` the texels this texture's last plain lookup decoded.
    #[inline(always)]
    pub(crate) fn lookup(
        &mut self,
        bound: &BoundTexture,
        shares: bool,
        uvs: &[[f32; 2]; 2],
        derivatives: &[[f32; 4]; 2],
        texels: &mut TexelCache,
    ) -> [f32; 4] {
        if bound.nearest || bound.mips.is_some() {
            return sample_texture(bound, uvs, derivatives);
        }
        let taps = match self.last {
            Some(taps) if shares => taps,
            _ => {
                let taps = first_taps(bound, uvs);
                self.last = Some(taps);
                taps
            }
        };
        bound.texture.filter_cached(&taps, texels)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render_model::Model;

    #[test]
    fn the_sample_maps_share_one_layout_and_a_mip_mapped_map_shares_nothing() {
        let scene = cel_scene::Scene::load(std::path::Path::new("../../samples/character.gltf"))
            .unwrap_or_else(|e| panic!("{e}"));
        let mut model = Model::from_scene(&scene, &cel_profile::Profile::ggxrd()).unwrap();
        let m = &mut model.materials[0];
        assert_eq!(plan([&m.ilm, &m.base, &m.sss]), [false, true, true]);
        let base = m.base.as_mut().expect("a base colour map");
        base.mips = Some(std::sync::Arc::new(cel_sampling::MipChain::new(
            &base.texture,
        )));
        assert_eq!(plan([&m.ilm, &m.base, &m.sss]), [false, false, true]);
        assert_eq!(plan([&None, &m.base, &m.sss]), [false, false, false]);
    }
}
