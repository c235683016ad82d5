//! Rendering a layout's line ink, and what `lines check` says of it.

use cel_lines::check::check_primitive;
use cel_lines::LineMask;
use cel_preview::geometry::Geometry;
use cel_preview::materials::BoundTexture;
use cel_preview::{render, Camera, Image, LineFilter, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::{srgb_to_linear, Texture, Wrap};
use cel_scene::Primitive;
use glam::{Vec2, Vec3};

use crate::measure::project;

/// A line mask: which texels are ink.
pub struct Mask {
    /// Width, texels.
    pub width: u32,
    /// Height, texels.
    pub height: u32,
    ink: Vec<bool>,
}

impl Mask {
    /// A `width`×`height` mask with ink where `ink(x, y)`.
    pub fn new(width: u32, height: u32, ink: impl Fn(u32, u32) -> bool) -> Mask {
        let ink = (0..width * height)
            .map(|i| ink(i % width, i / width))
            .collect();
        Mask { width, height, ink }
    }

    fn at(&self, x: u32, y: u32) -> bool {
        self.ink[(y * self.width + x) as usize]
    }

    /// The ilm with this mask in its alpha (0 ink, 1 paper).
    fn ilm(&self) -> Texture {
        Texture::from_fn(self.width, self.height, |x, y| {
            [0.0, 0.5, 0.0, if self.at(x, y) { 0.0 } else { 1.0 }]
        })
    }

    /// The codes `lines check` gives `primitive`'s UV set 0 over this mask
    /// (the texture rule first, then the layout's), with the count in each
    /// finding's `values` under `count` where it has one.
    pub fn check(&self, primitive: &Primitive) -> Vec<(String, Option<u64>)> {
        let mut mask = LineMask::filled(self.width, self.height, 1.0);
        for y in 0..self.height {
            for x in 0..self.width {
                if self.at(x, y) {
                    mask.set(x, y, 0.0);
                }
            }
        }
        let runs = mask.runs();
        let profile = Profile::ggxrd();
        let mut findings = cel_lines::check::check_texture(&runs, "");
        findings.extend(
            check_primitive(primitive, 0, &runs, &profile).expect("a small layout is checked"),
        );
        findings
            .into_iter()
            .filter(|f| f.severity != cel_report::Severity::Info)
            .map(|f| {
                let count = f.values.as_ref().and_then(|v| {
                    ["texels", "triangles", "lineEnds"]
                        .iter()
                        .find_map(|k| v[*k].as_u64())
                });
                (f.code, count)
            })
            .collect()
    }
}

/// A frame of line ink.
pub struct LineFrame {
    /// The frame as shown.
    pub picture: Image,
    /// Per pixel, the share of ink (0 paper, 1 ink).
    pub ink: Vec<f32>,
    /// The camera.
    pub camera: Camera,
}

impl LineFrame {
    /// Ink at `p` (pixels), bilinear between pixel centres.
    pub fn at(&self, p: Vec2) -> f32 {
        let (w, h) = (self.picture.width as i64, self.picture.height as i64);
        let q = p - Vec2::splat(0.5);
        let (x0, y0) = (q.x.floor(), q.y.floor());
        let (fx, fy) = (q.x - x0, q.y - y0);
        let v = |x: i64, y: i64| {
            if x < 0 || y < 0 || x >= w || y >= h {
                0.0
            } else {
                self.ink[(y * w + x) as usize]
            }
        };
        let (x, y) = (x0 as i64, y0 as i64);
        let top = v(x, y) * (1.0 - fx) + v(x + 1, y) * fx;
        let bottom = v(x, y + 1) * (1.0 - fx) + v(x + 1, y + 1) * fx;
        top * (1.0 - fy) + bottom * fy
    }

    /// Where `world` lands, pixels.
    pub fn project(&self, world: Vec3) -> Vec2 {
        project(&self.camera, world, self.picture.width, self.picture.height)
    }

    /// The line's profile across it at `station` along the unit `normal`,
    /// `reach` px each side, every 0.1 px: (width, centre offset) in px.
    pub fn across(&self, station: Vec2, normal: Vec2, reach: f32) -> (f32, f32) {
        let steps = (reach * 10.0) as i32;
        let (mut sum, mut moment) = (0.0, 0.0);
        for k in -steps..=steps {
            let s = k as f32 * 0.1;
            let v = self.at(station + normal * s) * 0.1;
            sum += v;
            moment += v * s;
        }
        (sum, if sum > 1e-6 { moment / sum } else { 0.0 })
    }
}

fn red(model: &Model, options: &RenderOptions) -> (Image, Vec<f32>) {
    let image = render(model, &Profile::ggxrd(), options).expect("a stability scene renders");
    let red = image
        .rgba
        .chunks_exact(4)
        .map(|p| srgb_to_linear(p[0] as f32 / 255.0))
        .collect();
    (image, red)
}

/// `primitive` with `mask` as its ilm (clamped at its edges) under `filter`
/// on a `size`² frame seen from `distance` at yaw `yaw_deg`.
pub fn line_frame(
    primitive: &Primitive,
    mask: &Mask,
    filter: LineFilter,
    size: u32,
    distance: f32,
    yaw_deg: f32,
) -> LineFrame {
    let profile = Profile::ggxrd();
    let geometry = Geometry::from_primitives(std::slice::from_ref(primitive), &profile);
    let with = |texture: Texture| {
        let mut m = Model::from_geometry(geometry.clone());
        m.default_material.ilm = Some(BoundTexture::new(texture, Wrap::Clamp, Wrap::Clamp));
        m
    };
    let mut options = RenderOptions {
        width: size,
        height: size,
        ssaa: 4,
        outline: OutlineMode::None,
        line_filter: filter,
        ..RenderOptions::default()
    };
    options.camera.distance = Some(distance);
    options.camera.yaw_deg = yaw_deg;
    let (picture, frame) = red(&with(mask.ilm()), &options);
    let (_, paper) = red(&with(Mask::new(1, 1, |_, _| false).ilm()), &options);
    let (_, full) = red(&with(Mask::new(1, 1, |_, _| true).ilm()), &options);
    let ink = cel_preview::inner_lines::ink_coverage(&frame, &paper, &full);
    let model = with(mask.ilm());
    LineFrame {
        picture,
        ink,
        camera: cel_preview::frame_camera(&model, &options).expect("triangles"),
    }
}

/// The filter's name as `--line-filter` spells it.
pub fn filter_name(filter: LineFilter) -> &'static str {
    match filter {
        LineFilter::Nearest => "nearest",
        LineFilter::Bilinear => "bilinear",
        LineFilter::Area => "area",
        LineFilter::Mip => "mip",
        LineFilter::Distance => "distance",
    }
}
