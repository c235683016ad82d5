//! Curves that carry a texel row: polylines and chains of cubic Bézier
//! segments, flat (in the XY plane, facing +Z) or in 3-D with an up
//! direction, with a width profile along their length. Each curve is turned
//! into dense samples (position, across direction, width, arc-length
//! fraction) that the strip and patch builders choose stations from.

use crate::LinesError;

/// Which shape the control points describe.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveKind {
    /// Straight legs through the points.
    Polyline,
    /// Cubic Bézier segments: points `0,1,2,3`, then `3,4,5,6`, … (3n + 1 points).
    Bezier,
}

/// The line weight along a curve, world units, by arc-length fraction.
#[derive(Debug, Clone, PartialEq)]
pub struct WidthProfile {
    /// `(fraction, width)` pairs, fractions increasing from 0 to 1.
    pub keys: Vec<(f64, f64)>,
}

impl WidthProfile {
    /// A constant width.
    pub fn constant(width: f64) -> Self {
        WidthProfile {
            keys: vec![(0.0, width), (1.0, width)],
        }
    }

    /// Checks the keys; `place` names the profile in errors.
    pub fn checked(keys: Vec<(f64, f64)>, place: &str) -> Result<Self, LinesError> {
        if keys.is_empty() {
            return Err(LinesError::spec(place, "needs at least one width"));
        }
        let mut last = -1.0;
        for (i, &(t, w)) in keys.iter().enumerate() {
            if !(t.is_finite() && (0.0..=1.0).contains(&t) && t > last) {
                return Err(LinesError::spec(
                    format!("{place}[{i}]"),
                    format!("fraction {t} must be in [0, 1] and above the previous one"),
                ));
            }
            if !(w.is_finite() && w >= 0.0) {
                return Err(LinesError::spec(
                    format!("{place}[{i}]"),
                    format!("width {w} must be a finite number of at least 0"),
                ));
            }
            last = t;
        }
        if keys.iter().all(|&(_, w)| w == 0.0) {
            return Err(LinesError::spec(
                place,
                "every width is 0: the line would vanish",
            ));
        }
        Ok(WidthProfile { keys })
    }

    /// The width at arc-length fraction `t` (linear between keys, held past the ends).
    pub fn at(&self, t: f64) -> f64 {
        let k = &self.keys;
        if t <= k[0].0 {
            return k[0].1;
        }
        for pair in k.windows(2) {
            let ((t0, w0), (t1, w1)) = (pair[0], pair[1]);
            if t <= t1 {
                return w0 + (w1 - w0) * (t - t0) / (t1 - t0);
            }
        }
        k[k.len() - 1].1
    }

    /// The largest width.
    pub fn max(&self) -> f64 {
        self.keys.iter().map(|k| k.1).fold(0.0, f64::max)
    }
}

/// A curve in world space.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Shape.
    pub kind: CurveKind,
    /// Control points (z = 0 for flat curves).
    pub points: Vec<[f64; 3]>,
    /// The surface normal the strip lies across (+Z for flat curves).
    pub up: [f64; 3],
    /// Line weight along the curve.
    pub width: WidthProfile,
}

/// Dense samples of a curve.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Dense {
    /// Positions on the curve.
    pub points: Vec<[f64; 3]>,
    /// Unit direction across the curve, in the surface (up × tangent).
    pub across: Vec<[f64; 3]>,
    /// Line weight at each sample.
    pub width: Vec<f64>,
    /// Arc-length fraction at each sample, 0 to 1.
    pub s: Vec<f64>,
    /// Total arc length.
    pub length: f64,
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn add_scaled(a: [f64; 3], b: [f64; 3], k: f64) -> [f64; 3] {
    [a[0] + b[0] * k, a[1] + b[1] * k, a[2] + b[2] * k]
}

pub(crate) fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Samples per cubic Bézier segment, and the longest polyline leg piece as a
/// fraction of the total length.
const BEZIER_SAMPLES: usize = 128;
const POLYLINE_PIECES: f64 = 512.0;

impl Curve {
    /// Checks the control points; `place` names the curve in errors.
    pub fn check(&self, place: &str) -> Result<(), LinesError> {
        let n = self.points.len();
        match self.kind {
            CurveKind::Polyline if n < 2 => {
                return Err(LinesError::spec(
                    place,
                    "a polyline needs at least 2 points",
                ))
            }
            CurveKind::Bezier if n < 4 || !(n - 1).is_multiple_of(3) => {
                return Err(LinesError::spec(
                    place,
                    format!("a cubic Bézier chain needs 3n + 1 points (4, 7, 10, …), not {n}"),
                ))
            }
            _ => {}
        }
        if let Some(i) = self
            .points
            .iter()
            .position(|p| p.iter().any(|c| !c.is_finite()))
        {
            return Err(LinesError::spec(
                format!("{place}.points[{i}]"),
                "is not finite",
            ));
        }
        if norm(self.up).is_nan()
            || norm(self.up) <= 1e-12
            || self.up.iter().any(|c| !c.is_finite())
        {
            return Err(LinesError::spec(
                format!("{place}.up"),
                "must be a non-zero direction",
            ));
        }
        Ok(())
    }

    /// The raw sample positions along the curve, before arc-length bookkeeping.
    fn positions(&self) -> Vec<[f64; 3]> {
        let p = &self.points;
        match self.kind {
            CurveKind::Polyline => {
                let total: f64 = p.windows(2).map(|w| norm(sub(w[1], w[0]))).sum();
                let piece = total / POLYLINE_PIECES;
                let mut out = vec![p[0]];
                for w in p.windows(2) {
                    let d = sub(w[1], w[0]);
                    let steps = ((norm(d) / piece).ceil() as usize).max(1);
                    for k in 1..=steps {
                        out.push(add_scaled(w[0], d, k as f64 / steps as f64));
                    }
                }
                out
            }
            CurveKind::Bezier => {
                let mut out = vec![p[0]];
                for seg in (0..p.len() - 1).step_by(3) {
                    let [a, b, c, d] = [p[seg], p[seg + 1], p[seg + 2], p[seg + 3]];
                    for k in 1..=BEZIER_SAMPLES {
                        let t = k as f64 / BEZIER_SAMPLES as f64;
                        let u = 1.0 - t;
                        let w = [u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t];
                        let mut q = [0.0; 3];
                        for (pt, wk) in [a, b, c, d].iter().zip(w) {
                            q = add_scaled(q, *pt, wk);
                        }
                        out.push(q);
                    }
                }
                out
            }
        }
    }

    /// Dense samples with across directions and widths; `place` names the curve in errors.
    pub fn dense(&self, place: &str) -> Result<Dense, LinesError> {
        self.check(place)?;
        let mut points = self.positions();
        points.dedup_by(|a, b| norm(sub(*a, *b)) < 1e-12);
        dense_from_points(points, self.up, &self.width, false, place)
    }
}

/// Builds [`Dense`] from sample positions. `closed` treats the last point as
/// joined to the first (tangents wrap around).
pub fn dense_from_points(
    points: Vec<[f64; 3]>,
    up: [f64; 3],
    width: &WidthProfile,
    closed: bool,
    place: &str,
) -> Result<Dense, LinesError> {
    let n = points.len();
    if n < 2 {
        return Err(LinesError::spec(place, "the curve has zero length"));
    }
    let mut cumulative = vec![0.0; n];
    for i in 1..n {
        cumulative[i] = cumulative[i - 1] + norm(sub(points[i], points[i - 1]));
    }
    let length = cumulative[n - 1]
        + if closed {
            norm(sub(points[0], points[n - 1]))
        } else {
            0.0
        };
    if length.is_nan() || length <= 1e-12 {
        return Err(LinesError::spec(place, "the curve has zero length"));
    }
    let up_len = norm(up);
    let up = [up[0] / up_len, up[1] / up_len, up[2] / up_len];
    let mut across = Vec::with_capacity(n);
    for i in 0..n {
        let (prev, next) = if closed {
            (points[(i + n - 1) % n], points[(i + 1) % n])
        } else {
            (points[i.saturating_sub(1)], points[(i + 1).min(n - 1)])
        };
        let tangent = sub(next, prev);
        let a = cross(up, tangent);
        let l = norm(a);
        if l.is_nan() || l <= 1e-12 * norm(tangent).max(1e-30) {
            return Err(LinesError::spec(
                place,
                format!(
                    "the curve runs along its up direction at sample {i}: no direction across it"
                ),
            ));
        }
        across.push([a[0] / l, a[1] / l, a[2] / l]);
    }
    let s: Vec<f64> = cumulative.iter().map(|c| c / length).collect();
    let width = s.iter().map(|&t| width.at(t)).collect();
    Ok(Dense {
        points,
        across,
        width,
        s,
        length,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bezier_quarter_circle_is_close_to_the_circle() {
        let k = 0.5522847498;
        let curve = Curve {
            kind: CurveKind::Bezier,
            points: vec![
                [1.0, 0.0, 0.0],
                [1.0, k, 0.0],
                [k, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ],
            up: [0.0, 0.0, 1.0],
            width: WidthProfile::constant(0.1),
        };
        let d = curve.dense("c").unwrap();
        for p in &d.points {
            assert!((norm(*p) - 1.0).abs() < 3e-4);
        }
        assert!((d.length - std::f64::consts::FRAC_PI_2).abs() < 1e-3);
        // Across points left of the direction of travel, into the circle.
        let mid = d.points.len() / 2;
        assert!(norm(add_scaled(d.points[mid], d.across[mid], 0.5)) < 1.0);
    }

    #[test]
    fn bad_curves_are_refused() {
        let mut curve = Curve {
            kind: CurveKind::Bezier,
            points: vec![[0.0; 3]; 5],
            up: [0.0, 0.0, 1.0],
            width: WidthProfile::constant(0.1),
        };
        assert!(curve.dense("c").unwrap_err().to_string().contains("3n + 1"));
        curve.kind = CurveKind::Polyline;
        assert!(curve
            .dense("c")
            .unwrap_err()
            .to_string()
            .contains("zero length"));
        curve.points = vec![[0.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(curve
            .dense("c")
            .unwrap_err()
            .to_string()
            .contains("up direction"));
        assert!(WidthProfile::checked(vec![(0.0, 0.0), (1.0, 0.0)], "w").is_err());
        assert!(WidthProfile::checked(vec![(0.5, 1.0), (0.2, 1.0)], "w").is_err());
        let w = WidthProfile::checked(vec![(0.0, 0.0), (0.5, 2.0), (1.0, 0.0)], "w").unwrap();
        assert_eq!(w.at(0.25), 1.0);
        assert_eq!(w.max(), 2.0);
    }
}
