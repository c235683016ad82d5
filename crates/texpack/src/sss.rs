//! SSS derivation (CONVENTIONS §3): in shadow the shader shows
//! `base × SSS × ambient`, so the SSS texture that reproduces a colour
//! designer's shadow colour is `SSS = shadow / (base × ambient)`, per channel
//! in linear light. Base, shadow design and SSS are sRGB-encoded colour
//! images (decoded to linear before dividing, encoded after); the ambient is
//! an sRGB `#rrggbb` colour. Where the design needs a value above 1 (a shadow
//! brighter than base × ambient), the texel is clamped to 1 and reported.

use cel_report::{Field, Report, Rule, Severity, Shape};

use crate::check::{first_texel, texel_location, Marks};
use crate::preset::Source;
use crate::srgb::{linear_to_srgb, srgb_to_linear};
use crate::{ChannelLayout, Depth, Pixels, Raster, TexError};

/// Code: the design needs an SSS value outside [0, 1].
pub const SSS_OUT_OF_RANGE: &str = "SSS_OUT_OF_RANGE";

/// The rule table of `celkit sss derive`. The derivation itself finds it,
/// so the rule has no check of its own.
pub const SSS_RULES: &[Rule] = &[Rule {
    code: SSS_OUT_OF_RANGE,
    default_severity: Severity::Error,
    summary: "the shadow design needs an SSS value outside [0, 1]",
    explanation: "Where a designed shadow colour is brighter than base × ambient in some \
                  channel, no SSS texel reproduces it: the texel is clamped to 1. Darken the \
                  design there, brighten the ambient, or accept the clamp.",
    values: &[
        Field::new(
            "largestNeeded",
            Shape::Either(&[Shape::Number, Shape::OneOf(&["infinite (black base)"])]),
            "the largest SSS value the design needs, in linear light",
        ),
        Field::new(
            "ambientLinear",
            Shape::Tuple(3, &Shape::Number),
            "the ambient colour in linear light (RGB)",
        ),
    ],
    check: (),
}];

/// The keys of the `info` of a `celkit sss derive` report.
pub const SSS_INFO: &[Field] = &[
    Field::new("width", Shape::Count, "the texture's width").unit("texels"),
    Field::new("height", Shape::Count, "the texture's height").unit("texels"),
    Field::new("clampedTexels", Shape::Count, "texels clamped to 1"),
];

/// The derived texture and its findings.
#[derive(Debug, Clone)]
pub struct SssResult {
    /// The SSS texture: RGB, 8 bits, sRGB-encoded.
    pub pixels: Pixels,
    /// Findings (at most one `SSS_OUT_OF_RANGE`) and statistics.
    pub report: Report,
    /// Texels flagged [`Marks::SSS_OUT_OF_RANGE`].
    pub marks: Marks,
}

/// Derives the SSS texture. `ambient` is in linear light (see
/// [`crate::parse_hex_colour`]); `paths` name base and shadow in errors and
/// `uri` names the report.
///
/// ```
/// use cel_texpack::{derive_sss, Raster};
/// let base = Raster::new(image::RgbImage::from_pixel(1, 1, image::Rgb([200, 100, 50])).into());
/// let r = derive_sss(&base, &base, [1.0; 3], ["b.png".as_ref(), "s.png".as_ref()], "sss.png").unwrap();
/// assert_eq!(r.pixels.bytes, vec![255, 255, 255]); // shadow = base under white: SSS = 1
/// ```
pub fn derive_sss(
    base: &Raster,
    shadow: &Raster,
    ambient: [f32; 3],
    paths: [&std::path::Path; 2],
    uri: &str,
) -> Result<SssResult, TexError> {
    if base.width() != shadow.width() || base.height() != shadow.height() {
        return Err(TexError::SizeMismatch {
            path: paths[1].to_path_buf(),
            width: shadow.width(),
            height: shadow.height(),
            reference: paths[0].to_path_buf(),
            expected_width: base.width(),
            expected_height: base.height(),
        });
    }
    if !ambient.iter().all(|a| a.is_finite() && *a > 0.0) {
        return Err(TexError::BadOption {
            field: "ambient",
            reason: "every channel of the ambient colour must be above 0".into(),
        });
    }
    let (width, height) = (base.width(), base.height());
    let channels = [Source::R, Source::G, Source::B];
    let linear = |r: &Raster, s: Source| -> Vec<f32> {
        let plane = r.plane(s).expect("R, G and B exist in every integer image");
        plane.normalized().into_iter().map(srgb_to_linear).collect()
    };
    let mut planes = Vec::with_capacity(3);
    let mut hit = vec![false; width as usize * height as usize];
    let mut worst = 0.0f32;
    for (c, s) in channels.into_iter().enumerate() {
        let b = linear(base, s);
        let d = linear(shadow, s);
        let values: Vec<u16> = b
            .iter()
            .zip(&d)
            .enumerate()
            .map(|(i, (&b, &d))| {
                let denominator = b * ambient[c];
                let sss = if d <= 0.0 {
                    0.0
                } else if denominator <= 0.0 {
                    f32::INFINITY
                } else {
                    d / denominator
                };
                // Over 1 by more than half an 8-bit step once encoded.
                if linear_to_srgb(sss.min(4.0)) > 1.0 + 0.5 / 255.0 {
                    hit[i] = true;
                    worst = worst.max(sss);
                }
                (linear_to_srgb(sss.clamp(0.0, 1.0)) * 255.0).round() as u16
            })
            .collect();
        planes.push(crate::Plane {
            width,
            height,
            depth: Depth::Eight,
            values,
        });
    }
    let refs: Vec<&crate::Plane> = planes.iter().collect();
    let pixels = Pixels::interleave(&refs, ChannelLayout::Rgb);
    let mut report = Report::new(uri);
    let mut marks = Marks::new(width, height);
    let location = texel_location(&hit, width);
    report.info.insert("width".into(), width.into());
    report.info.insert("height".into(), height.into());
    report
        .info
        .insert("clampedTexels".into(), location.count.into());
    if location.count > 0 {
        marks.set_where(&hit, Marks::SSS_OUT_OF_RANGE);
        let largest = if worst.is_finite() {
            serde_json::json!(worst)
        } else {
            serde_json::json!("infinite (black base)")
        };
        report.push(
            cel_report::finding(
                SSS_RULES,
                SSS_OUT_OF_RANGE,
                format!(
                    "{} of {} texels need an SSS value above 1 (the design is brighter than base × ambient), clamped to 1, {}",
                    location.count,
                    location.total,
                    first_texel(&location)
                ),
            )
            .with_values(serde_json::json!({ "largestNeeded": largest, "ambientLinear": ambient }))
            .with_hint("darken the designed shadow there, or use a brighter ambient")
            .with_location(location),
        );
    }
    Ok(SssResult {
        pixels,
        report,
        marks,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::{Rgb, RgbImage};
    use std::path::Path;

    fn rgb(w: u32, f: impl Fn(u32) -> [u8; 3]) -> Raster {
        Raster::new(RgbImage::from_fn(w, 1, |x, _| Rgb(f(x))).into())
    }

    fn paths() -> [&'static Path; 2] {
        [Path::new("base.png"), Path::new("shadow.png")]
    }

    #[test]
    fn derived_sss_reproduces_the_design_under_the_shader_formula() {
        let base = rgb(8, |x| [200, 150 + x as u8, 90]);
        let shadow = rgb(8, |x| [120, 60, 30 + 4 * x as u8]);
        let ambient = crate::parse_hex_colour("#c0c0e0").unwrap();
        let r = derive_sss(&base, &shadow, ambient, paths(), "sss.png").unwrap();
        assert!(r.report.findings.is_empty());
        for x in 0..8usize {
            for c in 0..3 {
                let lin = |raster: &Raster| {
                    let p = raster.plane([Source::R, Source::G, Source::B][c]).unwrap();
                    srgb_to_linear(f32::from(p.values[x]) / 255.0)
                };
                let sss = srgb_to_linear(f32::from(r.pixels.bytes[x * 3 + c]) / 255.0);
                let shaded = linear_to_srgb(lin(&base) * sss * ambient[c]) * 255.0;
                let designed = f32::from(
                    shadow
                        .plane([Source::R, Source::G, Source::B][c])
                        .unwrap()
                        .values[x],
                );
                assert!(
                    (shaded - designed).abs() <= 1.0,
                    "x {x} c {c}: {shaded} vs {designed}"
                );
            }
        }
    }

    #[test]
    fn shadow_brighter_than_base_times_ambient_is_reported_and_clamped() {
        let base = rgb(3, |_| [100, 100, 100]);
        let shadow = rgb(3, |x| if x == 1 { [200, 50, 50] } else { [50, 50, 50] });
        let r = derive_sss(&base, &shadow, [1.0; 3], paths(), "sss.png").unwrap();
        assert_eq!(r.report.findings.len(), 1);
        let location = r.report.findings[0].location.clone().unwrap();
        assert_eq!(location.count, 1);
        assert_eq!(location.first[0].texel, Some([1, 0]));
        assert_eq!(r.pixels.bytes[3], 255);
        assert_eq!(r.marks.count(Marks::SSS_OUT_OF_RANGE), 1);
    }

    #[test]
    fn black_base_with_coloured_shadow_needs_infinity() {
        let base = rgb(1, |_| [0, 0, 0]);
        let shadow = rgb(1, |_| [10, 0, 0]);
        let r = derive_sss(&base, &shadow, [1.0; 3], paths(), "sss.png").unwrap();
        assert_eq!(r.report.findings.len(), 1);
    }

    #[test]
    fn size_mismatch_and_black_ambient_are_errors() {
        let a = rgb(2, |_| [1, 1, 1]);
        let b = rgb(3, |_| [1, 1, 1]);
        assert!(matches!(
            derive_sss(&a, &b, [1.0; 3], paths(), "x").unwrap_err(),
            TexError::SizeMismatch { .. }
        ));
        assert!(matches!(
            derive_sss(&a, &a, [1.0, 0.0, 1.0], paths(), "x").unwrap_err(),
            TexError::BadOption { .. }
        ));
    }
}
