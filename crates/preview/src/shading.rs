//! Per-sample surface shading: the linear colour of one covered sample. A
//! hull sample takes its material's outline colour; a model sample samples
//! the material's textures at the interpolated UVs (with screen derivatives
//! for mipmaps and the area line filter) and goes through the toon shader,
//! or paints a debug view instead.
//!
//! Untextured materials take a fast path with the same formulas: their lit
//! and shadow colours are computed once per draw item, and where the lit
//! test has one answer over a whole triangle (most triangles away from the
//! terminator) no sample evaluates it at all.

use cel_profile::VertexColor;
use glam::{Vec3, Vec4};
use rayon::prelude::*;

use crate::debug_views::{heat, vector_colour, DebugView, OUTLINE_WIDTH_SCALE_PX};
use crate::findings::level_colour;
use crate::frame::Frame;
use crate::inner_lines::{line_mask, sample_texture, LineFilter};
use crate::materials::{BoundTexture, ShadingMaterial, DEFAULT_ILM, DEFAULT_SSS};
use crate::raster::{ScreenTriangle, Visibility, EMPTY};
use crate::surface::Surface;
use crate::toon::{toon, toon_colour, Lighting, SurfaceSample};

/// What every sample of one visible triangle shares, gathered once per run
/// of samples on it (the resolve visits samples triangle-coherently).
pub(crate) struct Prepared<'a> {
    /// The triangle's index in the frame.
    pub(crate) id: u32,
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

/// The shading of one frame's samples.
pub(crate) struct Shading<'a> {
    frame: &'a Frame<'a>,
    /// The options' lighting with a unit direction.
    light: Lighting,
    /// Per draw item, see [`PlainColours`].
    plain: Vec<PlainColours>,
}

fn tex(
    bound: &Option<BoundTexture>,
    uvs: &[[f32; 2]; 2],
    derivatives: &[[f32; 4]; 2],
    default: [f32; 4],
) -> [f32; 4] {
    match bound {
        Some(b) => sample_texture(b, uvs, derivatives),
        None => default,
    }
}

impl<'a> Shading<'a> {
    /// The shading of `frame`'s samples under its options' lighting.
    pub(crate) fn new(frame: &'a Frame<'a>) -> Shading<'a> {
        let mut light = frame.options.lighting;
        light.direction = light.direction.normalize();
        let mut shading = Shading {
            frame,
            light,
            plain: Vec::new(),
        };
        shading.plain = shading.plain_colours();
        shading
    }

    fn surface(&self, t: &ScreenTriangle, x: u32, y: u32) -> Surface<'_> {
        let geometry = &self.frame.model.geometry;
        let [i0, i1, i2] = geometry.triangles[t.source as usize];
        Surface {
            geometry,
            corners: [i0 as usize, i1 as usize, i2 as usize],
            weights: t.barycentrics(x, y),
            front: t.front,
        }
    }

    fn material(&self, item: usize) -> &ShadingMaterial {
        self.frame.model.material(item)
    }

    /// The shadow-offset control of a `COLOR_0` as the profile lays it out.
    fn shadow_offset(&self, rgba: [f32; 4]) -> f32 {
        VertexColor::from_rgba(rgba, &self.frame.profile.vertex_color).shadow_offset
    }

    /// Each UV set's screen derivatives per sample at sample `(x, y)`,
    /// `[∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]`, by differences to the neighbouring
    /// samples on the triangle's plane. Per sample, not per output pixel:
    /// every sample is shaded and the resolve box-filters them, so a
    /// footprint of a whole pixel would filter the texture twice (the
    /// frame at 4×4 samples is then the frame at four times the size, one
    /// sample each, box-downsampled).
    fn uv_derivatives(
        &self,
        t: &ScreenTriangle,
        x: u32,
        y: u32,
        uvs: &[[f32; 2]; 2],
    ) -> [[f32; 4]; 2] {
        let right = self.surface(t, x + 1, y).uvs();
        let down = self.surface(t, x, y + 1).uvs();
        [0, 1].map(|k| {
            let d = |n: &[[f32; 2]; 2], c: usize| n[k][c] - uvs[k][c];
            [d(&right, 0), d(&down, 0), d(&right, 1), d(&down, 1)]
        })
    }

    /// The fast-path colours of every draw item (see [`PlainColours`]).
    fn plain_colours(&self) -> Vec<PlainColours> {
        let profile = self.frame.profile;
        let options = self.frame.options;
        let untextured_default =
            options.debug.is_none() && DEFAULT_ILM[profile.ilm.specular_intensity.index()] == 0.0;
        (0..self.frame.model.geometry.items.len())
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
                    shadow_offset: 0.0,
                    base: material.base_factor,
                    ilm: DEFAULT_ILM,
                    sss: DEFAULT_SSS,
                    line_mask: 1.0,
                };
                let colour =
                    |lit| toon_colour(profile, &self.light, lit, &constant, options.line_colour);
                Some([colour(true), colour(false)])
            })
            .collect()
    }

    /// Gathers what the samples of triangle `id` share.
    pub(crate) fn prepare(&self, id: u32) -> Prepared<'_> {
        let g = &self.frame.model.geometry;
        let triangle = &self.frame.triangles[id as usize];
        let hull = self.frame.is_hull(triangle);
        let corners = g.triangles[self.frame.model_triangle(triangle)].map(|i| i as usize);
        let item = g.vertex_item[corners[0]] as usize;
        let material = self.material(item);
        let sign = if triangle.front { 1.0 } else { -1.0 };
        let plain = self.plain[item];
        let normals = corners.map(|i| g.normals[i] * sign);
        let shadow_offset = Vec3::from_array(corners.map(|i| self.shadow_offset(g.controls[i])));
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
        let profile = self.frame.profile;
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
        let ilm_g = DEFAULT_ILM[profile.ilm.shadow_threshold.index()];
        profile.lit_over(r_vc, n_dot_l, ilm_g)
    }

    /// Linear RGB of sample `(x, y)` on a prepared triangle; `edge` marks a
    /// post-outline edge. Untextured materials take the fast path (the same
    /// formulas, fewer lookups).
    pub(crate) fn shade_prepared(&self, p: &Prepared, x: u32, y: u32, edge: bool) -> [f32; 3] {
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
        let profile = self.frame.profile;
        let [b0, b1, b2] = p.triangle.barycentrics(x, y);
        let normal =
            (p.normals[0] * b0 + p.normals[1] * b1 + p.normals[2] * b2).normalize_or_zero();
        let r_vc = p.shadow_offset.dot(Vec3::new(b0, b1, b2));
        let ilm_g = DEFAULT_ILM[profile.ilm.shadow_threshold.index()];
        let lit = profile.is_lit(r_vc, normal.dot(self.light.direction), ilm_g);
        p.colours[if lit { 0 } else { 1 }]
    }

    /// Linear RGB of a covered sample.
    fn shade_sample(&self, id: u32, x: u32, y: u32, edge: bool) -> [f32; 3] {
        let frame = self.frame;
        let t = &frame.triangles[id as usize];
        if frame.is_hull(t) {
            let v = frame.model.geometry.triangles[frame.model_triangle(t)][0];
            let item = frame.model.geometry.vertex_item[v as usize] as usize;
            let c = self.material(item).outline_color;
            return [c[0], c[1], c[2]];
        }
        let s = self.surface(t, x, y);
        let material = self.material(s.item());
        if edge {
            let c = material.outline_color;
            return [c[0], c[1], c[2]];
        }
        let profile = frame.profile;
        let options = frame.options;
        let textured = material.base.is_some()
            || material.ilm.is_some()
            || material.sss.is_some()
            || material.line.is_some();
        let uvs = if textured { s.uvs() } else { [[0.0; 2]; 2] };
        let footprinted = matches!(
            options.line_filter,
            LineFilter::Area | LineFilter::Mip | LineFilter::Distance
        );
        let derivatives = if textured && (material.has_mipmaps() || footprinted) {
            self.uv_derivatives(t, x, y, &uvs)
        } else {
            [[0.0; 4]; 2]
        };
        let ilm = tex(&material.ilm, &uvs, &derivatives, DEFAULT_ILM);
        if let Some(view) = options.debug {
            return self.debug_colour(view, &s, &uvs, ilm);
        }
        let base = match &material.base {
            Some(_) => (Vec4::from_array(tex(&material.base, &uvs, &derivatives, [1.0; 4]))
                * Vec4::from_array(material.base_factor))
            .to_array(),
            None => material.base_factor,
        };
        let needs_eye = ilm[profile.ilm.specular_intensity.index()] != 0.0;
        let sample = SurfaceSample {
            normal: s.normal(),
            to_eye: if needs_eye {
                (frame.camera.eye - s.position()).normalize_or_zero()
            } else {
                Vec3::Z
            },
            shadow_offset: self.shadow_offset(s.controls()),
            base,
            ilm,
            sss: tex(&material.sss, &uvs, &derivatives, DEFAULT_SSS),
            line_mask: if textured {
                line_mask(
                    profile,
                    material,
                    &uvs,
                    ilm,
                    options.line_filter,
                    &derivatives,
                )
            } else {
                1.0
            },
        };
        toon(profile, &self.light, &sample, options.line_colour).colour
    }

    fn debug_colour(
        &self,
        view: DebugView,
        s: &Surface,
        uvs: &[[f32; 2]; 2],
        ilm: [f32; 4],
    ) -> [f32; 3] {
        let frame = self.frame;
        let profile = frame.profile;
        let material = self.material(s.item());
        match view {
            DebugView::VertexColor(c) => heat(s.controls()[c.index()]),
            DebugView::Ilm(c) => {
                if c == profile.lines.channel {
                    heat(line_mask(
                        profile,
                        material,
                        uvs,
                        ilm,
                        frame.options.line_filter,
                        &[[0.0; 4]; 2],
                    ))
                } else {
                    heat(ilm[c.index()])
                }
            }
            DebugView::Normals => vector_colour(s.normal()),
            DebugView::OutlineNormals => vector_colour(s.outline_normal()),
            DebugView::OutlineWidth => {
                let controls = VertexColor::from_rgba(s.controls(), &profile.vertex_color);
                let depth = frame.camera.view_depth(s.position()).max(frame.camera.near);
                let px = profile.outline_width_pixels(
                    controls.outline_thickness,
                    controls.outline_distance,
                    depth,
                    frame.camera.fov,
                    frame.options.height as f32,
                );
                heat(px / OUTLINE_WIDTH_SCALE_PX)
            }
            DebugView::LitMask | DebugView::Findings => {
                let r_vc = self.shadow_offset(s.controls());
                let ilm_g = ilm[profile.ilm.shadow_threshold.index()];
                let lit = profile.is_lit(r_vc, s.normal().dot(self.light.direction), ilm_g);
                if view == DebugView::LitMask {
                    return if lit {
                        [0.95, 0.95, 0.92]
                    } else {
                        [0.03, 0.05, 0.25]
                    };
                }
                let grey = if lit { 0.55 } else { 0.3 };
                let (mark, level) = match &frame.model.marks {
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

    /// The view depth and the shading normal of every model sample of
    /// `visibility` (infinite depth and a zero normal elsewhere): what the
    /// post outline's edge detection reads.
    pub(crate) fn view_depth_and_normal(&self, visibility: &Visibility) -> (Vec<f32>, Vec<Vec3>) {
        let frame = self.frame;
        let w = frame.grid.width;
        let ids = &visibility.ids;
        (0..ids.len())
            .into_par_iter()
            .map(|i| {
                let id = ids[i];
                if id == EMPTY {
                    return (f32::INFINITY, Vec3::ZERO);
                }
                let t = &frame.triangles[id as usize];
                let (x, y) = ((i as u32) % w, (i as u32) / w);
                if frame.is_hull(t) {
                    return (f32::INFINITY, Vec3::ZERO);
                }
                let s = self.surface(t, x, y);
                (frame.camera.view_depth(s.position()), s.normal())
            })
            .unzip()
    }
}
