//! Grazing angles and silhouettes of thin parts: the hull's width on
//! screen against the formula's. The hull moves each vertex along its
//! outline normal by the formula's width, so the line is as wide as the
//! formula only where the silhouette's normal lies across the view.
//!
//! - A strand modelled as a prism of few sides with smooth normals: its
//!   outermost vertex moves by w along a normal that points straight out
//!   when a vertex faces the side (turn 0), and the silhouette passes
//!   through that vertex; turned by π/N, an edge faces the side and its two
//!   vertices' normals lean π/N off it, so the line is `w · cos(π/N)`
//!   there ([`predicted_prism_px`]): 0.5 w for three sides, 0.71 w for four.
//! - A plate 2 cm thick with baked outline normals, tilted from face-on
//!   towards grazing about its horizontal axis: each rim corner's normal
//!   is the average of three faces, leaning out of each by 1/√3, so the
//!   line above its top rim is `w · (cos τ + sin τ) / √3` at tilt τ, and a
//!   little more where perspective enlarges the corner moved towards the
//!   eye ([`predicted_plate_top_px`]): 0.65 w face-on, 0.82 w at 45°, 0.58 w
//!   at 89° (grazing).

use cel_preview::Focus;
use glam::{Quat, Vec2, Vec3};

use crate::measure::{self, InkFrame};
use crate::shapes::{prism, split_box, Controls};

/// Camera distance from the part's centre.
const DISTANCE: f32 = 3.5;
/// The prism's radius to its vertices: 4 px on a 128² frame at 30°.
pub const PRISM_RADIUS: f32 = 0.0586;

/// One measurement of a line's width.
pub struct Reading {
    /// What was measured, for the page.
    pub name: String,
    /// The line's width, px.
    pub measured_px: f32,
    /// The width the geometry in the module's documentation predicts, px.
    pub predicted_px: f32,
    /// The formula's width, px.
    pub formula_px: f32,
    /// The frame.
    pub frame: InkFrame,
}

fn options(size: u32) -> cel_preview::RenderOptions {
    let mut o = measure::options(size, DISTANCE, 30.0);
    o.camera.focus = Some(Focus {
        centre: Vec3::ZERO,
        radius: 0.8,
    });
    o
}

fn formula_px(frame: &InkFrame) -> f32 {
    measure::profile().outline_width_pixels(
        0.5,
        1.0,
        DISTANCE,
        frame.camera.fov,
        frame.height() as f32,
    )
}

/// The line of a prism of `sides` sides turned by `turn` radians, for a
/// formula width of `formula_px`: `w · cos(turn)` for `turn` in [0, π/N],
/// the outermost vertex's normal `turn` off the screen's horizontal.
pub fn predicted_prism_px(sides: u32, turn: f32, formula_px: f32) -> f32 {
    let step = std::f32::consts::TAU / sides as f32;
    // The vertex nearest the +X side, and how far its normal leans off it.
    let lean = (turn / step).round() * step - turn;
    formula_px * lean.cos()
}

/// A prism strand of `sides` sides, turned by `turn` radians, on a
/// `size`² frame: the line on its right side at mid-height.
pub fn prism_line(sides: u32, turn: f32, size: u32) -> Reading {
    let profile = measure::profile();
    let part = prism(sides, PRISM_RADIUS, 1.0, turn, Controls::ON_SCREEN);
    let model = measure::model(&[part], Vec::new(), &profile);
    let (measured_px, frame) = measure::over_pans(&model, &profile, &options(size), |f, pan| {
        f.ink_along(f.project(Vec3::ZERO) + pan, Vec2::X, 24.0)
    });
    let formula = formula_px(&frame);
    Reading {
        name: format!("{sides}-sided strand, turned {:.0}°", turn.to_degrees()),
        measured_px,
        predicted_px: predicted_prism_px(sides, turn, formula),
        formula_px: formula,
        frame,
    }
}

/// The tilted plate's top line.
pub struct PlateReading {
    /// Tilt from face-on, degrees.
    pub tilt_deg: f32,
    /// The line above its top rim, px.
    pub top_px: f32,
    /// The width the geometry in the module's documentation predicts, px.
    pub predicted_px: f32,
    /// The formula's width, px.
    pub formula_px: f32,
    /// The frame.
    pub frame: InkFrame,
}

/// The line above the top rim of the plate tilted by `tilt_deg`, for a
/// formula width of `formula_px` on a frame `height` px tall with vertical
/// field of view `fov` (radians): the rim's front corner, `0.5 cos τ` up
/// and `0.5 sin τ` away, moves by w along the average of three faces'
/// normals, `(cos τ + sin τ) / √3` of it up and `(cos τ − sin τ) / √3`
/// towards the eye, seen in perspective.
pub fn predicted_plate_top_px(tilt_deg: f32, formula_px: f32, fov: f32, height: f32) -> f32 {
    let (s, c) = tilt_deg.to_radians().sin_cos();
    let (up, depth) = (0.5 * c, DISTANCE + 0.5 * s);
    let half = (fov * 0.5).tan();
    let w = formula_px * 2.0 * depth * half / height;
    let third = 3f32.sqrt();
    let (lift, nearer) = (w * (c + s) / third, w * (c - s) / third);
    ((up + lift) / (depth - nearer) - up / depth) * height / (2.0 * half)
}

/// The plate tilted by `tilt_deg` (its top away from the eye) on a
/// `size`² frame.
pub fn tilted_plate(tilt_deg: f32, size: u32) -> PlateReading {
    let profile = measure::profile();
    let mut plate = split_box(
        Vec3::new(-0.5, -0.5, -0.02),
        Vec3::new(0.5, 0.5, 0.0),
        Controls::ON_SCREEN,
    );
    let turn = Quat::from_rotation_x(-tilt_deg.to_radians());
    for p in &mut plate.positions {
        *p = (turn * Vec3::from(*p)).to_array();
    }
    for n in plate.normals.iter_mut().flatten() {
        *n = (turn * Vec3::from(*n)).to_array();
    }
    plate.outline_normals = Some(cel_lint::fix::outline_normals(&plate, &profile));
    let model = measure::model(&[plate], Vec::new(), &profile);
    let reach = size as f32 / 2.0 - 1.0;
    let (top_px, frame) = measure::over_pans(&model, &profile, &options(size), |f, pan| {
        f.ink_along(f.project(Vec3::ZERO) + pan, Vec2::new(0.0, -1.0), reach)
    });
    let formula = formula_px(&frame);
    PlateReading {
        tilt_deg,
        top_px,
        predicted_px: predicted_plate_top_px(tilt_deg, formula, frame.camera.fov, size as f32),
        formula_px: formula,
        frame,
    }
}
