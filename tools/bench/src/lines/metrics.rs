//! What a viewer sees of a rendered line, measured against the coverage
//! reference: at stations one pixel apart along the true curve, the ink
//! profile across the line is read from the image (bilinear between pixel
//! centres, every quarter pixel); its integral is the line's width there
//! and its centroid the line's centre. From those:
//! - staircase: RMS offset of the centre from the reference's centre (px);
//! - width error: mean absolute width difference from the reference (px);
//! - width variation: standard deviation of the width along the line (px);
//! - flicker: per station, the standard deviation of the width across
//!   sub-pixel camera shifts, averaged over the line (px).

use super::curves::TestCurve;

/// Centre offset and width at each station.
pub struct Profile {
    /// Signed centre offset along the normal, px.
    pub centre: Vec<f64>,
    /// Integrated ink, px.
    pub width: Vec<f64>,
}

/// Stations along `curve` (shifted): point and unit normal, one pixel apart,
/// skipping four pixels at the ends of open curves.
pub fn stations(curve: &TestCurve, shift: [f64; 2]) -> Vec<([f64; 2], [f64; 2])> {
    let p = &curve.points;
    let mut out = Vec::new();
    let mut travelled = 0.0;
    let mut next = if curve.closed { 0.0 } else { 4.0 };
    let total: f64 = p
        .windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .sum();
    let end = if curve.closed { total } else { total - 4.0 };
    for i in 1..p.len() - 1 {
        let step = ((p[i][0] - p[i - 1][0]).powi(2) + (p[i][1] - p[i - 1][1]).powi(2)).sqrt();
        travelled += step;
        if travelled >= next && travelled <= end {
            let t = [p[i + 1][0] - p[i - 1][0], p[i + 1][1] - p[i - 1][1]];
            let l = (t[0] * t[0] + t[1] * t[1]).sqrt();
            out.push((
                [p[i][0] + shift[0], p[i][1] + shift[1]],
                [-t[1] / l, t[0] / l],
            ));
            next += 1.0;
        }
    }
    out
}

fn sample(image: &[f32], size: usize, p: [f64; 2]) -> f64 {
    let (fx, fy) = (p[0] - 0.5, p[1] - 0.5);
    let (x0, y0) = (fx.floor(), fy.floor());
    let (tx, ty) = (fx - x0, fy - y0);
    let at = |x: f64, y: f64| -> f64 {
        if x < 0.0 || y < 0.0 || x as usize >= size || y as usize >= size {
            0.0
        } else {
            image[y as usize * size + x as usize] as f64
        }
    };
    at(x0, y0) * (1.0 - tx) * (1.0 - ty)
        + at(x0 + 1.0, y0) * tx * (1.0 - ty)
        + at(x0, y0 + 1.0) * (1.0 - tx) * ty
        + at(x0 + 1.0, y0 + 1.0) * tx * ty
}

/// The profile of the ink image `image` (`size`², 1 = ink) at `stations`, reading `reach` px to each side.
pub fn profile(
    image: &[f32],
    size: usize,
    stations: &[([f64; 2], [f64; 2])],
    reach: f64,
) -> Profile {
    let steps = (reach * 4.0).ceil() as i64;
    let mut centre = Vec::with_capacity(stations.len());
    let mut width = Vec::with_capacity(stations.len());
    for (p, n) in stations {
        let (mut sum, mut moment) = (0.0, 0.0);
        for k in -steps..=steps {
            let t = k as f64 / 4.0;
            let v = sample(image, size, [p[0] + n[0] * t, p[1] + n[1] * t]) * 0.25;
            sum += v;
            moment += v * t;
        }
        width.push(sum);
        centre.push(if sum > 1e-9 { moment / sum } else { 0.0 });
    }
    Profile { centre, width }
}

/// The edge of the ink profile at each station: the distance (px) over
/// which the ink rises from 10 % to 90 % of its peak, the mean of both
/// sides of the line, and the peak itself.
pub fn edges(
    image: &[f32],
    size: usize,
    stations: &[([f64; 2], [f64; 2])],
    reach: f64,
) -> (Vec<f64>, Vec<f64>) {
    let steps = (reach * 4.0).ceil() as i64;
    let mut rises = Vec::with_capacity(stations.len());
    let mut peaks = Vec::with_capacity(stations.len());
    for (p, n) in stations {
        let values: Vec<f64> = (-steps..=steps)
            .map(|k| {
                let t = k as f64 / 4.0;
                sample(image, size, [p[0] + n[0] * t, p[1] + n[1] * t])
            })
            .collect();
        let peak = values.iter().cloned().fold(0.0, f64::max);
        // Where the profile first reaches `level`, walking inwards, in px.
        let reach_at = |level: f64, order: &mut dyn Iterator<Item = usize>| -> Option<f64> {
            let mut previous: Option<usize> = None;
            for i in order {
                if values[i] >= level {
                    let Some(j) = previous else {
                        return Some(0.0);
                    };
                    let f = (level - values[j]) / (values[i] - values[j]);
                    return Some((j as f64 + f * (i as f64 - j as f64)) / 4.0);
                }
                previous = Some(i);
            }
            None
        };
        let side = |forward: bool| -> Option<f64> {
            let order = || -> Box<dyn Iterator<Item = usize>> {
                if forward {
                    Box::new(0..values.len())
                } else {
                    Box::new((0..values.len()).rev())
                }
            };
            let low = reach_at(0.1 * peak, &mut order())?;
            let high = reach_at(0.9 * peak, &mut order())?;
            Some((high - low).abs())
        };
        let rise = match (side(true), side(false)) {
            (Some(a), Some(b)) if peak > 1e-6 => (a + b) / 2.0,
            _ => f64::NAN,
        };
        rises.push(rise);
        peaks.push(peak);
    }
    (rises, peaks)
}

/// Staircase, width error and width variation of `m` against `reference`.
pub fn compare(m: &Profile, reference: &Profile) -> [f64; 3] {
    let n = m.width.len().max(1) as f64;
    let staircase = (m
        .centre
        .iter()
        .zip(&reference.centre)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    let width_error = m
        .width
        .iter()
        .zip(&reference.width)
        .map(|(a, b)| (a - b).abs())
        .sum::<f64>()
        / n;
    let mean = m.width.iter().sum::<f64>() / n;
    let variation = (m.width.iter().map(|w| (w - mean).powi(2)).sum::<f64>() / n).sqrt();
    [staircase, width_error, variation]
}

/// Mean over stations of the standard deviation of the width across shifts.
pub fn flicker(per_shift: &[Profile]) -> f64 {
    let stations = per_shift[0].width.len();
    let k = per_shift.len() as f64;
    let mut total = 0.0;
    for s in 0..stations {
        let mean = per_shift.iter().map(|p| p.width[s]).sum::<f64>() / k;
        total += (per_shift
            .iter()
            .map(|p| (p.width[s] - mean).powi(2))
            .sum::<f64>()
            / k)
            .sqrt();
    }
    total / stations.max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::super::curves;
    use super::*;

    #[test]
    fn the_reference_measures_its_own_width_and_centre() {
        let all = curves::all(64.0);
        let line = all.iter().find(|c| c.name == "line-30").unwrap();
        let stations = stations(line, [0.0, 0.0]);
        let image = curves::reference(line, [0.0, 0.0], 64, 2.5);
        let p = profile(&image, 64, &stations, 4.25);
        let mean = p.width.iter().sum::<f64>() / p.width.len() as f64;
        assert!((mean - 2.5).abs() < 0.05, "{mean}");
        assert!(p.centre.iter().all(|c| c.abs() < 0.1));
        assert_eq!(compare(&p, &p), [0.0, 0.0, compare(&p, &p)[2]]);
        // A shifted copy of the reference flickers less than a pixel's worth.
        let moved = curves::reference(line, [0.5, 0.25], 64, 2.5);
        let q = profile(&moved, 64, &super::stations(line, [0.5, 0.25]), 4.25);
        assert!(flicker(&[p, q]) < 0.05);
    }
}
