//! Motomura line methods through the renderer. A circle 8 px wide on a
//! 160² screen (radius 0.33 of the screen) is drawn by a strip (built by
//! `cel_lines::strip::build_strip`) mapping its width onto a band of ink
//! rows, the line's screen width held fixed while the texel density runs
//! from 0.125 to 8 px per texel (the band is 8 / density rows thick, and
//! the strip's length maps onto as many columns as keep texels square).
//! Methods: the strip's mask through `--line-filter` nearest, bilinear,
//! area, mip (trilinear over box mipmaps) and distance, and the circle
//! painted anti-aliased into a screen-covering texture of the same density
//! with box mipmaps (trilinear). Each is rendered at 1, 4 and 16 samples
//! per pixel, for ink rows starting 0–3 rows off (mip levels see the band
//! at different alignments) and at sub-pixel pans of the whole picture.
//! The ink a pixel shows is read against the same frame with paper and
//! with ink everywhere; the metrics of `crate::lines::metrics` compare it
//! with the analytic coverage of the circle. Memory is the mask at one
//! byte per texel (4/3 of that with mipmaps, plus the distance line's
//! spans) and the strip's vertices (position, normal, UV: 32 bytes) and
//! indices (2 bytes each under 65 536 vertices, else 4).

use anyhow::{Context, Result};
use cel_lines::curve::{Curve, CurveKind, WidthProfile};
use cel_lines::strip::{build_strip, RowTarget, Tolerance};
use cel_preview::geometry::Geometry;
use cel_preview::materials::BoundTexture;
use cel_preview::{frame_camera, LineFilter, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::distance_line::LineField;
use cel_sampling::{MipChain, Texture, Wrap};
use glam::Vec3;
use std::sync::Arc;

use super::frames::{frame, frame_ms, Spread};
use super::matched_flicker::Table;
use super::Row;
use crate::lines::curves::{reference, TestCurve};
use crate::lines::metrics;
use crate::progress::Steps;

/// Screen size in pixels.
pub const SCREEN: u32 = 160;
/// The line's width on screen, px.
pub const WIDTH_PX: f64 = 8.0;
/// The circle's radius on screen, px.
const RADIUS_PX: f64 = 0.33 * SCREEN as f64;
/// Points on the circle.
const POINTS: usize = 2400;

/// A method of drawing the line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// A strip sampled through a line filter.
    Strip(LineFilter),
    /// The circle painted into a screen-covering texture, trilinear over its mipmaps.
    Painted,
}

impl Method {
    /// Every method measured.
    pub const ALL: [Method; 6] = [
        Method::Strip(LineFilter::Nearest),
        Method::Strip(LineFilter::Bilinear),
        Method::Strip(LineFilter::Area),
        Method::Strip(LineFilter::Mip),
        Method::Painted,
        Method::Strip(LineFilter::Distance),
    ];

    /// Name in the CSV.
    pub fn name(self) -> &'static str {
        match self {
            Method::Strip(LineFilter::Nearest) => "nearest",
            Method::Strip(LineFilter::Bilinear) => "bilinear",
            Method::Strip(LineFilter::Area) => "area",
            Method::Strip(LineFilter::Mip) => "box-mips",
            Method::Strip(LineFilter::Distance) => "distance",
            Method::Painted => "painted-aa-mips",
        }
    }
}

/// What is swept.
pub struct Sweep {
    /// Texel densities, px per texel.
    pub densities: Vec<f64>,
    /// First ink row offsets.
    pub offsets: Vec<u32>,
    /// Sub-pixel pans of the picture.
    pub pans: Vec<[f32; 2]>,
    /// Samples per pixel.
    pub samples: Vec<u32>,
    /// Timed frames per method and setting.
    pub runs: usize,
}

/// A model with its line mask, the same model with paper and with ink
/// everywhere, the circle as the camera shows it, and the bytes it takes.
struct Drawn {
    model: Model,
    paper: Model,
    ink: Model,
    curve: TestCurve,
    texture_bytes: usize,
    mesh_bytes: usize,
    span_bytes: usize,
}

fn ilm(width: u32, height: u32, ink: impl Fn(u32, u32) -> bool) -> Texture {
    Texture::from_fn(width, height, |x, y| {
        [0.0, 0.5, 0.0, if ink(x, y) { 0.0 } else { 1.0 }]
    })
}

/// `primitive` with `mask` as its ilm (with mipmaps), and its paper and ink twins.
fn models(primitive: cel_scene::Primitive, mask: Texture, profile: &Profile) -> [Model; 3] {
    let geometry = Geometry::from_primitives(&[primitive], profile);
    let with = |texture: Texture, mips: bool| {
        let mut m = Model::from_geometry(geometry.clone());
        let mut bound = BoundTexture::new(texture, Wrap::Clamp, Wrap::Clamp);
        if mips {
            bound.mips = Some(Arc::new(MipChain::new(&bound.texture)));
        }
        m.default_material.ilm = Some(bound);
        m
    };
    [
        with(mask, true),
        with(ilm(1, 1, |_, _| false), false),
        with(ilm(1, 1, |_, _| true), false),
    ]
}

fn base_options(samples: u32) -> RenderOptions {
    let mut o = RenderOptions {
        width: SCREEN,
        height: SCREEN,
        ssaa: samples,
        outline: OutlineMode::None,
        ..RenderOptions::default()
    };
    // World units are the circle's radius: this distance shows it RADIUS_PX wide.
    let half = (o.camera.fov_deg.to_radians() * 0.5).tan() as f64;
    o.camera.distance = Some((SCREEN as f64 / (2.0 * RADIUS_PX * half)) as f32);
    o
}

/// The unit circle in the z = 0 plane as `model`'s camera shows it, px.
fn projected_circle(model: &Model) -> Result<TestCurve> {
    let camera = frame_camera(model, &base_options(1)).context("empty model")?;
    let s = SCREEN as f32;
    let points = (0..POINTS)
        .map(|k| {
            let a = std::f32::consts::TAU * k as f32 / POINTS as f32;
            let clip = camera.view_projection * Vec3::new(a.cos(), a.sin(), 0.0).extend(1.0);
            let ndc = clip.truncate() / clip.w;
            [
                ((ndc.x + 1.0) * 0.5 * s) as f64,
                ((1.0 - ndc.y) * 0.5 * s) as f64,
            ]
        })
        .collect();
    Ok(TestCurve {
        name: "circle",
        points,
        closed: true,
    })
}

/// The strip at `density` px per texel with its ink band `offset` rows off.
fn strip(density: f64, offset: u32, profile: &Profile) -> Result<Drawn> {
    let px_per_world = RADIUS_PX;
    let thickness = (WIDTH_PX / density).round().max(1.0) as u32;
    let margin = ((4.0 / density).ceil() as u32).max(2);
    let height = (2 * margin + thickness + 3).next_power_of_two();
    let length = std::f64::consts::TAU * RADIUS_PX / density;
    let width = (length.ceil() as u32).next_power_of_two();
    let row = margin + offset;
    let mut points: Vec<[f64; 3]> = (0..POINTS)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / POINTS as f64;
            [a.cos(), a.sin(), 0.0]
        })
        .collect();
    points.push(points[0]);
    let curve = Curve {
        kind: CurveKind::Polyline,
        points,
        up: [0.0, 0.0, 1.0],
        width: WidthProfile::constant(WIDTH_PX / px_per_world),
    };
    let target = RowTarget {
        texture: [width, height],
        row,
        thickness,
        columns: [0.0, length],
        margin,
    };
    let tolerance = Tolerance {
        chord: 0.05 / px_per_world,
        width: 0.01,
    };
    let mesh = build_strip(&curve, &target, tolerance, "circle")?;
    let mask = ilm(width, height, |_, y| (row..row + thickness).contains(&y));
    let span_bytes = LineField::from_channel(&mask, 3).span_bytes();
    let vertices = mesh.positions.len();
    let index_bytes = if vertices < 65_536 { 2 } else { 4 };
    let [model, paper, ink] = models(mesh.to_primitive(), mask, profile);
    Ok(Drawn {
        curve: projected_circle(&model)?,
        model,
        paper,
        ink,
        texture_bytes: (width * height) as usize,
        mesh_bytes: vertices * 32 + mesh.indices.len() * index_bytes,
        span_bytes,
    })
}

/// The circle painted anti-aliased into a texture covering the screen at `density`.
fn painted(density: f64, profile: &Profile) -> Result<Drawn> {
    let n = (SCREEN as f64 / density).round() as u32;
    let texel_px = SCREEN as f64 / n as f64;
    let half_side = (SCREEN as f64 / 2.0 / RADIUS_PX) as f32;
    let mut square = cel_preview::shapes::textured_square(1);
    for p in &mut square.positions {
        *p = p.map(|c| c * half_side);
    }
    let centre = SCREEN as f64 / 2.0;
    let mask = Texture::from_fn(n, n, |x, y| {
        let p = [(x as f64 + 0.5) * texel_px, (y as f64 + 0.5) * texel_px];
        let d = ((p[0] - centre).hypot(p[1] - centre) - RADIUS_PX).abs();
        let ink = ((WIDTH_PX / 2.0 - d) / texel_px + 0.5).clamp(0.0, 1.0) as f32;
        [0.0, 0.5, 0.0, 1.0 - ink]
    });
    let [model, paper, ink] = models(square, mask, profile);
    Ok(Drawn {
        curve: projected_circle(&model)?,
        model,
        paper,
        ink,
        texture_bytes: (n * n) as usize * 4 / 3,
        mesh_bytes: 4 * 32 + 6 * 2,
        span_bytes: 0,
    })
}

/// The ink image (1 ink) of `drawn` under `filter` at `options`.
fn ink_image(
    drawn: &Drawn,
    filter: LineFilter,
    options: &RenderOptions,
    profile: &Profile,
) -> Result<Vec<f32>> {
    let o = RenderOptions {
        line_filter: filter,
        ..options.clone()
    };
    let plain = RenderOptions {
        line_filter: LineFilter::Bilinear,
        ..options.clone()
    };
    let f = frame(&drawn.model, profile, &o)?;
    let paper = frame(&drawn.paper, profile, &plain)?;
    let ink = frame(&drawn.ink, profile, &plain)?;
    Ok((0..f.pixels.len())
        .map(|i| {
            let range = paper.pixels[i][0] - ink.pixels[i][0];
            if range > 0.02 {
                ((paper.pixels[i][0] - f.pixels[i][0]) / range).clamp(0.0, 1.0)
            } else {
                0.0
            }
        })
        .collect())
}

/// Per repeat of one method and setting: staircase, width error, rise, peak contrast.
#[derive(Default)]
struct Repeats {
    staircase: Vec<f64>,
    width_error: Vec<f64>,
    rise: Vec<f64>,
    peak: Vec<f64>,
    flicker: Vec<f64>,
    flicker_ratio: Vec<f64>,
}

/// The mean of the finite values of `v` (0 for none).
pub(super) fn mean(v: &[f64]) -> f64 {
    let finite: Vec<f64> = v.iter().cloned().filter(|x| x.is_finite()).collect();
    finite.iter().sum::<f64>() / finite.len().max(1) as f64
}

/// The analytic circle at each pan: its image, stations, profile, edge rise, peak.
struct Reference {
    pan: [f32; 2],
    image: Vec<f32>,
    stations: Vec<([f64; 2], [f64; 2])>,
    profile: metrics::Profile,
    rise: f64,
    peak: f64,
}

/// The flicker of the analytic line blurred to each edge rise, read at `refs`.
fn matched(refs: &[Reference]) -> Table {
    let images: Vec<&[f32]> = refs.iter().map(|r| r.image.as_slice()).collect();
    let stations: Vec<&[([f64; 2], [f64; 2])]> =
        refs.iter().map(|r| r.stations.as_slice()).collect();
    Table::new(&images, &stations, SCREEN as usize, WIDTH_PX / 2.0 + 3.0)
}

/// The analytic line's own rise and flicker (what the metrics read on a
/// perfect line), as rows of the method `analytic` at every sample count.
fn analytic_rows(refs: &[Reference], density: f64, samples: &[u32]) -> Vec<Row> {
    let profiles: Vec<metrics::Profile> = refs
        .iter()
        .map(|r| metrics::Profile {
            centre: r.profile.centre.clone(),
            width: r.profile.width.clone(),
        })
        .collect();
    let rises: Vec<f64> = refs.iter().map(|r| r.rise).collect();
    let flicker = metrics::flicker(&profiles);
    let mut rows = Vec::new();
    for s in samples {
        for (metric, value) in [
            ("staircase_px", Spread::of(&[0.0])),
            ("width_error_px", Spread::of(&[0.0])),
            ("rise_10_90_px", Spread::of(&rises)),
            ("peak_contrast_error", Spread::of(&[0.0])),
            ("flicker_px", Spread::of(&[flicker])),
            ("flicker_ratio", Spread::of(&[1.0])),
        ] {
            rows.push(Row {
                scene: format!("{s}spp"),
                setting: format!("{density}"),
                method: "analytic".into(),
                metric: metric.into(),
                value,
                ms: Spread::of(&[0.0]),
                bytes: 0,
                label: String::new(),
            });
        }
    }
    rows
}

fn references(curve: &TestCurve, pans: &[[f32; 2]]) -> Vec<Reference> {
    let reach = WIDTH_PX / 2.0 + 3.0;
    pans.iter()
        .map(|&pan| {
            let shift = [pan[0] as f64, pan[1] as f64];
            let stations = metrics::stations(curve, shift);
            let image = reference(curve, shift, SCREEN as usize, WIDTH_PX);
            let profile = metrics::profile(&image, SCREEN as usize, &stations, reach);
            let (rises, peaks) = metrics::edges(&image, SCREEN as usize, &stations, reach);
            Reference {
                pan,
                image,
                stations,
                profile,
                rise: mean(&rises),
                peak: mean(&peaks),
            }
        })
        .collect()
}

/// Measures `drawn` under `filter` at every pan into `repeats`, its
/// flicker also against the perfect line blurred to its rise (`matched`).
fn measure_drawn(
    drawn: &Drawn,
    filter: LineFilter,
    samples: u32,
    (refs, matched): (&[Reference], &Table),
    profile: &Profile,
    repeats: &mut Repeats,
) -> Result<()> {
    let reach = WIDTH_PX / 2.0 + 3.0;
    let mut per_pan = Vec::new();
    let mut pan_rises = Vec::new();
    for r in refs {
        let options = RenderOptions {
            pixel_shift: r.pan,
            ..base_options(samples)
        };
        let image = ink_image(drawn, filter, &options, profile)?;
        let got = metrics::profile(&image, SCREEN as usize, &r.stations, reach);
        let [staircase, width_error, _] = metrics::compare(&got, &r.profile);
        let (rises, peaks) = metrics::edges(&image, SCREEN as usize, &r.stations, reach);
        repeats.staircase.push(staircase);
        repeats.width_error.push(width_error);
        repeats.rise.push(mean(&rises));
        repeats.peak.push((mean(&peaks) - r.peak).abs());
        per_pan.push(got);
        pan_rises.push(mean(&rises));
    }
    let flicker = metrics::flicker(&per_pan);
    repeats.flicker.push(flicker);
    repeats
        .flicker_ratio
        .push(flicker / matched.flicker_at(mean(&pan_rises)));
    Ok(())
}

/// Every method at every density and sample count: rows of the CSV.
pub fn measure(sweep: &Sweep, profile: &Profile, steps: &Steps) -> Result<Vec<Row>> {
    let mut rows = Vec::new();
    for &density in &sweep.densities {
        let strips: Vec<Drawn> = sweep
            .offsets
            .iter()
            .map(|&o| strip(density, o, profile))
            .collect::<Result<_>>()?;
        let paint = painted(density, profile)?;
        // The analytic reference, per camera (strip and square frame alike).
        let strip_refs = references(&strips[0].curve, &sweep.pans);
        let paint_refs = references(&paint.curve, &sweep.pans);
        let (strip_matched, paint_matched) = (matched(&strip_refs), matched(&paint_refs));
        rows.extend(analytic_rows(&strip_refs, density, &sweep.samples));
        for &samples in &sweep.samples {
            for method in Method::ALL {
                let mut repeats = Repeats::default();
                let (first, filter, bytes) = match method {
                    Method::Painted => {
                        measure_drawn(
                            &paint,
                            LineFilter::Mip,
                            samples,
                            (&paint_refs, &paint_matched),
                            profile,
                            &mut repeats,
                        )?;
                        (
                            &paint,
                            LineFilter::Mip,
                            paint.texture_bytes + paint.mesh_bytes,
                        )
                    }
                    Method::Strip(filter) => {
                        for drawn in &strips {
                            measure_drawn(
                                drawn,
                                filter,
                                samples,
                                (&strip_refs, &strip_matched),
                                profile,
                                &mut repeats,
                            )?;
                        }
                        let s = &strips[0];
                        let texture = match filter {
                            LineFilter::Mip => s.texture_bytes * 4 / 3,
                            LineFilter::Distance => s.texture_bytes + s.span_bytes,
                            _ => s.texture_bytes,
                        };
                        (s, filter, texture + s.mesh_bytes)
                    }
                };
                let timed = RenderOptions {
                    line_filter: filter,
                    ..base_options(samples)
                };
                let ms = frame_ms(&first.model, profile, &timed, sweep.runs)?;
                for (metric, values) in [
                    ("staircase_px", &repeats.staircase),
                    ("width_error_px", &repeats.width_error),
                    ("rise_10_90_px", &repeats.rise),
                    ("peak_contrast_error", &repeats.peak),
                    ("flicker_px", &repeats.flicker),
                    ("flicker_ratio", &repeats.flicker_ratio),
                ] {
                    rows.push(Row {
                        scene: format!("{samples}spp"),
                        setting: format!("{density}"),
                        method: method.name().to_string(),
                        metric: metric.to_string(),
                        value: Spread::of(values),
                        ms,
                        bytes,
                        label: format!("{density}"),
                    });
                }
            }
            steps.done(&format!(
                "accuracy: lines at {density} px/texel, {samples} spp done"
            ));
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_strip_keeps_the_line_width_and_texels_square_at_every_density() {
        let profile = Profile::ggxrd();
        for density in [0.25, 2.0] {
            let drawn = strip(density, 1, &profile).unwrap();
            // The circle shows RADIUS_PX wide around the screen's centre.
            let c = &drawn.curve.points;
            let r = (c[0][0] - c[POINTS / 2][0]).abs() / 2.0;
            assert!((r - RADIUS_PX).abs() < 0.5, "{r}");
            // Bilinear at 16 samples draws about the line's width.
            let refs = references(&drawn.curve, &[[0.0, 0.0]]);
            let mut repeats = Repeats::default();
            measure_drawn(
                &drawn,
                LineFilter::Bilinear,
                16,
                (&refs, &matched(&refs)),
                &profile,
                &mut repeats,
            )
            .unwrap();
            assert!(
                repeats.width_error[0] < 0.5,
                "{density}: {:?}",
                repeats.width_error
            );
            assert!(
                repeats.staircase[0] < 0.3,
                "{density}: {:?}",
                repeats.staircase
            );
        }
    }
}
