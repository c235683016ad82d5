//! What a frame depends on besides the model and the profile: size,
//! supersampling, outline method, line filter, camera, light, background,
//! debug view, and the checks that keep each within what the renderer can do.

use crate::camera::CameraOptions;
use crate::debug_views::DebugView;
use crate::inner_lines::LineFilter;
use crate::materials::DEFAULT_OUTLINE;
use crate::post_outline::PostOutline;
use crate::toon::Lighting;
use crate::PreviewError;

/// Which outline to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OutlineMode {
    /// The inverted hull driven by `COLOR_0` (CONVENTIONS.md §4).
    #[default]
    Hull,
    /// Edge detection on depth and normals.
    Post,
    /// No outline.
    None,
}

/// Everything a frame depends on besides the model and profile.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// Output width, pixels.
    pub width: u32,
    /// Output height, pixels.
    pub height: u32,
    /// Samples per pixel: 1, 4 or 16.
    pub ssaa: u32,
    /// Outline method.
    pub outline: OutlineMode,
    /// Post-effect thresholds (for [`OutlineMode::Post`]).
    pub post: PostOutline,
    /// Filter for the line mask.
    pub line_filter: LineFilter,
    /// Ink colour of inner lines, linear RGB.
    pub line_colour: [f32; 3],
    /// Camera placement.
    pub camera: CameraOptions,
    /// Light and ambient.
    pub lighting: Lighting,
    /// Background, linear RGBA.
    pub background: [f32; 4],
    /// A debug view instead of the shaded colour.
    pub debug: Option<DebugView>,
    /// Moves the whole picture by a fraction of a pixel (right, down), each
    /// within [−1, 1]: frames shifted by the offsets of a finer sample grid
    /// and averaged are supersampled beyond the ordered grid's 16 samples,
    /// and frames shifted a little at a time show sub-pixel motion.
    pub pixel_shift: [f32; 2],
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 1024,
            height: 1024,
            ssaa: 4,
            outline: OutlineMode::Hull,
            post: PostOutline::default(),
            line_filter: LineFilter::Bilinear,
            line_colour: [DEFAULT_OUTLINE[0], DEFAULT_OUTLINE[1], DEFAULT_OUTLINE[2]],
            camera: CameraOptions::default(),
            lighting: Lighting::default(),
            background: [0.6, 0.6, 0.62, 1.0],
            debug: None,
            pixel_shift: [0.0, 0.0],
        }
    }
}

/// Largest side accepted, pixels.
pub const MAX_SIZE: u32 = 8192;
/// Most samples per frame (8192² at 4×: 2 GiB of depth and ids).
pub const MAX_SAMPLES: u64 = 8192 * 8192 * 4;

impl RenderOptions {
    /// Checks every field once; errors name the field.
    pub fn validate(&self) -> Result<(), PreviewError> {
        let bad = |field, reason: String| Err(PreviewError::Option { field, reason });
        if self.width == 0 || self.height == 0 || self.width > MAX_SIZE || self.height > MAX_SIZE {
            return bad(
                "width/height",
                format!("{}×{} is outside 1..={MAX_SIZE}", self.width, self.height),
            );
        }
        if ![1, 4, 16].contains(&self.ssaa) {
            return bad("ssaa", format!("{} is not 1, 4 or 16", self.ssaa));
        }
        let samples = self.width as u64 * self.height as u64 * self.ssaa as u64;
        if samples > MAX_SAMPLES {
            return bad(
                "width/height",
                format!(
                    "{}×{} at {} samples per pixel is {samples} samples, over the {MAX_SAMPLES} limit; lower --size or --ssaa",
                    self.width, self.height, self.ssaa
                ),
            );
        }
        let c = &self.camera;
        if !(c.fov_deg > 0.5 && c.fov_deg < 170.0) {
            return bad(
                "camera.fov_deg",
                format!("{} is outside (0.5, 170)", c.fov_deg),
            );
        }
        if !c.yaw_deg.is_finite() || !c.pitch_deg.is_finite() {
            return bad("camera.yaw_deg/pitch_deg", "must be finite".into());
        }
        if let Some(d) = c.distance {
            if !(d.is_finite() && d > 0.0) {
                return bad("camera.distance", format!("{d} must be a positive number"));
            }
        }
        if let Some(focus) = c.focus {
            if !(focus.centre.is_finite() && focus.radius.is_finite() && focus.radius > 0.0) {
                return bad(
                    "camera.focus",
                    format!("{focus:?} needs a finite centre and a positive radius"),
                );
            }
        }
        let l = &self.lighting;
        if !l.direction.is_finite() || l.direction.length() < 1e-6 {
            return bad(
                "lighting.direction",
                "must be a non-zero finite vector".into(),
            );
        }
        let finite = |v: &[f32]| v.iter().all(|c| c.is_finite());
        if !finite(&l.colour)
            || !finite(&l.ambient)
            || !finite(&self.background)
            || !finite(&self.line_colour)
        {
            return bad(
                "lighting/background/line_colour",
                "colours must be finite".into(),
            );
        }
        if !self.pixel_shift.iter().all(|s| s.abs() <= 1.0) {
            return bad(
                "pixel_shift",
                format!("{:?} is outside [-1, 1]", self.pixel_shift),
            );
        }
        if !(self.post.width_px > 0.0 && self.post.width_px <= 64.0) {
            return bad(
                "post.width_px",
                format!("{} is outside (0, 64]", self.post.width_px),
            );
        }
        Ok(())
    }

    /// Samples per pixel side.
    pub fn samples_per_side(&self) -> u32 {
        match self.ssaa {
            16 => 4,
            4 => 2,
            _ => 1,
        }
    }
}
