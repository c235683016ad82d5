//! A 45° line painted as a chain of texels, against a texel row on a
//! square turned 45°.

use cel_preview::LineFilter;
use glam::{Vec2, Vec3};

use super::{filling, filter_name, line_frame, LineFrame, Mask};

/// A diagonal line: how even it is along its length.
pub struct DiagonalReading {
    /// How it was made and drawn, for the page.
    pub name: String,
    /// Mean width across the line, px.
    pub width_px: f32,
    /// Standard deviation of the width along the line over its mean.
    pub width_variation: f32,
    /// RMS of the line's centre about its mean, px: the staircase.
    pub staircase_px: f32,
    /// What `lines check` reports (code, count).
    pub check: Vec<(String, Option<u64>)>,
    /// The frame.
    pub frame: LineFrame,
}

/// The texel size of the diagonal cases.
pub const DIAGONAL_TEXELS: u32 = 32;

/// The 45° line on a `size`² frame under `filter`: painted as a chain of
/// texels (`painted`) or as a texel row mapped onto the diagonal.
pub fn diagonal(painted: bool, filter: LineFilter, size: u32) -> DiagonalReading {
    let n = DIAGONAL_TEXELS;
    let mut square = cel_preview::shapes::textured_square(4);
    let mask = if painted {
        Mask::new(n, n, |x, y| x == y)
    } else {
        // The row through the middle, the square and its mesh rows turned
        // 45° so the row runs from the top left to the bottom right on
        // screen, along mesh edges.
        let turn = glam::Quat::from_rotation_z(-std::f32::consts::FRAC_PI_4);
        for p in &mut square.positions {
            *p = (turn * Vec3::from(*p)).to_array();
        }
        Mask::new(n, n, |_, y| y == n / 2)
    };
    let frame = line_frame(&square, &mask, filter, size, filling(), 0.0);
    let along = Vec2::new(1.0, 1.0).normalize();
    let normal = Vec2::new(1.0, -1.0).normalize();
    let from = frame.project(Vec3::new(-0.6, 0.6, 0.0));
    let to = frame.project(Vec3::new(0.6, -0.6, 0.0));
    let length = (to - from).length();
    let stations: Vec<(f32, f32)> = (0..(length * 4.0) as u32)
        .map(|k| frame.across(from + along * (k as f32 * 0.25), normal, 8.0))
        .collect();
    let k = stations.len() as f32;
    let width = stations.iter().map(|s| s.0).sum::<f32>() / k;
    let centre = stations.iter().map(|s| s.1).sum::<f32>() / k;
    let spread = |f: &dyn Fn(&(f32, f32)) -> f32, mean: f32| {
        (stations.iter().map(|s| (f(s) - mean).powi(2)).sum::<f32>() / k).sqrt()
    };
    DiagonalReading {
        name: format!(
            "{}, {}",
            if painted {
                "painted diagonal"
            } else {
                "row mapped onto the diagonal"
            },
            filter_name(filter)
        ),
        width_px: width,
        width_variation: spread(&|s| s.0, width) / width,
        staircase_px: spread(&|s| s.1, centre),
        check: mask.check(&square),
        frame,
    }
}
