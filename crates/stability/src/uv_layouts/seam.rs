//! A ring line round a tube meeting its UV seam.

use cel_preview::LineFilter;
use cel_scene::Primitive;
use glam::{Vec2, Vec3};

use super::{line_frame, LineFrame, Mask};

/// A ring line at the UV seam of a tube.
pub struct SeamReading {
    /// Whether the line stops short of the seam.
    pub stops: bool,
    /// Pixels along the line where it shows under half its ink.
    pub gap_px: f32,
    /// What two texels at the seam measure on screen, px.
    pub two_texels_px: f32,
    /// What `lines check` reports.
    pub check: Vec<(String, Option<u64>)>,
    /// The frame.
    pub frame: LineFrame,
}

/// The tube's texture: 64 × 16 texels, its island from column 2 to 62 and
/// row 2 to 14, the line in row 8.
const TUBE: [u32; 2] = [64, 16];
const SEGMENTS: u32 = 48;

/// A tube of radius 0.5 and height 1 about the y axis, its UV seam at the
/// back (−Z), rows on the line's texel edges.
fn tube() -> Primitive {
    let rows = [2.0f32, 5.0, 8.0, 9.0, 11.0, 14.0];
    let (mut positions, mut normals, mut uvs, mut indices) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for &row in &rows {
        let y = 0.5 - (row - 2.0) / 12.0;
        for s in 0..=SEGMENTS {
            let phi = std::f32::consts::PI + std::f32::consts::TAU * s as f32 / SEGMENTS as f32;
            let out = Vec3::new(phi.sin(), 0.0, phi.cos());
            positions.push((out * 0.5 + Vec3::Y * y).to_array());
            normals.push(out.to_array());
            let u = (2.0 + 60.0 * s as f32 / SEGMENTS as f32) / TUBE[0] as f32;
            uvs.push([u, row / TUBE[1] as f32]);
        }
    }
    let ring = SEGMENTS + 1;
    for r in 0..rows.len() as u32 - 1 {
        for s in 0..SEGMENTS {
            let (a, b) = (r * ring + s, r * ring + s + 1);
            let (c, d) = (a + ring, b + ring);
            indices.extend([a, c, d, a, d, b]);
        }
    }
    let mut p = Primitive::from_positions(positions);
    p.normals = Some(normals);
    p.texcoords = vec![uvs];
    p.indices = Some(indices);
    p
}

/// The ring line on a `size`² frame, stopping a texel short of the seam
/// on both sides (`stops`) or drawn across it into the gutter.
pub fn seam(stops: bool, size: u32) -> SeamReading {
    let tube = tube();
    let (first, last) = if stops { (3, 61) } else { (0, TUBE[0]) };
    let mask = Mask::new(TUBE[0], TUBE[1], |x, y| {
        y == 8 && (first..last).contains(&x)
    });
    let frame = line_frame(&tube, &mask, LineFilter::Bilinear, size, 3.5, 180.0);
    // The line's ink summed down each pixel column across it, along the
    // middle of the frame where the seam faces the eye.
    let top = frame.project(Vec3::new(0.0, 0.05, -0.5));
    let bottom = frame.project(Vec3::new(0.0, -0.15, -0.5));
    let column = |x: f32| -> f32 {
        let mut sum = 0.0;
        let mut y = top.y;
        while y < bottom.y {
            sum += frame.at(Vec2::new(x, y)) * 0.1;
            y += 0.1;
        }
        sum
    };
    let centre = frame.project(Vec3::new(0.0, 0.0, -0.5)).x;
    let full = column(centre + 20.0).max(column(centre - 20.0));
    let mut gap = 0.0;
    let mut x = centre - 15.0;
    while x < centre + 15.0 {
        if column(x) < 0.5 * full {
            gap += 0.1;
        }
        x += 0.1;
    }
    // A texel at the seam: the tube's circumference over the island's 60 texels.
    let texel = std::f32::consts::TAU * 0.5 / 60.0;
    let two_texels_px = frame.project(Vec3::new(texel, 0.0, -0.5)).x - centre;
    SeamReading {
        stops,
        gap_px: gap,
        two_texels_px: 2.0 * two_texels_px.abs(),
        check: mask.check(&tube),
        frame,
    }
}
