//! The lit test's one answer over a whole model triangle, where it has one
//! (most triangles away from the terminator), so that its samples skip the
//! test: the profile's [`Profile::lit_over_range`] over the box the
//! triangle's samples can reach. A sample's shadow offset is a convex mix of
//! the corners'; its `N·L` (interpolated normal, normalized) is at least the
//! smallest corner `n·L` over the longest corner normal when that is
//! positive, at most the largest over the longest when that is negative;
//! and its ilm.G is a weighted mean of the texels its UV's bilinear or
//! nearest lookup reads, which lie in the span of texels around the
//! corners' UVs (a triangle of a mip-mapped ilm, whose lookups reach
//! texels that depend on each sample's footprint, gets no answer).

use cel_profile::Profile;
use glam::Vec3;

use crate::materials::BoundTexture;

/// The widest span of ilm texels, per side, scanned for one triangle; a
/// triangle that spans more gets no answer and its samples take the test.
const MAX_SPAN: i64 = 32;

/// The range of ilm channel `channel` over every lookup at a UV inside the
/// triangle whose corners have the UV sets `corner_uvs`, or `None`.
pub(crate) fn texel_range(
    bound: &BoundTexture,
    corner_uvs: &[[[f32; 2]; 2]; 3],
    channel: usize,
) -> Option<[f32; 2]> {
    if bound.mips.is_some() {
        return None;
    }
    let texture = &bound.texture;
    let uvs = corner_uvs.map(|sets| bound.uv(&sets));
    // Bilinear taps reach floor(u·w − 0.5) and the texel after it; nearest
    // reads floor(u·w), one of the two. Widened a little for the rounding
    // of the interpolated UV.
    let span = |axis: usize, size: u32| -> Option<(i64, i64)> {
        let (lo, hi) = uvs.iter().fold((f32::MAX, f32::MIN), |(lo, hi), uv| {
            (lo.min(uv[axis]), hi.max(uv[axis]))
        });
        let (a, b) = (lo * size as f32 - 0.5 - 1e-3, hi * size as f32 - 0.5 + 1e-3);
        if !(a.is_finite() && b.is_finite()) || b - a > MAX_SPAN as f32 {
            return None;
        }
        Some((a.floor() as i64, b.floor() as i64 + 1))
    };
    let (x0, x1) = span(0, texture.width())?;
    let (y0, y1) = span(1, texture.height())?;
    let mut range = [f32::MAX, f32::MIN];
    for y in y0..=y1 {
        let ty = bound.wrap_t.texel(y, texture.height());
        for x in x0..=x1 {
            let v = texture.texel(bound.wrap_s.texel(x, texture.width()), ty)[channel];
            range = [range[0].min(v), range[1].max(v)];
        }
    }
    range.iter().all(|v| v.is_finite()).then_some(range)
}

/// The answer for a triangle with (facing-signed) corner normals
/// `normals`, corner shadow offsets `shadow_offset` and ilm.G in `ilm_g`,
/// under the unit light direction `light`.
pub(crate) fn uniform_lit(
    profile: &Profile,
    light: Vec3,
    normals: [Vec3; 3],
    shadow_offset: Vec3,
    ilm_g: [f32; 2],
) -> Option<bool> {
    let dots = normals.map(|n| n.dot(light));
    let longest = normals.iter().map(|n| n.length()).fold(0.0f32, f32::max);
    if longest == 0.0 || !dots.iter().all(|d| d.is_finite()) {
        return None;
    }
    let (lo, hi) = (
        dots[0].min(dots[1]).min(dots[2]),
        dots[0].max(dots[1]).max(dots[2]),
    );
    let n_dot_l = [
        if lo >= 0.0 { lo / longest } else { -1.0 },
        if hi <= 0.0 { hi / longest } else { 1.0 },
    ];
    let r_vc = [shadow_offset.min_element(), shadow_offset.max_element()];
    profile.lit_over_range(r_vc, n_dot_l, ilm_g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cel_sampling::{Texture, Wrap};
    use std::sync::Arc;

    fn ramp(wrap: Wrap) -> BoundTexture {
        // G is x / 15 across 16 columns.
        BoundTexture::new(
            Texture::from_fn(16, 4, |x, _| [0.0, x as f32 / 15.0, 0.0, 1.0]),
            wrap,
            wrap,
        )
    }

    fn corners(us: [f32; 3]) -> [[[f32; 2]; 2]; 3] {
        us.map(|u| [[u, 0.5], [0.0, 0.0]])
    }

    #[test]
    fn the_range_holds_every_bilinear_lookup_inside_the_triangle() {
        let bound = ramp(Wrap::Repeat);
        let us = [0.30, 0.42, 0.36];
        let range = texel_range(&bound, &corners(us), 1).expect("narrow");
        for k in 0..=100 {
            let u = 0.30 + 0.12 * k as f32 / 100.0;
            let g = bound.texture.bilinear([u, 0.5], Wrap::Repeat, Wrap::Repeat)[1];
            assert!(range[0] <= g && g <= range[1], "{u}: {g} outside {range:?}");
        }
        // Not the whole texture: a few columns around the corners.
        assert!(range[0] > 0.2 && range[1] < 0.5, "{range:?}");
    }

    #[test]
    fn wrapping_triangles_read_across_the_edge_and_wide_or_mipmapped_ones_get_none() {
        let repeat = texel_range(&ramp(Wrap::Repeat), &corners([0.98, 1.02, 1.0]), 1).unwrap();
        assert_eq!(repeat, [0.0, 1.0]);
        let clamp = texel_range(&ramp(Wrap::Clamp), &corners([0.98, 1.02, 1.0]), 1).unwrap();
        assert!(clamp[0] > 0.9 && clamp[1] == 1.0, "{clamp:?}");
        assert_eq!(
            texel_range(&ramp(Wrap::Repeat), &corners([0.0, 9.0, 3.0]), 1),
            None
        );
        let mut mipped = ramp(Wrap::Repeat);
        mipped.mips = Some(Arc::new(cel_sampling::MipChain::new(&mipped.texture)));
        assert_eq!(texel_range(&mipped, &corners([0.3, 0.4, 0.35]), 1), None);
    }
}
