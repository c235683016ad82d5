//! Camera framing: an orbit camera around the centre of the model's bounds.
//! The eye sits on the view direction (front = +Z looking down −Z, side =
//! +X, back = −Z, three-quarter = 45° between front and side, then `yaw`
//! about +Y and `pitch` up), at a distance that fits the bounding sphere
//! (centre of the box, radius the farthest vertex) into the narrower field of
//! view with a small margin for the outline, unless `distance` is given; a
//! `focus` sphere (a close-up) is framed the same way instead of the bounds.
//! Projection is OpenGL's right-handed perspective (NDC z in [−1, 1]).

use glam::{Mat4, Vec3};

/// A named starting direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum View {
    /// Eye on +Z, looking down −Z (glTF's front).
    #[default]
    Front,
    /// Eye on +X.
    Side,
    /// Eye on −Z.
    Back,
    /// Halfway between front and side.
    ThreeQuarter,
}

impl View {
    /// The view's yaw about +Y in degrees.
    pub fn yaw_deg(self) -> f32 {
        match self {
            View::Front => 0.0,
            View::ThreeQuarter => 45.0,
            View::Side => 90.0,
            View::Back => 180.0,
        }
    }
}

/// How the camera is placed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraOptions {
    /// Starting direction.
    pub view: View,
    /// Extra yaw about +Y, degrees.
    pub yaw_deg: f32,
    /// Elevation, degrees (positive looks down on the model), within ±89.
    pub pitch_deg: f32,
    /// Vertical field of view, degrees, in (0, 180).
    pub fov_deg: f32,
    /// Eye distance from the centre of the bounds; `None` frames the model.
    pub distance: Option<f32>,
    /// A sphere to frame instead of the model's bounds (a close-up).
    pub focus: Option<Focus>,
}

/// A sphere the camera frames instead of the model's bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Focus {
    /// Centre, world space.
    pub centre: Vec3,
    /// Radius, world units.
    pub radius: f32,
}

impl Default for CameraOptions {
    fn default() -> Self {
        CameraOptions {
            view: View::Front,
            yaw_deg: 0.0,
            pitch_deg: 0.0,
            fov_deg: 30.0,
            distance: None,
            focus: None,
        }
    }
}

/// Margin on the framing distance so the hull outline stays inside the frame.
const FRAME_MARGIN: f32 = 1.08;

/// A placed camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// World to view.
    pub view: Mat4,
    /// View to clip.
    pub projection: Mat4,
    /// World to clip.
    pub view_projection: Mat4,
    /// Eye position, world space.
    pub eye: Vec3,
    /// Vertical field of view, radians.
    pub fov: f32,
    /// Near plane distance.
    pub near: f32,
}

impl Camera {
    /// Frames a bounding sphere (`centre`, `radius`) for a viewport of `aspect` = width / height.
    pub fn frame(centre: Vec3, radius: f32, options: &CameraOptions, aspect: f32) -> Camera {
        let fov = options.fov_deg.to_radians();
        let radius = radius.max(1e-6);
        let half_v = (fov * 0.5).tan();
        let half = half_v.min(half_v * aspect).atan();
        let distance = options
            .distance
            .unwrap_or(FRAME_MARGIN * radius / half.sin());
        let yaw = (options.view.yaw_deg() + options.yaw_deg).to_radians();
        let pitch = options.pitch_deg.clamp(-89.0, 89.0).to_radians();
        let direction = Vec3::new(
            yaw.sin() * pitch.cos(),
            pitch.sin(),
            yaw.cos() * pitch.cos(),
        );
        let eye = centre + direction * distance;
        let view = Mat4::look_at_rh(eye, centre, Vec3::Y);
        let near = (distance - 2.0 * radius).max(distance * 1e-3);
        let far = distance + 4.0 * radius + 1.0;
        let projection = Mat4::perspective_rh_gl(fov, aspect, near, far);
        Camera {
            view,
            projection,
            view_projection: projection * view,
            eye,
            fov,
            near,
        }
    }

    /// The same camera with the picture moved by `pixels` (right, down) on
    /// a `width`×`height` viewport: a translation after the projection, so
    /// depth and every view-space quantity stay as they were.
    pub fn shifted(mut self, pixels: [f32; 2], width: u32, height: u32) -> Camera {
        if pixels == [0.0, 0.0] {
            return self;
        }
        let ndc = Vec3::new(
            2.0 * pixels[0] / width as f32,
            -2.0 * pixels[1] / height as f32,
            0.0,
        );
        self.projection = Mat4::from_translation(ndc) * self.projection;
        self.view_projection = self.projection * self.view;
        self
    }

    /// Depth of a world point along the view axis (positive in front of the eye).
    pub fn view_depth(&self, world: Vec3) -> f32 {
        -self.view.transform_point3(world).z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn framing_fits_the_sphere_and_views_turn() {
        let c = Camera::frame(Vec3::ZERO, 1.0, &CameraOptions::default(), 1.0);
        assert!(
            (c.eye - Vec3::new(0.0, 0.0, FRAME_MARGIN / 15f32.to_radians().sin())).length() < 1e-4
        );
        let side = CameraOptions {
            view: View::Side,
            distance: Some(5.0),
            ..CameraOptions::default()
        };
        let c = Camera::frame(Vec3::ZERO, 1.0, &side, 1.0);
        assert!((c.eye - Vec3::new(5.0, 0.0, 0.0)).length() < 1e-4);
        assert!((c.view_depth(Vec3::ZERO) - 5.0).abs() < 1e-4);
    }

    #[test]
    fn a_shift_moves_the_picture_by_that_many_pixels_and_keeps_depth() {
        let c = Camera::frame(Vec3::ZERO, 1.0, &CameraOptions::default(), 2.0);
        let s = c.shifted([0.25, -0.5], 200, 100);
        let to_pixels = |camera: &Camera, p: Vec3| {
            let clip = camera.view_projection * p.extend(1.0);
            let ndc = clip.truncate() / clip.w;
            ((ndc.x + 1.0) * 100.0, (1.0 - ndc.y) * 50.0, ndc.z)
        };
        for p in [Vec3::ZERO, Vec3::new(0.3, -0.2, 0.4)] {
            let (a, b) = (to_pixels(&c, p), to_pixels(&s, p));
            assert!((b.0 - a.0 - 0.25).abs() < 1e-3, "{a:?} {b:?}");
            assert!((b.1 - a.1 + 0.5).abs() < 1e-3, "{a:?} {b:?}");
            assert!((b.2 - a.2).abs() < 1e-6);
        }
        assert_eq!(c.shifted([0.0, 0.0], 200, 100), c);
    }
}
