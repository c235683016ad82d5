//! A frame read as outline ink. Each scene is rendered three times with
//! the same camera and light: with its outline (the picture), without it
//! over the same background (the paper), and without it over a transparent
//! background (the model's coverage). The outline colour is black, so a
//! pixel's ink, the share of it the outline covers, is `1 − frame / paper`
//! in linear light; summed across a line it is the line's width in pixels.

use cel_preview::{frame_camera, render, Camera, Image, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::srgb_to_linear;
use glam::{Vec2, Vec3};

/// The outline colour every stability scene draws with: black, so ink is a
/// plain ratio to the paper.
pub const INK: [f32; 4] = [0.0, 0.0, 0.0, 1.0];

/// A rendered frame, its ink and its coverage.
pub struct InkFrame {
    /// The frame with its outline, as a person sees it.
    pub picture: Image,
    /// Per pixel, row-major: the share the outline covers (0 to 1).
    pub ink: Vec<f32>,
    /// Per pixel: the share the model itself covers (0 to 1).
    pub coverage: Vec<f32>,
    /// The camera the frame was seen through.
    pub camera: Camera,
}

fn red(image: &Image) -> Vec<f32> {
    image
        .rgba
        .chunks_exact(4)
        .map(|p| srgb_to_linear(p[0] as f32 / 255.0))
        .collect()
}

impl InkFrame {
    /// Renders `model` at `options` (its outline mode as given) and reads
    /// the ink against the same frame without an outline, and the coverage
    /// of `silhouette` (the model itself, or a double-sided twin of a card
    /// seen from behind, which covers nothing itself); without one the
    /// coverage reads 0 everywhere and is not rendered.
    pub fn render(
        model: &Model,
        silhouette: Option<&Model>,
        profile: &Profile,
        options: &RenderOptions,
    ) -> InkFrame {
        let picture = render(model, profile, options).expect("a stability scene renders");
        let plain = RenderOptions {
            outline: OutlineMode::None,
            ..options.clone()
        };
        let paper = render(model, profile, &plain).expect("a stability scene renders");
        let mut clear = plain.clone();
        clear.background[3] = 0.0;
        let coverage = match silhouette {
            Some(s) => render(s, profile, &clear)
                .expect("a stability scene renders")
                .rgba
                .chunks_exact(4)
                .map(|p| p[3] as f32 / 255.0)
                .collect(),
            None => vec![0.0; paper.rgba.len() / 4],
        };
        let (frame, paper) = (red(&picture), red(&paper));
        let ink = frame
            .iter()
            .zip(&paper)
            .map(|(f, p)| {
                if *p > 0.02 {
                    (1.0 - f / p).clamp(0.0, 1.0)
                } else {
                    0.0
                }
            })
            .collect();
        InkFrame {
            camera: frame_camera(model, options).expect("a stability scene has triangles"),
            picture,
            ink,
            coverage,
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.picture.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.picture.height
    }

    fn value(&self, values: &[f32], x: i64, y: i64) -> f32 {
        let (w, h) = (self.width() as i64, self.height() as i64);
        if x < 0 || y < 0 || x >= w || y >= h {
            0.0
        } else {
            values[(y * w + x) as usize]
        }
    }

    /// Ink at `p` (pixels, the frame's top left at 0), bilinear between
    /// pixel centres.
    pub fn ink_at(&self, p: Vec2) -> f32 {
        let q = p - Vec2::splat(0.5);
        let (x0, y0) = (q.x.floor(), q.y.floor());
        let (fx, fy) = (q.x - x0, q.y - y0);
        let (x, y) = (x0 as i64, y0 as i64);
        let at = |i: i64, j: i64| self.value(&self.ink, i, j);
        let top = at(x, y) * (1.0 - fx) + at(x + 1, y) * fx;
        let bottom = at(x, y + 1) * (1.0 - fx) + at(x + 1, y + 1) * fx;
        top * (1.0 - fy) + bottom * fy
    }

    /// The ink summed along a ray of `length` pixels from `from` along the
    /// unit `direction`: a line's width where the ray crosses it square.
    pub fn ink_along(&self, from: Vec2, direction: Vec2, length: f32) -> f32 {
        const STEP: f32 = 0.05;
        (0..(length / STEP) as u32)
            .map(|k| self.ink_at(from + direction * (k as f32 * STEP)) * STEP)
            .sum()
    }

    /// All the ink of the frame, in pixels.
    pub fn total_ink(&self) -> f32 {
        self.ink.iter().sum()
    }

    /// The ink on pixels the model covers (at least half), in pixels.
    pub fn ink_inside(&self) -> f32 {
        self.ink
            .iter()
            .zip(&self.coverage)
            .filter(|(_, c)| **c >= 0.5)
            .map(|(i, _)| i)
            .sum()
    }

    /// Pixels the model covers (its coverage summed).
    pub fn covered(&self) -> f32 {
        self.coverage.iter().sum()
    }

    /// The length of the model's silhouette in pixels: the coverage's
    /// gradient summed over the frame (central differences).
    pub fn silhouette_length(&self) -> f32 {
        let (w, h) = (self.width() as i64, self.height() as i64);
        let c = |x, y| self.value(&self.coverage, x, y);
        let mut sum = 0.0;
        for y in 0..h {
            for x in 0..w {
                let gx = 0.5 * (c(x + 1, y) - c(x - 1, y));
                let gy = 0.5 * (c(x, y + 1) - c(x, y - 1));
                sum += (gx * gx + gy * gy).sqrt();
            }
        }
        sum
    }

    /// The pixels outside the model (coverage under a half) whose centre
    /// lies within `reach` pixels of the centre of a covered pixel: the
    /// band just outside the silhouette, where any outline at least
    /// `reach` wide must draw.
    pub fn band(&self, reach: f32) -> Vec<[u32; 2]> {
        let (w, h) = (self.width() as i64, self.height() as i64);
        let r = reach.ceil() as i64;
        let inside = |x: i64, y: i64| self.value(&self.coverage, x, y) >= 0.5;
        let mut out = Vec::new();
        for y in 0..h {
            for x in 0..w {
                if inside(x, y) {
                    continue;
                }
                let near = (-r..=r).any(|j| {
                    (-r..=r)
                        .any(|i| ((i * i + j * j) as f32).sqrt() <= reach && inside(x + i, y + j))
                });
                if near {
                    out.push([x as u32, y as u32]);
                }
            }
        }
        out
    }

    /// Of `pixels`, those with less than half ink: gaps in a line.
    pub fn gaps(&self, pixels: &[[u32; 2]]) -> usize {
        pixels
            .iter()
            .filter(|[x, y]| self.ink[(*y * self.width() + *x) as usize] < 0.5)
            .count()
    }

    /// Where `world` lands on the frame, in pixels.
    pub fn project(&self, world: Vec3) -> Vec2 {
        project(&self.camera, world, self.width(), self.height())
    }

    /// World units per pixel across the view axis at view depth `depth`.
    pub fn world_per_pixel(&self, depth: f32) -> f32 {
        2.0 * depth * (self.camera.fov * 0.5).tan() / self.height() as f32
    }
}

/// Eight sub-pixel pans of the picture, spread over the pixel in both
/// directions (x in eighths, y in a shuffled order of eighths).
pub fn pans() -> [Vec2; 8] {
    std::array::from_fn(|k| Vec2::new(k as f32 / 8.0, ((3 * k) % 8) as f32 / 8.0))
}

/// The mean of `read` over the frames of `model` at the eight [`pans`]
/// (each given the frame and the pan in pixels), and the frame at the
/// first pan (none): a line's width measured on one row of pixels moves
/// in steps of a sample, and the mean over pans is steady to a small
/// fraction of that.
pub fn over_pans(
    model: &Model,
    profile: &Profile,
    options: &RenderOptions,
    read: impl Fn(&InkFrame, Vec2) -> f32,
) -> (f32, InkFrame) {
    let mut first = None;
    let mut sum = 0.0;
    for pan in pans() {
        let o = RenderOptions {
            pixel_shift: pan.to_array(),
            ..options.clone()
        };
        let frame = InkFrame::render(model, None, profile, &o);
        sum += read(&frame, pan);
        first.get_or_insert(frame);
    }
    (sum / 8.0, first.expect("eight pans"))
}

/// Where `world` lands on a `width`×`height` frame seen by `camera`, in pixels.
pub fn project(camera: &Camera, world: Vec3, width: u32, height: u32) -> Vec2 {
    let clip = camera.view_projection * world.extend(1.0);
    Vec2::new(
        (clip.x / clip.w + 1.0) * 0.5 * width as f32,
        (1.0 - clip.y / clip.w) * 0.5 * height as f32,
    )
}

/// The profile of the stability scenes: ggxrd with a base width of 5 cm
/// instead of 3 mm, so that the standard A = 0.5 with G = 1 draws a line
/// 4 px wide on a frame 128 px tall (`outline_width_pixels`), wide enough
/// to measure losses of a fraction of it.
pub fn profile() -> Profile {
    let mut p = Profile::ggxrd();
    p.outline.width = 0.05;
    p
}

/// Options for a `size`² frame at 4 samples per pixel with the hull, seen
/// from `distance` with vertical field of view `fov_deg`, over a pale
/// background.
pub fn options(size: u32, distance: f32, fov_deg: f32) -> RenderOptions {
    let mut o = RenderOptions {
        width: size,
        height: size,
        ssaa: 4,
        outline: OutlineMode::Hull,
        background: [0.78, 0.84, 0.9, 1.0],
        ..RenderOptions::default()
    };
    o.camera.distance = Some(distance);
    o.camera.fov_deg = fov_deg;
    o
}

/// A model of `primitives` drawn with the black outline; material `k` of
/// a primitive whose `material` is `Some(k)` is `materials[k]`.
pub fn model(
    primitives: &[cel_scene::Primitive],
    materials: Vec<cel_preview::materials::ShadingMaterial>,
    profile: &Profile,
) -> Model {
    let geometry = cel_preview::geometry::Geometry::from_primitives(primitives, profile);
    let mut m = Model::from_geometry(geometry);
    m.default_material.outline_color = INK;
    m.materials = materials
        .into_iter()
        .map(|mut s| {
            s.outline_color = INK;
            s
        })
        .collect();
    m
}
