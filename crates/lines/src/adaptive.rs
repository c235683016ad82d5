//! Station choice for strips: the fewest stations along dense curve samples
//! such that, between consecutive stations, the straight chords of the
//! centre line and of both rails stay within `chord` of the curve, and the
//! linearly interpolated width stays within `width` of the profile. Greedy
//! farthest-reach selection (from each station, extend to the farthest
//! sample whose segment still passes), which is optimal when a passing
//! segment's sub-segments also pass, as they do for these error measures up
//! to sampling.

use crate::curve::{add_scaled, norm, sub, Dense};

/// The errors a segment between two stations makes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SegmentError {
    /// Largest distance of the curve (centre or rails) from its chord.
    pub chord: f64,
    /// Largest width error.
    pub width: f64,
}

fn point_segment_distance(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab = sub(b, a);
    let len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    let ap = sub(p, a);
    let t = if len2 > 0.0 {
        ((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    norm(sub(p, add_scaled(a, ab, t)))
}

/// The rail point at sample `k`: `side` = ±1, `extent(width)` the half-extent.
fn rail(d: &Dense, k: usize, side: f64, extent: &dyn Fn(f64) -> f64) -> [f64; 3] {
    add_scaled(d.points[k], d.across[k], side * extent(d.width[k]))
}

/// The error of the segment between samples `i` and `j` (indices into `d`, `j > i`,
/// taken modulo the sample count for closed curves).
pub fn segment_error(d: &Dense, i: usize, j: usize, extent: &dyn Fn(f64) -> f64) -> SegmentError {
    let n = d.points.len();
    let (a, b) = (i % n, j % n);
    let span = |k: usize| {
        let sk = d.s[k % n] + if k >= n { 1.0 } else { 0.0 };
        let sa = d.s[a];
        let sb = d.s[b] + if j >= n && b <= a { 1.0 } else { 0.0 };
        if sb > sa {
            (sk - sa) / (sb - sa)
        } else {
            0.0
        }
    };
    let mut error = SegmentError::default();
    for k in i + 1..j {
        let m = k % n;
        let mut chord = point_segment_distance(d.points[m], d.points[a], d.points[b]);
        for side in [-1.0, 1.0] {
            chord = chord.max(point_segment_distance(
                rail(d, m, side, extent),
                rail(d, a, side, extent),
                rail(d, b, side, extent),
            ));
        }
        let f = span(k);
        let w = d.width[a] + (d.width[b] - d.width[a]) * f;
        error.chord = error.chord.max(chord);
        error.width = error.width.max((w - d.width[m]).abs());
    }
    error
}

/// Station indices from `start` to `end` (inclusive, `end` may exceed the
/// sample count for closed curves; indices are then taken modulo it).
pub fn stations(
    d: &Dense,
    start: usize,
    end: usize,
    chord: f64,
    width: f64,
    extent: &dyn Fn(f64) -> f64,
) -> Vec<usize> {
    let mut out = vec![start];
    let mut i = start;
    while i < end {
        let mut best = i + 1;
        for j in i + 2..=end {
            let e = segment_error(d, i, j, extent);
            if e.chord <= chord && e.width <= width {
                best = j;
            } else {
                break;
            }
        }
        out.push(best);
        i = best;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{dense_from_points, WidthProfile};

    fn arc(n: usize) -> Dense {
        let points = (0..=n)
            .map(|k| {
                let a = std::f64::consts::PI * k as f64 / n as f64;
                [a.cos(), a.sin(), 0.0]
            })
            .collect();
        dense_from_points(
            points,
            [0.0, 0.0, 1.0],
            &WidthProfile::constant(0.1),
            false,
            "arc",
        )
        .unwrap()
    }

    #[test]
    fn stations_meet_the_tolerance_and_fall_as_it_grows() {
        let d = arc(1000);
        let extent = |w: f64| w / 2.0;
        let mut last = usize::MAX;
        for tol in [1e-4, 1e-3, 1e-2, 1e-1] {
            let s = stations(&d, 0, 1000, tol, 1.0, &extent);
            for pair in s.windows(2) {
                assert!(segment_error(&d, pair[0], pair[1], &extent).chord <= tol);
            }
            assert!(s.len() < last, "tol {tol}: {} stations", s.len());
            last = s.len();
        }
    }

    #[test]
    fn a_straight_constant_line_needs_one_segment() {
        let points = (0..=100).map(|k| [k as f64, 0.0, 0.0]).collect();
        let d = dense_from_points(
            points,
            [0.0, 0.0, 1.0],
            &WidthProfile::constant(1.0),
            false,
            "l",
        )
        .unwrap();
        assert_eq!(stations(&d, 0, 100, 1e-6, 1e-6, &|w| w), vec![0, 100]);
    }
}
