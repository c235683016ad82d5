//! Motomura inner lines (CONVENTIONS.md §6): the line mask sampled from the
//! texture and channel the profile names (ilm.A on UV0 by default, or a
//! separate line texture on another UV set), with nearest or bilinear
//! filtering. The mask multiplies the shaded colour through
//! `Profile::line_factor`.

use cel_profile::{LineTexture, Profile};

use crate::materials::{BoundTexture, ShadingMaterial};

/// How the line mask is filtered.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LineFilter {
    /// Nearest texel: shows the texel squares.
    Nearest,
    /// Bilinear: soft edges that work as anti-aliasing while a texel covers at least a pixel.
    #[default]
    Bilinear,
}

impl LineFilter {
    /// Parses `nearest` or `bilinear`.
    pub fn parse(text: &str) -> Option<LineFilter> {
        match text {
            "nearest" => Some(LineFilter::Nearest),
            "bilinear" => Some(LineFilter::Bilinear),
            _ => None,
        }
    }
}

/// Samples a bound texture at the interpolated UV sets.
pub fn sample(bound: &BoundTexture, uvs: &[[f32; 2]; 2], filter: LineFilter) -> [f32; 4] {
    let uv = uvs[(bound.texcoord as usize).min(1)];
    match filter {
        LineFilter::Nearest => bound.texture.nearest(uv, bound.wrap_s, bound.wrap_t),
        LineFilter::Bilinear => bound.texture.bilinear(uv, bound.wrap_s, bound.wrap_t),
    }
}

/// The line mask (1 paper, 0 ink) at a sample; `ilm` is the ilm texel
/// already sampled (with the material's filter) for the ilm-hosted case.
pub fn line_mask(
    profile: &Profile,
    material: &ShadingMaterial,
    uvs: &[[f32; 2]; 2],
    ilm: [f32; 4],
    filter: LineFilter,
) -> f32 {
    let channel = profile.lines.channel.index();
    match profile.lines.texture {
        LineTexture::Ilm => match &material.ilm {
            Some(bound) => {
                let mut b = bound.clone();
                b.texcoord = profile.lines.texcoord;
                if b.texcoord == bound.texcoord && filter == LineFilter::Bilinear {
                    ilm[channel]
                } else {
                    sample(&b, uvs, filter)[channel]
                }
            }
            None => 1.0,
        },
        LineTexture::Separate => material
            .line
            .as_ref()
            .map(|b| sample(b, uvs, filter)[channel])
            .unwrap_or(1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cel_sampling::{Texture, Wrap};
    use std::sync::Arc;

    fn stripes() -> BoundTexture {
        // Column 1 of 4 is ink.
        BoundTexture {
            texture: Arc::new(Texture::from_fn(4, 1, |x, _| {
                [0.0, 0.5, 0.0, if x == 1 { 0.0 } else { 1.0 }]
            })),
            texcoord: 0,
            wrap_s: Wrap::Clamp,
            wrap_t: Wrap::Clamp,
        }
    }

    #[test]
    fn nearest_and_bilinear_masks_differ_between_texels() {
        let p = Profile::ggxrd();
        let material = ShadingMaterial {
            ilm: Some(stripes()),
            ..ShadingMaterial::default()
        };
        let uvs = [[0.5, 0.5], [0.0, 0.0]];
        let near = line_mask(&p, &material, &uvs, [0.0; 4], LineFilter::Nearest);
        assert_eq!(near, 1.0);
        let ilm = sample(material.ilm.as_ref().unwrap(), &uvs, LineFilter::Bilinear);
        let soft = line_mask(&p, &material, &uvs, ilm, LineFilter::Bilinear);
        assert!((soft - 0.5).abs() < 1e-6, "{soft}");
        // No ilm texture: paper.
        assert_eq!(
            line_mask(
                &p,
                &ShadingMaterial::default(),
                &uvs,
                [0.0; 4],
                LineFilter::Nearest
            ),
            1.0
        );
    }
}
