//! Per-sample surface shading: the linear colour of one covered sample. A
//! hull sample takes its material's outline colour; a model sample samples
//! the material's textures at the interpolated UVs (with screen derivatives
//! for mipmaps and the area line filter) and goes through the toon shader,
//! or paints a debug view instead.
//!
//! Two fast paths give the general path's bytes with less work. Untextured
//! materials compute their lit and shadow colours once per draw item.
//! Textured ones keep what a triangle's samples share (corners, normals,
//! UVs) and look each texture up once per sample, only where the colour
//! needs it (no SSS lookup on a lit sample). For both, where the lit test
//! has one answer over a whole triangle (most triangles away from the
//! terminator, [`crate::uniform_lit`]), no sample evaluates it at all.

use cel_profile::VertexColor;
use cel_sampling::{Taps, TexelCache};
use glam::{Vec2, Vec3, Vec4};
use rayon::prelude::*;

use crate::debug_views::{
    heat, vector_colour, DebugView, LIT_COLOUR, OUTLINE_WIDTH_SCALE_PX, SHADOW_COLOUR,
};
use crate::findings::finding_colour;
use crate::frame::Frame;
use crate::inner_lines::{line_mask, sample_texture, LineFilter};
use crate::materials::{BoundTexture, ShadingMaterial, DEFAULT_ILM, DEFAULT_SSS};
use crate::raster::{ScreenTriangle, Visibility, EMPTY};
use crate::shared_taps::{first_taps, plain_bilinear, plan, SharedTaps};
use crate::surface::Surface;
use crate::toon::{toon, toon_colour, Lighting, SurfaceSample};
use crate::uniform_lit::{texel_range, uniform_lit};

/// How the samples of a triangle are shaded.
#[derive(Clone, Copy)]
enum Path {
    /// Untextured: the lit and the shadow colour, which no sample varies.
    Plain([[f32; 3]; 2]),
    /// Textured: the same formulas as the general path, from what the
    /// triangle's samples share.
    Textured,
    /// Debug views: [`Shading::shade_sample`].
    General,
}

/// What every sample of one visible triangle shares, gathered once per run
/// of samples on it (the resolve visits samples triangle-coherently).
pub(crate) struct Prepared<'a> {
    /// The triangle's index in the frame.
    pub(crate) id: u32,
    triangle: &'a ScreenTriangle,
    /// Set for hull triangles: the outline colour.
    hull: Option<[f32; 3]>,
    material: &'a ShadingMaterial,
    path: Path,
    /// Corner normals, negated on a back face.
    normals: [Vec3; 3],
    /// The shadow-offset control (`COLOR_0` R by default) at each corner.
    shadow_offset: Vec3,
    /// Corner positions (the eye vector of the specular term).
    positions: [Vec3; 3],
    /// Each UV set at each corner.
    uvs: [[Vec2; 3]; 2],
    /// The lit test's answer where it is the same at every sample of the
    /// triangle (most triangles away from the terminator).
    uniform: Option<bool>,
    /// Which texture lookups reuse the taps of the one before
    /// ([`crate::shared_taps::plan`]).
    taps_plan: [bool; 3],
}

/// What one run of samples keeps from sample to sample: per texture role
/// of the textured path (ilm, base colour, SSS), the texels its last
/// lookup decoded.
#[derive(Default)]
pub(crate) struct RunCache {
    texels: [TexelCache; 3],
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
    /// Per draw item, the [`crate::shared_taps::plan`] of its material.
    taps_plans: Vec<[bool; 3]>,
    /// Per model triangle of the frame, the lit test's one answer (0 none,
    /// 1 shadow, 2 lit), decided once per frame.
    uniform: Vec<u8>,
    /// Per triangle of the frame, the one colour of every sample that is
    /// not a post-outline edge, where no sample varies it: a hull
    /// triangle, or an untextured one with one lit answer. Decided once
    /// per frame, so that the resolve prepares only the triangles whose
    /// samples differ.
    fixed: Vec<Option<[f32; 3]>>,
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
            taps_plans: Vec::new(),
            uniform: Vec::new(),
            fixed: Vec::new(),
        };
        shading.plain = shading.plain_colours();
        shading.taps_plans = (0..frame.model.geometry.items.len())
            .map(|item| {
                let m = shading.material(item);
                plan([&m.ilm, &m.base, &m.sss])
            })
            .collect();
        shading.uniform = frame.triangles[..frame.late]
            .par_iter()
            .map(|t| match shading.triangle_lit(t) {
                None => 0,
                Some(lit) => 1 + lit as u8,
            })
            .collect();
        shading.fixed = (0..frame.triangles.len() as u32)
            .into_par_iter()
            .with_min_len(4096)
            .map(|id| shading.fixed_colour(id))
            .collect();
        shading
    }

    /// The one colour of every sample of triangle `id` that is not a
    /// post-outline edge, where no sample varies it.
    #[inline]
    pub(crate) fn fixed(&self, id: u32) -> Option<[f32; 3]> {
        self.fixed[id as usize]
    }

    /// The draw item of triangle `triangle`.
    fn item_of(&self, triangle: &ScreenTriangle) -> usize {
        let g = &self.frame.model.geometry;
        g.vertex_item[self.corners(triangle)[0]] as usize
    }

    /// The lit test's one answer over triangle `id`, where it was decided.
    fn uniform_of(&self, id: u32) -> Option<bool> {
        match self.uniform.get(id as usize) {
            Some(1) => Some(false),
            Some(2) => Some(true),
            _ => None,
        }
    }

    /// [`Shading::fixed`] of triangle `id`, worked out.
    fn fixed_colour(&self, id: u32) -> Option<[f32; 3]> {
        let triangle = &self.frame.triangles[id as usize];
        let item = self.item_of(triangle);
        if self.frame.is_hull(triangle) {
            let c = self.material(item).outline_color;
            return Some([c[0], c[1], c[2]]);
        }
        if let Some(view) = self.frame.options.debug {
            return self.fixed_debug_colour(view, triangle, item, self.uniform_of(id)?);
        }
        let colours = self.plain[item]?;
        self.uniform_of(id)
            .map(|lit| colours[if lit { 0 } else { 1 }])
    }

    /// [`Shading::fixed`] of a model triangle in debug view `view` whose
    /// samples all take the lit answer `lit`: the views painted by the lit
    /// test alone (`lit`, and `findings` on a triangle with no marked
    /// corner) take one colour, as [`Shading::debug_colour`] gives it.
    fn fixed_debug_colour(
        &self,
        view: DebugView,
        triangle: &ScreenTriangle,
        item: usize,
        lit: bool,
    ) -> Option<[f32; 3]> {
        match view {
            DebugView::LitMask => Some(if lit { LIT_COLOUR } else { SHADOW_COLOUR }),
            DebugView::Findings => match &self.frame.model.marks {
                // No marked corner: a mark weight of 0, no place.
                Some(m) => (self.corners(triangle).iter().all(|&i| m.vertex[i] == 0))
                    .then(|| finding_colour(lit, m.item[item], false)),
                None => Some(finding_colour(lit, 0, false)),
            },
            _ => None,
        }
    }

    /// The corners of the model triangle `triangle` was set up from.
    fn corners(&self, triangle: &ScreenTriangle) -> [usize; 3] {
        let g = &self.frame.model.geometry;
        g.triangles[self.frame.model_triangle(triangle)].map(|i| i as usize)
    }

    /// The lit test's one answer over model triangle `t`, if it has one and
    /// a fast path can use it.
    fn triangle_lit(&self, t: &ScreenTriangle) -> Option<bool> {
        let g = &self.frame.model.geometry;
        let profile = self.frame.profile;
        let corners = self.corners(t);
        let item = g.vertex_item[corners[0]] as usize;
        // Of the debug views, only those painted by the lit test use it.
        if !matches!(
            self.frame.options.debug,
            None | Some(DebugView::LitMask | DebugView::Findings)
        ) {
            return None;
        }
        let material = self.material(item);
        let channel = profile.ilm.shadow_threshold.index();
        let ilm_g = match &material.ilm {
            None => [DEFAULT_ILM[channel]; 2],
            Some(bound) => texel_range(bound, &corners.map(|i| g.uvs[i]), channel)?,
        };
        let sign = if t.front { 1.0 } else { -1.0 };
        let normals = corners.map(|i| g.normals[i] * sign);
        let shadow_offset = Vec3::from_array(corners.map(|i| self.shadow_offset(g.controls[i])));
        uniform_lit(profile, self.light.direction, normals, shadow_offset, ilm_g)
    }

    /// Always inlined: returned through memory, its weights would be read
    /// back whole after being stored one by one (a stalled load).
    #[inline(always)]
    fn surface(&self, t: &ScreenTriangle, x: u32, y: u32) -> Surface<'_> {
        let geometry = &self.frame.model.geometry;
        let [i0, i1, i2] = geometry.triangles[t.source as usize];
        Surface {
            geometry,
            corners: [i0 as usize, i1 as usize, i2 as usize],
            weights: t.barycentrics(x, y, &self.frame.clipped),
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
        let corners = self.corners(triangle);
        let item = g.vertex_item[corners[0]] as usize;
        let material = self.material(item);
        let sign = if triangle.front { 1.0 } else { -1.0 };
        let path = match self.plain[item] {
            Some(colours) => Path::Plain(colours),
            None if self.frame.options.debug.is_none() => Path::Textured,
            None => Path::General,
        };
        let uniform = self.uniform_of(id);
        let hull = hull.then(|| {
            [
                material.outline_color[0],
                material.outline_color[1],
                material.outline_color[2],
            ]
        });
        Prepared {
            id,
            triangle,
            hull,
            material,
            path,
            normals: corners.map(|i| g.normals[i] * sign),
            shadow_offset: Vec3::from_array(corners.map(|i| self.shadow_offset(g.controls[i]))),
            positions: corners.map(|i| g.positions[i]),
            uvs: [0, 1].map(|k| corners.map(|i| Vec2::from_array(g.uvs[i][k]))),
            uniform,
            taps_plan: self.taps_plans.get(item).copied().unwrap_or_default(),
        }
    }

    /// Linear RGB of sample `(x, y)` on a prepared triangle; `edge` marks a
    /// post-outline edge; `run` is what the samples of one row keep.
    /// Undebugged materials take a fast path (the same formulas, fewer
    /// lookups).
    pub(crate) fn shade_prepared(
        &self,
        p: &Prepared,
        x: u32,
        y: u32,
        edge: bool,
        run: &mut RunCache,
    ) -> [f32; 3] {
        if let Some(c) = p.hull {
            return c;
        }
        if edge {
            let c = p.material.outline_color;
            return [c[0], c[1], c[2]];
        }
        let colours = match p.path {
            Path::General => return self.shade_sample(p.id, x, y, edge),
            Path::Textured => return self.shade_textured(p, x, y, run),
            Path::Plain(colours) => colours,
        };
        if let Some(lit) = p.uniform {
            return colours[if lit { 0 } else { 1 }];
        }
        let weights = p.triangle.barycentrics(x, y, &self.frame.clipped);
        let ilm_g = DEFAULT_ILM[self.frame.profile.ilm.shadow_threshold.index()];
        let lit = self.lit_at(p, weights, ilm_g);
        colours[if lit { 0 } else { 1 }]
    }

    /// The interpolated shading normal at `weights` (as [`Surface::normal`]).
    fn normal_at(p: &Prepared, [b0, b1, b2]: [f32; 3]) -> Vec3 {
        (p.normals[0] * b0 + p.normals[1] * b1 + p.normals[2] * b2).normalize_or_zero()
    }

    /// The lit test at `weights` on a prepared triangle.
    fn lit_at(&self, p: &Prepared, weights: [f32; 3], ilm_g: f32) -> bool {
        let normal = Self::normal_at(p, weights);
        let r_vc = p.shadow_offset.dot(Vec3::from_array(weights));
        let n_dot_l = normal.dot(self.light.direction);
        self.frame.profile.is_lit(r_vc, n_dot_l, ilm_g)
    }

    /// A textured sample on the fast path: the general path's formulas (see
    /// [`Shading::shade_sample`]) with the triangle's shared data, each
    /// texture looked up once, and only the lookups the colour reads.
    fn shade_textured(&self, p: &Prepared, x: u32, y: u32, run: &mut RunCache) -> [f32; 3] {
        let weights = p.triangle.barycentrics(x, y, &self.frame.clipped);
        let uvs = Self::uvs_at(p, weights);
        self.shade_textured_at(p, (x, y), weights, &uvs, None, run)
    }

    /// Each UV set at `weights` on a prepared triangle (as [`Surface::uvs`]).
    #[inline]
    fn uvs_at(p: &Prepared, [b0, b1, b2]: [f32; 3]) -> [[f32; 2]; 2] {
        let mix = |k: usize| (p.uvs[k][0] * b0 + p.uvs[k][1] * b1 + p.uvs[k][2] * b2).to_array();
        [mix(0), mix(1)]
    }

    /// Whether a prepared triangle's samples take the textured path.
    pub(crate) fn textured(p: &Prepared) -> bool {
        p.hull.is_none() && matches!(p.path, Path::Textured)
    }

    /// [`Shading::shade_prepared`] of the samples `(x0 + k, y)` of a
    /// textured triangle (see [`Shading::textured`]), none a post-outline
    /// edge, into `out`: the same colours, with what the samples do not
    /// share worked out a few at a time side by side (barycentrics, UVs,
    /// the bilinear taps of the ilm), the rest sample by sample.
    pub(crate) fn shade_textured_run(
        &self,
        p: &Prepared,
        (x0, y): (u32, u32),
        out: &mut [[f32; 3]],
        run: &mut RunCache,
    ) {
        const LANES: usize = 8;
        let ilm_taps = p.material.ilm.as_ref().filter(|b| plain_bilinear(b));
        for (chunk, lanes) in out.chunks_mut(LANES).enumerate() {
            let x = x0 + (chunk * LANES) as u32;
            let weights: [[f32; 3]; LANES] = p.triangle.barycentrics_run(x, y, &self.frame.clipped);
            let mut uvs = [[[0f32; 2]; 2]; LANES];
            for (uv, &w) in uvs.iter_mut().zip(&weights).take(lanes.len()) {
                *uv = Self::uvs_at(p, w);
            }
            let mut taps = [None; LANES];
            if let Some(bound) = ilm_taps {
                for (t, uv) in taps.iter_mut().zip(&uvs).take(lanes.len()) {
                    *t = Some(first_taps(bound, uv));
                }
            }
            for (k, o) in lanes.iter_mut().enumerate() {
                *o =
                    self.shade_textured_at(p, (x + k as u32, y), weights[k], &uvs[k], taps[k], run);
            }
        }
    }

    /// [`Shading::shade_textured`] at sample `(x, y)` with its barycentrics
    /// `weights` and UV sets `uvs`, and the taps of its ilm lookup where
    /// they were worked out already. Inlined into the run's loop, so the
    /// lanes' barycentrics and UVs stay in registers.
    #[inline(always)]
    fn shade_textured_at(
        &self,
        p: &Prepared,
        (x, y): (u32, u32),
        weights: [f32; 3],
        uvs: &[[f32; 2]; 2],
        ilm_taps: Option<Taps>,
        run: &mut RunCache,
    ) -> [f32; 3] {
        let frame = self.frame;
        let (profile, options, material) = (frame.profile, frame.options, p.material);
        let [b0, b1, b2] = weights;
        let uvs = *uvs;
        let footprinted = matches!(
            options.line_filter,
            LineFilter::Area | LineFilter::Mip | LineFilter::Distance
        );
        let derivatives = if material.has_mipmaps() || footprinted {
            self.uv_derivatives(p.triangle, x, y, &uvs)
        } else {
            [[0.0; 4]; 2]
        };
        let mut taps = SharedTaps::starting_with(ilm_taps);
        let [ilm_cache, base_cache, sss_cache] = &mut run.texels;
        let mut tex = |bound: &Option<BoundTexture>,
                       shares: bool,
                       default: [f32; 4],
                       texels: &mut TexelCache| match bound {
            Some(b) => taps.lookup(b, shares, &uvs, &derivatives, texels),
            None => default,
        };
        let [ilm_shares, base_shares, sss_shares] = p.taps_plan;
        let ilm_shares = ilm_shares || ilm_taps.is_some();
        let ilm = tex(&material.ilm, ilm_shares, DEFAULT_ILM, ilm_cache);
        let lit = match p.uniform {
            Some(lit) => lit,
            None => self.lit_at(p, weights, ilm[profile.ilm.shadow_threshold.index()]),
        };
        let base = match &material.base {
            Some(_) => (Vec4::from_array(tex(&material.base, base_shares, [1.0; 4], base_cache))
                * Vec4::from_array(material.base_factor))
            .to_array(),
            None => material.base_factor,
        };
        // What the colour of a lit sample reads: the specular term's normal
        // and eye vector where ilm.R is not 0; of a shadowed one: the SSS.
        let specular = lit && ilm[profile.ilm.specular_intensity.index()] != 0.0;
        let (normal, to_eye) = if specular {
            let position = p.positions[0] * b0 + p.positions[1] * b1 + p.positions[2] * b2;
            (
                Self::normal_at(p, weights),
                (frame.camera.eye - position).normalize_or_zero(),
            )
        } else {
            (Vec3::Z, Vec3::Z)
        };
        let sample = SurfaceSample {
            normal,
            to_eye,
            shadow_offset: 0.0,
            base,
            ilm,
            sss: if lit {
                DEFAULT_SSS
            } else {
                tex(&material.sss, sss_shares, DEFAULT_SSS, sss_cache)
            },
            line_mask: self.line_mask_at(material, &uvs, ilm, &derivatives),
        };
        toon_colour(profile, &self.light, lit, &sample, options.line_colour)
    }

    /// The line mask at a sample with UV sets `uvs` and their screen
    /// `derivatives` (the area filter's footprint), `ilm` already sampled.
    fn line_mask_at(
        &self,
        material: &ShadingMaterial,
        uvs: &[[f32; 2]; 2],
        ilm: [f32; 4],
        derivatives: &[[f32; 4]; 2],
    ) -> f32 {
        let filter = self.frame.options.line_filter;
        line_mask(self.frame.profile, material, uvs, ilm, filter, derivatives)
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
        // Views of vertex data and normals read no texture.
        let reads_ilm = !matches!(
            options.debug,
            Some(
                DebugView::VertexColor(_)
                    | DebugView::Normals
                    | DebugView::OutlineNormals
                    | DebugView::OutlineWidth
            )
        );
        let ilm = if reads_ilm {
            tex(&material.ilm, &uvs, &derivatives, DEFAULT_ILM)
        } else {
            DEFAULT_ILM
        };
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
                self.line_mask_at(material, &uvs, ilm, &derivatives)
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
                    return if lit { LIT_COLOUR } else { SHADOW_COLOUR };
                }
                let (mark, place, item) = match &frame.model.marks {
                    Some(m) => s.mark(m),
                    None => (0.0, 0, 0),
                };
                if mark > 0.25 && place > 0 {
                    finding_colour(lit, place, true)
                } else {
                    finding_colour(lit, item, false)
                }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::options::RenderOptions;
    use crate::raster::rasterize;
    use crate::render_model::Model;
    use cel_profile::Profile;
    use cel_sampling::MipChain;
    use std::sync::Arc;

    /// Shades every covered sample of a frame of `model` both ways and
    /// asserts the same colour; returns how many model samples took the
    /// one-answer lit test.
    fn fast_equals_general(model: &Model, profile: &Profile, options: &RenderOptions) -> usize {
        let frame = Frame::new(model, profile, options).unwrap();
        let shading = Shading::new(&frame);
        let visibility = rasterize(frame.grid, &frame.triangles, frame.late);
        let mut decided = 0;
        // One run cache over the whole frame, row by row, as the resolve
        // keeps one per sample row: decoded texels reused between samples.
        let mut run = RunCache::default();
        for (i, &id) in visibility.ids.iter().enumerate() {
            if id == EMPTY {
                continue;
            }
            let (x, y) = (i as u32 % frame.grid.width, i as u32 / frame.grid.width);
            let prepared = shading.prepare(id);
            decided += (prepared.hull.is_none() && prepared.uniform.is_some()) as usize;
            let fast = shading.shade_prepared(&prepared, x, y, false, &mut run);
            let general = shading.shade_sample(id, x, y, false);
            assert_eq!(fast, general, "sample ({x}, {y}) on triangle {id}");
            if Shading::textured(&prepared) {
                // As one of a run of any length from here (a run's samples
                // need not be on the triangle: only the colours are compared).
                let mut out = [[0.0; 3]; 11];
                let n = 1 + (x as usize % 11);
                shading.shade_textured_run(&prepared, (x, y), &mut out[..n], &mut run);
                for (k, c) in out[..n].iter().enumerate() {
                    let alone = shading.shade_prepared(&prepared, x + k as u32, y, false, &mut run);
                    assert_eq!(*c, alone, "sample ({x} + {k}, {y}) of a run of {n}");
                }
            }
        }
        decided
    }

    #[test]
    fn debug_views_take_one_colour_a_triangle_only_where_every_sample_has_it() {
        let scene = cel_scene::Scene::load(std::path::Path::new("../../samples/character.gltf"))
            .unwrap_or_else(|e| panic!("{e}"));
        let profile = Profile::ggxrd();
        let mut model = Model::from_scene(&scene, &profile).unwrap();
        // Every eighth vertex marked, and the first item: marked and
        // unmarked corners side by side.
        let vertices = model.geometry.positions.len();
        let items = model.geometry.items.len();
        model.marks = Some(crate::findings::FindingMarks {
            vertex: (0..vertices).map(|v| (v % 8 == 0) as u8 * 4).collect(),
            item: (0..items).map(|i| (i == 0) as u8 * 3).collect(),
            ..Default::default()
        });
        for view in DebugView::ALL {
            let options = RenderOptions {
                width: 64,
                height: 64,
                ssaa: 4,
                debug: Some(view),
                ..RenderOptions::default()
            };
            let frame = Frame::new(&model, &profile, &options).unwrap();
            let shading = Shading::new(&frame);
            let visibility = rasterize(frame.grid, &frame.triangles, frame.late);
            let mut fixed = 0;
            for (i, &id) in visibility.ids.iter().enumerate() {
                let Some(colour) = (id != EMPTY).then(|| shading.fixed(id)).flatten() else {
                    continue;
                };
                let (x, y) = (i as u32 % frame.grid.width, i as u32 / frame.grid.width);
                let general = shading.shade_sample(id, x, y, false);
                assert_eq!(colour, general, "{view:?}: sample ({x}, {y})");
                fixed += !frame.is_hull(&frame.triangles[id as usize]) as usize;
            }
            let by_lit = matches!(view, DebugView::LitMask | DebugView::Findings);
            assert_eq!(
                fixed > 1000,
                by_lit,
                "{view:?}: {fixed} samples of one colour"
            );
        }
    }

    #[test]
    fn textured_fast_path_shades_every_sample_like_the_general_path() {
        let scene = cel_scene::Scene::load(std::path::Path::new("../../samples/character.gltf"))
            .unwrap_or_else(|e| panic!("{e}"));
        for name in Profile::builtin_names() {
            let profile = Profile::builtin(name).unwrap();
            let mut model = Model::from_scene(&scene, &profile).unwrap();
            let options = RenderOptions {
                width: 64,
                height: 64,
                ssaa: 4,
                ..RenderOptions::default()
            };
            let decided = fast_equals_general(&model, &profile, &options);
            assert!(
                decided > 1000,
                "{name}: {decided} samples decided per triangle"
            );
            // Mip-mapped textures and the area line filter: derivatives on
            // the fast path too.
            for material in &mut model.materials {
                for bound in [&mut material.base, &mut material.ilm, &mut material.sss]
                    .into_iter()
                    .flatten()
                {
                    bound.mips = Some(Arc::new(MipChain::new(&bound.texture)));
                }
            }
            let area = RenderOptions {
                line_filter: LineFilter::Area,
                ..options.clone()
            };
            fast_equals_general(&model, &profile, &area);
        }
    }
}
