//! Flicker at matched sharpness. The flicker metric (the spread of a
//! line's width over sub-pixel pans) rewards blur: a softer edge samples
//! more smoothly, so a blurred line reads steadier than a sharp one even
//! where it is no better drawn. To compare methods fairly, the analytic
//! line is blurred by Gaussians of growing σ; each blurred copy's edge rise
//! (10–90 %) and flicker are measured with the same stations and pans as
//! the methods, and a method's flicker is divided by the flicker of the
//! perfect line blurred to the method's own rise ([`Table::flicker_at`]).
//! A ratio of 1 is as steady as a perfect line that sharp can be; above 1
//! the method flickers more than its blur accounts for. A method sharper
//! than the analytic line (nearest) is compared with the unblurred line.

use super::lines::mean;
use crate::lines::metrics;

/// The blurred perfect line's flicker against its edge rise, rise ascending.
pub struct Table {
    points: Vec<(f64, f64)>,
}

/// `image` (`size`², row-major) blurred by a Gaussian of `sigma` px,
/// zero outside.
fn blur(image: &[f32], size: usize, sigma: f64) -> Vec<f32> {
    if sigma <= 0.0 {
        return image.to_vec();
    }
    let r = (3.0 * sigma).ceil() as i64;
    let kernel: Vec<f64> = (-r..=r)
        .map(|k| (-0.5 * (k as f64 / sigma).powi(2)).exp())
        .collect();
    let total: f64 = kernel.iter().sum();
    let pass = |src: &[f32], horizontal: bool| -> Vec<f32> {
        let mut out = vec![0.0f32; src.len()];
        for y in 0..size as i64 {
            for x in 0..size as i64 {
                let mut sum = 0.0;
                for (k, w) in (-r..=r).zip(&kernel) {
                    let (sx, sy) = if horizontal { (x + k, y) } else { (x, y + k) };
                    if (0..size as i64).contains(&sx) && (0..size as i64).contains(&sy) {
                        sum += w * src[(sy * size as i64 + sx) as usize] as f64;
                    }
                }
                out[(y * size as i64 + x) as usize] = (sum / total) as f32;
            }
        }
        out
    };
    pass(&pass(image, true), false)
}

impl Table {
    /// The table for the analytic line's `images` (one per pan, `size`²)
    /// read at each pan's `stations`, `reach` px across.
    pub fn new(
        images: &[&[f32]],
        stations: &[&[([f64; 2], [f64; 2])]],
        size: usize,
        reach: f64,
    ) -> Table {
        let points = (0..=30)
            .map(|k| {
                let sigma = k as f64 * 0.1;
                let mut rises = Vec::new();
                let profiles: Vec<metrics::Profile> = images
                    .iter()
                    .zip(stations)
                    .map(|(image, st)| {
                        let blurred = blur(image, size, sigma);
                        rises.push(mean(&metrics::edges(&blurred, size, st, reach).0));
                        metrics::profile(&blurred, size, st, reach)
                    })
                    .collect();
                (mean(&rises), metrics::flicker(&profiles))
            })
            .collect();
        Table { points }
    }

    /// The flicker of the perfect line blurred to an edge rise of `rise`
    /// px, linear between the table's points (the unblurred line's below
    /// its own rise, the most blurred one's above the table).
    pub fn flicker_at(&self, rise: f64) -> f64 {
        let p = &self.points;
        if !rise.is_finite() || rise <= p[0].0 {
            return p[0].1;
        }
        for w in p.windows(2) {
            let ((r0, f0), (r1, f1)) = (w[0], w[1]);
            if rise <= r1 {
                return f0 + (f1 - f0) * (rise - r0) / (r1 - r0).max(1e-12);
            }
        }
        p[p.len() - 1].1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lines::curves::{reference, TestCurve};

    #[test]
    fn blur_softens_the_edge_and_steadies_the_perfect_line() {
        let curve = TestCurve {
            name: "circle",
            points: (0..600)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / 600.0;
                    [32.0 + 20.0 * a.cos(), 32.0 + 20.0 * a.sin()]
                })
                .collect(),
            closed: true,
        };
        let pans = [[0.0, 0.0], [0.37, 0.61], [0.74, 0.23]];
        let images: Vec<Vec<f32>> = pans
            .iter()
            .map(|&p| reference(&curve, p, 64, 4.0))
            .collect();
        let stations: Vec<_> = pans.iter().map(|&p| metrics::stations(&curve, p)).collect();
        let table = Table::new(
            &images.iter().map(|i| i.as_slice()).collect::<Vec<_>>(),
            &stations.iter().map(|s| s.as_slice()).collect::<Vec<_>>(),
            64,
            5.0,
        );
        let (sharp, soft) = (table.points[0], table.points[20]);
        assert!(soft.0 > sharp.0 + 2.0, "rise {sharp:?} → {soft:?}");
        assert!(soft.1 < sharp.1, "flicker {sharp:?} → {soft:?}");
        assert_eq!(table.flicker_at(0.1), sharp.1);
        let mid = table.flicker_at((sharp.0 + table.points[1].0) / 2.0);
        assert!(mid <= sharp.1.max(table.points[1].1) && mid >= sharp.1.min(table.points[1].1));
    }
}
