//! Motomura inner lines (CONVENTIONS.md §6): the line mask sampled from the
//! texture and channel the profile names (ilm.A on UV0 by default, or a
//! separate line texture on another UV set), with nearest or bilinear
//! filtering, the minification-safe area filter of
//! `cel_sampling::line_filter`, or the distance-field line of
//! `cel_sampling::distance_line`; the last two over the sample's UV
//! footprint (one sample's extent, so supersampling does not filter the
//! lines twice). The mask multiplies the shaded colour through
//! `Profile::line_factor`.

use cel_profile::{LineTexture, Profile};
use cel_sampling::line_filter::{line_sample, Footprint};

use crate::materials::{BoundTexture, ShadingMaterial};

/// How the line mask is filtered.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LineFilter {
    /// Nearest texel: shows the texel squares.
    Nearest,
    /// Bilinear: soft edges that work as anti-aliasing while a texel covers at least a pixel.
    #[default]
    Bilinear,
    /// The box (area) filter over the sample's footprint: bilinear when
    /// magnified, the true mean of the covered texels when minified.
    Area,
    /// Trilinear over the texture's box mipmaps where it has them (as an
    /// engine samples a mip-mapped line texture), bilinear otherwise.
    Mip,
    /// The distance-field line of §6: lines as bands derived from the
    /// mask's runs, covered by the 1-D distance to their edges over the
    /// sample's footprint; sharp when magnified, steady when minified.
    Distance,
}

/// Samples a bound texture at the interpolated UV sets.
pub fn sample(bound: &BoundTexture, uvs: &[[f32; 2]; 2], filter: LineFilter) -> [f32; 4] {
    let uv = bound.uv(uvs);
    match filter {
        LineFilter::Nearest => bound.texture.nearest(uv, bound.wrap_s, bound.wrap_t),
        LineFilter::Bilinear | LineFilter::Area | LineFilter::Mip | LineFilter::Distance => {
            bound.texture.bilinear(uv, bound.wrap_s, bound.wrap_t)
        }
    }
}

/// Samples a colour or ilm texture as the engine would: nearest where the
/// sampler asks for it, trilinear over the mipmaps where it has them (with
/// `derivatives[set]`, each UV set's screen derivatives, choosing the
/// level), bilinear otherwise.
pub fn sample_texture(
    bound: &BoundTexture,
    uvs: &[[f32; 2]; 2],
    derivatives: &[[f32; 4]; 2],
) -> [f32; 4] {
    if bound.nearest {
        return sample(bound, uvs, LineFilter::Nearest);
    }
    match &bound.mips {
        Some(mips) => {
            let d = bound.derivatives(derivatives[(bound.texcoord as usize).min(1)]);
            mips.sample(bound.uv(uvs), d, bound.wrap_s, bound.wrap_t)
        }
        None => sample(bound, uvs, LineFilter::Bilinear),
    }
}

/// Channel `channel` of a line mask in UV set `set`: nearest or bilinear,
/// or for [`LineFilter::Area`], [`LineFilter::Mip`] and
/// [`LineFilter::Distance`] the filter over the sample's extent from
/// `derivatives[set]` (each UV set's screen derivatives per sample).
fn sample_lines(
    bound: &BoundTexture,
    set: u32,
    uvs: &[[f32; 2]; 2],
    channel: usize,
    filter: LineFilter,
    derivatives: &[[f32; 4]; 2],
) -> f32 {
    let set = set.min(1);
    let uv = bound.uv_in_set(uvs, set);
    let d = derivatives[set as usize];
    let texture = &bound.texture;
    let (wrap_s, wrap_t) = (bound.wrap_s, bound.wrap_t);
    match filter {
        LineFilter::Area => {
            let [a, b, c, e] = d;
            let footprint = transformed(Footprint::from_derivatives(a, b, c, e), bound);
            line_sample(texture, uv, footprint, wrap_s, wrap_t)[channel]
        }
        LineFilter::Mip => match &bound.mips {
            Some(mips) => mips.sample(uv, bound.derivatives(d), wrap_s, wrap_t)[channel],
            None => texture.bilinear(uv, wrap_s, wrap_t)[channel],
        },
        LineFilter::Distance => {
            bound
                .line_fields
                .get(texture, channel)
                .mask(uv, bound.derivatives(d), wrap_s, wrap_t)
        }
        LineFilter::Nearest => texture.nearest(uv, wrap_s, wrap_t)[channel],
        LineFilter::Bilinear => texture.bilinear(uv, wrap_s, wrap_t)[channel],
    }
}

/// A sample's footprint in the texture's own coordinates: through the linear
/// part of its `KHR_texture_transform`, the bounding box of the transformed
/// box (exact for scale, a little wide under rotation).
fn transformed(footprint: Footprint, bound: &BoundTexture) -> Footprint {
    match &bound.transform {
        None => footprint,
        Some(t) => {
            let [[a, b], [c, d]] = t.matrix();
            Footprint {
                du: a.abs() * footprint.du + b.abs() * footprint.dv,
                dv: c.abs() * footprint.du + d.abs() * footprint.dv,
            }
        }
    }
}

/// The line mask (1 paper, 0 ink) at a sample; `ilm` is the ilm texel
/// already sampled for shading, reused for the ilm-hosted mask where that
/// lookup was the plain bilinear one the filter asks for. `derivatives`
/// are each UV set's screen derivatives per sample (read by the area and
/// distance filters only).
pub fn line_mask(
    profile: &Profile,
    material: &ShadingMaterial,
    uvs: &[[f32; 2]; 2],
    ilm: [f32; 4],
    filter: LineFilter,
    derivatives: &[[f32; 4]; 2],
) -> f32 {
    let channel = profile.lines.channel.index();
    match profile.lines.texture {
        LineTexture::Ilm => match &material.ilm {
            Some(bound) => {
                let set = profile.lines.texcoord;
                let plain_lookup = !bound.nearest && bound.mips.is_none();
                if set == bound.texcoord && filter == LineFilter::Bilinear && plain_lookup {
                    ilm[channel]
                } else {
                    sample_lines(bound, set, uvs, channel, filter, derivatives)
                }
            }
            None => 1.0,
        },
        LineTexture::Separate => material
            .line
            .as_ref()
            .map(|b| sample_lines(b, b.texcoord, uvs, channel, filter, derivatives))
            .unwrap_or(1.0),
    }
}

/// How much of each pixel of `frame` is line ink, in [0, 1]: where the
/// same frame drawn without ink (`paper`) and drawn all ink (`full`) lie on
/// a channel, read on that channel. Pixels where the two differ by 0.05 or
/// less (no line can show there) read 0. For measuring drawn lines.
pub fn ink_coverage(frame: &[f32], paper: &[f32], full: &[f32]) -> Vec<f32> {
    frame
        .iter()
        .zip(paper.iter().zip(full))
        .map(|(&f, (&p, &k))| {
            let range = p - k;
            if range > 0.05 {
                ((p - f) / range).clamp(0.0, 1.0)
            } else {
                0.0
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use cel_sampling::{Texture, Wrap};
    use std::sync::Arc;

    const NONE: [[f32; 4]; 2] = [[0.0; 4]; 2];

    /// A one-row ilm of `width` texels whose A is ink at column `ink`, clamped, no mipmaps.
    fn one_ink_column(width: u32, ink: u32) -> BoundTexture {
        BoundTexture::new(
            Texture::from_fn(width, 1, |x, _| {
                [0.0, 0.5, 0.0, if x == ink { 0.0 } else { 1.0 }]
            }),
            Wrap::Clamp,
            Wrap::Clamp,
        )
    }

    fn stripes() -> BoundTexture {
        // Column 1 of 4 is ink.
        one_ink_column(4, 1)
    }

    #[test]
    fn nearest_and_bilinear_masks_differ_between_texels() {
        let p = Profile::ggxrd();
        let material = ShadingMaterial {
            ilm: Some(stripes()),
            ..ShadingMaterial::default()
        };
        let uvs = [[0.5, 0.5], [0.0, 0.0]];
        let near = line_mask(&p, &material, &uvs, [0.0; 4], LineFilter::Nearest, &NONE);
        assert_eq!(near, 1.0);
        let ilm = sample(material.ilm.as_ref().unwrap(), &uvs, LineFilter::Bilinear);
        let soft = line_mask(&p, &material, &uvs, ilm, LineFilter::Bilinear, &NONE);
        assert!((soft - 0.5).abs() < 1e-6, "{soft}");
        // No ilm texture: paper.
        assert_eq!(
            line_mask(
                &p,
                &ShadingMaterial::default(),
                &uvs,
                [0.0; 4],
                LineFilter::Nearest,
                &NONE
            ),
            1.0
        );
    }

    #[test]
    fn area_filter_keeps_a_minified_line_from_vanishing() {
        let p = Profile::ggxrd();
        // One ink column of 64: a pixel 16 texels wide sees 1/16 of ink wherever it sits.
        let lines = one_ink_column(64, 20);
        let material = ShadingMaterial {
            ilm: Some(lines),
            ..ShadingMaterial::default()
        };
        let wide = [[16.0 / 64.0, 0.0, 0.0, 0.0]; 2];
        for centre in [20.5, 22.0, 26.0] {
            let uvs = [[centre / 64.0, 0.5], [0.0, 0.0]];
            let area = line_mask(&p, &material, &uvs, [0.0; 4], LineFilter::Area, &wide);
            assert!((area - 15.0 / 16.0).abs() < 1e-5, "{centre}: {area}");
        }
        // Bilinear misses it two texels away.
        let uvs = [[23.5 / 64.0, 0.5], [0.0, 0.0]];
        let ilm = sample(material.ilm.as_ref().unwrap(), &uvs, LineFilter::Bilinear);
        assert_eq!(
            line_mask(&p, &material, &uvs, ilm, LineFilter::Bilinear, &wide),
            1.0
        );
    }

    #[test]
    fn the_mip_filter_sees_a_minified_line_through_the_mipmaps() {
        let p = Profile::ggxrd();
        let mut lines = one_ink_column(64, 20);
        lines.mips = Some(Arc::new(cel_sampling::MipChain::new(&lines.texture)));
        let material = ShadingMaterial {
            ilm: Some(lines),
            ..ShadingMaterial::default()
        };
        let uvs = [[23.5 / 64.0, 0.5], [0.0, 0.0]];
        let at = |filter, du: f32| {
            line_mask(
                &p,
                &material,
                &uvs,
                [0.0; 4],
                filter,
                &[[du, 0.0, 0.0, 0.0]; 2],
            )
        };
        // Sixteen texels per sample: level 4, where column 20 is a sixteenth of a texel.
        let mip = at(LineFilter::Mip, 16.0 / 64.0);
        assert!((0.9..0.97).contains(&mip), "{mip}");
        assert_eq!(at(LineFilter::Bilinear, 16.0 / 64.0), 1.0);
        // Magnified it is bilinear.
        assert_eq!(at(LineFilter::Mip, 0.1 / 64.0), 1.0);
    }

    #[test]
    fn texture_transform_moves_the_lookup_and_scales_the_footprint() {
        // Offset by one texel of four: the ink column 1 is read at column 0.
        let mut shifted = stripes();
        shifted.transform = Some(cel_scene::UvTransform {
            offset: [0.25, 0.0],
            rotation: 0.0,
            scale: [1.0, 1.0],
        });
        let at =
            |b: &BoundTexture, u: f32| sample(b, &[[u, 0.5], [0.0, 0.0]], LineFilter::Nearest)[3];
        assert_eq!(at(&stripes(), 0.375), 0.0);
        assert_eq!(at(&shifted, 0.375), 1.0);
        assert_eq!(at(&shifted, 0.125), 0.0);
        // Scale 4: the footprint grows fourfold along u.
        let mut scaled = stripes();
        scaled.transform = Some(cel_scene::UvTransform {
            offset: [0.0, 0.0],
            rotation: 0.0,
            scale: [4.0, 1.0],
        });
        let f = transformed(Footprint { du: 0.1, dv: 0.2 }, &scaled);
        assert!(
            (f.du - 0.4).abs() < 1e-6 && (f.dv - 0.2).abs() < 1e-6,
            "{f:?}"
        );
    }
}
