//! One frame in pass order:
//!
//! 1. frame the camera on the model's bounds;
//! 2. transform the model's vertices, and for the inverted-hull outline the
//!    hull's ([`crate::hull`]), to clip space;
//! 3. clip, cull and set up every model triangle, then every hull triangle
//!    (front faces culled), in parallel ([`crate::raster`]);
//! 4. rasterize the visibility buffer and resolve each pixel: shade every
//!    covered sample ([`crate::shading`]) and take the box-filtered mean in
//!    linear light, encoded to sRGB ([`crate::resolve`]);
//! 5. for the post outline, find the depth and normal edges of the whole
//!    rasterized frame ([`crate::post_outline`]) before resolving.
//!
//! Supersampling uses an ordered grid: 1, 2×2 or 4×4 samples per pixel.
//! Without the post outline each band of rows is rasterized and resolved at
//! once while its buffers are in cache; the post outline needs every
//! sample's neighbours first, so it rasterizes the whole frame, then
//! resolves. Both give the same bytes (tested).

use cel_profile::Profile;
use cel_scene::Facing;
use glam::{Vec3, Vec4};
use rayon::prelude::*;

use crate::camera::Camera;
use crate::debug_views::DebugView;
use crate::hull::hull_clip_positions;
use crate::image_out::Image;
use crate::options::{OutlineMode, RenderOptions};
use crate::post_outline::detect_edges;
use crate::raster::{rasterize, setup_triangle, ClipWeights, Cull, Grid, ScreenTriangle};
use crate::render_model::Model;
use crate::resolve::{render_in_bands, resolve};
use crate::shading::Shading;
use crate::PreviewError;

/// The bounding sphere the camera frames: box centre, farthest vertex.
pub fn bounding_sphere(model: &Model) -> Option<(Vec3, f32)> {
    let (lo, hi) = model.geometry.bounds()?;
    let centre = (lo + hi) * 0.5;
    let radius = model
        .geometry
        .positions
        .iter()
        .map(|p| p.distance_squared(centre))
        .fold(0.0f32, f32::max)
        .sqrt();
    Some((centre, radius))
}

/// The camera a frame of `model` uses: framing the model's bounding sphere,
/// or the options' focus sphere. The named views turn with the model's
/// facing, so `front` looks at a VRM 0.x character's face (−Z) as at a
/// glTF one's (+Z); the projection is moved by the options' `pixel_shift`.
pub fn frame_camera(model: &Model, options: &RenderOptions) -> Option<Camera> {
    let (centre, radius) = match options.camera.focus {
        Some(_) if model.geometry.positions.is_empty() => return None,
        Some(focus) => (focus.centre, focus.radius),
        None => bounding_sphere(model)?,
    };
    let mut camera = options.camera;
    if model.facing == Facing::MinusZ {
        camera.yaw_deg += 180.0;
    }
    let camera = Camera::frame(
        centre,
        radius,
        &camera,
        options.width as f32 / options.height as f32,
    );
    Some(camera.shifted(options.pixel_shift, options.width, options.height))
}

/// A frame with its camera placed and its triangles set up on the sample
/// grid: model triangles first, then the hull's.
pub(crate) struct Frame<'a> {
    pub(crate) model: &'a Model,
    pub(crate) profile: &'a Profile,
    pub(crate) options: &'a RenderOptions,
    pub(crate) camera: Camera,
    /// The sample grid (the output size times the samples per side).
    pub(crate) grid: Grid,
    pub(crate) triangles: Vec<ScreenTriangle>,
    /// The source weights of the clipped pieces among `triangles`.
    pub(crate) clipped: ClipWeights,
    /// Index of the first hull triangle in `triangles`.
    pub(crate) late: usize,
    /// How many triangles the model has; a `source` from here on is a hull triangle.
    model_triangles: u32,
}

/// Renders one frame of `model`.
///
/// ```
/// use cel_preview::{render, Model, RenderOptions, geometry::Geometry};
/// let mut square = cel_scene::Primitive::from_positions(vec![
///     [-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]]);
/// square.indices = Some(vec![0, 1, 2, 0, 2, 3]);
/// square.normals = Some(vec![[0.0, 0.0, 1.0]; 4]);
/// let profile = cel_profile::Profile::ggxrd();
/// let model = Model::from_geometry(Geometry::from_primitives(&[square], &profile));
/// let options = RenderOptions { width: 32, height: 32, ..RenderOptions::default() };
/// let image = render(&model, &profile, &options).unwrap();
/// // The centre is lit white; the corner is background.
/// assert_eq!(image.pixel(16, 16), [255, 255, 255, 255]);
/// assert_ne!(image.pixel(0, 0), image.pixel(16, 16));
/// ```
pub fn render(
    model: &Model,
    profile: &Profile,
    options: &RenderOptions,
) -> Result<Image, PreviewError> {
    render_observed(model, profile, options, &|_| {})
}

/// What a render calls, from its worker threads, each time `n` more rows
/// of the output are finished: for a progress display.
pub type RowsDone<'a> = &'a (dyn Fn(u32) + Sync);

/// [`render`], calling `rows_done` as rows of the output are finished (the
/// frame's `height` rows in all). The picture is the same.
pub fn render_observed(
    model: &Model,
    profile: &Profile,
    options: &RenderOptions,
    rows_done: RowsDone,
) -> Result<Image, PreviewError> {
    let frame = Frame::new(model, profile, options)?;
    let shading = Shading::new(&frame);
    if options.outline != OutlineMode::Post {
        return Ok(render_in_bands(&frame, &shading, rows_done));
    }
    let visibility = rasterize(frame.grid, &frame.triangles, frame.late);
    let (depth, normals) = shading.view_depth_and_normal(&visibility);
    let edges = detect_edges(
        frame.grid,
        &depth,
        &normals,
        &options.post,
        options.samples_per_side(),
    );
    Ok(resolve(
        &frame,
        &shading,
        &visibility,
        Some(&edges),
        rows_done,
    ))
}

/// Samples up to which [`render_views_observed`] keeps one frame's
/// visibility for all its views (4 bytes a sample; larger frames render
/// each view band by band, as [`render_observed`] does).
const SHARED_VISIBILITY_SAMPLES: u64 = 1 << 22;

/// One picture of `model` per entry of `views` (`None`: the shaded colour,
/// else that debug view), each as [`render_observed`] gives it with the
/// options' `debug` set to the entry, handed to `each` with its index as
/// soon as it is made. The views of one frame differ only in the colour
/// each sample takes, so a small frame is set up and rasterized once for
/// all of them (with its post-outline edges), and only the shading runs
/// per view; `rows_done` is told `views × height` rows in all.
pub fn render_views_observed<E: From<PreviewError>>(
    model: &Model,
    profile: &Profile,
    options: &RenderOptions,
    views: &[Option<DebugView>],
    rows_done: RowsDone,
    mut each: impl FnMut(usize, Image) -> Result<(), E>,
) -> Result<(), E> {
    let per_view: Vec<RenderOptions> = views
        .iter()
        .map(|&debug| RenderOptions {
            debug,
            ..options.clone()
        })
        .collect();
    options.validate()?;
    let f = u64::from(options.samples_per_side());
    let samples = u64::from(options.width) * u64::from(options.height) * f * f;
    if per_view.len() < 2 || samples > SHARED_VISIBILITY_SAMPLES {
        for (k, o) in per_view.iter().enumerate() {
            each(k, render_observed(model, profile, o, rows_done)?)?;
        }
        return Ok(());
    }
    let mut frame = Frame::new(model, profile, &per_view[0])?;
    let mut visibility = rasterize(frame.grid, &frame.triangles, frame.late);
    let edges = (options.outline == OutlineMode::Post).then(|| {
        let (depth, normals) = Shading::new(&frame).view_depth_and_normal(&visibility);
        detect_edges(
            frame.grid,
            &depth,
            &normals,
            &options.post,
            options.samples_per_side(),
        )
    });
    // The resolve reads the ids only.
    visibility.depth = Vec::new();
    for (k, o) in per_view.iter().enumerate() {
        frame.options = o;
        let shading = Shading::new(&frame);
        each(
            k,
            resolve(&frame, &shading, &visibility, edges.as_deref(), rows_done),
        )?;
    }
    Ok(())
}

impl<'a> Frame<'a> {
    /// Frames the camera, transforms the vertices (and the hull's), and
    /// clips, culls and sets up every triangle, in parallel.
    pub(crate) fn new(
        model: &'a Model,
        profile: &'a Profile,
        options: &'a RenderOptions,
    ) -> Result<Frame<'a>, PreviewError> {
        options.validate()?;
        let geometry = &model.geometry;
        let camera = frame_camera(model, options)
            .filter(|_| !geometry.triangles.is_empty())
            .ok_or_else(|| PreviewError::Empty {
                path: "<model>".into(),
                reason: "no triangles".into(),
            })?;
        let f = options.samples_per_side();
        let grid = Grid {
            width: options.width * f,
            height: options.height * f,
        };
        let clip: Vec<Vec4> = geometry
            .positions
            .par_iter()
            .map(|p| camera.view_projection * p.extend(1.0))
            .collect();
        let hull = (options.outline == OutlineMode::Hull)
            .then(|| hull_clip_positions(profile, &camera, options.height as f32, geometry));
        let model_triangles = geometry.triangles.len() as u32;
        let passes = if hull.is_some() { 2 } else { 1 };
        let total = model_triangles as usize * passes;
        const CHUNK: usize = 2048;
        let chunks: Vec<(Vec<ScreenTriangle>, ClipWeights)> = (0..total.div_ceil(CHUNK))
            .into_par_iter()
            .map(|chunk| {
                let mut out = (Vec::with_capacity(CHUNK), Vec::new());
                for source in chunk * CHUNK..((chunk + 1) * CHUNK).min(total) {
                    let is_hull = source >= model_triangles as usize;
                    let tri = geometry.triangles[source % model_triangles as usize];
                    let positions = if is_hull {
                        hull.as_ref().expect("hull pass")
                    } else {
                        &clip
                    };
                    let corners = tri.map(|i| positions[i as usize]);
                    let item = geometry.vertex_item[tri[0] as usize] as usize;
                    let cull = if is_hull {
                        Cull::Front
                    } else if model.material(item).double_sided {
                        Cull::None
                    } else {
                        Cull::Back
                    };
                    setup_triangle(grid, corners, cull, source as u32, (&mut out.0, &mut out.1));
                }
                out
            })
            .collect();
        // One allocation of the exact size, the chunks copied in order.
        let mut triangles = Vec::with_capacity(chunks.iter().map(|c| c.0.len()).sum());
        let mut clipped = ClipWeights::new();
        for (list, weights) in chunks {
            let offset = clipped.len() as u32;
            triangles.extend(list.into_iter().map(|mut t| {
                t.move_clip_weights(offset);
                t
            }));
            clipped.extend(weights);
        }
        let late = triangles.partition_point(|t| t.source < model_triangles);
        Ok(Frame {
            model,
            profile,
            options,
            camera,
            grid,
            triangles,
            clipped,
            late,
            model_triangles,
        })
    }

    /// True for a triangle of the outline hull.
    pub(crate) fn is_hull(&self, triangle: &ScreenTriangle) -> bool {
        triangle.source >= self.model_triangles
    }

    /// The index in the geometry of the model triangle `triangle` was set
    /// up from (for a hull triangle, the one it inflates).
    pub(crate) fn model_triangle(&self, triangle: &ScreenTriangle) -> usize {
        if self.is_hull(triangle) {
            (triangle.source - self.model_triangles) as usize
        } else {
            triangle.source as usize
        }
    }
}

/// Renders `views` turntable frames (yaw steps of 360°/N from the options'
/// view) and lays them out on a contact sheet, `ceil(√N)` across.
pub fn render_sheet(
    model: &Model,
    profile: &Profile,
    options: &RenderOptions,
    views: u32,
) -> Result<Image, PreviewError> {
    render_sheet_observed(model, profile, options, views, &|_| {})
}

/// [`render_sheet`], calling `rows_done` as rows of each view are finished
/// (`views × height` rows in all).
pub fn render_sheet_observed(
    model: &Model,
    profile: &Profile,
    options: &RenderOptions,
    views: u32,
    rows_done: RowsDone,
) -> Result<Image, PreviewError> {
    if views == 0 || views > 64 {
        return Err(PreviewError::Option {
            field: "sheet",
            reason: format!("{views} views is outside 1..=64"),
        });
    }
    let mut frames = Vec::with_capacity(views as usize);
    for k in 0..views {
        let mut o = options.clone();
        o.camera.yaw_deg += 360.0 * k as f32 / views as f32;
        frames.push(render_observed(model, profile, &o, rows_done)?);
    }
    let columns = (views as f32).sqrt().ceil() as u32;
    Ok(Image::sheet(&frames, columns, [0, 0, 0, 0]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn views_sharing_one_rasterization_give_the_bytes_of_each_render() {
        let scene = cel_scene::Scene::load(std::path::Path::new("../../samples/character.gltf"))
            .unwrap_or_else(|e| panic!("{e}"));
        let profile = Profile::ggxrd();
        let model = Model::from_scene(&scene, &profile).unwrap();
        let views: Vec<Option<DebugView>> = std::iter::once(None)
            .chain(DebugView::ALL.map(Some))
            .collect();
        for (outline, ssaa) in [(OutlineMode::Hull, 4), (OutlineMode::Post, 16)] {
            let options = RenderOptions {
                width: 48,
                height: 40,
                ssaa,
                outline,
                ..RenderOptions::default()
            };
            let mut shown = Vec::new();
            render_views_observed(&model, &profile, &options, &views, &|_| {}, |k, image| {
                shown.push((k, image));
                Ok::<(), PreviewError>(())
            })
            .unwrap();
            assert_eq!(shown.len(), views.len());
            for ((k, image), view) in shown.into_iter().zip(&views) {
                let alone = RenderOptions {
                    debug: *view,
                    ..options.clone()
                };
                let expected = render(&model, &profile, &alone).unwrap();
                assert!(image == expected, "{view:?}, {outline:?}: view {k}");
            }
        }
    }
}
