//! The overlay picture of `--overlay FILE`: the checked channel in grey,
//! dimmed, with every marked texel painted in its rule's colour, scaled up by
//! a whole number (nearest) so that single texels stay visible.

use super::Marks;
use crate::{ChannelLayout, Depth, Pixels};

/// Rule colours, in priority order (the first flag set on a texel wins).
pub const PALETTE: &[(u8, [u8; 3], &str)] = &[
    (
        Marks::DIAGONAL,
        [255, 0, 0],
        "red: diagonal-only line contact",
    ),
    (
        Marks::ISOLATED,
        [255, 0, 255],
        "magenta: isolated ink texel",
    ),
    (
        Marks::THIN,
        [255, 140, 0],
        "orange: line thinner than one texel",
    ),
    (
        Marks::OUT_OF_RANGE,
        [0, 255, 255],
        "cyan: value outside the slot's range",
    ),
    (
        Marks::SSS_OUT_OF_RANGE,
        [255, 0, 0],
        "red: SSS value outside [0, 1] needed",
    ),
    (
        Marks::PERMANENT_SHADOW,
        [40, 60, 200],
        "blue: permanent shadow",
    ),
    (Marks::ALWAYS_LIT, [255, 230, 80], "yellow: always lit"),
];

/// What the overlay's colours mean, as a legend for the HTML report.
pub fn overlay_legend() -> cel_report::html::Legend {
    use cel_report::html::{Legend, LegendEntry, Swatch};
    let mut entries: Vec<LegendEntry> = PALETTE
        .iter()
        .filter(|(flag, _, _)| *flag != Marks::SSS_OUT_OF_RANGE)
        .map(|(_, colour, label)| LegendEntry {
            swatch: Swatch::Colour(*colour),
            label: label
                .split_once(": ")
                .map_or(*label, |(_, what)| what)
                .to_string(),
        })
        .collect();
    entries.push(LegendEntry {
        swatch: Swatch::Ramp(vec![[0, 0, 0], [191, 191, 191]]),
        label: "the line channel (or the luma), dimmed: ink dark, paper light".into(),
    });
    Legend {
        title: "texture overlay: the texels a finding lists".into(),
        entries,
    }
}

/// Paints `marks` over `background` (one RGB8 triple per texel), scaled so
/// that the longer side is about 512 pixels (between 1× and 8×).
///
/// ```
/// use cel_texpack::{check::render_overlay, Marks};
/// let mut marks = Marks::new(2, 1);
/// marks.flags[1] = Marks::ISOLATED;
/// let px = render_overlay(&[[255, 255, 255]; 2], &marks);
/// assert_eq!(px.width, 2 * 8);
/// assert_eq!(&px.bytes[..3], &[191, 191, 191]); // dimmed paper
/// ```
pub fn render_overlay(background: &[[u8; 3]], marks: &Marks) -> Pixels {
    let (w, h) = (marks.width as usize, marks.height as usize);
    let scale = (512 / w.max(h).max(1)).clamp(1, 8);
    let (ow, oh) = (w * scale, h * scale);
    let mut bytes = vec![0u8; ow * oh * 3];
    for y in 0..oh {
        for x in 0..ow {
            let i = (y / scale) * w + x / scale;
            let flags = marks.flags[i];
            let colour = PALETTE
                .iter()
                .find(|(flag, _, _)| flags & flag != 0)
                .map(|(_, c, _)| *c)
                .unwrap_or_else(|| background[i].map(|v| (u16::from(v) * 3 / 4) as u8));
            bytes[(y * ow + x) * 3..][..3].copy_from_slice(&colour);
        }
    }
    Pixels {
        width: ow as u32,
        height: oh as u32,
        depth: Depth::Eight,
        layout: ChannelLayout::Rgb,
        bytes,
    }
}

/// The overlay of a texture check: the preset's line channel as background
/// when it has one (that is where most marks fall), else the luma of the
/// stored values.
pub fn texture_overlay(raster: &crate::Raster, preset: &crate::Preset, marks: &Marks) -> Pixels {
    use crate::{Role, Source};
    let source = match preset.slot_with_role(Role::Lines) {
        Some((3, _)) if raster.has_alpha() => Source::A,
        Some((0, _)) => Source::R,
        Some((1, _)) => Source::G,
        Some((2, _)) => Source::B,
        _ => Source::Luma,
    };
    let plane = raster
        .plane(source)
        .or_else(|| raster.plane(Source::Luma))
        .expect("luma exists for every integer image")
        .to_depth(Depth::Eight);
    let background: Vec<[u8; 3]> = plane.values.iter().map(|&v| [v as u8; 3]).collect();
    render_overlay(&background, marks)
}
