//! Layouts that draw one texture line in more or other places: a UV fold
//! and a mirrored island.

use cel_preview::LineFilter;
use cel_scene::Primitive;
use glam::{Vec2, Vec3};

use super::{filling, line_frame, LineFrame, Mask};

/// A layout that draws one texture line in more or other places.
pub struct PlacesReading {
    /// Lines crossed along the middle row of the square(s).
    pub lines_seen: usize,
    /// Where each line crosses, as a share of its square's width from its left.
    pub positions: Vec<f32>,
    /// What `lines check` reports.
    pub check: Vec<(String, Option<u64>)>,
    /// The frame.
    pub frame: LineFrame,
}

/// The runs of ink over a half along the row `y` of `frame` from `x0` to
/// `x1`: each run's centre as a share of `[x0, x1]`.
fn runs_along(frame: &LineFrame, y: f32, x0: f32, x1: f32) -> Vec<f32> {
    let (mut out, mut start) = (Vec::new(), None);
    let mut x = x0;
    while x <= x1 {
        let inked = frame.at(Vec2::new(x, y)) > 0.5;
        match (inked, start) {
            (true, None) => start = Some(x),
            (false, Some(s)) => {
                out.push(((s + x) / 2.0 - x0) / (x1 - x0));
                start = None;
            }
            _ => {}
        }
        x += 0.1;
    }
    out
}

/// The square `[-1, 1]²` in three columns of quads whose UVs run 0.2 →
/// 0.6 → 0.4 → 0.8 across (`folded`) or 0.2 → 0.8 evenly, over a line
/// at texel column 16 of 32 (u 0.5 to 0.53), on a `size`² frame.
pub fn fold(folded: bool, size: u32) -> PlacesReading {
    let us: [f32; 4] = if folded {
        [0.2, 0.6, 0.4, 0.8]
    } else {
        [0.2, 0.4, 0.6, 0.8]
    };
    let (rows, cols) = (4u32, 3u32);
    let (mut positions, mut uvs, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..=rows {
        for (i, &u) in us.iter().enumerate() {
            let (x, y) = (
                -1.0 + 2.0 * i as f32 / cols as f32,
                1.0 - 2.0 * j as f32 / rows as f32,
            );
            positions.push([x, y, 0.0]);
            uvs.push([u, j as f32 / rows as f32]);
        }
    }
    let w = cols + 1;
    for j in 0..rows {
        for i in 0..cols {
            let (a, b, c, d) = (
                j * w + i,
                j * w + i + 1,
                (j + 1) * w + i,
                (j + 1) * w + i + 1,
            );
            indices.extend([c, d, b, c, b, a]);
        }
    }
    let count = positions.len();
    let mut square = Primitive::from_positions(positions);
    square.normals = Some(vec![[0.0, 0.0, 1.0]; count]);
    square.texcoords = vec![uvs];
    square.indices = Some(indices);
    let mask = Mask::new(32, 32, |x, _| x == 16);
    let frame = line_frame(&square, &mask, LineFilter::Bilinear, size, filling(), 0.0);
    let left = frame.project(Vec3::new(-1.0, 0.0, 0.0));
    let right = frame.project(Vec3::new(1.0, 0.0, 0.0));
    let positions = runs_along(&frame, left.y, left.x, right.x);
    PlacesReading {
        lines_seen: positions.len(),
        positions,
        check: mask.check(&square),
        frame,
    }
}

/// Two squares side by side, each its own island over the whole texture,
/// the right one's UVs mirrored across (`mirrored`), over a line at texel
/// column 8 of 32 (u 0.25 to 0.28), on a `size`² frame.
pub fn flipped_island(mirrored: bool, size: u32) -> PlacesReading {
    let mut pair = Primitive::from_positions(Vec::new());
    let (mut positions, mut uvs, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    for (k, offset) in [-0.55f32, 0.55].into_iter().enumerate() {
        let base = positions.len() as u32;
        for (x, y) in [(-0.5f32, 0.5f32), (0.5, 0.5), (0.5, -0.5), (-0.5, -0.5)] {
            positions.push([x + offset, y, 0.0]);
            let u = x + 0.5;
            let u = if k == 1 && mirrored { 1.0 - u } else { u };
            uvs.push([u, 0.5 - y]);
        }
        indices.extend([base + 3, base + 2, base + 1, base + 3, base + 1, base]);
    }
    let count = positions.len();
    pair.positions = positions;
    pair.normals = Some(vec![[0.0, 0.0, 1.0]; count]);
    pair.texcoords = vec![uvs];
    pair.indices = Some(indices);
    let mask = Mask::new(32, 32, |x, _| x == 8);
    let frame = line_frame(&pair, &mask, LineFilter::Bilinear, size, filling(), 0.0);
    let mut positions = Vec::new();
    for offset in [-0.55f32, 0.55] {
        let l = frame.project(Vec3::new(offset - 0.5, 0.0, 0.0));
        let r = frame.project(Vec3::new(offset + 0.5, 0.0, 0.0));
        positions.extend(runs_along(&frame, l.y, l.x, r.x));
    }
    PlacesReading {
        lines_seen: positions.len(),
        positions,
        check: mask.check(&pair),
        frame,
    }
}
