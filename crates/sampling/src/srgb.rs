//! The sRGB transfer function (IEC 61966-2-1), both ways. Colour textures
//! (base colour, SSS) are stored sRGB-encoded; data textures (ilm, line
//! masks) are linear and must not go through the curve.

/// sRGB-encoded value in [0, 1] to linear light.
pub fn srgb_to_linear(v: f32) -> f32 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear light to its sRGB encoding. Not clamped: light above 1 encodes
/// above 1, which is how a caller learns that a value is out of gamut.
pub fn linear_to_srgb(v: f32) -> f32 {
    if v <= 0.003_130_8 {
        v * 12.92
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_every_code() {
        for code in 0..=255u32 {
            let v = code as f32 / 255.0;
            let back = linear_to_srgb(srgb_to_linear(v));
            assert!((back - v).abs() < 1e-4, "code {code}: {back}");
        }
    }

    #[test]
    fn standard_half_is_about_0_214() {
        assert!((srgb_to_linear(0.5) - 0.214).abs() < 1e-3);
    }
}
