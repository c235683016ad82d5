//! Frames for the accuracy measurements: one rendered frame in linear
//! light, supersampled references beyond the renderer's 16 samples (frames
//! at 16× moved by the sub-sample offsets of a finer ordered grid through
//! `RenderOptions::pixel_shift`, averaged in linear light), frame timings,
//! and summaries of repeated measurements.

use anyhow::Result;
use cel_preview::{render, Model, RenderOptions};
use cel_profile::Profile;
use cel_sampling::{linear_to_srgb, srgb_to_linear};

use crate::stats::{median, time_ms};

/// A frame in linear light: RGB and coverage (alpha) per pixel, row-major.
pub struct Linear {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Linear RGB and alpha.
    pub pixels: Vec<[f32; 4]>,
}

impl Linear {
    /// Pixel `(x, y)`.
    pub fn at(&self, x: u32, y: u32) -> [f32; 4] {
        self.pixels[(y * self.width + x) as usize]
    }

    /// Channel `c` (0–2) of pixel `i` in 8-bit sRGB levels, unrounded.
    pub fn level(&self, i: usize, c: usize) -> f32 {
        linear_to_srgb(self.pixels[i][c].clamp(0.0, 1.0)) * 255.0
    }
}

/// One frame of `model` at `options`, decoded to linear light.
pub fn frame(model: &Model, profile: &Profile, options: &RenderOptions) -> Result<Linear> {
    let image = render(model, profile, options)?;
    let pixels = image
        .rgba
        .chunks_exact(4)
        .map(|p| {
            let c = |k: usize| srgb_to_linear(p[k] as f32 / 255.0);
            [c(0), c(1), c(2), p[3] as f32 / 255.0]
        })
        .collect();
    Ok(Linear {
        width: image.width,
        height: image.height,
        pixels,
    })
}

/// `model` at `samples` per pixel (1, 4, 16, 64 or 256): the renderer's own
/// grid up to 16, beyond it 2×2 or 4×4 frames at 16× shifted by the finer
/// grid's offsets (around `options.pixel_shift`) and averaged.
pub fn supersampled(
    model: &Model,
    profile: &Profile,
    options: &RenderOptions,
    samples: u32,
) -> Result<Linear> {
    if samples <= 16 {
        return frame(
            model,
            profile,
            &RenderOptions {
                ssaa: samples,
                ..options.clone()
            },
        );
    }
    // Frames per side; the 16× grid's 4 samples per side become 4·k.
    let k = ((samples / 16) as f64).sqrt().round() as u32;
    let fine = 4 * k;
    let mut sum: Option<Linear> = None;
    for j in 0..k {
        for i in 0..k {
            // The 4×4 grid sits at (a + 0.5)/4; moving it by (i + 0.5)/fine − 1/8
            // puts its samples on the (b + 0.5)/fine grid.
            let offset = |n: u32| (n as f32 + 0.5) / fine as f32 - 0.125;
            let shifted = RenderOptions {
                ssaa: 16,
                pixel_shift: [
                    options.pixel_shift[0] + offset(i),
                    options.pixel_shift[1] + offset(j),
                ],
                ..options.clone()
            };
            let f = frame(model, profile, &shifted)?;
            match &mut sum {
                None => sum = Some(f),
                Some(s) => {
                    for (a, b) in s.pixels.iter_mut().zip(&f.pixels) {
                        for c in 0..4 {
                            a[c] += b[c];
                        }
                    }
                }
            }
        }
    }
    let mut s = sum.expect("at least one frame");
    let n = (k * k) as f32;
    for p in &mut s.pixels {
        for c in p.iter_mut() {
            *c /= n;
        }
    }
    Ok(s)
}

/// Median, fastest and slowest of `runs` timed frames (after one warm-up).
pub fn frame_ms(
    model: &Model,
    profile: &Profile,
    options: &RenderOptions,
    runs: usize,
) -> Result<Spread> {
    render(model, profile, options)?;
    let times: Vec<f64> = (0..runs.max(1))
        .map(|_| {
            time_ms(1, || {
                render(model, profile, options).expect("rendered once already");
            })
        })
        .collect();
    Ok(Spread::of(&times).with_centre(median(&times)))
}

/// A measured value with its spread over repeats.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spread {
    /// The value reported (mean unless said otherwise).
    pub value: f64,
    /// Smallest repeat.
    pub lo: f64,
    /// Largest repeat.
    pub hi: f64,
}

impl Spread {
    /// Mean, smallest and largest of `values` (NaN for none).
    pub fn of(values: &[f64]) -> Spread {
        if values.is_empty() {
            return Spread {
                value: f64::NAN,
                lo: f64::NAN,
                hi: f64::NAN,
            };
        }
        Spread {
            value: values.iter().sum::<f64>() / values.len() as f64,
            lo: values.iter().cloned().fold(f64::INFINITY, f64::min),
            hi: values.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// The same spread around another centre (a median).
    pub fn with_centre(self, value: f64) -> Spread {
        Spread { value, ..self }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cel_preview::geometry::Geometry;
    use cel_preview::OutlineMode;

    #[test]
    fn a_256_sample_frame_is_close_to_16_samples_and_the_spread_summarises() {
        let profile = Profile::ggxrd();
        let sphere = cel_preview::shapes::uv_sphere(24, 12, 1.0);
        let model = Model::from_geometry(Geometry::from_primitives(&[sphere], &profile));
        let options = RenderOptions {
            width: 32,
            height: 32,
            outline: OutlineMode::None,
            ..RenderOptions::default()
        };
        let a = supersampled(&model, &profile, &options, 16).unwrap();
        let b = supersampled(&model, &profile, &options, 256).unwrap();
        let worst = (0..a.pixels.len())
            .map(|i| (a.level(i, 0) - b.level(i, 0)).abs())
            .fold(0.0, f32::max);
        assert!(worst > 0.0 && worst < 40.0, "{worst}");
        // The silhouette's coverage agrees on the whole.
        let cover = |f: &Linear| f.pixels.iter().map(|p| p[3] as f64).sum::<f64>();
        assert!((cover(&a) - cover(&b)).abs() < 2.0);
        let s = Spread::of(&[1.0, 3.0, 2.0]);
        assert_eq!((s.value, s.lo, s.hi), (2.0, 1.0, 3.0));
    }
}
