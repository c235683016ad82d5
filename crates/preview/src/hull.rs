//! The inverted-hull outline of CONVENTIONS.md §4: every vertex moves along
//! its outline normal (`_OUTLINE_NORMAL`, else the shading normal) by
//! `Profile::outline_width_world(A, G, view depth, fov)`, then away from the
//! eye along its view ray by `Profile::outline_z_offset(B)` (along the ray,
//! so the depth push does not change the line's screen width). The hull is
//! drawn with front faces culled after the model, so only its rim shows.

use cel_profile::{Profile, VertexColor};
use glam::{Vec3, Vec4};
use rayon::prelude::*;

use crate::camera::Camera;
use crate::geometry::Geometry;

/// The world-space position of a hull vertex with `COLOR_0` `rgba`.
pub fn hull_position(
    profile: &Profile,
    camera: &Camera,
    position: Vec3,
    outline_normal: Vec3,
    rgba: [f32; 4],
) -> Vec3 {
    let controls = VertexColor::from_rgba(rgba, &profile.vertex_color);
    let depth = camera.view_depth(position).max(camera.near);
    let width = profile.outline_width_world(
        controls.outline_thickness,
        controls.outline_distance,
        depth,
        camera.fov,
    );
    let expanded = position + outline_normal * width;
    let ray = (expanded - camera.eye).normalize_or_zero();
    expanded + ray * profile.outline_z_offset(controls.outline_z_offset)
}

/// Clip-space positions of every hull vertex of `geometry`.
pub fn hull_clip_positions(profile: &Profile, camera: &Camera, geometry: &Geometry) -> Vec<Vec4> {
    geometry
        .positions
        .par_iter()
        .zip(geometry.outline_normals.par_iter())
        .zip(geometry.controls.par_iter())
        .map(|((p, n), c)| {
            let world = hull_position(profile, camera, *p, *n, *c);
            camera.view_projection * world.extend(1.0)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::CameraOptions;

    #[test]
    fn hull_moves_by_the_profile_width_and_b_pushes_it_back() {
        let p = Profile::ggxrd();
        let options = CameraOptions {
            distance: Some(3.0),
            ..CameraOptions::default()
        };
        let cam = Camera::frame(Vec3::ZERO, 1.0, &options, 1.0);
        let pos = Vec3::new(1.0, 0.0, 0.0);
        let moved = hull_position(&p, &cam, pos, Vec3::X, [1.0, 0.0, 0.0, 1.0]);
        let w = p.outline_width_world(1.0, 0.0, 3.0, cam.fov);
        assert!((moved - pos - Vec3::X * w).length() < 1e-6);
        let pushed = hull_position(&p, &cam, pos, Vec3::X, [1.0, 0.0, 1.0, 1.0]);
        let extra = (pushed - cam.eye).length() - (moved - cam.eye).length();
        assert!((extra - p.outline_z_offset(1.0)).abs() < 1e-5);
        // A = 0: no outline.
        assert_eq!(
            hull_position(&p, &cam, pos, Vec3::X, [1.0, 0.0, 0.0, 0.0]),
            pos
        );
    }
}
