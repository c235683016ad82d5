//! Which texels the filter reads for a triangle.
//!
//! Bilinear filtering at a point reads the texels whose centre lies less
//! than one texel away along each axis (nearest: the texel under the point,
//! half a texel), so a triangle reads every texel whose centre is within
//! that open square of it: row by row, the texels whose centre lies in the
//! triangle's extent along the row's band, widened by the radius. At mip level
//! L the same holds in level-L texels, each the box average of 2^L × 2^L
//! texels below it. Texel indices outside the image go through the
//! sampler's wrap mode; a texel reached that way is reached across the
//! texture's edge.

use cel_sampling::Wrap;

/// Slack for points on a boundary, in texels: a texel centre exactly one
/// texel from a sample gets weight 0 and is not read.
const EPS: f64 = 1e-6;

/// One mip level's grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Level {
    /// The level, 0 for the image itself.
    pub number: u32,
    /// Width in the level's texels.
    pub width: u32,
    /// Height in the level's texels.
    pub height: u32,
    /// Level texels per level-0 texel, along x and y.
    scale: [f64; 2],
}

impl Level {
    /// Level `number` of a `size` image (each level halves, rounding down, at least 1).
    pub fn new(size: (u32, u32), number: u32) -> Self {
        let (width, height) = ((size.0 >> number).max(1), (size.1 >> number).max(1));
        Level {
            number,
            width,
            height,
            scale: [width as f64 / size.0 as f64, height as f64 / size.1 as f64],
        }
    }

    /// Level 0 of a `size` image.
    pub fn base(size: (u32, u32)) -> Self {
        Level::new(size, 0)
    }

    /// Texel count.
    pub fn texels(&self) -> usize {
        self.width as usize * self.height as usize
    }

    /// A level-0 triangle in this level's texels.
    fn scaled(&self, texel: &[[f64; 2]; 3]) -> [[f64; 2]; 3] {
        texel.map(|p| [p[0] * self.scale[0], p[1] * self.scale[1]])
    }

    /// The texel of this level above texel `index` of `lower` (a lower level).
    pub fn above(&self, lower: &Level, index: usize) -> usize {
        let (x, y) = (index % lower.width as usize, index / lower.width as usize);
        let up = |v: usize, from: u32, to: u32| (v as u64 * to as u64 / from as u64) as usize;
        up(y, lower.height, self.height) * self.width as usize + up(x, lower.width, self.width)
    }

    /// The level-0 texel at this level's texel `index` (its top-left one).
    pub fn base_texel(&self, index: usize) -> [u32; 2] {
        let (x, y) = (index % self.width as usize, index / self.width as usize);
        [
            (x as f64 / self.scale[0]) as u32,
            (y as f64 / self.scale[1]) as u32,
        ]
    }
}

/// Texel coordinates beyond this are not whole numbers apart: UVs that far
/// out (or not finite) are taken as tiling the texture.
const MAX_EXACT: f64 = (1u64 << 52) as f64;

/// The index range of texels whose centre may lie within `r` of `lo..hi`,
/// or `None` when that spans more than the whole level (a triangle that
/// tiles the texture, or one at UVs too far out to place).
fn candidates(lo: f64, hi: f64, r: f64, size: u32) -> Option<std::ops::RangeInclusive<i64>> {
    let (first, last) = ((lo - r - 0.5).floor(), (hi + r - 0.5).ceil());
    if !(first.abs() <= MAX_EXACT && last.abs() <= MAX_EXACT) {
        return None;
    }
    (last - first <= f64::from(size) + 2.0).then_some(first as i64..=last as i64)
}

/// The x-extent of triangle `t` within the rows `lo..=hi` (one row when
/// they are equal), or `None` where it does not reach them.
fn x_extent(t: &[[f64; 2]; 3], lo: f64, hi: f64) -> Option<(f64, f64)> {
    let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut take = |x: f64| {
        min = min.min(x);
        max = max.max(x);
    };
    for k in 0..3 {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        if (lo..=hi).contains(&a[1]) {
            take(a[0]);
        }
        for y in [lo, hi] {
            if (a[1] - y) * (b[1] - y) < 0.0 {
                take(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
            }
        }
    }
    (min <= max).then_some((min, max))
}

/// Calls `found` with each texel of `level` (wrapped by `wrap`; a texel may
/// come more than once where the triangle wraps onto itself) whose centre
/// lies less than `r` texels from the level-0 triangle `texel` along each
/// axis (the open square of half-size `r` around the centre meets the
/// triangle), or, for `r` = 0, strictly inside it; and whether it was
/// reached across the texture's edge. Row by row: the triangle's x-extent
/// within the row's band, widened by `r`.
fn texels_within(
    texel: &[[f64; 2]; 3],
    level: &Level,
    wrap: [Wrap; 2],
    r: f64,
    mut found: impl FnMut(usize, bool),
) {
    let t = level.scaled(texel);
    let bound = |k: usize| {
        let lo = t.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
        let hi = t.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let ((x0, x1), (y0, y1)) = (bound(0), bound(1));
    // A corner that is not a number has no place: taken as tiling too.
    let placed = t.iter().flatten().all(|v| !v.is_nan());
    let (true, Some(_), Some(ys)) = (
        placed,
        candidates(x0, x1, r, level.width),
        candidates(y0, y1, r, level.height),
    ) else {
        // It tiles the texture: it reads all of it.
        (0..level.texels()).for_each(|i| found(i, false));
        return;
    };
    let (w, h) = (level.width as i64, level.height as i64);
    for y in ys {
        let cy = y as f64 + 0.5;
        let (lo, hi) = if r > 0.0 {
            (cy - r + EPS, cy + r - EPS)
        } else {
            (cy, cy)
        };
        let Some((xmin, xmax)) = x_extent(&t, lo, hi) else {
            continue;
        };
        if r == 0.0 && !(y0 + EPS < cy && cy < y1 - EPS) {
            continue;
        }
        // Texel centres x + ½ strictly inside (xmin − r, xmax + r), by more than EPS.
        let first = (xmin - r + EPS - 0.5).floor() as i64 + 1;
        let last = (xmax + r - EPS - 0.5).ceil() as i64 - 1;
        let wy = wrap[1].texel(y, level.height) as usize;
        for x in first..=last {
            let across = x < 0 || x >= w || y < 0 || y >= h;
            found(
                wy * level.width as usize + wrap[0].texel(x, level.width) as usize,
                across,
            );
        }
    }
}

/// Calls `found` with each texel of `level` the filter reads for samples
/// on the level-0 triangle `texel` (centres within `radius` texels: 1
/// bilinear, ½ nearest), and whether it is reached across the edge.
pub fn reach(
    texel: &[[f64; 2]; 3],
    level: &Level,
    wrap: [Wrap; 2],
    radius: f64,
    found: impl FnMut(usize, bool),
) {
    texels_within(texel, level, wrap, radius, found)
}

/// Calls `found` with each texel of `level` whose centre lies strictly
/// inside the level-0 triangle `texel`.
pub fn inside(texel: &[[f64; 2]; 3], level: &Level, wrap: [Wrap; 2], mut found: impl FnMut(usize)) {
    texels_within(texel, level, wrap, 0.0, |i, _| found(i))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uvs_not_finite_or_far_out_read_the_whole_texture_without_overflow() {
        // Found by fuzzing: a GLB whose UVs reach ±infinity made the span
        // of candidate texels overflow.
        let level = Level::base((8, 4));
        for far in [f64::INFINITY, f64::NAN, 1e300, -1e300] {
            let t = [[far, 0.0], [1.0, 1.0], [0.0, 2.0]];
            let mut count = 0;
            reach(&t, &level, [Wrap::Repeat; 2], 1.0, |_, _| count += 1);
            assert_eq!(count, level.texels(), "{far}");
        }
    }

    /// The open square of half-size `r` around `c` meets triangle `t`, by
    /// separating axes (x, y and the edge normals): the definition the row
    /// scan must agree with.
    fn meets(t: &[[f64; 2]; 3], c: [f64; 2], r: f64) -> bool {
        let separated = |n: [f64; 2], half: f64| {
            let length = n[0].hypot(n[1]);
            if length == 0.0 {
                return false;
            }
            let proj = t.map(|p| n[0] * p[0] + n[1] * p[1]);
            let lo = proj.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = proj.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let centre = n[0] * c[0] + n[1] * c[1];
            hi <= centre - half + EPS * length || lo >= centre + half - EPS * length
        };
        !separated([1.0, 0.0], r)
            && !separated([0.0, 1.0], r)
            && (0..3).all(|k| {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let n = [a[1] - b[1], b[0] - a[0]];
                !separated(n, r * (n[0].abs() + n[1].abs()))
            })
    }

    #[test]
    fn the_row_scan_reads_exactly_the_texels_within_the_filter_radius() {
        // Random triangles (a fixed linear congruential sequence) in a 64² level,
        // some on texel boundaries and half texels, some thin.
        let mut state = 12345u64;
        let mut next = |scale: f64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) as f64 / (1u64 << 31) as f64 * scale * 4.0).round() / 4.0
        };
        let level = Level::base((64, 64));
        for case in 0..300 {
            let origin = [next(48.0) + 4.0, next(48.0) + 4.0];
            let t = [0, 1, 2].map(|_| [origin[0] + next(10.0), origin[1] + next(10.0)]);
            for r in [0.5, 1.0] {
                let mut scanned = Vec::new();
                reach(&t, &level, [Wrap::Clamp; 2], r, |i, _| scanned.push(i));
                scanned.sort_unstable();
                let brute: Vec<usize> = (0..64 * 64)
                    .filter(|&i| meets(&t, [(i % 64) as f64 + 0.5, (i / 64) as f64 + 0.5], r))
                    .collect();
                assert_eq!(scanned, brute, "case {case}, r {r}, triangle {t:?}");
            }
        }
    }

    #[test]
    fn texels_past_the_edge_wrap_and_say_so() {
        let level = Level::base((8, 8));
        let t = [[0.0, 2.0], [2.0, 2.0], [0.0, 4.0]];
        let mut reached = Vec::new();
        reach(&t, &level, [Wrap::Repeat; 2], 1.0, |i, across| {
            reached.push((i % 8, i / 8, across))
        });
        assert!(reached.contains(&(7, 2, true)), "{reached:?}");
        assert!(reached.contains(&(0, 2, false)), "{reached:?}");
        let mut inner = Vec::new();
        inside(
            &[[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]],
            &level,
            [Wrap::Repeat; 2],
            |i| inner.push(i),
        );
        // Centres (0.5, 0.5) … strictly inside x + y < 4.
        assert_eq!(inner.len(), 6, "{inner:?}");
    }
}
