//! The triangles that sample one image, in its texel space (`x = u·W`,
//! `y = v·H` after the reference's `KHR_texture_transform`), each with the
//! highest mip level its sampler reads for it. The level is OpenGL's level
//! of detail (`cel_sampling::level_of_detail`) of the triangle seen face-on
//! at the profile's farthest target distance: the texels one pixel spans
//! along the triangle's most minified direction (the larger singular value
//! of its texel-per-world gradient, in world units placed as the renderer
//! places them). Trilinear filtering reads that level rounded up; a sampler
//! without mipmaps reads level 0 only. Triangles with no area on the model
//! are never drawn, and ones with non-finite coordinates cannot be placed:
//! both are left out.

use cel_profile::formulas::world_to_pixels;
use cel_profile::Profile;
use cel_scene::Scene;

use super::uses::TextureUse;

/// One drawn triangle in the image's texel space.
#[derive(Debug, Clone, PartialEq)]
pub struct TexelTriangle {
    /// Index of its use in the image's list of uses.
    pub usage: usize,
    /// Triangle index in its primitive.
    pub index: usize,
    /// Corners in texels.
    pub texel: [[f64; 2]; 3],
    /// Corners on the model, in world units.
    pub world: [[f32; 3]; 3],
    /// The highest mip level the sampler reads for it.
    pub level: u32,
}

/// Every drawn triangle sampling one image.
#[derive(Debug, Clone)]
pub struct TriangleSet<'u, 's> {
    /// The image's uses, as [`TexelTriangle::usage`] indexes them.
    pub uses: &'u [TextureUse<'s>],
    /// The image's width and height in texels.
    pub size: (u32, u32),
    /// The triangles, use by use, in triangle order.
    pub triangles: Vec<TexelTriangle>,
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f64; 3] {
    [0, 1, 2].map(|k| a[k] as f64 - b[k] as f64)
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The larger singular value of the gradient of the texel coordinates over
/// the triangle (texels per world unit along its most minified direction),
/// or `None` for a triangle without area on the model.
pub fn texels_per_world(texel: &[[f64; 2]; 3], world: &[[f32; 3]; 3]) -> Option<f64> {
    let (e1, e2) = (sub(world[1], world[0]), sub(world[2], world[0]));
    let n = cross(e1, e2);
    let n2 = dot(n, n);
    if n2 <= 0.0 || !n2.is_finite() {
        return None;
    }
    // ∇f = (Δf₁ (e₂ × n) + Δf₂ (n × e₁)) / |n|² for a linear f over the triangle.
    let (a, b) = (cross(e2, n), cross(n, e1));
    let gradient = |k: usize| {
        let (d1, d2) = (texel[1][k] - texel[0][k], texel[2][k] - texel[0][k]);
        [0, 1, 2].map(|c| (d1 * a[c] + d2 * b[c]) / n2)
    };
    let (gx, gy) = (gradient(0), gradient(1));
    let (xx, yy, xy) = (dot(gx, gx), dot(gy, gy), dot(gx, gy));
    let trace = xx + yy;
    let largest = 0.5 * (trace + ((xx - yy).powi(2) + 4.0 * xy * xy).sqrt());
    largest.is_finite().then(|| largest.sqrt())
}

impl<'u, 's> TriangleSet<'u, 's> {
    /// The drawn triangles of every use of a `size` image.
    pub fn new(
        scene: &Scene,
        profile: &Profile,
        uses: &'u [TextureUse<'s>],
        size: (u32, u32),
    ) -> Self {
        let target = &profile.target;
        let far = target.distances.iter().copied().fold(0.0f32, f32::max);
        let pixel = 1.0
            / world_to_pixels(
                1.0,
                far,
                target.fov_deg.to_radians(),
                target.resolution[1] as f32,
            ) as f64;
        let levels = cel_sampling::mip_levels(size.0, size.1);
        let (w, h) = (size.0 as f64, size.1 as f64);
        let mut triangles = Vec::new();
        for (usage, u) in uses.iter().enumerate() {
            let placed = scene.placed_primitive(u.primitive);
            let Some(uvs) = placed.texcoord(u.texcoord as usize) else {
                continue;
            };
            for (index, corners) in placed.triangles().into_iter().enumerate() {
                let Some(uv) = corners
                    .iter()
                    .map(|&v| uvs.get(v as usize).copied())
                    .collect::<Option<Vec<_>>>()
                else {
                    continue;
                };
                let texel = [0, 1, 2].map(|k| {
                    let [s, t] = u.transform.map_or(uv[k], |m| m.apply(uv[k]));
                    [s as f64 * w, t as f64 * h]
                });
                let world = corners.map(|v| placed.positions[v as usize]);
                let finite = texel.iter().flatten().all(|c| c.is_finite())
                    && world.iter().flatten().all(|c| c.is_finite());
                let Some(density) = texels_per_world(&texel, &world).filter(|_| finite) else {
                    continue;
                };
                let level = if u.sampling.mipmaps {
                    cel_sampling::level_of_detail((density * pixel) as f32, levels).ceil() as u32
                } else {
                    0
                };
                triangles.push(TexelTriangle {
                    usage,
                    index,
                    texel,
                    world,
                    level,
                });
            }
        }
        TriangleSet {
            uses,
            size,
            triangles,
        }
    }
}
