//! Outlines against a 256-sample reference: hull, post and none at the
//! default 4× on each scene and size, and the hull at 256 samples per
//! pixel (16 shifted 16× frames) as the reference. Outline pixels are
//! those a frame draws differently from the same frame without an outline
//! (more than [`OUTLINE_LEVELS`] in some channel); the boundary F-score
//! matches them to the reference's within one pixel. The width is the
//! outline's ink (each pixel's share of the way from the outline-free
//! colour to the outline colour) over the silhouette's length (the summed
//! gradient of the outline-free frame's coverage), against the profile's
//! formula at the model's vertices (their median).

use anyhow::Result;
use cel_preview::{frame_camera, Model, OutlineMode, RenderOptions};
use cel_profile::{Profile, VertexColor};

use super::frames::{frame, frame_ms, supersampled, Linear, Spread};
use super::{Row, Scene};

/// Levels (of 255) by which an outline pixel differs from the frame without outlines.
pub const OUTLINE_LEVELS: f32 = 24.0;

/// Pixels a frame draws as outline: where it differs from `plain` by more than [`OUTLINE_LEVELS`].
pub fn outline_pixels(frame: &Linear, plain: &Linear) -> Vec<bool> {
    (0..frame.pixels.len())
        .map(|i| (0..3).any(|c| (frame.level(i, c) - plain.level(i, c)).abs() > OUTLINE_LEVELS))
        .collect()
}

fn near(mask: &[bool], width: u32, height: u32, x: u32, y: u32) -> bool {
    let (x0, y0) = (x.saturating_sub(1), y.saturating_sub(1));
    let (x1, y1) = ((x + 1).min(width - 1), (y + 1).min(height - 1));
    (y0..=y1).any(|j| (x0..=x1).any(|i| mask[(j * width + i) as usize]))
}

/// Boundary F-score of `got` against `want` with a one-pixel tolerance:
/// the harmonic mean of the shares of each mask's pixels that have a pixel
/// of the other within one pixel (0 when either is empty).
pub fn f_score(got: &[bool], want: &[bool], width: u32, height: u32) -> f64 {
    let matched = |a: &[bool], b: &[bool]| -> f64 {
        let (mut hit, mut all) = (0usize, 0usize);
        for y in 0..height {
            for x in 0..width {
                if a[(y * width + x) as usize] {
                    all += 1;
                    hit += near(b, width, height, x, y) as usize;
                }
            }
        }
        if all == 0 {
            0.0
        } else {
            hit as f64 / all as f64
        }
    };
    let (precision, recall) = (matched(got, want), matched(want, got));
    if precision + recall == 0.0 {
        0.0
    } else {
        2.0 * precision * recall / (precision + recall)
    }
}

/// Mean outline width in pixels: ink over silhouette length.
pub fn outline_width(frame: &Linear, plain: &Linear, outline_colour: [f32; 3]) -> f64 {
    let luma = |p: [f32; 4]| 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    let ink_luma =
        0.2126 * outline_colour[0] + 0.7152 * outline_colour[1] + 0.0722 * outline_colour[2];
    let mut ink = 0.0f64;
    for (f, p) in frame.pixels.iter().zip(&plain.pixels) {
        // Outside the model the plain frame is transparent: the outline's
        // coverage is the alpha it adds; inside, the darkening towards the outline colour.
        let added_alpha = (f[3] - p[3]).max(0.0);
        let range = luma(*p) - ink_luma;
        let darkening = if range > 0.02 {
            ((luma(*p) - luma(*f)) / range).clamp(0.0, 1.0) * p[3]
        } else {
            0.0
        };
        ink += (added_alpha + darkening) as f64;
    }
    let (w, h) = (plain.width, plain.height);
    let mut length = 0.0f64;
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let a = |i: u32, j: u32| plain.at(i, j)[3];
            let gx = (a(x + 1, y) - a(x - 1, y)) / 2.0;
            let gy = (a(x, y + 1) - a(x, y - 1)) / 2.0;
            length += gx.hypot(gy) as f64;
        }
    }
    if length > 0.0 {
        ink / length
    } else {
        0.0
    }
}

/// The formula's outline width in pixels at the median vertex of `model`.
pub fn formula_width(model: &Model, profile: &Profile, options: &RenderOptions) -> f64 {
    let Some(camera) = frame_camera(model, options) else {
        return f64::NAN;
    };
    let g = &model.geometry;
    let mut widths: Vec<f64> = g
        .positions
        .iter()
        .zip(&g.controls)
        .map(|(p, c)| {
            let v = VertexColor::from_rgba(*c, &profile.vertex_color);
            let depth = camera.view_depth(*p).max(camera.near);
            profile.outline_width_pixels(
                v.outline_thickness,
                v.outline_distance,
                depth,
                camera.fov,
                options.height as f32,
            ) as f64
        })
        .collect();
    widths.sort_by(|a, b| a.total_cmp(b));
    widths.get(widths.len() / 2).copied().unwrap_or(f64::NAN)
}

/// The outline colour the scene's first material draws (the default where none).
fn outline_colour(model: &Model) -> [f32; 3] {
    let c = model
        .materials
        .first()
        .unwrap_or(&model.default_material)
        .outline_color;
    [c[0], c[1], c[2]]
}

/// Measures every outline method on `scene` at `size`² over `pans`, and
/// returns the rows, plus the 256-sample hull references (by pan) for the
/// supersampling measurement.
pub fn measure(
    scene: &Scene,
    profile: &Profile,
    size: u32,
    pans: &[[f32; 2]],
    runs: usize,
) -> Result<(Vec<Row>, Vec<Linear>)> {
    let base = RenderOptions {
        width: size,
        height: size,
        ssaa: 4,
        background: [0.6, 0.6, 0.62, 0.0],
        ..scene.options.clone()
    };
    let with = |outline, pan: [f32; 2]| RenderOptions {
        outline,
        pixel_shift: pan,
        ..base.clone()
    };
    let formula = formula_width(&scene.model, profile, &base);
    let colour = outline_colour(&scene.model);
    let methods = [
        ("hull", OutlineMode::Hull),
        ("post", OutlineMode::Post),
        ("none", OutlineMode::None),
    ];
    let mut scores: Vec<Vec<f64>> = vec![Vec::new(); methods.len() + 1];
    let mut widths: Vec<Vec<f64>> = vec![Vec::new(); methods.len() + 1];
    let mut references = Vec::new();
    for &pan in pans {
        let reference = supersampled(&scene.model, profile, &with(OutlineMode::Hull, pan), 256)?;
        let reference_plain =
            supersampled(&scene.model, profile, &with(OutlineMode::None, pan), 256)?;
        let want = outline_pixels(&reference, &reference_plain);
        widths[methods.len()].push(outline_width(&reference, &reference_plain, colour));
        scores[methods.len()].push(1.0);
        let plain = frame(&scene.model, profile, &with(OutlineMode::None, pan))?;
        for (k, (_, mode)) in methods.iter().enumerate() {
            let f = frame(&scene.model, profile, &with(*mode, pan))?;
            scores[k].push(f_score(&outline_pixels(&f, &plain), &want, size, size));
            widths[k].push(outline_width(&f, &plain, colour));
        }
        references.push(reference);
    }
    let mut rows = Vec::new();
    let setting = format!("{size}px");
    for (k, name) in methods
        .iter()
        .map(|m| m.0)
        .chain(["hull-256spp"])
        .enumerate()
    {
        let ms = if k < methods.len() {
            frame_ms(&scene.model, profile, &with(methods[k].1, [0.0, 0.0]), runs)?
        } else {
            frame_ms(
                &scene.model,
                profile,
                &RenderOptions {
                    ssaa: 16,
                    ..with(OutlineMode::Hull, [0.0, 0.0])
                },
                runs,
            )
            .map(|s| Spread {
                value: s.value * 16.0,
                lo: s.lo * 16.0,
                hi: s.hi * 16.0,
            })?
        };
        let errors: Vec<f64> = widths[k].iter().map(|w| (w - formula).abs()).collect();
        for (metric, spread) in [
            ("boundary_f_score", Spread::of(&scores[k])),
            ("width_error_px", Spread::of(&errors)),
            ("width_px", Spread::of(&widths[k])),
        ] {
            rows.push(Row {
                scene: scene.name.to_string(),
                setting: setting.clone(),
                method: name.to_string(),
                metric: metric.to_string(),
                value: spread,
                ms,
                bytes: 0,
                label: format!("{name} {setting}"),
            });
        }
    }
    rows.push(Row {
        scene: scene.name.to_string(),
        setting,
        method: "formula".into(),
        metric: "width_px".into(),
        value: Spread::of(&[formula]),
        ms: Spread::of(&[0.0]),
        bytes: 0,
        label: String::new(),
    });
    Ok((rows, references))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f_score_tolerates_a_pixel_and_counts_misses() {
        let (w, h) = (8, 8);
        let line = |x: u32| (0..w * h).map(|i| i % w == x).collect::<Vec<bool>>();
        assert_eq!(f_score(&line(3), &line(3), w, h), 1.0);
        assert_eq!(f_score(&line(3), &line(4), w, h), 1.0);
        assert_eq!(f_score(&line(3), &line(6), w, h), 0.0);
        let mut both = line(3);
        both.iter_mut().zip(line(6)).for_each(|(a, b)| *a |= b);
        let f = f_score(&both, &line(3), w, h);
        assert!((f - 2.0 * 0.5 / 1.5).abs() < 1e-9, "{f}");
        assert_eq!(f_score(&[false; 64], &line(3), w, h), 0.0);
    }
}
