//! Which texels the filter reads for a triangle, and where two islands read
//! the same ones.
//!
//! Bilinear filtering at a point reads the texels whose centre lies less
//! than one texel away along each axis (nearest: the texel under the point,
//! half a texel), so a triangle reads every texel whose centre is within
//! that open square of it (a separating-axis test per texel). At mip level
//! L the same holds in level-L texels, each the box average of 2^L × 2^L
//! texels below it. Texel indices outside the image go through the
//! sampler's wrap mode; a texel reached that way is reached across the
//! texture's edge.
//!
//! A triangle reading level L needs every level-0 texel under the level-L
//! texels it reads to hold its island's colour, and so does every triangle
//! reading a lower level for the texels it reads there. So, level by level
//! (only up to the highest level any triangle reads), each triangle reading
//! that level claims its texels, and each triangle reading a lower level
//! claims the level's texels above its own: a texel claimed by two groups,
//! at least one of them reading that level, is a bleed for both triangles.
//! Two claims that both come from lower levels meet (if at all) at a lower
//! level, where they are found.

use cel_sampling::Wrap;

use super::triangles::TriangleSet;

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
    fn above(&self, lower: &Level, index: usize) -> usize {
        let (x, y) = (index % lower.width as usize, index / lower.width as usize);
        let up = |v: usize, from: u32, to: u32| (v as u64 * to as u64 / from as u64) as usize;
        up(y, lower.height, self.height) * self.width as usize + up(x, lower.width, self.width)
    }

    /// The level-0 texel at this level's texel `index` (its top-left one).
    fn base_texel(&self, index: usize) -> [u32; 2] {
        let (x, y) = (index % self.width as usize, index / self.width as usize);
        [
            (x as f64 / self.scale[0]) as u32,
            (y as f64 / self.scale[1]) as u32,
        ]
    }
}

/// The index range of texels whose centre may lie within `r` of `lo..hi`,
/// or `None` when that spans more than the whole level (a triangle that
/// tiles the texture).
fn candidates(lo: f64, hi: f64, r: f64, size: u32) -> Option<std::ops::RangeInclusive<i64>> {
    let (first, last) = ((lo - r - 0.5).floor() as i64, (hi + r - 0.5).ceil() as i64);
    (last - first <= size as i64 + 2).then_some(first..=last)
}

/// True when the open square of half-size `r` around `c` meets triangle `t`
/// (separating axes: x, y and the three edge normals).
fn reaches(t: &[[f64; 2]; 3], c: [f64; 2], r: f64) -> bool {
    let separated = |n: [f64; 2], half: f64| {
        let length = n[0].hypot(n[1]);
        if length == 0.0 {
            return false;
        }
        let proj = t.map(|p| n[0] * p[0] + n[1] * p[1]);
        let (lo, hi) = (
            proj.iter().copied().fold(f64::INFINITY, f64::min),
            proj.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        let centre = n[0] * c[0] + n[1] * c[1];
        hi <= centre - half + EPS * length || lo >= centre + half - EPS * length
    };
    if separated([1.0, 0.0], r) || separated([0.0, 1.0], r) {
        return false;
    }
    (0..3).all(|k| {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        let n = [a[1] - b[1], b[0] - a[0]];
        !separated(n, r * (n[0].abs() + n[1].abs()))
    })
}

/// True when `c` lies strictly inside triangle `t` (either winding).
fn strictly_inside(t: &[[f64; 2]; 3], c: [f64; 2]) -> bool {
    let side = |a: [f64; 2], b: [f64; 2]| {
        let length = (b[0] - a[0]).hypot(b[1] - a[1]);
        let s = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if s > EPS * length {
            1
        } else if s < -EPS * length {
            -1
        } else {
            0
        }
    };
    let s = [side(t[0], t[1]), side(t[1], t[2]), side(t[2], t[0])];
    s == [1, 1, 1] || s == [-1, -1, -1]
}

/// The texels of `level` (wrapped by `wrap`, each once) whose centre passes
/// `test` against the level-0 triangle `texel`, searching within `r` of it;
/// each with whether it was reached across the texture's edge.
fn texels_where(
    texel: &[[f64; 2]; 3],
    level: &Level,
    wrap: [Wrap; 2],
    r: f64,
    test: impl Fn(&[[f64; 2]; 3], [f64; 2]) -> bool,
) -> Vec<(usize, bool)> {
    let t = level.scaled(texel);
    let bound = |k: usize| {
        let lo = t.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
        let hi = t.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let ((x0, x1), (y0, y1)) = (bound(0), bound(1));
    let (Some(xs), Some(ys)) = (
        candidates(x0, x1, r, level.width),
        candidates(y0, y1, r, level.height),
    ) else {
        // It tiles the texture: it reads all of it.
        return (0..level.texels()).map(|i| (i, false)).collect();
    };
    let mut out = Vec::new();
    for y in ys {
        for x in xs.clone() {
            if !test(&t, [x as f64 + 0.5, y as f64 + 0.5]) {
                continue;
            }
            let (wx, wy) = (
                wrap[0].texel(x, level.width),
                wrap[1].texel(y, level.height),
            );
            let across = x < 0 || x >= level.width as i64 || y < 0 || y >= level.height as i64;
            out.push((wy as usize * level.width as usize + wx as usize, across));
        }
    }
    out.sort_unstable();
    out.dedup_by_key(|(i, _)| *i);
    out
}

/// The texels of `level` the filter reads for samples on the level-0
/// triangle `texel`: centres within `radius` texels (1 bilinear, ½ nearest).
pub fn reach(
    texel: &[[f64; 2]; 3],
    level: &Level,
    wrap: [Wrap; 2],
    radius: f64,
) -> Vec<(usize, bool)> {
    texels_where(texel, level, wrap, radius, |t, c| reaches(t, c, radius))
}

/// The texels of `level` whose centre lies strictly inside the level-0 triangle `texel`.
pub fn inside(texel: &[[f64; 2]; 3], level: &Level, wrap: [Wrap; 2]) -> Vec<usize> {
    texels_where(texel, level, wrap, 0.0, strictly_inside)
        .into_iter()
        .map(|(i, _)| i)
        .collect()
}

/// A triangle's filter reads texels another island reads too.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bleed {
    /// The lowest mip level where it happens.
    pub level: u32,
    /// A level-0 texel where it happens.
    pub texel: [u32; 2],
    /// The other triangle (index in the set).
    pub other: usize,
    /// This triangle reaches the texel across the texture's edge.
    pub across_edge: bool,
}

/// Where two groups claim one texel of a level: the first triangle reading
/// it at the level, and the first of another group to read it there or to
/// need it from a lower level.
#[derive(Debug, Clone, Copy)]
struct Conflict {
    first: usize,
    full: Option<usize>,
    lower: Option<usize>,
}

const NONE: u32 = u32::MAX;

/// Every triangle's claims on `level`: the texels it reads there when it
/// reads that level (`full`), else the level's texels above those it reads
/// at its own level; each with whether it reached it across the edge.
fn claims(set: &TriangleSet, i: usize, level: &Level) -> (bool, Vec<(usize, bool)>) {
    let t = &set.triangles[i];
    let wrap = set.uses[t.usage].sampling.wrap;
    let radius = if set.uses[t.usage].sampling.nearest {
        0.5
    } else {
        1.0
    };
    if t.level >= level.number {
        return (true, reach(&t.texel, level, wrap, radius));
    }
    let own = Level::new(set.size, t.level);
    let mut above: Vec<(usize, bool)> = reach(&t.texel, &own, wrap, radius)
        .into_iter()
        .map(|(texel, across)| (level.above(&own, texel), across))
        .collect();
    above.sort_unstable();
    above.dedup_by_key(|(texel, _)| *texel);
    (false, above)
}

/// Every triangle of `set` that bleeds, with its first bleed (lowest level),
/// in set order; `groups` from [`super::islands::groups`].
pub fn bleeds(set: &TriangleSet, groups: &[u32]) -> Vec<(usize, Bleed)> {
    let n = set.triangles.len();
    let mut found: Vec<Option<Bleed>> = vec![None; n];
    let top = set.triangles.iter().map(|t| t.level).max().unwrap_or(0);
    for number in 0..=top {
        let level = Level::new(set.size, number);
        // The first triangle reading each texel at this level, then where another group meets it.
        let mut first = vec![NONE; level.texels()];
        let mut conflicts: std::collections::HashMap<usize, Conflict> = Default::default();
        for full in [true, false] {
            let claimants = (0..n).filter(|&i| (set.triangles[i].level >= number) == full);
            for i in claimants {
                let (_, texels) = claims(set, i, &level);
                for (texel, _) in texels {
                    let owner = first[texel];
                    if owner == NONE {
                        if full {
                            first[texel] = i as u32;
                        }
                        continue;
                    }
                    let owner = owner as usize;
                    if groups[owner] == groups[i] {
                        continue;
                    }
                    let c = conflicts.entry(texel).or_insert(Conflict {
                        first: owner,
                        full: None,
                        lower: None,
                    });
                    if full {
                        c.full.get_or_insert(i);
                    } else {
                        c.lower.get_or_insert(i);
                    }
                }
            }
        }
        if conflicts.is_empty() {
            continue;
        }
        // Every triangle claiming a texel where another group reads (or needs) it bleeds.
        for i in 0..n {
            if found[i].is_some() {
                continue;
            }
            let (full, texels) = claims(set, i, &level);
            for (texel, across) in texels {
                let Some(c) = conflicts.get(&texel) else {
                    continue;
                };
                let other_group = |j: &usize| groups[*j] != groups[i];
                let readers = [Some(c.first), c.full].into_iter().flatten();
                let other = if full {
                    readers.chain(c.lower).find(other_group)
                } else {
                    readers.into_iter().find(other_group)
                };
                if let Some(other) = other {
                    found[i] = Some(Bleed {
                        level: number,
                        texel: level.base_texel(texel),
                        other,
                        across_edge: across,
                    });
                    break;
                }
            }
        }
    }
    found
        .into_iter()
        .enumerate()
        .filter_map(|(i, b)| Some((i, b?)))
        .collect()
}
