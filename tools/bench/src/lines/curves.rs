//! The measured curves (circle, ellipse, S-curve, straight lines at several
//! angles) as dense polylines in screen pixels, with a uniform-grid index
//! for distance queries, and the analytic coverage reference: each pixel's
//! share of 16×16 sub-samples within half the line width of the curve.

/// A test curve in screen pixels.
pub struct TestCurve {
    /// Name for the CSV.
    pub name: &'static str,
    /// Dense points, about a quarter pixel apart.
    pub points: Vec<[f64; 2]>,
    /// The last point joins the first.
    pub closed: bool,
}

fn bezier(p: &[[f64; 2]], per_segment: usize) -> Vec<[f64; 2]> {
    let mut out = vec![p[0]];
    for s in (0..p.len() - 1).step_by(3) {
        for k in 1..=per_segment {
            let t = k as f64 / per_segment as f64;
            let u = 1.0 - t;
            let w = [u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t];
            let mut q = [0.0; 2];
            for (i, wk) in w.iter().enumerate() {
                q[0] += p[s + i][0] * wk;
                q[1] += p[s + i][1] * wk;
            }
            out.push(q);
        }
    }
    out
}

/// Every measured curve on a `size`-pixel square screen.
pub fn all(size: f64) -> Vec<TestCurve> {
    let c = size / 2.0;
    let ring = |rx: f64, ry: f64, rot: f64| -> Vec<[f64; 2]> {
        let (s, co) = (rot.sin(), rot.cos());
        (0..2400)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 2400.0;
                let (x, y) = (rx * a.cos(), ry * a.sin());
                [c + co * x - s * y, c + s * x + co * y]
            })
            .collect()
    };
    let mut curves = vec![
        TestCurve {
            name: "circle",
            points: ring(0.36 * size, 0.36 * size, 0.0),
            closed: true,
        },
        TestCurve {
            name: "ellipse",
            points: ring(0.42 * size, 0.24 * size, 0.35),
            closed: true,
        },
        TestCurve {
            name: "s-curve",
            points: bezier(
                &[
                    [0.1 * size, 0.5 * size],
                    [0.3 * size, 0.05 * size],
                    [0.45 * size, 0.1 * size],
                    [0.5 * size, 0.5 * size],
                    [0.55 * size, 0.9 * size],
                    [0.7 * size, 0.95 * size],
                    [0.9 * size, 0.5 * size],
                ],
                600,
            ),
            closed: false,
        },
    ];
    for (name, deg) in [
        ("line-0", 0.0f64),
        ("line-10", 10.0),
        ("line-30", 30.0),
        ("line-45", 45.0),
    ] {
        let (s, co) = deg.to_radians().sin_cos();
        let half = 0.4 * size;
        curves.push(TestCurve {
            name,
            points: (0..=1200)
                .map(|k| {
                    let t = -half + 2.0 * half * k as f64 / 1200.0;
                    [c + co * t, c + s * t + 0.5 * size * 0.013]
                })
                .collect(),
            closed: false,
        });
    }
    curves
}

/// A uniform grid of segment indices for nearest-distance queries.
pub struct DistanceIndex {
    segments: Vec<([f64; 2], [f64; 2])>,
    cell: f64,
    cols: usize,
    rows: usize,
    cells: Vec<Vec<u32>>,
}

fn point_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1]];
    let l2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let d = [p[0] - a[0] - t * ab[0], p[1] - a[1] - t * ab[1]];
    (d[0] * d[0] + d[1] * d[1]).sqrt()
}

impl DistanceIndex {
    /// Indexes `curve` (shifted by `shift`) on a `size`-pixel screen; queries
    /// are exact within `reach` pixels of the curve and `f64::INFINITY` beyond.
    pub fn new(curve: &TestCurve, shift: [f64; 2], size: f64, reach: f64) -> Self {
        let p: Vec<[f64; 2]> = curve
            .points
            .iter()
            .map(|q| [q[0] + shift[0], q[1] + shift[1]])
            .collect();
        let mut segments: Vec<_> = p.windows(2).map(|w| (w[0], w[1])).collect();
        if curve.closed {
            segments.push((p[p.len() - 1], p[0]));
        }
        let cell = reach.max(1.0);
        let cols = (size / cell).ceil() as usize + 2;
        let rows = cols;
        let mut cells = vec![Vec::new(); cols * rows];
        for (i, (a, b)) in segments.iter().enumerate() {
            let lo = |k: usize| ((a[k].min(b[k]) - reach) / cell).floor().max(0.0) as usize;
            let hi = |k: usize, n: usize| {
                (((a[k].max(b[k]) + reach) / cell).floor().max(0.0) as usize).min(n - 1)
            };
            for y in lo(1)..=hi(1, rows) {
                for x in lo(0)..=hi(0, cols) {
                    cells[y * cols + x].push(i as u32);
                }
            }
        }
        DistanceIndex {
            segments,
            cell,
            cols,
            rows,
            cells,
        }
    }

    /// Distance from `p` to the curve, or infinity when it is beyond the reach.
    pub fn distance(&self, p: [f64; 2]) -> f64 {
        let (x, y) = ((p[0] / self.cell).floor(), (p[1] / self.cell).floor());
        if x < 0.0 || y < 0.0 || x as usize >= self.cols || y as usize >= self.rows {
            return f64::INFINITY;
        }
        self.cells[y as usize * self.cols + x as usize]
            .iter()
            .map(|&i| {
                let (a, b) = self.segments[i as usize];
                point_segment(p, a, b)
            })
            .fold(f64::INFINITY, f64::min)
    }
}

/// Ink coverage of each pixel of a `size`² screen: the share of 16×16
/// sub-samples within `width / 2` of the curve.
pub fn reference(curve: &TestCurve, shift: [f64; 2], size: usize, width: f64) -> Vec<f32> {
    let index = DistanceIndex::new(curve, shift, size as f64, width / 2.0 + 1.5);
    let mut image = vec![0.0f32; size * size];
    for y in 0..size {
        for x in 0..size {
            let centre = [x as f64 + 0.5, y as f64 + 0.5];
            if index.distance(centre) > width / 2.0 + 0.75 {
                continue;
            }
            let mut inside = 0;
            for sy in 0..16 {
                for sx in 0..16 {
                    let p = [
                        x as f64 + (sx as f64 + 0.5) / 16.0,
                        y as f64 + (sy as f64 + 0.5) / 16.0,
                    ];
                    if index.distance(p) <= width / 2.0 {
                        inside += 1;
                    }
                }
            }
            image[y * size + x] = inside as f32 / 256.0;
        }
    }
    image
}
