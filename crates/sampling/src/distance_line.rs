//! The distance-field line of CONVENTIONS.md §6: a Motomura line evaluated
//! from the warped UV and its screen derivative instead of from filtered
//! texels. The line geometry is derived once from the mask's runs
//! (`cel_ink`): every ink texel belongs to a horizontal line, a vertical
//! line, or both where they meet, and each texel column keeps the `v`
//! spans of the horizontal lines crossing it (each texel row the `u` spans
//! of the vertical ones). A line is then a band between two edges, and at
//! a sample the coverage is the 1-D signed distance to those edges divided
//! by the sample's footprint across the line: the length of the band
//! inside a window one footprint wide, over the footprint. The footprint
//! is the length of the screen gradient of `v` (for horizontal lines) or
//! `u` (for vertical ones), in texels, so the edge ramp is one sample wide
//! in every screen direction: as sharp as nearest when magnified, without
//! its staircase, and when minified each sample gets the line's true share
//! of its footprint, so the ink summed over a row of samples does not
//! change under sub-pixel motion (the analytic anti-aliasing of distance
//! fields, Green 2007, reduced to one dimension per line). Along the line
//! the same box over the neighbouring columns rounds off the line's end.
//! Where a horizontal and a vertical line cross, the two coverages are
//! combined as the union of independent covers (`a + b − ab`).
//!
//! The mask's greys are not kept: a texel is ink or paper by
//! [`cel_ink::INK_BELOW`], and the line is drawn at full ink.

use cel_ink::{InkMap, Orientation, Runs};

use crate::line_filter::{box_weights, MAX_FOOTPRINT_TEXELS};
use crate::{Texture, Wrap};

/// The smallest footprint, in texels, the coverage divides by (a sample
/// this small sees a hard edge).
const MIN_FOOTPRINT_TEXELS: f32 = 1e-3;

/// Sorted, disjoint ink spans `[start, end)` along one texel column or row.
type Spans = Vec<[u32; 2]>;

/// The lines of a mask as bands, ready to be evaluated at any footprint.
#[derive(Debug, Clone, PartialEq)]
pub struct LineField {
    width: u32,
    height: u32,
    /// Per texel column: the `v` spans of the horizontal lines through it.
    rows_in_column: Vec<Spans>,
    /// Per texel row: the `u` spans of the vertical lines through it.
    columns_in_row: Vec<Spans>,
}

/// Spans of consecutive true values of `flags(0..count)`.
fn spans(count: u32, flags: impl Fn(u32) -> bool) -> Spans {
    let mut out = Vec::new();
    let mut k = 0;
    while k < count {
        if !flags(k) {
            k += 1;
            continue;
        }
        let start = k;
        while k < count && flags(k) {
            k += 1;
        }
        out.push([start, k]);
    }
    out
}

fn overlap(a: [f32; 2], b: [f32; 2]) -> f32 {
    (a[1].min(b[1]) - a[0].max(b[0])).max(0.0)
}

/// Length of ink in the window `[lo, hi]` (texels) along an axis of `size`
/// texels whose ink is `spans`, with the texture's wrap beyond its edges.
fn ink_in(spans: &[[u32; 2]], window: [f32; 2], size: u32, wrap: Wrap) -> f32 {
    let n = size as f32;
    let sum_at = |offset: f32| -> f32 {
        // Spans shifted by `offset`; skip those ending before the window.
        let local = [window[0] - offset, window[1] - offset];
        let first = spans.partition_point(|s| (s[1] as f32) <= local[0]);
        spans[first..]
            .iter()
            .take_while(|s| (s[0] as f32) < local[1])
            .map(|s| overlap([s[0] as f32, s[1] as f32], local))
            .sum()
    };
    match wrap {
        Wrap::Repeat => {
            let (k0, k1) = (
                (window[0] / n).floor() as i64,
                (window[1] / n).floor() as i64,
            );
            (k0..=k1).map(|k| sum_at(k as f32 * n)).sum()
        }
        Wrap::Clamp => {
            // The edge texels repeat outwards: ink touching an edge runs on.
            let mut total = sum_at(0.0);
            if spans.first().is_some_and(|s| s[0] == 0) {
                total += overlap([f32::NEG_INFINITY, 0.0], window);
            }
            if spans.last().is_some_and(|s| s[1] == size) {
                total += overlap([n, f32::INFINITY], window);
            }
            total
        }
        Wrap::Mirror => {
            let period = 2.0 * n;
            let (k0, k1) = (
                (window[0] / period).floor() as i64,
                (window[1] / period).floor() as i64,
            );
            (k0..=k1)
                .map(|k| {
                    let offset = k as f32 * period;
                    let mirrored: f32 = spans
                        .iter()
                        .map(|s| {
                            let m = [period - s[1] as f32, period - s[0] as f32];
                            overlap([m[0] + offset, m[1] + offset], window)
                        })
                        .sum();
                    sum_at(offset) + mirrored
                })
                .sum()
        }
    }
}

impl LineField {
    /// The field of `width × height` row-major mask values (1 paper, 0 ink).
    ///
    /// # Panics
    /// When `values` does not hold `width × height` values.
    pub fn from_mask(values: &[f32], width: u32, height: u32) -> LineField {
        let runs = Runs::analyse(InkMap::from_values(values, width, height));
        let orientation = |x: u32, y: u32| runs.orientation(x, y).map(|(o, _)| o);
        let horizontal = |x, y| {
            matches!(
                orientation(x, y),
                Some(Orientation::Horizontal | Orientation::Junction)
            )
        };
        let vertical = |x, y| {
            matches!(
                orientation(x, y),
                Some(Orientation::Vertical | Orientation::Junction)
            )
        };
        LineField {
            width,
            height,
            rows_in_column: (0..width)
                .map(|x| spans(height, |y| horizontal(x, y)))
                .collect(),
            columns_in_row: (0..height)
                .map(|y| spans(width, |x| vertical(x, y)))
                .collect(),
        }
    }

    /// The field of channel `channel` (0–3) of `texture`.
    pub fn from_channel(texture: &Texture, channel: usize) -> LineField {
        let (width, height) = (texture.width(), texture.height());
        let values: Vec<f32> = (0..height)
            .flat_map(|y| (0..width).map(move |x| texture.texel(x, y)[channel]))
            .collect();
        LineField::from_mask(&values, texture.width(), texture.height())
    }

    /// Bytes the field's spans take (8 per span), for memory comparisons.
    pub fn span_bytes(&self) -> usize {
        let count: usize = self
            .rows_in_column
            .iter()
            .chain(&self.columns_in_row)
            .map(Vec::len)
            .sum();
        count * std::mem::size_of::<[u32; 2]>()
    }

    /// Coverage of the horizontal lines (those of `across` spans per
    /// `along` index) over a `footprint` box centred at `centre`, in texel
    /// units `[along, across]`.
    fn coverage(
        lines: &[Spans],
        centre: [f32; 2],
        footprint: [f32; 2],
        wraps: [Wrap; 2],
        sizes: [u32; 2],
    ) -> f32 {
        let window = [
            centre[1] - footprint[1] / 2.0,
            centre[1] + footprint[1] / 2.0,
        ];
        let (first, weights) = box_weights(centre[0], footprint[0]);
        let covered: f32 = weights
            .iter()
            .enumerate()
            .filter(|(_, w)| **w > 0.0)
            .map(|(i, w)| {
                let spans = &lines[wraps[0].texel(first + i as i64, sizes[0]) as usize];
                w * ink_in(spans, window, sizes[1], wraps[1])
            })
            .sum();
        (covered / footprint[1]).clamp(0.0, 1.0)
    }

    /// The mask value (1 paper, 0 ink) at `uv` for a sample whose screen
    /// derivatives are `d = [∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]` (UV units per
    /// sample).
    ///
    /// ```
    /// use cel_sampling::{distance_line::LineField, Wrap};
    /// // One ink row (3) of 8, four texels long.
    /// let mut values = vec![1.0; 8 * 8];
    /// values[3 * 8 + 2..3 * 8 + 6].fill(0.0);
    /// let field = LineField::from_mask(&values, 8, 8);
    /// let at = |v: f32, per_sample: f32| {
    ///     field.mask([0.5, v / 8.0], [per_sample / 8.0, 0.0, 0.0, per_sample / 8.0], Wrap::Clamp, Wrap::Clamp)
    /// };
    /// // Magnified (a tenth of a texel per sample): ink inside, paper a sample outside.
    /// assert!(at(3.5, 0.1) < 1e-5);
    /// assert!(at(2.9, 0.1) > 1.0 - 1e-5);
    /// // On the edge: half covered.
    /// assert!((at(3.0, 0.1) - 0.5).abs() < 1e-5);
    /// // Minified (four texels per sample): a quarter of ink wherever the window holds the row.
    /// assert!((at(3.5, 4.0) - 0.75).abs() < 1e-5);
    /// assert!((at(4.9, 4.0) - 0.75).abs() < 1e-5);
    /// ```
    pub fn mask(&self, uv: [f32; 2], d: [f32; 4], wrap_s: Wrap, wrap_t: Wrap) -> f32 {
        let (w, h) = (self.width as f32, self.height as f32);
        let at = [uv[0] * w, uv[1] * h];
        let fit = |f: f32| f.clamp(MIN_FOOTPRINT_TEXELS, MAX_FOOTPRINT_TEXELS);
        let fu = fit(d[0].hypot(d[1]) * w);
        let fv = fit(d[2].hypot(d[3]) * h);
        let sizes = [self.width, self.height];
        let horizontal =
            LineField::coverage(&self.rows_in_column, at, [fu, fv], [wrap_s, wrap_t], sizes);
        let vertical = LineField::coverage(
            &self.columns_in_row,
            [at[1], at[0]],
            [fv, fu],
            [wrap_t, wrap_s],
            [sizes[1], sizes[0]],
        );
        1.0 - (horizontal + vertical - horizontal * vertical)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A `size`² mask with ink where `inked` says.
    fn field(size: u32, inked: impl Fn(u32, u32) -> bool) -> LineField {
        let values: Vec<f32> = (0..size * size)
            .map(|i| if inked(i % size, i / size) { 0.0 } else { 1.0 })
            .collect();
        LineField::from_mask(&values, size, size)
    }

    fn isotropic(per_sample_texels: f32, size: u32) -> [f32; 4] {
        let d = per_sample_texels / size as f32;
        [d, 0.0, 0.0, d]
    }

    #[test]
    fn horizontal_and_vertical_lines_go_to_their_own_spans() {
        // A 2-thick horizontal line (rows 4–5, columns 2–13) and a vertical
        // one (column 10, rows 8–15) below it.
        let f = field(16, |x, y| {
            ((2..14).contains(&x) && (4..6).contains(&y)) || (x == 10 && y >= 8)
        });
        assert_eq!(f.rows_in_column[3], vec![[4, 6]]);
        assert_eq!(f.rows_in_column[10], vec![[4, 6]]);
        assert_eq!(f.columns_in_row[12], vec![[10, 11]]);
        assert!(f.columns_in_row[4].is_empty());
        assert_eq!(f.span_bytes(), 8 * (12 + 8));
    }

    #[test]
    fn magnified_the_edge_ramp_is_one_sample_wide_wherever_the_line_runs() {
        // 0.05 texel per sample: the ramp across the row edge at v = 4 spans
        // 0.05 texels, and the line is 2 texels wide (rows 4–5) at 50 %.
        let f = field(16, |x, y| (2..14).contains(&x) && (4..6).contains(&y));
        let d = isotropic(0.05, 16);
        let at = |v: f32| f.mask([8.0 / 16.0, v / 16.0], d, Wrap::Clamp, Wrap::Clamp);
        assert!(at(3.97) > 1.0 - 1e-5 && at(4.03) < 1e-5);
        assert!(at(5.97) < 1e-5 && at(6.03) > 1.0 - 1e-5);
        assert!((at(4.0) - 0.5).abs() < 1e-4);
        assert!((at(6.0) - 0.5).abs() < 1e-4);
        assert!((at(4.0125) - 0.25).abs() < 1e-3, "{}", at(4.0125));
        // Rotated 30° on screen: the gradient's length sets the ramp, not its direction.
        let (s, c) = (30f32.to_radians().sin(), 30f32.to_radians().cos());
        let k = 0.05 / 16.0;
        let rotated = [k * c, -k * s, k * s, k * c];
        let r = f.mask([0.5, 4.0125 / 16.0], rotated, Wrap::Clamp, Wrap::Clamp);
        assert!((r - 0.25).abs() < 1e-3, "{r}");
    }

    #[test]
    fn minified_the_ink_summed_over_samples_does_not_depend_on_the_shift() {
        // One ink row of 64 texels height; samples 5 texels apart.
        let f = field(64, |_, y| y == 30);
        let d = isotropic(5.0, 64);
        let total = |shift: f32| -> f32 {
            (0..13)
                .map(|k| {
                    let v = (shift + 5.0 * k as f32) / 64.0;
                    1.0 - f.mask([0.5, v], d, Wrap::Clamp, Wrap::Clamp)
                })
                .sum()
        };
        let sums: Vec<f32> = (0..20).map(|k| total(k as f32 * 0.25)).collect();
        for s in &sums {
            assert!((s - 0.2).abs() < 1e-4, "{sums:?}");
        }
    }

    #[test]
    fn a_line_ends_at_its_last_texel_and_crossings_are_full_ink() {
        // A horizontal line (row 8, columns 2–9) meeting a vertical one
        // (column 9, rows 2–8) at a corner texel.
        let f = field(16, |x, y| {
            (y == 8 && (2..10).contains(&x)) || (x == 9 && (2..9).contains(&y))
        });
        let d = isotropic(0.1, 16);
        let at = |u: f32, v: f32| f.mask([u / 16.0, v / 16.0], d, Wrap::Clamp, Wrap::Clamp);
        let (ink, paper) = (|m: f32| m < 1e-5, |m: f32| m > 1.0 - 1e-5);
        assert!(ink(at(5.0, 8.5)) && paper(at(1.9, 8.5)));
        assert!((at(2.0, 8.5) - 0.5).abs() < 1e-4);
        assert!(ink(at(9.5, 8.5)) && ink(at(9.5, 4.0)) && paper(at(10.1, 4.0)));
        assert!(paper(at(9.5, 1.9)) && paper(at(10.1, 8.5)));
    }

    #[test]
    fn wraps_carry_the_line_across_the_texture_edge() {
        // Ink in row 0 only: under Repeat it continues at the bottom edge,
        // under Clamp it runs on above the top, under Mirror it is mirrored.
        let f = field(8, |_, y| y == 0);
        let d = isotropic(2.0, 8);
        let at = |v: f32, wrap| 1.0 - f.mask([0.5, v / 8.0], d, Wrap::Clamp, wrap);
        assert!((at(8.0, Wrap::Repeat) - 0.5).abs() < 1e-5);
        assert!((at(8.0, Wrap::Clamp)).abs() < 1e-5);
        assert!((at(-0.5, Wrap::Clamp) - 1.0).abs() < 1e-5);
        assert!((at(0.0, Wrap::Mirror) - 1.0).abs() < 1e-5);
        assert!((at(-1.0, Wrap::Mirror) - 0.5).abs() < 1e-5);
        assert!((at(1.0, Wrap::Repeat) - 0.5).abs() < 1e-5);
    }
}
