//! The B z-offset sweep (CONVENTIONS §4): a ball 8 mm across with a wall
//! 1 mm behind it, the wall covering the left half of the frame, as a nose
//! over a cheek or a strand over the forehead. B pushes the ball's hull
//! away from the eye by `B · z_max` (1 cm); where the pushed hull falls
//! behind the wall the overlap line over the wall goes, while the
//! silhouette against the empty right half stays at any B.
//!
//! What the hull shows outside the ball is the far half of the hull sphere
//! (radius R + w; front faces are culled), which lies `√((R + w)² − r²)`
//! behind the ball's centre at a distance r from its axis; it stays in
//! front of the wall, `R + gap` behind the centre, while that depth plus
//! `B · z_max` is smaller. So the line thins from its inner edge once
//! `B · z_max > R + gap − √(2Rw + w²)` and is gone at `B · z_max = R + gap`
//! ([`predicted_overlap_px`], which also takes the perspective into
//! account: without it the prediction is 0.2 mm of depth off, half a pixel).

use cel_preview::materials::ShadingMaterial;
use cel_preview::shapes::uv_sphere;
use cel_preview::Focus;
use cel_profile::Profile;
use glam::{Vec2, Vec3};

use crate::measure::{self, InkFrame};
use crate::shapes::{split_box, Controls};

/// The ball's radius, metres.
pub const RADIUS: f32 = 0.004;
/// The gap between the ball's back and the wall, metres.
pub const GAP: f32 = 0.001;
/// Camera distance from the ball's centre, metres.
const DISTANCE: f32 = 0.1;
/// Field of view that shows the ball 0.31 of the frame tall.
fn fov_deg() -> f32 {
    (2.0 * (1.6 * RADIUS / DISTANCE).atan()).to_degrees()
}

/// One frame of the sweep.
pub struct Reading {
    /// B of the ball.
    pub b: f32,
    /// The line over the wall, px (mean of three rays, 160° to 200°).
    pub overlap_px: f32,
    /// The line against the empty background, px (mean of three rays, −20° to 20°).
    pub silhouette_px: f32,
    /// The overlap line's width the geometry above predicts, px.
    pub predicted_overlap_px: f32,
    /// The formula's width, px.
    pub formula_px: f32,
    /// The frame.
    pub frame: InkFrame,
}

/// The ball with B = `b` and the wall (A = 0: it draws no line of its own).
fn scene(b: f32, profile: &Profile) -> cel_preview::Model {
    let mut ball = uv_sphere(96, 48, RADIUS);
    let c = Controls {
        z_offset: b,
        ..Controls::ON_SCREEN
    };
    ball.colors[0].values.iter_mut().for_each(|v| *v = c.rgba());
    let front = -(RADIUS + GAP);
    let mut wall = split_box(
        Vec3::new(-3.0 * RADIUS, -3.0 * RADIUS, front - 0.5 * RADIUS),
        Vec3::new(0.0, 3.0 * RADIUS, front),
        Controls::NONE,
    );
    wall.material = Some(0);
    let grey = ShadingMaterial {
        base_factor: [0.55, 0.55, 0.55, 1.0],
        ..ShadingMaterial::default()
    };
    measure::model(&[ball, wall], vec![grey], profile)
}

/// The overlap line's width in pixels at B = `b`, from the geometry in the
/// module's documentation seen in perspective from the camera's distance,
/// for a hull `w` world units wide at the ball's depth (G = 1: wider in
/// the world in proportion to depth) and `unit` world units per pixel
/// there. Screen radii are in world units at the ball's depth.
pub fn predicted_overlap_px(profile: &Profile, b: f32, w: f32, unit: f32) -> f32 {
    let room = RADIUS + GAP - profile.outline_z_offset(b);
    if room <= 0.0 {
        return 0.0;
    }
    // The silhouettes of a ball of radius r: its tangent cone from the eye.
    let silhouette = |r: f32| r * DISTANCE / (DISTANCE * DISTANCE - r * r).sqrt();
    // Where the hull's far side lies `room` behind the centre, seen from the eye.
    let far = RADIUS + w * (1.0 + room / DISTANCE);
    let across = (far * far - room * room).max(0.0).sqrt();
    let hidden_inside = across * DISTANCE / (DISTANCE + room);
    let visible = silhouette(RADIUS + w) - hidden_inside.max(silhouette(RADIUS));
    visible.max(0.0) / unit
}

/// The sweep's frame at B = `b`, `size` pixels square.
pub fn measure(b: f32, size: u32) -> Reading {
    let profile = measure::profile();
    let model = scene(b, &profile);
    let mut options = measure::options(size, DISTANCE, fov_deg());
    options.camera.focus = Some(Focus {
        centre: Vec3::ZERO,
        radius: 2.0 * RADIUS,
    });
    let frame = InkFrame::render(&model, None, &profile, &options);
    let centre = frame.project(Vec3::ZERO);
    let reach = frame.project(Vec3::X * RADIUS).x - centre.x + 16.0;
    let rays = |degrees: [f32; 3]| {
        degrees
            .iter()
            .map(|d| {
                let a = d.to_radians();
                frame.ink_along(centre, Vec2::new(a.cos(), -a.sin()), reach)
            })
            .sum::<f32>()
            / 3.0
    };
    let unit = frame.world_per_pixel(DISTANCE);
    let formula_px =
        profile.outline_width_pixels(0.5, 1.0, DISTANCE, frame.camera.fov, frame.height() as f32);
    Reading {
        b,
        overlap_px: rays([160.0, 180.0, 200.0]),
        silhouette_px: rays([-20.0, 0.0, 20.0]),
        predicted_overlap_px: predicted_overlap_px(&profile, b, formula_px * unit, unit),
        formula_px,
        frame,
    }
}
