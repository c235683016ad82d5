//! Which points a camera sees: the model rasterized once at one sample per
//! pixel, without outline or shading, into a buffer of view depths; a
//! world point is seen when no surface lies in front of it at its pixel (or
//! at a neighbouring one, so points on a silhouette count). The finding
//! pictures use it to pick the view that shows a finding best.

use cel_profile::Profile;
use glam::{Vec2, Vec3};

use crate::camera::Camera;
use crate::frame::Frame;
use crate::options::{OutlineMode, RenderOptions};
use crate::raster::rasterize;
use crate::render_model::Model;
use crate::PreviewError;

/// The view depth of every pixel of one camera's frame.
#[derive(Debug, Clone)]
pub struct DepthProbe {
    /// The camera.
    pub camera: Camera,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major view depth of the nearest surface (infinite where none).
    depth: Vec<f32>,
}

impl DepthProbe {
    /// Rasterizes `model` as `options` frame it (size and camera; one
    /// sample per pixel, no outline).
    pub fn new(
        model: &Model,
        profile: &Profile,
        options: &RenderOptions,
    ) -> Result<DepthProbe, PreviewError> {
        let options = RenderOptions {
            ssaa: 1,
            outline: OutlineMode::None,
            debug: None,
            ..options.clone()
        };
        let frame = Frame::new(model, profile, &options)?;
        let visibility = rasterize(frame.grid, &frame.triangles, frame.late);
        let projection = frame.camera.projection;
        // NDC z = −a − b / z_view for an OpenGL perspective, so the view
        // depth −z_view is b / (z + a).
        let (a, b) = (projection.z_axis.z, projection.w_axis.z);
        let depth = visibility
            .depth
            .iter()
            .map(|&z| {
                if z.is_finite() {
                    b / (z + a)
                } else {
                    f32::INFINITY
                }
            })
            .collect();
        Ok(DepthProbe {
            camera: frame.camera,
            width: options.width,
            height: options.height,
            depth,
        })
    }

    /// Where `world` lands in the frame, in pixels (x right, y down), and
    /// its view depth; `None` behind the eye.
    pub fn project(&self, world: Vec3) -> Option<(Vec2, f32)> {
        let clip = self.camera.view_projection * world.extend(1.0);
        if clip.w <= self.camera.near * 0.5 {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        let pixel = Vec2::new(
            (ndc.x + 1.0) * 0.5 * self.width as f32,
            (1.0 - ndc.y) * 0.5 * self.height as f32,
        );
        Some((pixel, clip.w))
    }

    /// True when `world` is inside the frame and no surface lies more than
    /// `tolerance` (world units) in front of it at its pixel or one of the
    /// eight around it.
    pub fn sees(&self, world: Vec3, tolerance: f32) -> bool {
        let Some((pixel, depth)) = self.project(world) else {
            return false;
        };
        let (w, h) = (self.width as i64, self.height as i64);
        let (x, y) = (pixel.x.floor() as i64, pixel.y.floor() as i64);
        if x < 0 || y < 0 || x >= w || y >= h {
            return false;
        }
        let mut farthest = f32::NEG_INFINITY;
        for ny in (y - 1).max(0)..=(y + 1).min(h - 1) {
            for nx in (x - 1).max(0)..=(x + 1).min(w - 1) {
                farthest = farthest.max(self.depth[(ny * w + nx) as usize]);
            }
        }
        farthest >= depth - tolerance
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{CameraOptions, View};
    use crate::geometry::Geometry;

    fn quad(z: f32, size: f32) -> cel_scene::Primitive {
        let mut p = cel_scene::Primitive::from_positions(vec![
            [-size, -size, z],
            [size, -size, z],
            [size, size, z],
            [-size, size, z],
        ]);
        p.indices = Some(vec![0, 1, 2, 0, 2, 3]);
        p.normals = Some(vec![[0.0, 0.0, 1.0]; 4]);
        p
    }

    #[test]
    fn a_point_behind_a_wall_is_hidden_from_the_front_and_seen_from_the_back() {
        let profile = Profile::ggxrd();
        // A small square at z = 0 behind a big one at z = 0.5, and a point on each.
        let mut back = quad(0.5, 1.0);
        back.normals = Some(vec![[0.0, 0.0, 1.0]; 4]);
        let model =
            Model::from_geometry(Geometry::from_primitives(&[quad(0.0, 0.3), back], &profile));
        let options = |view| RenderOptions {
            width: 64,
            height: 64,
            camera: CameraOptions {
                view,
                ..CameraOptions::default()
            },
            ..RenderOptions::default()
        };
        let front = DepthProbe::new(&model, &profile, &options(View::Front)).unwrap();
        assert!(front.sees(Vec3::new(0.9, 0.9, 0.5), 0.01));
        assert!(!front.sees(Vec3::new(0.1, 0.1, 0.0), 0.01));
        // From the back both squares are back faces: nothing is in front.
        let behind = DepthProbe::new(&model, &profile, &options(View::Back)).unwrap();
        assert!(behind.sees(Vec3::new(0.1, 0.1, 0.0), 0.01));
        let (pixel, depth) = front.project(Vec3::new(0.0, 0.0, 0.5)).unwrap();
        assert!((pixel - Vec2::splat(32.0)).length() < 0.6, "{pixel}");
        assert!(depth > 0.0);
    }
}
