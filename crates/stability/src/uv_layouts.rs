//! UV layouts under Motomura lines (CONVENTIONS §6): what `lines check`
//! (`cel_lines::check`) reports and what the render shows.
//!
//! - **Diagonal ink**: a 45° line painted as a chain of texels, against the
//!   same line made the Motomura way, a straight texel row on a square
//!   turned 45° (its mesh rows along the line); magnified 4 px per texel.
//! - **A line ending at a seam**: a ring line round a tube that stops one
//!   texel short of the UV seam on both sides, against one drawn on across
//!   it into the gutter; seen from behind, where the seam is.
//! - **A UV fold**: a square whose middle third's UVs run backwards, over a
//!   texture with one vertical line that all three thirds' UVs cover.
//! - **A flipped island**: two squares, the second's UVs mirrored, each its
//!   own island, over a line a quarter of the way across.
//!
//! The ink a pixel shows is read against the same frame with paper and
//! with ink everywhere, so shading cancels out.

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
    let ink = (0..frame.len())
        .map(|i| {
            let range = paper[i] - full[i];
            if range > 0.05 {
                ((paper[i] - frame[i]) / range).clamp(0.0, 1.0)
            } else {
                0.0
            }
        })
        .collect();
    let model = with(mask.ilm());
    LineFrame {
        picture,
        ink,
        camera: cel_preview::frame_camera(&model, &options).expect("triangles"),
    }
}

/// The camera distance at which the square `[-1, 1]²` fills a 30° frame.
fn filling() -> f32 {
    1.0 / 15f32.to_radians().tan()
}

/// A diagonal line: how even it is along its length.
pub struct DiagonalReading {
    /// How it was made and drawn, for the page.
    pub name: String,
    /// Mean width across the line, px.
    pub width_px: f32,
    /// Standard deviation of the width along the line over its mean.
    pub width_variation: f32,
    /// RMS of the line's centre about its mean, px: the staircase.
    pub staircase_px: f32,
    /// What `lines check` reports (code, count).
    pub check: Vec<(String, Option<u64>)>,
    /// The frame.
    pub frame: LineFrame,
}

/// The texel size of the diagonal cases.
pub const DIAGONAL_TEXELS: u32 = 32;

/// The 45° line on a `size`² frame under `filter`: painted as a chain of
/// texels (`painted`) or as a texel row mapped onto the diagonal.
pub fn diagonal(painted: bool, filter: LineFilter, size: u32) -> DiagonalReading {
    let n = DIAGONAL_TEXELS;
    let mut square = cel_preview::shapes::textured_square(4);
    let mask = if painted {
        Mask::new(n, n, |x, y| x == y)
    } else {
        // The row through the middle, the square and its mesh rows turned
        // 45° so the row runs from the top left to the bottom right on
        // screen, along mesh edges.
        let turn = glam::Quat::from_rotation_z(-std::f32::consts::FRAC_PI_4);
        for p in &mut square.positions {
            *p = (turn * Vec3::from(*p)).to_array();
        }
        Mask::new(n, n, |_, y| y == n / 2)
    };
    let frame = line_frame(&square, &mask, filter, size, filling(), 0.0);
    let along = Vec2::new(1.0, 1.0).normalize();
    let normal = Vec2::new(1.0, -1.0).normalize();
    let from = frame.project(Vec3::new(-0.6, 0.6, 0.0));
    let to = frame.project(Vec3::new(0.6, -0.6, 0.0));
    let length = (to - from).length();
    let stations: Vec<(f32, f32)> = (0..(length * 4.0) as u32)
        .map(|k| frame.across(from + along * (k as f32 * 0.25), normal, 8.0))
        .collect();
    let k = stations.len() as f32;
    let width = stations.iter().map(|s| s.0).sum::<f32>() / k;
    let centre = stations.iter().map(|s| s.1).sum::<f32>() / k;
    let spread = |f: &dyn Fn(&(f32, f32)) -> f32, mean: f32| {
        (stations.iter().map(|s| (f(s) - mean).powi(2)).sum::<f32>() / k).sqrt()
    };
    DiagonalReading {
        name: format!(
            "{}, {}",
            if painted {
                "painted diagonal"
            } else {
                "row mapped onto the diagonal"
            },
            filter_name(filter)
        ),
        width_px: width,
        width_variation: spread(&|s| s.0, width) / width,
        staircase_px: spread(&|s| s.1, centre),
        check: mask.check(&square),
        frame,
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

/// A ring line at the UV seam of a tube.
pub struct SeamReading {
    /// Whether the line stops short of the seam.
    pub stops: bool,
    /// Pixels along the line where it shows under half its ink.
    pub gap_px: f32,
    /// What two texels at the seam measure on screen, px.
    pub two_texels_px: f32,
    /// What `lines check` reports.
    pub check: Vec<(String, Option<u64>)>,
    /// The frame.
    pub frame: LineFrame,
}

/// The tube's texture: 64 × 16 texels, its island from column 2 to 62 and
/// row 2 to 14, the line in row 8.
const TUBE: [u32; 2] = [64, 16];
const SEGMENTS: u32 = 48;

/// A tube of radius 0.5 and height 1 about the y axis, its UV seam at the
/// back (−Z), rows on the line's texel edges.
fn tube() -> Primitive {
    let rows = [2.0f32, 5.0, 8.0, 9.0, 11.0, 14.0];
    let (mut positions, mut normals, mut uvs, mut indices) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for &row in &rows {
        let y = 0.5 - (row - 2.0) / 12.0;
        for s in 0..=SEGMENTS {
            let phi = std::f32::consts::PI + std::f32::consts::TAU * s as f32 / SEGMENTS as f32;
            let out = Vec3::new(phi.sin(), 0.0, phi.cos());
            positions.push((out * 0.5 + Vec3::Y * y).to_array());
            normals.push(out.to_array());
            let u = (2.0 + 60.0 * s as f32 / SEGMENTS as f32) / TUBE[0] as f32;
            uvs.push([u, row / TUBE[1] as f32]);
        }
    }
    let ring = SEGMENTS + 1;
    for r in 0..rows.len() as u32 - 1 {
        for s in 0..SEGMENTS {
            let (a, b) = (r * ring + s, r * ring + s + 1);
            let (c, d) = (a + ring, b + ring);
            indices.extend([a, c, d, a, d, b]);
        }
    }
    let mut p = Primitive::from_positions(positions);
    p.normals = Some(normals);
    p.texcoords = vec![uvs];
    p.indices = Some(indices);
    p
}

/// The ring line on a `size`² frame, stopping a texel short of the seam
/// on both sides (`stops`) or drawn across it into the gutter.
pub fn seam(stops: bool, size: u32) -> SeamReading {
    let tube = tube();
    let (first, last) = if stops { (3, 61) } else { (0, TUBE[0]) };
    let mask = Mask::new(TUBE[0], TUBE[1], |x, y| {
        y == 8 && (first..last).contains(&x)
    });
    let frame = line_frame(&tube, &mask, LineFilter::Bilinear, size, 3.5, 180.0);
    // The line's ink summed down each pixel column across it, along the
    // middle of the frame where the seam faces the eye.
    let top = frame.project(Vec3::new(0.0, 0.05, -0.5));
    let bottom = frame.project(Vec3::new(0.0, -0.15, -0.5));
    let column = |x: f32| -> f32 {
        let mut sum = 0.0;
        let mut y = top.y;
        while y < bottom.y {
            sum += frame.at(Vec2::new(x, y)) * 0.1;
            y += 0.1;
        }
        sum
    };
    let centre = frame.project(Vec3::new(0.0, 0.0, -0.5)).x;
    let full = column(centre + 20.0).max(column(centre - 20.0));
    let mut gap = 0.0;
    let mut x = centre - 15.0;
    while x < centre + 15.0 {
        if column(x) < 0.5 * full {
            gap += 0.1;
        }
        x += 0.1;
    }
    // A texel at the seam: the tube's circumference over the island's 60 texels.
    let texel = std::f32::consts::TAU * 0.5 / 60.0;
    let two_texels_px = frame.project(Vec3::new(texel, 0.0, -0.5)).x - centre;
    SeamReading {
        stops,
        gap_px: gap,
        two_texels_px: 2.0 * two_texels_px.abs(),
        check: mask.check(&tube),
        frame,
    }
}

/// A layout that draws one texture line in more or other places.
pub struct PlacesReading {
    /// Lines crossed along the middle row of the square(s).
    pub lines_seen: usize,
    /// Where each line crosses, as a share of its square's width from its left.
    pub positions: Vec<f32>,
    /// What `lines check` reports.
    pub check: Vec<(String, Option<u64>)>,
    /// The frame.
    pub frame: LineFrame,
}

/// The runs of ink over a half along the row `y` of `frame` from `x0` to
/// `x1`: each run's centre as a share of `[x0, x1]`.
fn runs_along(frame: &LineFrame, y: f32, x0: f32, x1: f32) -> Vec<f32> {
    let (mut out, mut start) = (Vec::new(), None);
    let mut x = x0;
    while x <= x1 {
        let inked = frame.at(Vec2::new(x, y)) > 0.5;
        match (inked, start) {
            (true, None) => start = Some(x),
            (false, Some(s)) => {
                out.push(((s + x) / 2.0 - x0) / (x1 - x0));
                start = None;
            }
            _ => {}
        }
        x += 0.1;
    }
    out
}

/// The square `[-1, 1]²` in three columns of quads whose UVs run 0.2 →
/// 0.6 → 0.4 → 0.8 across (`folded`) or 0.2 → 0.8 evenly, over a line
/// at texel column 16 of 32 (u 0.5 to 0.53), on a `size`² frame.
pub fn fold(folded: bool, size: u32) -> PlacesReading {
    let us: [f32; 4] = if folded {
        [0.2, 0.6, 0.4, 0.8]
    } else {
        [0.2, 0.4, 0.6, 0.8]
    };
    let (rows, cols) = (4u32, 3u32);
    let (mut positions, mut uvs, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..=rows {
        for (i, &u) in us.iter().enumerate() {
            let (x, y) = (
                -1.0 + 2.0 * i as f32 / cols as f32,
                1.0 - 2.0 * j as f32 / rows as f32,
            );
            positions.push([x, y, 0.0]);
            uvs.push([u, j as f32 / rows as f32]);
        }
    }
    let w = cols + 1;
    for j in 0..rows {
        for i in 0..cols {
            let (a, b, c, d) = (
                j * w + i,
                j * w + i + 1,
                (j + 1) * w + i,
                (j + 1) * w + i + 1,
            );
            indices.extend([c, d, b, c, b, a]);
        }
    }
    let count = positions.len();
    let mut square = Primitive::from_positions(positions);
    square.normals = Some(vec![[0.0, 0.0, 1.0]; count]);
    square.texcoords = vec![uvs];
    square.indices = Some(indices);
    let mask = Mask::new(32, 32, |x, _| x == 16);
    let frame = line_frame(&square, &mask, LineFilter::Bilinear, size, filling(), 0.0);
    let left = frame.project(Vec3::new(-1.0, 0.0, 0.0));
    let right = frame.project(Vec3::new(1.0, 0.0, 0.0));
    let positions = runs_along(&frame, left.y, left.x, right.x);
    PlacesReading {
        lines_seen: positions.len(),
        positions,
        check: mask.check(&square),
        frame,
    }
}

/// Two squares side by side, each its own island over the whole texture,
/// the right one's UVs mirrored across (`mirrored`), over a line at texel
/// column 8 of 32 (u 0.25 to 0.28), on a `size`² frame.
pub fn flipped_island(mirrored: bool, size: u32) -> PlacesReading {
    let mut pair = Primitive::from_positions(Vec::new());
    let (mut positions, mut uvs, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    for (k, offset) in [-0.55f32, 0.55].into_iter().enumerate() {
        let base = positions.len() as u32;
        for (x, y) in [(-0.5f32, 0.5f32), (0.5, 0.5), (0.5, -0.5), (-0.5, -0.5)] {
            positions.push([x + offset, y, 0.0]);
            let u = x + 0.5;
            let u = if k == 1 && mirrored { 1.0 - u } else { u };
            uvs.push([u, 0.5 - y]);
        }
        indices.extend([base + 3, base + 2, base + 1, base + 3, base + 1, base]);
    }
    let count = positions.len();
    pair.positions = positions;
    pair.normals = Some(vec![[0.0, 0.0, 1.0]; count]);
    pair.texcoords = vec![uvs];
    pair.indices = Some(indices);
    let mask = Mask::new(32, 32, |x, _| x == 8);
    let frame = line_frame(&pair, &mask, LineFilter::Bilinear, size, filling(), 0.0);
    let mut positions = Vec::new();
    for offset in [-0.55f32, 0.55] {
        let l = frame.project(Vec3::new(offset - 0.5, 0.0, 0.0));
        let r = frame.project(Vec3::new(offset + 0.5, 0.0, 0.0));
        positions.extend(runs_along(&frame, l.y, l.x, r.x));
    }
    PlacesReading {
        lines_seen: positions.len(),
        positions,
        check: mask.check(&pair),
        frame,
    }
}
