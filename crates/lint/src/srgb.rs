//! The sRGB transfer function (IEC 61966-2-1), both ways. The lint uses the
//! decode to recognise control data an exporter treated as colour (0.5 read
//! as 0.214); the fix-srgb bake uses the encode to undo it.

/// sRGB-encoded value → linear (what an exporter does to "colour").
pub fn decode(v: f32) -> f32 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear → sRGB-encoded value (the inverse of [`decode`]).
///
/// ```
/// let mangled = cel_lint::srgb::decode(0.5);
/// assert!((mangled - 0.214).abs() < 1e-3);
/// assert!((cel_lint::srgb::encode(mangled) - 0.5).abs() < 1e-6);
/// ```
pub fn encode(v: f32) -> f32 {
    if v <= 0.0031308 {
        v * 12.92
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_over_the_unit_range() {
        for i in 0..=1000 {
            let v = i as f32 / 1000.0;
            assert!((encode(decode(v)) - v).abs() < 1e-5, "{v}");
        }
        assert_eq!(decode(0.0), 0.0);
        assert!((decode(1.0) - 1.0).abs() < 1e-6);
    }
}
