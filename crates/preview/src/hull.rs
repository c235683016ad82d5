//! The inverted-hull outline of CONVENTIONS.md §4: every vertex moves along
//! its outline normal (`_OUTLINE_NORMAL`, else the shading normal) by
//! `Profile::outline_width_world_on_viewport(A, G, view depth, fov, height)`
//! (the formula's width with the profile's optional pixel clamp), then away
//! from the eye along its view ray by `Profile::outline_z_offset(B)` (along
//! the ray, so the depth push does not change the line's screen width). The
//! hull is drawn with front faces culled after the model, so only its rim
//! shows.
//!
//! The formula's width is a width on screen, in pixels at the vertex's view
//! depth (`world_to_pixels`), which is what a step across the view axis
//! shows. Off the axis a step across the view ray projects longer, by up to
//! 1/cos θ along the radius of the frame (θ the ray's angle to the axis,
//! 45° at the edge of a square 90° frame: 41 % wider). The step is shortened
//! by that projection ([`off_axis_factor`]), so the rim is the formula's
//! width anywhere in the frame, as the lint's pixel checks assume.

use cel_profile::{Profile, VertexColor};
use glam::{Vec2, Vec3, Vec4};
use rayon::prelude::*;

use crate::camera::Camera;
use crate::geometry::Geometry;

/// The factor, in [cos θ, 1], that makes a world step along `normal` at
/// `position` show on screen as long as the same step across the view
/// axis at the same view depth would: `|n⊥| / (d·|J n|)`, with `n⊥` the
/// part of the normal across the view ray, `J` the projection's Jacobian
/// and `d` the view depth. 1 on the view axis; where the normal lies along
/// the ray the step does not move the vertex on screen and the factor is 1.
pub fn off_axis_factor(camera: &Camera, position: Vec3, normal: Vec3) -> f32 {
    let p = camera.view.transform_point3(position);
    let n = camera.view.transform_vector3(normal);
    let depth = -p.z;
    let distance = p.length();
    if depth <= 0.0 || distance == 0.0 {
        return 1.0;
    }
    // Screen position as tangents of the view angle: (x, y) / depth.
    let (u, v) = (p.x / depth, p.y / depth);
    // d·J·n: how far the step moves the vertex on screen, times the depth.
    let on_screen = Vec2::new(n.x + u * n.z, n.y + v * n.z).length();
    let ray = p / distance;
    let across = (n - ray * n.dot(ray)).length();
    if across <= 1e-5 * n.length() || on_screen == 0.0 {
        return 1.0;
    }
    let cos_theta = depth / distance;
    (across / on_screen).clamp(cos_theta, 1.0)
}

/// The world-space position of a hull vertex with `COLOR_0` `rgba`, in a
/// frame `height` pixels tall (for the profile's pixel clamp).
pub fn hull_position(
    profile: &Profile,
    camera: &Camera,
    height: f32,
    position: Vec3,
    outline_normal: Vec3,
    rgba: [f32; 4],
) -> Vec3 {
    let controls = VertexColor::from_rgba(rgba, &profile.vertex_color);
    let depth = camera.view_depth(position).max(camera.near);
    let width = profile.outline_width_world_on_viewport(
        controls.outline_thickness,
        controls.outline_distance,
        depth,
        camera.fov,
        height,
    );
    let step = width * off_axis_factor(camera, position, outline_normal);
    let expanded = position + outline_normal * step;
    let ray = (expanded - camera.eye).normalize_or_zero();
    expanded + ray * profile.outline_z_offset(controls.outline_z_offset)
}

/// Clip-space positions of every hull vertex of `geometry` in a frame
/// `height` pixels tall.
pub fn hull_clip_positions(
    profile: &Profile,
    camera: &Camera,
    height: f32,
    geometry: &Geometry,
) -> Vec<Vec4> {
    geometry
        .positions
        .par_iter()
        .zip(geometry.outline_normals.par_iter())
        .zip(geometry.controls.par_iter())
        .map(|((p, n), c)| {
            let world = hull_position(profile, camera, height, *p, *n, *c);
            camera.view_projection * world.extend(1.0)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::CameraOptions;

    fn camera(fov_deg: f32) -> Camera {
        let options = CameraOptions {
            distance: Some(3.0),
            fov_deg,
            ..CameraOptions::default()
        };
        Camera::frame(Vec3::ZERO, 1.0, &options, 1.0)
    }

    #[test]
    fn hull_moves_by_the_profile_width_and_b_pushes_it_back() {
        let p = Profile::ggxrd();
        let cam = camera(30.0);
        // On the view axis, across it: the formula's width exactly.
        let pos = Vec3::new(0.0, 0.0, 0.0);
        let moved = hull_position(&p, &cam, 1080.0, pos, Vec3::X, [1.0, 0.0, 0.0, 1.0]);
        let w = p.outline_width_world(1.0, 0.0, 3.0, cam.fov);
        assert!((moved - pos - Vec3::X * w).length() < 1e-6);
        let pushed = hull_position(&p, &cam, 1080.0, pos, Vec3::X, [1.0, 0.0, 1.0, 1.0]);
        let extra = (pushed - cam.eye).length() - (moved - cam.eye).length();
        assert!((extra - p.outline_z_offset(1.0)).abs() < 1e-5);
        // A = 0: no outline.
        let none = hull_position(&p, &cam, 1080.0, pos, Vec3::X, [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(none, pos);
        // The pixel clamp: a floor of 20 px at 1080 rows widens the step to 20 px.
        let mut floored = p.clone();
        floored.outline.min_px = Some(20.0);
        let moved = hull_position(&floored, &cam, 1080.0, pos, Vec3::X, [1.0, 0.0, 0.0, 1.0]);
        let px = cel_profile::formulas::world_to_pixels(moved.x, 3.0, cam.fov, 1080.0);
        assert!((px - 20.0).abs() < 1e-3, "{px}");
    }

    /// Pixels (in tangent units times the depth) that a small world step
    /// of `step` along `normal` at `position` moves on screen.
    fn screen_step(cam: &Camera, position: Vec3, normal: Vec3, step: f32) -> f32 {
        let project = |w: Vec3| {
            let c = cam.view_projection * w.extend(1.0);
            glam::Vec2::new(c.x / c.w, c.y / c.w)
        };
        (project(position + normal * step) - project(position)).length()
    }

    #[test]
    fn off_axis_a_step_across_the_ray_shows_as_long_as_on_the_axis() {
        for fov in [30.0f32, 60.0, 90.0] {
            let cam = camera(fov);
            let reach = 0.95 * 3.0 * (fov.to_radians() * 0.5).tan();
            let on_axis = screen_step(&cam, Vec3::ZERO, Vec3::X, 1e-3);
            for (x, y) in [(reach, 0.0), (reach, reach), (0.0, -reach)] {
                let position = Vec3::new(x, y, 0.0);
                let ray = (position - cam.eye).normalize();
                // Radial and tangential directions across the ray.
                let radial =
                    (Vec3::new(x, y, 0.0) - ray * ray.dot(Vec3::new(x, y, 0.0))).normalize();
                let tangential = ray.cross(radial);
                for normal in [radial, tangential, (radial + tangential).normalize()] {
                    let f = off_axis_factor(&cam, position, normal);
                    let shown = screen_step(&cam, position, normal, 1e-3 * f);
                    assert!(
                        (shown / on_axis - 1.0).abs() < 2e-3,
                        "fov {fov} at ({x}, {y}) along {normal}: {} of the axis step",
                        shown / on_axis
                    );
                }
                // Without the factor the radial step is 1/cos θ longer.
                let cos = ray.dot(-Vec3::Z);
                let plain = screen_step(&cam, position, radial, 1e-3);
                assert!((plain / on_axis * cos - 1.0).abs() < 2e-3);
            }
            // Along the ray the step does not move on screen; the factor stays 1.
            let position = Vec3::new(reach, 0.0, 0.0);
            let ray = (position - cam.eye).normalize();
            assert_eq!(off_axis_factor(&cam, position, ray), 1.0);
        }
    }
}
