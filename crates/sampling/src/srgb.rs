//! The sRGB transfer function (IEC 61966-2-1), both ways, and 8-bit image
//! data turned into a linear [`Texture`]. Colour textures (base colour, SSS)
//! are stored sRGB-encoded; data textures (ilm, line masks) are linear and
//! must not go through the curve.

use crate::Texture;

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

/// A table of the 256 8-bit sRGB codes decoded to linear light.
fn srgb_table() -> [f32; 256] {
    let mut table = [0.0; 256];
    for (code, slot) in table.iter_mut().enumerate() {
        *slot = srgb_to_linear(code as f32 / 255.0);
    }
    table
}

impl Texture {
    /// A texture from row-major RGBA8 bytes. With `srgb` the colour channels
    /// are decoded through the sRGB curve (alpha never is); without it every
    /// channel is read as linear data, code / 255. `None` if the sizes disagree.
    ///
    /// ```
    /// let t = cel_sampling::Texture::from_rgba8(1, 1, &[255, 128, 0, 128], false).unwrap();
    /// assert!((t.texel(0, 0)[1] - 128.0 / 255.0).abs() < 1e-6);
    /// let s = cel_sampling::Texture::from_rgba8(1, 1, &[255, 128, 0, 128], true).unwrap();
    /// assert!(s.texel(0, 0)[1] < 0.22 && s.texel(0, 0)[3] > 0.5);
    /// ```
    pub fn from_rgba8(width: u32, height: u32, rgba: &[u8], srgb: bool) -> Option<Texture> {
        if rgba.len() != width as usize * height as usize * 4 {
            return None;
        }
        let table = srgb_table();
        let texels = rgba
            .chunks_exact(4)
            .map(|p| {
                let colour = |c: u8| {
                    if srgb {
                        table[c as usize]
                    } else {
                        c as f32 / 255.0
                    }
                };
                [
                    colour(p[0]),
                    colour(p[1]),
                    colour(p[2]),
                    p[3] as f32 / 255.0,
                ]
            })
            .collect();
        Texture::new(width, height, texels)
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
