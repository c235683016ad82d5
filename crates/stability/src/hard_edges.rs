//! Hard edges with split normals (CONVENTIONS §4): a cube as exporters
//! write it, four vertices per face with the face's normal. The hull moves
//! each face out along its own normal, so the faces part at every edge and
//! the outline opens where two of them meet on the silhouette. After
//! `celkit bake outline-normals` (`cel_lint::fix::outline_normals`: one
//! averaged `_OUTLINE_NORMAL` for the coincident corners) the hull is
//! closed. A gap pixel is a pixel outside the cube within
//! [`BAND_PX`] of its silhouette that the outline leaves with less than
//! half ink.

use cel_preview::{Focus, View};
use glam::Vec3;

use crate::measure::{self, InkFrame};
use crate::shapes::{split_box, Controls};

/// How far outside the silhouette a line must reach for a pixel to count
/// as a gap when it does not: half the formula's 4 px.
pub const BAND_PX: f32 = 2.0;

/// Camera distance from the cube's centre (the cube is 1 across).
const DISTANCE: f32 = 4.0;

/// Which side the cube is seen from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Side {
    /// Face on: the four side faces are edge-on.
    Front,
    /// 35° of yaw and 25° of pitch: three faces in view, six silhouette edges.
    ThreeQuarter,
}

impl Side {
    /// Both sides.
    pub const ALL: [Side; 2] = [Side::Front, Side::ThreeQuarter];

    /// Its name on the page.
    pub fn name(self) -> &'static str {
        match self {
            Side::Front => "front",
            Side::ThreeQuarter => "three-quarter",
        }
    }
}

/// The cube seen from one side, with and without the bake.
pub struct Reading {
    /// The side.
    pub side: Side,
    /// Pixels of the band ([`BAND_PX`]) outside the silhouette.
    pub band_px: usize,
    /// Gap pixels with split normals.
    pub gaps_split: usize,
    /// Gap pixels after the bake.
    pub gaps_baked: usize,
    /// The line's mean width with split normals: ink over silhouette length, px.
    pub width_split_px: f32,
    /// The same after the bake.
    pub width_baked_px: f32,
    /// The formula's width, px.
    pub formula_px: f32,
    /// Lint codes before the bake.
    pub lint_split: Vec<String>,
    /// Lint codes after it.
    pub lint_baked: Vec<String>,
    /// The frame with split normals.
    pub split: InkFrame,
    /// The frame after the bake.
    pub baked: InkFrame,
}

fn codes(prim: &cel_scene::Primitive, profile: &cel_profile::Profile) -> Vec<String> {
    let (findings, _) = cel_lint::lint_primitive(prim, profile);
    findings.into_iter().map(|f| f.code).collect()
}

/// The cube from `side` on a `size`² frame.
pub fn measure(side: Side, size: u32) -> Reading {
    let profile = measure::profile();
    let split_cube = split_box(Vec3::splat(-0.5), Vec3::splat(0.5), Controls::ON_SCREEN);
    let mut baked_cube = split_cube.clone();
    baked_cube.outline_normals = Some(cel_lint::fix::outline_normals(&split_cube, &profile));
    let mut options = measure::options(size, DISTANCE, 30.0);
    options.camera.view = View::Front;
    options.camera.focus = Some(Focus {
        centre: Vec3::ZERO,
        radius: 1.0,
    });
    if side == Side::ThreeQuarter {
        options.camera.yaw_deg = 35.0;
        options.camera.pitch_deg = 25.0;
    }
    let frame = |cube: &cel_scene::Primitive| {
        let model = measure::model(std::slice::from_ref(cube), Vec::new(), &profile);
        InkFrame::render(&model, Some(&model), &profile, &options)
    };
    let (split, baked) = (frame(&split_cube), frame(&baked_cube));
    let band = split.band(BAND_PX);
    let width = |f: &InkFrame| (f.total_ink() - f.ink_inside()) / f.silhouette_length();
    Reading {
        side,
        band_px: band.len(),
        gaps_split: split.gaps(&band),
        gaps_baked: baked.gaps(&band),
        width_split_px: width(&split),
        width_baked_px: width(&baked),
        formula_px: profile.outline_width_pixels(0.5, 1.0, DISTANCE, split.camera.fov, size as f32),
        lint_split: codes(&split_cube, &profile),
        lint_baked: codes(&baked_cube, &profile),
        split,
        baked,
    }
}
