//! The sRGB transfer functions (IEC 61966-2-1), for the colour textures of
//! the SSS derivation (base, designer's shadow, SSS), and the `#rrggbb`
//! colour syntax of `--ambient`. Data textures (ilm) never pass through here.

/// An sRGB-encoded value in [0, 1] to linear light.
///
/// ```
/// assert!((cel_texpack::srgb_to_linear(0.5) - 0.21404).abs() < 1e-4);
/// ```
pub fn srgb_to_linear(v: f32) -> f32 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear light in [0, 1] to an sRGB-encoded value.
///
/// ```
/// let v = cel_texpack::linear_to_srgb(cel_texpack::srgb_to_linear(0.7));
/// assert!((v - 0.7).abs() < 1e-5);
/// ```
pub fn linear_to_srgb(v: f32) -> f32 {
    if v <= 0.0031308 {
        v * 12.92
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

/// Parses `#rrggbb` (or `rrggbb`) as an sRGB colour and returns it in linear light.
///
/// ```
/// let c = cel_texpack::parse_hex_colour("#8080a0").unwrap();
/// assert!((c[0] - cel_texpack::srgb_to_linear(128.0 / 255.0)).abs() < 1e-6);
/// assert!(cel_texpack::parse_hex_colour("#80").is_none());
/// ```
pub fn parse_hex_colour(text: &str) -> Option<[f32; 3]> {
    let hex = text.strip_prefix('#').unwrap_or(text);
    if hex.len() != 6 || !hex.chars().all(|c| c.is_ascii_hexdigit()) {
        return None;
    }
    let channel = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
    let [r, g, b] = [channel(0)?, channel(2)?, channel(4)?];
    Some([r, g, b].map(|c| srgb_to_linear(f32::from(c) / 255.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_eight_bit_value_round_trips() {
        for v in 0..=255u8 {
            let x = f32::from(v) / 255.0;
            let back = (linear_to_srgb(srgb_to_linear(x)) * 255.0).round() as u8;
            assert_eq!(back, v);
        }
    }

    #[test]
    fn ends_are_fixed() {
        assert_eq!(srgb_to_linear(0.0), 0.0);
        assert!((srgb_to_linear(1.0) - 1.0).abs() < 1e-6);
    }
}
