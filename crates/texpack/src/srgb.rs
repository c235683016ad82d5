//! The sRGB transfer functions (IEC 61966-2-1, shared with the preview
//! through `cel-sampling`) for the colour textures of the SSS derivation
//! (base, designer's shadow, SSS), and the `#rrggbb` colour syntax of `--ambient`.
//! Data textures (ilm) never pass through here.

pub use cel_sampling::{linear_to_srgb, srgb_to_linear};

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
