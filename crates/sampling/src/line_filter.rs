//! Minification-safe sampling of line masks: the exact box (area) filter of
//! the texture's texel squares over the pixel's footprint in texel space,
//! separable along u and v. The footprint is the screen derivative of the
//! UV coordinate (`|∂u/∂x| + |∂u/∂y|`, same for v), widened to at least one
//! texel. At magnification the one-texel box over texel squares is exactly
//! bilinear interpolation, so lines keep Motomura's soft edge; under
//! minification each pixel gets the true mean of the texels it covers, so
//! a thin line neither vanishes nor flickers under sub-pixel motion: summed
//! over a row of pixels, the ink is the same for every shift. It filters
//! texels, so the one-texel minimum keeps a magnified line as soft as
//! bilinear: it is not the distance-field line of CONVENTIONS.md §6, which
//! is [`crate::distance_line`]. Based on the box prefilter of area sampling
//! (Crow's summed-area tables compute the same integral).

use crate::{Texture, Wrap};

/// The pixel's footprint in UV units: how far u and v move across one pixel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Footprint {
    /// Extent along u (`|∂u/∂x| + |∂u/∂y|`).
    pub du: f32,
    /// Extent along v (`|∂v/∂x| + |∂v/∂y|`).
    pub dv: f32,
}

impl Footprint {
    /// The footprint from the four screen derivatives of `(u, v)`.
    pub fn from_derivatives(du_dx: f32, du_dy: f32, dv_dx: f32, dv_dy: f32) -> Self {
        Footprint {
            du: du_dx.abs() + du_dy.abs(),
            dv: dv_dx.abs() + dv_dy.abs(),
        }
    }
}

/// Box weights of texels `first..first + weights.len()` for a box of
/// `width` texels centred at `centre` (texel units).
pub(crate) fn box_weights(centre: f32, width: f32) -> (i64, Vec<f32>) {
    let (a, b) = (centre - width / 2.0, centre + width / 2.0);
    let first = a.floor() as i64;
    let last = (b.ceil() as i64 - 1).max(first);
    let weights = (first..=last)
        .map(|i| {
            let (lo, hi) = ((i as f32).max(a), ((i + 1) as f32).min(b));
            (hi - lo).max(0.0) / width
        })
        .collect();
    (first, weights)
}

/// The largest footprint, in texels, that [`line_sample`] integrates over
/// (wider footprints are clamped to it, which keeps the cost bounded).
pub const MAX_FOOTPRINT_TEXELS: f32 = 64.0;

/// The area-filtered value of `texture` over the footprint at `uv`.
///
/// ```
/// use cel_sampling::{line_filter::{line_sample, Footprint}, Texture, Wrap};
/// // One ink row (0) in paper (1), 8 rows tall.
/// let t = Texture::from_fn(1, 8, |_, y| if y == 3 { [0.0; 4] } else { [1.0; 4] });
/// // A pixel covering 4 rows centred on the ink row's centre sees a quarter of ink.
/// let v = line_sample(&t, [0.5, 3.5 / 8.0], Footprint { du: 0.0, dv: 4.0 / 8.0 }, Wrap::Clamp, Wrap::Clamp);
/// assert!((v[0] - 0.75).abs() < 1e-6);
/// ```
pub fn line_sample(
    texture: &Texture,
    uv: [f32; 2],
    footprint: Footprint,
    wrap_s: Wrap,
    wrap_t: Wrap,
) -> [f32; 4] {
    let (w, h) = (texture.width(), texture.height());
    let wx = (footprint.du * w as f32).clamp(1.0, MAX_FOOTPRINT_TEXELS);
    let wy = (footprint.dv * h as f32).clamp(1.0, MAX_FOOTPRINT_TEXELS);
    let (x0, xs) = box_weights(uv[0] * w as f32, wx);
    let (y0, ys) = box_weights(uv[1] * h as f32, wy);
    let mut out = [0.0; 4];
    for (j, wy) in ys.iter().enumerate() {
        if *wy == 0.0 {
            continue;
        }
        let y = wrap_t.texel(y0 + j as i64, h);
        for (i, wx) in xs.iter().enumerate() {
            let weight = wx * wy;
            if weight == 0.0 {
                continue;
            }
            let t = texture.texel(wrap_s.texel(x0 + i as i64, w), y);
            for c in 0..4 {
                out[c] += weight * t[c];
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line_texture() -> Texture {
        Texture::from_fn(16, 16, |_, y| {
            if (6..8).contains(&y) {
                [0.0; 4]
            } else {
                [1.0; 4]
            }
        })
    }

    #[test]
    fn magnified_it_is_bilinear() {
        let t = line_texture();
        for k in 0..50 {
            let uv = [0.37, 0.2 + 0.3 * k as f32 / 50.0];
            let tiny = Footprint {
                du: 0.001,
                dv: 0.001,
            };
            let a = line_sample(&t, uv, tiny, Wrap::Clamp, Wrap::Clamp)[0];
            let b = t.bilinear(uv, Wrap::Clamp, Wrap::Clamp)[0];
            assert!((a - b).abs() < 1e-5, "{uv:?}: {a} vs {b}");
        }
    }

    #[test]
    fn minified_ink_does_not_depend_on_the_shift() {
        // Pixels 4 texels tall sliding over a 2-texel line: the summed ink is
        // constant for the area filter and swings for plain bilinear.
        let t = line_texture();
        let total = |shift: f32, area: bool| -> f32 {
            (0..8)
                .map(|p| {
                    let v = (shift + 4.0 * p as f32 - 8.0 + 2.0) / 16.0 + 0.25;
                    let uv = [0.5, v];
                    let value = if area {
                        line_sample(
                            &t,
                            uv,
                            Footprint {
                                du: 0.0,
                                dv: 4.0 / 16.0,
                            },
                            Wrap::Clamp,
                            Wrap::Clamp,
                        )[0]
                    } else {
                        t.bilinear(uv, Wrap::Clamp, Wrap::Clamp)[0]
                    };
                    1.0 - value
                })
                .sum()
        };
        let shifts: Vec<f32> = (0..16).map(|k| k as f32 / 4.0).collect();
        let area: Vec<f32> = shifts.iter().map(|&s| total(s, true)).collect();
        let plain: Vec<f32> = shifts.iter().map(|&s| total(s, false)).collect();
        let spread = |v: &[f32]| {
            v.iter().cloned().fold(f32::MIN, f32::max) - v.iter().cloned().fold(f32::MAX, f32::min)
        };
        assert!(spread(&area) < 1e-4, "{area:?}");
        assert!(
            (area[0] - 0.5).abs() < 1e-4,
            "2 ink texels over 4-texel pixels: {area:?}"
        );
        assert!(spread(&plain) > 0.3, "{plain:?}");
    }
}
