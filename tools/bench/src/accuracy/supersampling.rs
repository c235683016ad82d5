//! Supersampling against the 256-sample reference: the hull-outlined frame
//! at 1, 4, 16 and 64 samples per pixel (64: four shifted 16× frames) on
//! each scene and size. Edge pixels are those where the reference changes
//! by more than [`EDGE_LEVELS`] to a neighbour; the edge RMSE is the root
//! mean square difference there, over the three channels, in 8-bit sRGB
//! levels.

use anyhow::Result;
use cel_preview::{OutlineMode, RenderOptions};
use cel_profile::Profile;

use super::frames::{frame_ms, supersampled, Linear, Spread};
use super::{Row, Scene};

/// Levels (of 255) a reference pixel differs from a 4-neighbour by to be an edge pixel.
pub const EDGE_LEVELS: f32 = 16.0;

/// Edge pixels of `reference`.
pub fn edge_pixels(reference: &Linear) -> Vec<bool> {
    let (w, h) = (reference.width as i64, reference.height as i64);
    let level = |x: i64, y: i64, c: usize| reference.level((y * w + x) as usize, c);
    (0..w * h)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|(dx, dy)| {
                let (nx, ny) = (x + dx, y + dy);
                nx >= 0
                    && ny >= 0
                    && nx < w
                    && ny < h
                    && (0..3).any(|c| (level(x, y, c) - level(nx, ny, c)).abs() > EDGE_LEVELS)
            })
        })
        .collect()
}

/// RMS difference of `frame` from `reference` over `edges`, in 8-bit levels.
pub fn edge_rmse(frame: &Linear, reference: &Linear, edges: &[bool]) -> f64 {
    let (mut sum, mut n) = (0.0f64, 0usize);
    for (i, _) in edges.iter().enumerate().filter(|(_, e)| **e) {
        for c in 0..3 {
            sum += ((frame.level(i, c) - reference.level(i, c)) as f64).powi(2);
            n += 1;
        }
    }
    if n == 0 {
        0.0
    } else {
        (sum / n as f64).sqrt()
    }
}

/// Rows for every sample count on `scene` at `size`², against the hull
/// references of [`super::outlines::measure`] (one per pan).
pub fn measure(
    scene: &Scene,
    profile: &Profile,
    size: u32,
    pans: &[[f32; 2]],
    references: &[Linear],
    runs: usize,
) -> Result<Vec<Row>> {
    let base = RenderOptions {
        width: size,
        height: size,
        outline: OutlineMode::Hull,
        background: [0.6, 0.6, 0.62, 0.0],
        ..scene.options.clone()
    };
    let mut rows = Vec::new();
    let edges: Vec<Vec<bool>> = references.iter().map(edge_pixels).collect();
    for samples in [1u32, 4, 16, 64] {
        let mut errors = Vec::new();
        for ((pan, reference), edges) in pans.iter().zip(references).zip(&edges) {
            let options = RenderOptions {
                pixel_shift: *pan,
                ..base.clone()
            };
            let f = supersampled(&scene.model, profile, &options, samples)?;
            errors.push(edge_rmse(&f, reference, edges));
        }
        let timed = RenderOptions {
            ssaa: samples.min(16),
            ..base.clone()
        };
        let frames = (samples / 16).max(1) as f64;
        let ms = frame_ms(&scene.model, profile, &timed, runs)?;
        rows.push(Row {
            scene: scene.name.to_string(),
            setting: format!("{size}px"),
            method: format!("{samples}spp"),
            metric: "edge_rmse_levels".into(),
            value: Spread::of(&errors),
            ms: Spread {
                value: ms.value * frames,
                lo: ms.lo * frames,
                hi: ms.hi * frames,
            },
            bytes: 0,
            label: format!("{samples}×"),
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edges_are_where_the_reference_steps_and_rmse_counts_only_them() {
        let flat = |v: f32| Linear {
            width: 4,
            height: 1,
            pixels: vec![[v, v, v, 1.0]; 4],
        };
        let mut step = flat(0.0);
        step.pixels[2] = [1.0, 1.0, 1.0, 1.0];
        step.pixels[3] = [1.0, 1.0, 1.0, 1.0];
        assert_eq!(edge_pixels(&step), vec![false, true, true, false]);
        assert!(edge_pixels(&flat(0.5)).iter().all(|e| !e));
        // Off by a whole step on the two edge pixels, and nowhere else counted.
        let mut off = step.pixels.clone();
        off[1] = [1.0; 4];
        off[2] = [0.0, 0.0, 0.0, 1.0];
        off[0] = [1.0; 4];
        let got = Linear {
            width: 4,
            height: 1,
            pixels: off,
        };
        let e = edge_rmse(&got, &step, &edge_pixels(&step));
        assert!((e - 255.0).abs() < 1e-3, "{e}");
    }
}
