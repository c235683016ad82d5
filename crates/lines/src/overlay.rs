//! `--overlay`: the findings painted on the line texture, for a person who
//! would rather look than read. The mask is drawn dimmed in grey, every
//! checked primitive's UV wireframe in blue, the triangles a finding names
//! filled (red for errors, orange for warnings), and the texels it names
//! marked with a cross of the same colour.

use std::collections::BTreeMap;

use cel_report::{Finding, LocationKind, Severity};
use image::{Rgb, RgbImage};

use crate::LineMask;

/// The UV triangles (texel space) of each checked primitive, by the pointer its findings use.
#[derive(Debug, Clone, Default)]
pub struct Overlay {
    primitives: BTreeMap<String, Vec<[[f64; 2]; 3]>>,
}

/// The colour of the UV wireframe.
const WIRE: Rgb<u8> = Rgb([60, 110, 255]);

/// The grey of a mask value: 64 ink … 214 paper.
fn grey(mask: f32) -> u8 {
    (64.0 + 150.0 * mask.clamp(0.0, 1.0)).round() as u8
}

/// What the overlay's colours mean, as a legend for the HTML report.
pub fn overlay_legend() -> cel_report::html::Legend {
    use cel_report::html::{Legend, LegendEntry, Swatch};
    let entry = |swatch, label: &str| LegendEntry {
        swatch,
        label: label.into(),
    };
    let severity = |s| colour(s).map_or([0; 3], |c| c.0);
    Legend {
        title: "line texture overlay (lines check)".into(),
        entries: vec![
            entry(
                Swatch::Ramp(vec![[grey(0.0); 3], [grey(1.0); 3]]),
                "the line mask: ink dark, paper light",
            ),
            entry(
                Swatch::Colour(WIRE.0),
                "the UV wireframe of the checked primitives",
            ),
            entry(
                Swatch::Colour(severity(Severity::Error)),
                "error: the triangles and texels the finding names",
            ),
            entry(
                Swatch::Colour(severity(Severity::Warning)),
                "warning: the triangles and texels the finding names",
            ),
        ],
    }
}

fn colour(severity: Severity) -> Option<Rgb<u8>> {
    match severity {
        Severity::Error => Some(Rgb([230, 30, 30])),
        Severity::Warning => Some(Rgb([255, 150, 0])),
        _ => None,
    }
}

fn blend(image: &mut RgbImage, x: i64, y: i64, c: Rgb<u8>, alpha: f32) {
    let (w, h) = (image.width() as i64, image.height() as i64);
    let (x, y) = (x.rem_euclid(w) as u32, y.rem_euclid(h) as u32);
    let p = image.get_pixel_mut(x, y);
    for k in 0..3 {
        p.0[k] = (p.0[k] as f32 * (1.0 - alpha) + c.0[k] as f32 * alpha).round() as u8;
    }
}

fn line(image: &mut RgbImage, a: [f64; 2], b: [f64; 2], c: Rgb<u8>) {
    let steps = ((b[0] - a[0]).abs().max((b[1] - a[1]).abs()) * 2.0)
        .ceil()
        .clamp(1.0, 1e5) as usize;
    for k in 0..=steps {
        let f = k as f64 / steps as f64;
        blend(
            image,
            (a[0] + (b[0] - a[0]) * f).floor() as i64,
            (a[1] + (b[1] - a[1]) * f).floor() as i64,
            c,
            0.8,
        );
    }
}

fn fill(image: &mut RgbImage, t: &[[f64; 2]; 3], c: Rgb<u8>) {
    let lo = |k: usize| t.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min).floor() as i64;
    let hi = |k: usize| {
        t.iter()
            .map(|p| p[k])
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil() as i64
    };
    let side = |a: [f64; 2], b: [f64; 2], p: [f64; 2]| {
        (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    };
    let limit = 4 * (image.width() as i64).max(image.height() as i64);
    for y in lo(1).max(-limit)..hi(1).min(limit) {
        for x in lo(0).max(-limit)..hi(0).min(limit) {
            let p = [x as f64 + 0.5, y as f64 + 0.5];
            let s = [
                side(t[0], t[1], p),
                side(t[1], t[2], p),
                side(t[2], t[0], p),
            ];
            if s.iter().all(|&v| v >= 0.0) || s.iter().all(|&v| v <= 0.0) {
                blend(image, x, y, c, 0.45);
            }
        }
    }
}

impl Overlay {
    /// Registers a primitive's UV triangles in texel space under `pointer`.
    pub fn add_primitive(&mut self, pointer: &str, triangles: Vec<[[f64; 2]; 3]>) {
        self.primitives.insert(pointer.to_string(), triangles);
    }

    /// Paints `findings` over `mask`.
    pub fn paint(&self, mask: &LineMask, findings: &[Finding]) -> RgbImage {
        let mut image = RgbImage::from_fn(mask.width, mask.height, |x, y| {
            let v = grey(mask.get(x, y));
            Rgb([v, v, v])
        });
        let wire = WIRE;
        for triangles in self.primitives.values() {
            for t in triangles {
                for k in 0..3 {
                    line(&mut image, t[k], t[(k + 1) % 3], wire);
                }
            }
        }
        for finding in findings {
            let (Some(c), Some(location)) = (colour(finding.severity), &finding.location) else {
                continue;
            };
            let triangles = self
                .primitives
                .iter()
                .find(|(pointer, _)| finding.pointer.starts_with(pointer.as_str()))
                .map(|(_, t)| t);
            for sample in &location.first {
                if let (LocationKind::Triangle, Some(i), Some(tris)) =
                    (location.kind, sample.index, triangles)
                {
                    if let Some(t) = tris.get(i as usize) {
                        fill(&mut image, t, c);
                    }
                }
                if let Some([x, y]) = sample.texel {
                    for d in -2i64..=2 {
                        blend(&mut image, x as i64 + d, y as i64, c, 1.0);
                        blend(&mut image, x as i64, y as i64 + d, c, 1.0);
                    }
                }
            }
        }
        image
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_painted_where_they_are() {
        let mask = LineMask::filled(16, 16, 1.0);
        let mut overlay = Overlay::default();
        overlay.add_primitive(
            "/meshes/0/primitives/0",
            vec![[[0.0, 0.0], [8.0, 0.0], [0.0, 8.0]]],
        );
        let mut location = cel_report::Location::new(LocationKind::Triangle, 1);
        location.add(cel_report::Sample {
            index: Some(0),
            position: None,
            texel: Some([12, 12]),
        });
        let finding = Finding::new("X", Severity::Error, "x")
            .at_pointer("/meshes/0/primitives/0/attributes/TEXCOORD_0")
            .with_location(location);
        let plain = overlay.paint(&mask, &[]);
        let painted = overlay.paint(&mask, &[finding]);
        assert_eq!(painted.get_pixel(12, 12), &Rgb([230, 30, 30]));
        assert_ne!(painted.get_pixel(2, 2), plain.get_pixel(2, 2));
        assert_eq!(painted.get_pixel(14, 2), plain.get_pixel(14, 2));
    }
}
