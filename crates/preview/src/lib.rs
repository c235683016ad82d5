//! CPU preview renderer for cel-shaded models: a tiled, multi-threaded
//! rasterizer (perspective-correct, near-plane clipped, depth-buffered,
//! culled, top-left fill rule, 1/4/16× supersampling) with the toon shader,
//! SSS tint, specular, inverted-hull and post-effect outlines, Motomura inner
//! lines, debug views and findings painted on the model. Every formula comes
//! from `cel_profile`, the same code the lint uses. The output bytes are the
//! same for any thread count.
//!
//! ```
//! use cel_preview::{render, Model, RenderOptions, OutlineMode};
//! let sphere = cel_preview::shapes::uv_sphere(24, 12, 1.0);
//! let profile = cel_profile::Profile::ggxrd();
//! let model = Model::from_geometry(cel_preview::geometry::Geometry::from_primitives(&[sphere], &profile));
//! let options = RenderOptions { width: 48, height: 48, ssaa: 1, outline: OutlineMode::Hull, ..RenderOptions::default() };
//! let image = render(&model, &profile, &options).unwrap();
//! assert_eq!((image.width, image.height), (48, 48));
//! ```

pub mod camera;
pub mod clip;
pub mod debug_views;
mod error;
pub mod finding_pictures;
pub mod findings;
mod frame;
pub mod geometry;
pub mod hull;
mod image_out;
pub mod inner_lines;
pub mod legends;
pub mod line_fields;
pub mod materials;
mod memory;
mod options;
pub mod post_outline;
pub mod probe;
pub mod raster;
mod render_model;
mod resolve;
mod shading;
pub mod shapes;
mod shared_taps;
mod surface;
mod texture_cache;
pub mod toon;
mod uniform_lit;

pub use camera::{Camera, CameraOptions, Focus, View};
pub use debug_views::DebugView;
pub use error::PreviewError;
pub use frame::{
    bounding_sphere, frame_camera, render, render_observed, render_sheet, render_sheet_observed,
    render_views_observed, RowsDone,
};
pub use image_out::Image;
pub use inner_lines::LineFilter;
pub use options::{OutlineMode, RenderOptions, MAX_SAMPLES, MAX_SIZE};
pub use render_model::Model;
pub use toon::Lighting;
