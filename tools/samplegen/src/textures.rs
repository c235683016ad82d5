//! The sample's textures, painted per texel from the atlas layout of
//! [`crate::atlas`]: base colour and SSS (sRGB colour), the ilm maps (linear
//! data: R specular, G shadow threshold, B specular ease, A Motomura lines)
//! separately and packed, and a colour designer's shadow colours from which
//! `celkit sss derive` recovers the SSS texture (CONVENTIONS.md §2, §3).
//!
//! The designer's shadow is `base × SSS × ambient`, each multiplied in linear
//! light after decoding the 8-bit sRGB values, with the ambient `#8080a0`;
//! so `SSS = shadow / (base × ambient)` gives sss.png back within [0, 1].

use crate::atlas;
use crate::character::to_byte;
use crate::grid::ATLAS;

/// The ambient colour the shadow design assumes, 8-bit sRGB.
pub const AMBIENT: [u8; 3] = [0x80, 0x80, 0xa0];

/// What a texel of the atlas shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stuff {
    /// Face, neck and hands.
    Skin,
    /// Eyes.
    Eye,
    /// Mouth.
    Mouth,
    /// Hair.
    Hair,
    /// The hair's baked highlight band.
    HairShine,
    /// Jacket.
    Cloth,
    /// Leather belt.
    Belt,
    /// Metal-trimmed cuffs.
    Cuff,
}

/// Per-material texture values.
struct Swatch {
    base: [u8; 3],
    sss: [u8; 3],
    specular: f32,
    ease: f32,
}

fn swatch(stuff: Stuff) -> Swatch {
    let s = |base, sss, specular, ease| Swatch {
        base,
        sss,
        specular,
        ease,
    };
    match stuff {
        Stuff::Skin => s([246, 214, 192], [236, 160, 150], 0.0, 0.0),
        Stuff::Eye => s([70, 45, 60], [210, 170, 190], 0.0, 0.0),
        Stuff::Mouth => s([200, 120, 115], [236, 160, 150], 0.0, 0.0),
        Stuff::Hair => s([205, 85, 60], [190, 120, 130], 0.35, 0.25),
        Stuff::HairShine => s([205, 85, 60], [190, 120, 130], 0.6, 1.0),
        Stuff::Cloth => s([80, 110, 190], [150, 150, 215], 0.1, 0.2),
        Stuff::Belt => s([125, 88, 58], [195, 150, 130], 0.3, 0.4),
        Stuff::Cuff => s([232, 232, 240], [175, 175, 215], 0.7, 0.5),
    }
}

/// What texel (x, y) of the atlas shows.
pub fn stuff_at(x: u32, y: u32) -> Stuff {
    let (fx, fy) = (x as f32 + 0.5, y as f32 + 0.5);
    if x < 128 && y < 128 {
        let eye = [54.0f32, 74.0]
            .iter()
            .any(|&cx| ((fx - cx) / 3.0).powi(2) + ((fy - 62.0) / 4.0).powi(2) <= 1.0);
        if eye {
            Stuff::Eye
        } else if (60..68).contains(&x) && (82..84).contains(&y) {
            Stuff::Mouth
        } else {
            Stuff::Skin
        }
    } else if y < 96 {
        if (14..20).contains(&y) {
            Stuff::HairShine
        } else {
            Stuff::Hair
        }
    } else if y < 128 {
        match x {
            216..248 => Stuff::Skin,
            _ => Stuff::Hair,
        }
    } else if x < 128 {
        let row = y as f32 - atlas::TORSO.y;
        let [belt_top, belt_bottom] = atlas::BELT_ROWS;
        if row < 28.0 {
            Stuff::Skin
        } else if row >= belt_top && row < belt_bottom + atlas::LINE_WIDTH {
            Stuff::Belt
        } else {
            Stuff::Cloth
        }
    } else if (y - 128) >= 100 {
        Stuff::Cuff
    } else {
        Stuff::Cloth
    }
}

/// ilm.G at texel (x, y): neutral 0.5, darker (shades sooner) under the chin
/// on the neck and on the hair's underside.
fn shadow_threshold(x: u32, y: u32) -> f32 {
    let neck = x < 128 && (132..156).contains(&y);
    let hair_underside = x >= 128 && (80..96).contains(&y);
    if neck || hair_underside {
        0.42
    } else {
        0.5
    }
}

/// sRGB 8-bit to linear.
pub fn decode(v: u8) -> f32 {
    crate::mistakes::srgb_to_linear(v as f32 / 255.0)
}

/// Linear to sRGB 8-bit.
pub fn encode(v: f32) -> u8 {
    let v = v.clamp(0.0, 1.0);
    let s = if v <= 0.003_130_8 {
        v * 12.92
    } else {
        1.055 * crate::det::powf(v, 1.0 / 2.4) - 0.055
    };
    to_byte(s)
}

/// Every sample texture, row-major 8-bit pixels.
pub struct Textures {
    /// Base colour, sRGB RGB.
    pub base: Vec<u8>,
    /// SSS tint, sRGB RGB.
    pub sss: Vec<u8>,
    /// ilm, linear RGBA.
    pub ilm: Vec<u8>,
    /// ilm.R alone.
    pub spec: Vec<u8>,
    /// ilm.G alone.
    pub shadow: Vec<u8>,
    /// ilm.B alone.
    pub ease: Vec<u8>,
    /// ilm.A alone (the line texture).
    pub lines: Vec<u8>,
    /// The designer's shadow colours, sRGB RGB.
    pub shadow_design: Vec<u8>,
}

/// Paints every texture.
pub fn paint() -> Textures {
    let n = (ATLAS * ATLAS) as usize;
    let lines: Vec<u8> = atlas::render_lines(&atlas::line_spec())
        .into_iter()
        .map(to_byte)
        .collect();
    let mut t = Textures {
        base: Vec::with_capacity(3 * n),
        sss: Vec::with_capacity(3 * n),
        ilm: Vec::with_capacity(4 * n),
        spec: Vec::with_capacity(n),
        shadow: Vec::with_capacity(n),
        ease: Vec::with_capacity(n),
        lines: lines.clone(),
        shadow_design: Vec::with_capacity(3 * n),
    };
    let ambient = AMBIENT.map(decode);
    for y in 0..ATLAS {
        for x in 0..ATLAS {
            let s = swatch(stuff_at(x, y));
            let i = (y * ATLAS + x) as usize;
            let (r, g, b, a) = (
                to_byte(s.specular),
                to_byte(shadow_threshold(x, y)),
                to_byte(s.ease),
                lines[i],
            );
            t.base.extend(s.base);
            t.sss.extend(s.sss);
            t.ilm.extend([r, g, b, a]);
            t.spec.push(r);
            t.shadow.push(g);
            t.ease.push(b);
            for ((&base, &sss), &light) in s.base.iter().zip(&s.sss).zip(&ambient) {
                t.shadow_design
                    .push(encode(decode(base) * decode(sss) * light));
            }
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_round_trip_is_exact_on_bytes() {
        for v in 0..=255u8 {
            assert_eq!(encode(decode(v)), v);
        }
    }

    #[test]
    fn deriving_sss_from_the_design_gives_sss_back() {
        let t = paint();
        let ambient = AMBIENT.map(decode);
        let mut worst = 0i32;
        for i in 0..t.sss.len() {
            let c = i % 3;
            let derived = decode(t.shadow_design[i]) / (decode(t.base[i]) * ambient[c]);
            assert!(derived <= 1.0 + 1e-3, "texel {} needs SSS {derived}", i / 3);
            worst = worst.max((encode(derived) as i32 - t.sss[i] as i32).abs());
        }
        assert!(worst <= 8, "worst SSS error {worst} levels");
    }

    #[test]
    fn packed_ilm_is_the_four_maps() {
        let t = paint();
        for i in 0..t.spec.len() {
            assert_eq!(
                t.ilm[4 * i..4 * i + 4],
                [t.spec[i], t.shadow[i], t.ease[i], t.lines[i]]
            );
        }
        assert!(t.lines.contains(&0) && t.lines.contains(&255));
    }
}
