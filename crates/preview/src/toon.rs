//! The toon shader of CONVENTIONS.md §5, per sample. Every decision comes
//! from the profile's formulas (`is_lit`, `specular`, `line_factor`), so the
//! render agrees with what the lint assumed:
//!
//! ```text
//! colour = lit ? base·light + spec : base·SSS·ambient
//! spec   = ilm.R · light  where  max(N·H, 0)^shininess ≥ 1 − ilm.B
//! final  = colour · lerp(line_colour, 1, line mask)
//! ```

use cel_profile::Profile;
use glam::Vec3;

/// The character's light and the ambient colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lighting {
    /// Unit vector towards the light, world space.
    pub direction: Vec3,
    /// Light colour, linear RGB.
    pub colour: [f32; 3],
    /// Ambient colour, linear RGB (multiplies the SSS tint in shadow).
    pub ambient: [f32; 3],
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting {
            direction: Vec3::new(0.3, 0.6, 0.7).normalize(),
            colour: [1.0; 3],
            ambient: [1.0; 3],
        }
    }
}

impl Lighting {
    /// This lighting with the direction and colour of the light a model
    /// stores for itself (`extras.celkit.light`); the ambient stays.
    pub fn with_stored(self, light: &cel_scene::StoredLight) -> Lighting {
        Lighting {
            direction: Vec3::from(light.direction).normalize(),
            colour: light.color,
            ..self
        }
    }
}

/// What the shader needs at one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceSample {
    /// Unit shading normal.
    pub normal: Vec3,
    /// Unit vector towards the eye.
    pub to_eye: Vec3,
    /// The shadow-offset control of `COLOR_0` (R by default).
    pub shadow_offset: f32,
    /// Base colour (texture × factor), linear.
    pub base: [f32; 4],
    /// ilm texel.
    pub ilm: [f32; 4],
    /// SSS texel, linear.
    pub sss: [f32; 4],
    /// Line mask: 1 paper, 0 ink.
    pub line_mask: f32,
}

/// The shader's result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shaded {
    /// Linear RGB.
    pub colour: [f32; 3],
    /// The sample is lit.
    pub lit: bool,
}

/// Shades one sample with the profile's formulas. `line_colour` is the ink.
pub fn toon(
    profile: &Profile,
    light: &Lighting,
    s: &SurfaceSample,
    line_colour: [f32; 3],
) -> Shaded {
    let ilm_g = s.ilm[profile.ilm.shadow_threshold.index()];
    let lit = profile.is_lit(s.shadow_offset, s.normal.dot(light.direction), ilm_g);
    Shaded {
        colour: toon_colour(profile, light, lit, s, line_colour),
        lit,
    }
}

/// The colour of a sample once the lit test has decided `lit`.
#[inline]
pub fn toon_colour(
    profile: &Profile,
    light: &Lighting,
    lit: bool,
    s: &SurfaceSample,
    line_colour: [f32; 3],
) -> [f32; 3] {
    let mut colour = [0.0; 3];
    if lit {
        let ilm_r = s.ilm[profile.ilm.specular_intensity.index()];
        // With ilm.R = 0 the specular term is 0 whatever N·H is: skip the power.
        let spec = if ilm_r == 0.0 {
            0.0
        } else {
            let half = (light.direction + s.to_eye).normalize_or_zero();
            profile.specular(
                ilm_r,
                s.ilm[profile.ilm.specular_ease.index()],
                s.normal.dot(half),
            )
        };
        for (c, out) in colour.iter_mut().enumerate() {
            *out = s.base[c] * light.colour[c] + spec * light.colour[c];
        }
    } else {
        for (c, out) in colour.iter_mut().enumerate() {
            *out = s.base[c] * s.sss[c] * light.ambient[c];
        }
    }
    if s.line_mask < 1.0 {
        for (out, ink) in colour.iter_mut().zip(line_colour) {
            *out *= profile.line_factor(s.line_mask, ink);
        }
    }
    colour
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(normal: Vec3) -> SurfaceSample {
        SurfaceSample {
            normal,
            to_eye: Vec3::Z,
            shadow_offset: 1.0,
            base: [0.8, 0.6, 0.4, 1.0],
            ilm: [0.0, 0.5, 0.0, 1.0],
            sss: [0.5, 0.25, 1.0, 1.0],
            line_mask: 1.0,
        }
    }

    #[test]
    fn lit_side_is_base_times_light_and_shadow_is_base_sss_ambient() {
        let p = Profile::ggxrd();
        let light = Lighting {
            direction: Vec3::X,
            colour: [1.0, 0.5, 1.0],
            ambient: [0.5, 1.0, 1.0],
        };
        let lit = toon(&p, &light, &sample(Vec3::X), [0.0; 3]);
        assert!(lit.lit);
        assert_eq!(lit.colour, [0.8, 0.3, 0.4]);
        let dark = toon(&p, &light, &sample(-Vec3::X), [0.0; 3]);
        assert!(!dark.lit);
        assert_eq!(dark.colour, [0.8 * 0.5 * 0.5, 0.6 * 0.25, 0.4]);
    }

    #[test]
    fn r_zero_is_always_shadow_and_ink_darkens() {
        let p = Profile::ggxrd();
        let light = Lighting::default();
        let mut s = sample(light.direction);
        s.shadow_offset = 0.0;
        assert!(!toon(&p, &light, &s, [0.0; 3]).lit);
        let mut s = sample(light.direction);
        s.line_mask = 0.0;
        assert_eq!(toon(&p, &light, &s, [0.1; 3]).colour[0], 0.8 * 0.1);
    }

    #[test]
    fn baked_highlight_with_full_ease() {
        let p = Profile::ggxrd();
        let light = Lighting::default();
        let mut s = sample(light.direction);
        s.ilm = [0.5, 0.5, 1.0, 1.0];
        assert!((toon(&p, &light, &s, [0.0; 3]).colour[0] - 1.3).abs() < 1e-6);
    }
}
