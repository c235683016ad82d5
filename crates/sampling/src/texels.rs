//! Texel storage as the image decoded it: 8-bit or 16-bit codes, four
//! channels a texel, or linear `f32` for textures built in code. A lookup
//! turns codes into linear values through tables (`code / max`, or the sRGB
//! curve for the colour channels of a colour texture), so a 2048² RGBA8 map
//! takes 16 MB instead of the 64 MB of `f32` texels, and the same decoded
//! image serves a colour and a data role alike.

use std::sync::OnceLock;

use crate::srgb::{linear_to_srgb, srgb_to_linear};

/// The texels of one texture, row-major, four channels each.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Texels {
    /// 8-bit codes, `4·w·h` of them.
    Unorm8(Vec<u8>),
    /// 16-bit codes, `4·w·h` of them.
    Unorm16(Vec<u16>),
    /// Linear values.
    Float(Vec<[f32; 4]>),
}

/// `code / 255` for every 8-bit code.
pub(crate) fn unorm8_linear() -> &'static [f32; 256] {
    static TABLE: OnceLock<[f32; 256]> = OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|code| code as f32 / 255.0))
}

/// The sRGB curve of `code / 255` for every 8-bit code.
pub(crate) fn unorm8_srgb() -> &'static [f32; 256] {
    static TABLE: OnceLock<[f32; 256]> = OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|code| srgb_to_linear(code as f32 / 255.0)))
}

/// The sRGB curve of `code / 65535` for every 16-bit code.
pub(crate) fn unorm16_srgb() -> &'static [f32] {
    static TABLE: OnceLock<Vec<f32>> = OnceLock::new();
    TABLE.get_or_init(|| {
        (0..=u16::MAX)
            .map(|code| srgb_to_linear(code as f32 / 65535.0))
            .collect()
    })
}

/// The linear values where the nearest 8-bit sRGB code steps up: code `k`
/// encodes the values from `thresholds[k − 1]` up to `thresholds[k]`.
fn srgb8_thresholds() -> &'static [f32; 255] {
    static TABLE: OnceLock<[f32; 255]> = OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|k| srgb_to_linear((k as f32 + 0.5) / 255.0)))
}

/// The 8-bit code of a linear value in [0, 1]: through the sRGB curve for a
/// colour channel (the nearest code in sRGB space), else `round(v · 255)`.
pub(crate) fn encode8(v: f32, srgb: bool) -> u8 {
    if srgb {
        srgb8_thresholds().partition_point(|&t| t <= v) as u8
    } else {
        (v.clamp(0.0, 1.0) * 255.0).round() as u8
    }
}

/// The 16-bit code of a linear value in [0, 1] (see [`encode8`]).
pub(crate) fn encode16(v: f32, srgb: bool) -> u16 {
    let coded = if srgb { linear_to_srgb(v) } else { v };
    (coded.clamp(0.0, 1.0) * 65535.0).round() as u16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encoding_a_decoded_code_gives_the_code_back() {
        for code in 0..=255u8 {
            assert_eq!(encode8(unorm8_srgb()[code as usize], true), code);
            assert_eq!(encode8(unorm8_linear()[code as usize], false), code);
        }
        for code in [0u16, 1, 2, 1000, 32767, 65534, 65535] {
            assert_eq!(encode16(unorm16_srgb()[code as usize], true), code);
            assert_eq!(encode16(code as f32 / 65535.0, false), code);
        }
    }

    #[test]
    fn srgb_encoding_rounds_in_srgb_space() {
        // Halfway between two codes in sRGB space: below it the lower code.
        let mid = srgb_to_linear(100.5 / 255.0);
        assert_eq!(encode8(mid * 0.999, true), 100);
        assert_eq!(encode8(mid * 1.001, true), 101);
        assert_eq!(encode8(2.0, true), 255);
        assert_eq!(encode8(-1.0, true), 0);
    }
}
