//! One frame, start to end: frame the camera on the bounds, transform the
//! vertices (and the hull's), clip, cull and set up triangles in parallel,
//! rasterize the visibility buffer, then shade every covered sample (toon,
//! hull colour, post-effect edges or a debug view) and resolve each pixel as
//! the box-filtered mean of its samples in linear light, encoded to sRGB.
//! Supersampling uses an ordered grid: 1, 2×2 or 4×4 samples per pixel.
//!
//! Without the post outline, each band of rows is rasterized and resolved
//! at once while its buffers are in cache; the post outline needs every
//! sample's neighbours first, so it rasterizes the whole frame, then
//! resolves. Both give the same bytes (tested).

use cel_profile::Profile;
use cel_sampling::linear_to_srgb;
use glam::{Vec3, Vec4};
use rayon::prelude::*;

use crate::camera::Camera;
use crate::debug_views::{heat, vector_colour, DebugView, OUTLINE_WIDTH_SCALE_PX};
use crate::findings::level_colour;
use crate::hull::{hull_clip_positions, outline_controls};
use crate::image_out::Image;
use crate::inner_lines::{line_mask, sample_texture, LineFilter};
use crate::materials::{ShadingMaterial, DEFAULT_ILM, DEFAULT_SSS};
use crate::model::Model;
use crate::options::{OutlineMode, RenderOptions};
use crate::post_outline::detect_edges;
use crate::raster::{
    bin_by_band, draw_band, rasterize, setup_triangle, Cull, Grid, ScreenTriangle, Visibility,
    BAND_ROWS, EMPTY,
};
use crate::shade::{toon, toon_colour, Lighting, SurfaceSample};
use crate::surface::Surface;
use crate::PreviewError;
use cel_sampling::line_filter::Footprint;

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

/// The camera a frame of `model` uses.
pub fn frame_camera(model: &Model, options: &RenderOptions) -> Option<Camera> {
    let (centre, radius) = bounding_sphere(model)?;
    Some(Camera::frame(
        centre,
        radius,
        &options.camera,
        options.width as f32 / options.height as f32,
    ))
}

/// What every sample of one visible triangle shares, gathered once per run
/// of samples on it (the resolve visits samples triangle-coherently).
struct Prepared<'a> {
    id: u32,
    triangle: &'a ScreenTriangle,
    /// Set for hull triangles: the outline colour.
    hull: Option<[f32; 3]>,
    material: &'a ShadingMaterial,
    /// Untextured, no debug view: the fast path applies.
    plain: bool,
    normals: [Vec3; 3],
    /// The shadow-offset control (`COLOR_0` R by default) at each corner.
    shadow_offset: Vec3,
    /// Fast path: the lit and the shadow colour (no texture varies them).
    colours: [[f32; 3]; 2],
    /// Fast path: the lit test's answer where it is the same at every
    /// sample of the triangle (most triangles away from the terminator).
    uniform: Option<bool>,
}

/// A draw item's shading on the untextured fast path: its lit and shadow
/// colours, which no sample varies (`None` where textures or a debug view
/// make every sample differ).
type PlainColours = Option<[[f32; 3]; 2]>;

struct Frame<'a> {
    model: &'a Model,
    profile: &'a Profile,
    options: &'a RenderOptions,
    camera: Camera,
    grid: Grid,
    triangles: Vec<ScreenTriangle>,
    /// Index of the first hull triangle in `triangles`.
    late: usize,
    model_triangles: u32,
    light: Lighting,
    /// Per draw item, see [`PlainColours`].
    plain: Vec<PlainColours>,
}

/// 14-bit linear → 8-bit sRGB table.
fn srgb_lut() -> Vec<u8> {
    (0..16384)
        .map(|i| (linear_to_srgb(i as f32 / 16383.0) * 255.0).round() as u8)
        .collect()
}

fn tex(
    bound: &Option<crate::materials::BoundTexture>,
    uvs: &[[f32; 2]; 2],
    derivatives: &[[f32; 4]; 2],
    default: [f32; 4],
) -> [f32; 4] {
    match bound {
        Some(b) => sample_texture(b, uvs, derivatives),
        None => default,
    }
}

impl Frame<'_> {
    fn surface(&self, t: &ScreenTriangle, x: u32, y: u32) -> Surface<'_> {
        let [i0, i1, i2] = self.model.geometry.triangles[t.source as usize];
        Surface {
            geometry: &self.model.geometry,
            corners: [i0 as usize, i1 as usize, i2 as usize],
            weights: t.barycentrics(x, y),
            front: t.front,
        }
    }

    fn material(&self, item: usize) -> &ShadingMaterial {
        self.model.material(item)
    }

    /// Each UV set's screen derivatives per output pixel at sample `(x, y)`,
    /// `[∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]`, by differences to the neighbouring
    /// samples on the triangle's plane.
    fn uv_derivatives(
        &self,
        t: &ScreenTriangle,
        x: u32,
        y: u32,
        uvs: &[[f32; 2]; 2],
    ) -> [[f32; 4]; 2] {
        let per_pixel = self.options.samples_per_side() as f32;
        let right = self.surface(t, x + 1, y).uvs();
        let down = self.surface(t, x, y + 1).uvs();
        [0, 1].map(|k| {
            let d = |n: &[[f32; 2]; 2], c: usize| (n[k][c] - uvs[k][c]) * per_pixel;
            [d(&right, 0), d(&down, 0), d(&right, 1), d(&down, 1)]
        })
    }

    /// The fast-path colours of every draw item (see [`PlainColours`]).
    fn plain_colours(&self) -> Vec<PlainColours> {
        let untextured_default = self.options.debug.is_none()
            && DEFAULT_ILM[self.profile.ilm.specular_intensity.index()] == 0.0;
        (0..self.model.geometry.items.len())
            .map(|item| {
                let material = self.material(item);
                let textured = material.base.is_some()
                    || material.ilm.is_some()
                    || material.sss.is_some()
                    || material.line.is_some();
                if textured || !untextured_default {
                    return None;
                }
                let constant = SurfaceSample {
                    normal: Vec3::Z,
                    to_eye: Vec3::Z,
                    controls: [0.0; 4],
                    base: material.base_factor,
                    ilm: DEFAULT_ILM,
                    sss: DEFAULT_SSS,
                    line_mask: 1.0,
                };
                let colour = |lit| {
                    toon_colour(
                        self.profile,
                        &self.light,
                        lit,
                        &constant,
                        self.options.line_colour,
                    )
                };
                Some([colour(true), colour(false)])
            })
            .collect()
    }

    fn prepare(&self, id: u32) -> Prepared<'_> {
        let g = &self.model.geometry;
        let triangle = &self.triangles[id as usize];
        let hull = triangle.source >= self.model_triangles;
        let source = if hull {
            triangle.source - self.model_triangles
        } else {
            triangle.source
        };
        let corners = g.triangles[source as usize].map(|i| i as usize);
        let item = g.vertex_item[corners[0]] as usize;
        let material = self.material(item);
        let sign = if triangle.front { 1.0 } else { -1.0 };
        let plain = self.plain[item];
        let r = self.profile.vertex_color.shadow_offset.channel.index();
        let normals = corners.map(|i| g.normals[i] * sign);
        let shadow_offset = Vec3::from_array(corners.map(|i| g.controls[i][r]));
        let uniform = match plain {
            Some(_) if !hull => self.uniform_lit(normals, shadow_offset),
            _ => None,
        };
        Prepared {
            id,
            triangle,
            hull: hull.then(|| {
                [
                    material.outline_color[0],
                    material.outline_color[1],
                    material.outline_color[2],
                ]
            }),
            material,
            plain: plain.is_some(),
            normals,
            shadow_offset,
            colours: plain.unwrap_or([[0.0; 3]; 2]),
            uniform,
        }
    }

    /// The fast path's lit test for a whole triangle, where one answer holds
    /// at every sample: a sample's shadow offset is a convex mix of the
    /// corners', and its `N·L` (interpolated normal, normalized) is at least
    /// the smallest corner `n·L` over the longest corner normal when that is
    /// positive, at most the largest over the longest when that is negative.
    fn uniform_lit(&self, normals: [Vec3; 3], shadow_offset: Vec3) -> Option<bool> {
        let dots = normals.map(|n| n.dot(self.light.direction));
        let longest = normals.iter().map(|n| n.length()).fold(0.0f32, f32::max);
        if longest == 0.0 || !dots.iter().all(|d| d.is_finite()) {
            return None;
        }
        let (lo, hi) = (
            dots[0].min(dots[1]).min(dots[2]),
            dots[0].max(dots[1]).max(dots[2]),
        );
        let n_dot_l = [
            if lo >= 0.0 { lo / longest } else { -1.0 },
            if hi <= 0.0 { hi / longest } else { 1.0 },
        ];
        let r_vc = [shadow_offset.min_element(), shadow_offset.max_element()];
        let ilm_g = DEFAULT_ILM[self.profile.ilm.shadow_threshold.index()];
        self.profile.lit_over(r_vc, n_dot_l, ilm_g)
    }

    /// [`Frame::shade_sample`] through a prepared triangle, with a fast path
    /// for untextured materials (the same formulas, fewer lookups).
    fn shade_prepared(&self, p: &Prepared, x: u32, y: u32, edge: bool) -> [f32; 3] {
        if let Some(c) = p.hull {
            return c;
        }
        if edge {
            let c = p.material.outline_color;
            return [c[0], c[1], c[2]];
        }
        if !p.plain {
            return self.shade_sample(p.id, x, y, edge);
        }
        if let Some(lit) = p.uniform {
            return p.colours[if lit { 0 } else { 1 }];
        }
        let [b0, b1, b2] = p.triangle.barycentrics(x, y);
        let normal =
            (p.normals[0] * b0 + p.normals[1] * b1 + p.normals[2] * b2).normalize_or_zero();
        let r_vc = p.shadow_offset.dot(Vec3::new(b0, b1, b2));
        let ilm_g = DEFAULT_ILM[self.profile.ilm.shadow_threshold.index()];
        let lit = self
            .profile
            .is_lit(r_vc, normal.dot(self.light.direction), ilm_g);
        p.colours[if lit { 0 } else { 1 }]
    }

    /// Linear RGB of a covered sample.
    fn shade_sample(&self, id: u32, x: u32, y: u32, edge: bool) -> [f32; 3] {
        let t = &self.triangles[id as usize];
        if t.source >= self.model_triangles {
            let source = t.source - self.model_triangles;
            let v = self.model.geometry.triangles[source as usize][0];
            let item = self.model.geometry.vertex_item[v as usize] as usize;
            let c = self.material(item).outline_color;
            return [c[0], c[1], c[2]];
        }
        let s = self.surface(t, x, y);
        let material = self.material(s.item());
        if edge {
            let c = material.outline_color;
            return [c[0], c[1], c[2]];
        }
        let textured = material.base.is_some()
            || material.ilm.is_some()
            || material.sss.is_some()
            || material.line.is_some();
        let uvs = if textured { s.uvs() } else { [[0.0; 2]; 2] };
        let area = self.options.line_filter == LineFilter::Area;
        let derivatives = if textured && (material.has_mipmaps() || area) {
            self.uv_derivatives(t, x, y, &uvs)
        } else {
            [[0.0; 4]; 2]
        };
        let ilm = tex(&material.ilm, &uvs, &derivatives, DEFAULT_ILM);
        if let Some(view) = self.options.debug {
            return self.debug_colour(view, &s, &uvs, ilm);
        }
        let base = match &material.base {
            Some(_) => (Vec4::from_array(tex(&material.base, &uvs, &derivatives, [1.0; 4]))
                * Vec4::from_array(material.base_factor))
            .to_array(),
            None => material.base_factor,
        };
        let needs_eye = ilm[self.profile.ilm.specular_intensity.index()] != 0.0;
        let sample = SurfaceSample {
            normal: s.normal(),
            to_eye: if needs_eye {
                (self.camera.eye - s.position()).normalize_or_zero()
            } else {
                Vec3::Z
            },
            controls: s.controls(),
            base,
            ilm,
            sss: tex(&material.sss, &uvs, &derivatives, DEFAULT_SSS),
            line_mask: if textured {
                line_mask(
                    self.profile,
                    material,
                    &uvs,
                    ilm,
                    self.options.line_filter,
                    &if area {
                        derivatives.map(|[a, b, c, d]| Footprint::from_derivatives(a, b, c, d))
                    } else {
                        [Footprint::default(); 2]
                    },
                )
            } else {
                1.0
            },
        };
        toon(self.profile, &self.light, &sample, self.options.line_colour).colour
    }

    fn debug_colour(
        &self,
        view: DebugView,
        s: &Surface,
        uvs: &[[f32; 2]; 2],
        ilm: [f32; 4],
    ) -> [f32; 3] {
        let material = self.material(s.item());
        match view {
            DebugView::VertexColor(c) => heat(s.controls()[c.index()]),
            DebugView::Ilm(c) => {
                if c == self.profile.lines.channel {
                    heat(line_mask(
                        self.profile,
                        material,
                        uvs,
                        ilm,
                        self.options.line_filter,
                        &[Footprint::default(); 2],
                    ))
                } else {
                    heat(ilm[c.index()])
                }
            }
            DebugView::Normals => vector_colour(s.normal()),
            DebugView::OutlineNormals => vector_colour(s.outline_normal()),
            DebugView::OutlineWidth => {
                let (a, g, _) = outline_controls(self.profile, s.controls());
                let depth = self.camera.view_depth(s.position()).max(self.camera.near);
                let px = self.profile.outline_width_pixels(
                    a,
                    g,
                    depth,
                    self.camera.fov,
                    self.options.height as f32,
                );
                heat(px / OUTLINE_WIDTH_SCALE_PX)
            }
            DebugView::LitMask | DebugView::Findings => {
                let controls = s.controls();
                let r_vc = controls[self.profile.vertex_color.shadow_offset.channel.index()];
                let ilm_g = ilm[self.profile.ilm.shadow_threshold.index()];
                let lit = self
                    .profile
                    .is_lit(r_vc, s.normal().dot(self.light.direction), ilm_g);
                if view == DebugView::LitMask {
                    return if lit {
                        [0.95, 0.95, 0.92]
                    } else {
                        [0.03, 0.05, 0.25]
                    };
                }
                let grey = if lit { 0.55 } else { 0.3 };
                let (mark, level) = match &self.model.marks {
                    Some(m) => s.mark(m),
                    None => (0.0, 0),
                };
                if level == 0 {
                    return [grey; 3];
                }
                let colour = level_colour(level);
                let amount = if mark > 0.25 { 1.0 } else { 0.3 };
                [0, 1, 2].map(|c| grey + (colour[c] - grey) * amount)
            }
        }
    }

    fn view_depth_and_normal(&self, visibility: &Visibility) -> (Vec<f32>, Vec<Vec3>) {
        let w = self.grid.width;
        let ids = &visibility.ids;
        (0..ids.len())
            .into_par_iter()
            .map(|i| {
                let id = ids[i];
                if id == EMPTY {
                    return (f32::INFINITY, Vec3::ZERO);
                }
                let t = &self.triangles[id as usize];
                let (x, y) = ((i as u32) % w, (i as u32) / w);
                if t.source >= self.model_triangles {
                    return (f32::INFINITY, Vec3::ZERO);
                }
                let s = self.surface(t, x, y);
                (self.camera.view_depth(s.position()), s.normal())
            })
            .unzip()
    }

    /// Shades and resolves output row `py` into `row` (RGBA8). `ids` holds
    /// the visibility of sample rows from `ids_row0` on; `edges` (post
    /// outline), when given, covers the whole frame.
    fn resolve_row(
        &self,
        py: u32,
        row: &mut [u8],
        ids: &[u32],
        ids_row0: u32,
        edges: Option<&[bool]>,
        lut: &[u8],
    ) {
        let f = self.options.samples_per_side();
        let encode = |v: f32| lut[((v.clamp(0.0, 1.0) * 16383.0) + 0.5) as usize];
        let bg = self.options.background;
        let inv = 1.0 / (f * f) as f32;
        let w = self.grid.width;
        // One prepared triangle per sample row of the pixel row: the samples
        // of one row usually stay on a triangle for several pixels, where the
        // rows of one pixel often do not.
        let mut cache: [Option<Prepared>; 4] = [None, None, None, None];
        for px in 0..self.options.width {
            let mut acc = [0.0f32; 4];
            for sy in 0..f {
                let y = py * f + sy;
                let line = ((y - ids_row0) * w) as usize;
                for sx in 0..f {
                    let x = px * f + sx;
                    let id = ids[line + x as usize];
                    if id == EMPTY {
                        for c in 0..3 {
                            acc[c] += bg[c] * bg[3];
                        }
                        acc[3] += bg[3];
                        continue;
                    }
                    let edge = edges.is_some_and(|e| e[(y * w + x) as usize]);
                    let slot = &mut cache[sy as usize];
                    if slot.as_ref().map(|p| p.id) != Some(id) {
                        *slot = Some(self.prepare(id));
                    }
                    let c = self.shade_prepared(slot.as_ref().expect("prepared"), x, y, edge);
                    acc[0] += c[0];
                    acc[1] += c[1];
                    acc[2] += c[2];
                    acc[3] += 1.0;
                }
            }
            let alpha = acc[3] * inv;
            let o = px as usize * 4;
            for c in 0..3 {
                let premultiplied = acc[c] * inv;
                row[o + c] = encode(if alpha > 0.0 {
                    premultiplied / alpha
                } else {
                    0.0
                });
            }
            row[o + 3] = (alpha.clamp(0.0, 1.0) * 255.0).round() as u8;
        }
    }

    fn image(&self, rgba: Vec<u8>) -> Image {
        Image {
            width: self.options.width,
            height: self.options.height,
            rgba,
        }
    }

    /// Resolves a frame rasterized whole (the post outline needs every
    /// sample's neighbours before any pixel can be shaded).
    fn resolve(&self, visibility: &Visibility, edges: Option<&[bool]>) -> Image {
        let lut = srgb_lut();
        let mut rgba = vec![0u8; self.options.width as usize * self.options.height as usize * 4];
        rgba.par_chunks_mut(self.options.width as usize * 4)
            .enumerate()
            .for_each(|(py, row)| {
                self.resolve_row(py as u32, row, &visibility.ids, 0, edges, &lut);
            });
        self.image(rgba)
    }

    /// Rasterizes and resolves band by band: each band's visibility is
    /// shaded while it is still in cache, and the frame never holds a
    /// whole-frame depth or id buffer. Same bytes as [`Frame::resolve`]
    /// after [`rasterize`].
    fn render_in_bands(&self) -> Image {
        let lut = srgb_lut();
        let f = self.options.samples_per_side() as usize;
        let width = self.grid.width as usize;
        let bins = bin_by_band(self.grid, &self.triangles);
        let row_bytes = self.options.width as usize * 4;
        let mut rgba = vec![0u8; row_bytes * self.options.height as usize];
        rgba.par_chunks_mut(row_bytes * BAND_ROWS / f)
            .zip(bins.par_iter())
            .enumerate()
            .for_each_init(
                || (Vec::new(), Vec::new()),
                |(depth, ids): &mut (Vec<f32>, Vec<u32>), (band, (pixels, bin))| {
                    let sample_rows = pixels.len() / row_bytes * f;
                    depth.resize(sample_rows * width, 0.0);
                    ids.resize(sample_rows * width, 0);
                    draw_band(width, band, &self.triangles, bin, self.late, depth, ids);
                    let row0 = (band * BAND_ROWS) as u32;
                    for (k, row) in pixels.chunks_mut(row_bytes).enumerate() {
                        let py = row0 / f as u32 + k as u32;
                        self.resolve_row(py, row, ids, row0, None, &lut);
                    }
                },
            );
        self.image(rgba)
    }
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
    let frame = Frame::new(model, profile, options)?;
    if options.outline != OutlineMode::Post {
        return Ok(frame.render_in_bands());
    }
    let visibility = rasterize(frame.grid, &frame.triangles, frame.late);
    let (depth, normals) = frame.view_depth_and_normal(&visibility);
    let edges = detect_edges(
        frame.grid,
        &depth,
        &normals,
        &options.post,
        options.samples_per_side(),
    );
    Ok(frame.resolve(&visibility, Some(&edges)))
}

impl<'a> Frame<'a> {
    /// Frames the camera, transforms the vertices (and the hull's), and
    /// clips, culls and sets up every triangle, in parallel.
    fn new(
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
            .then(|| hull_clip_positions(profile, &camera, geometry));
        let model_triangles = geometry.triangles.len() as u32;
        let passes = if hull.is_some() { 2 } else { 1 };
        let total = model_triangles as usize * passes;
        const CHUNK: usize = 2048;
        let triangles: Vec<ScreenTriangle> = (0..total.div_ceil(CHUNK))
            .into_par_iter()
            .flat_map_iter(|chunk| {
                let mut out = Vec::with_capacity(CHUNK);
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
                    setup_triangle(grid, corners, cull, source as u32, &mut out);
                }
                out
            })
            .collect();
        let late = triangles.partition_point(|t| t.source < model_triangles);
        let mut light = options.lighting;
        light.direction = light.direction.normalize();
        let mut frame = Frame {
            model,
            profile,
            options,
            camera,
            grid,
            triangles,
            late,
            model_triangles,
            light,
            plain: Vec::new(),
        };
        frame.plain = frame.plain_colours();
        Ok(frame)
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
        frames.push(render(model, profile, &o)?);
    }
    let columns = (views as f32).sqrt().ceil() as u32;
    Ok(Image::sheet(&frames, columns, [0, 0, 0, 0]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Geometry;
    use crate::shapes::bumpy_sphere;

    #[test]
    fn band_by_band_gives_the_bytes_of_the_whole_frame_path() {
        let profile = Profile::ggxrd();
        let model = Model::from_geometry(Geometry::from_primitives(
            &[bumpy_sphere(60, 41, 0.04)],
            &profile,
        ));
        for (ssaa, outline) in [
            (1, OutlineMode::Hull),
            (4, OutlineMode::Hull),
            (16, OutlineMode::None),
        ] {
            // 77 rows: the last band is a partial one at every ssaa.
            let options = RenderOptions {
                width: 90,
                height: 77,
                ssaa,
                outline,
                ..RenderOptions::default()
            };
            let frame = Frame::new(&model, &profile, &options).unwrap();
            let whole = rasterize(frame.grid, &frame.triangles, frame.late);
            let expected = frame.resolve(&whole, None);
            let banded = frame.render_in_bands();
            assert!(banded == expected, "ssaa {ssaa}, {outline:?}");
            assert!(whole.ids.contains(&EMPTY));
            assert!(
                whole
                    .ids
                    .iter()
                    .any(|&id| id as usize >= frame.late && id != EMPTY)
                    == (outline == OutlineMode::Hull)
            );
        }
    }
}
