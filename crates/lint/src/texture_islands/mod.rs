//! Where the UV islands of a scene's textures reach, for `TEXTURE_BLEED`.
//!
//! Every image sampled as a base colour, ilm, SSS or line texture is taken
//! with every primitive that samples it ([`uses`]): each triangle in the
//! image's texel space with the highest mip level its sampler uses for it
//! at the profile's farthest target distance ([`triangles`]). Triangles
//! that share a corner on the model and in UV form an island; islands that
//! cover the same texels (stacked or mirrored UVs) count as one
//! ([`islands`]). Then, level by level, every triangle claims the texels its
//! filter reads ([`footprint`]), and a texel claimed by two islands is a
//! bleed: whatever colour it holds, one island's border shows the other's.
//! Only sizes and samplers are read, never a texel value.

mod claims;
mod footprint;
mod islands;
mod triangles;
mod uses;

use std::collections::BTreeMap;

use cel_profile::Profile;
use cel_scene::Scene;

pub use claims::Bleed;
use triangles::TriangleSet;
use uses::TextureUse;

/// A triangle whose footprint reaches another island.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BleedingTriangle {
    /// Triangle index in its primitive.
    pub index: usize,
    /// Its centroid in world units.
    pub centroid: [f32; 3],
    /// The highest mip level its sampler reads for it.
    pub reads_level: u32,
    /// Its first bleed (lowest level).
    pub bleed: Bleed,
}

/// Triangles of one primitive's UV set whose footprint reaches another island.
#[derive(Debug, Clone, PartialEq)]
pub struct PrimitiveBleed {
    /// The primitive's JSON pointer.
    pub primitive: String,
    /// `n` of the `TEXCOORD_n` the textures sample.
    pub texcoord: u32,
    /// Triangle count of the primitive.
    pub triangles: usize,
    /// Each bleeding triangle, in triangle order, with its lowest-level
    /// bleed over every image.
    pub bleeding: Vec<BleedingTriangle>,
    /// The textures it bleeds in (`/textures/N`, or a sidecar file's path), sorted.
    pub textures: Vec<String>,
    /// The other primitives whose islands it meets, sorted (its own pointer
    /// when two islands of the primitive meet each other).
    pub meets: Vec<String>,
}

/// What the analysis of a scene gives.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Analysis {
    /// Per primitive and UV set, in document order.
    pub bleeds: Vec<PrimitiveBleed>,
    /// Images whose size could not be read, with the reason.
    pub not_checked: Vec<String>,
}

/// One analysed layout: the image size, its uses, the bleeding triangles
/// (index in the set, first bleed) and the triangles.
type Layout<'u, 's> = (
    (u32, u32),
    &'u [TextureUse<'s>],
    Vec<(usize, Bleed)>,
    TriangleSet<'u, 's>,
);

/// The texel places a layout's triangles may cover, at most, before the
/// analysis refuses it: this many times the texture's texels...
const PLACES_PER_TEXEL: f64 = 64.0;
/// ...plus this many per triangle. A real atlas covers its texture about
/// once; UVs that tile it thousands of times (or corrupt ones) would make
/// the texel scans cost the texture's size times the triangle count.
const PLACES_PER_TRIANGLE: f64 = 1024.0;

/// The texel places the triangles of `set` cover (each triangle's texel
/// bounding box, at most the texture a side; the whole texture for UVs not
/// finite), when that passes the bound; `None` within it.
fn beyond_bound(set: &triangles::TriangleSet, size: (u32, u32)) -> Option<f64> {
    let (w, h) = (f64::from(size.0), f64::from(size.1));
    let places: f64 = set
        .triangles
        .iter()
        .map(|t| {
            let extent = |k: usize, side: f64| {
                let lo = t.texel.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
                let hi = t
                    .texel
                    .iter()
                    .map(|p| p[k])
                    .fold(f64::NEG_INFINITY, f64::max);
                let span = hi - lo + 2.0;
                if span.is_finite() {
                    span.min(side + 2.0)
                } else {
                    side + 2.0
                }
            };
            extent(0, w) * extent(1, h)
        })
        .sum();
    let bound = PLACES_PER_TEXEL * w * h + PLACES_PER_TRIANGLE * set.triangles.len() as f64;
    (places > bound).then_some(places)
}

/// Finds the bleeding triangles of every textured primitive of `scene`.
pub fn analyse(scene: &Scene, profile: &Profile) -> Analysis {
    let mut analysis = Analysis::default();
    // (mesh, primitive index, texcoord) → what the images found.
    let mut found: BTreeMap<(usize, usize, u32), PrimitiveBleed> = BTreeMap::new();
    let by_image = uses::image_uses(scene, profile);
    // Images of one size sampled the same way (base, ilm and SSS of one
    // atlas) have the same islands: each layout is analysed once.
    let mut layouts: Vec<Layout> = Vec::new();
    for (key, image_uses) in &by_image {
        let size = match key.size(scene) {
            Ok(size) => size,
            Err(e) => {
                analysis
                    .not_checked
                    .push(format!("TEXTURE_BLEED: {}: {e}", key.name()));
                continue;
            }
        };
        let known = layouts
            .iter()
            .position(|(s, u, _, _)| *s == size && uses::same_uses(u, image_uses));
        let layout = match known {
            Some(k) => &layouts[k],
            None => {
                let set = triangles::TriangleSet::new(scene, profile, image_uses, size);
                if let Some(places) = beyond_bound(&set, size) {
                    analysis.not_checked.push(format!(
                        "TEXTURE_BLEED: {}: the UV triangles cover {places:.0} texel places, more than {}× the texture's texels plus {} a triangle (UVs that repeat the texture far beyond an atlas)",
                        key.name(),
                        PLACES_PER_TEXEL,
                        PLACES_PER_TRIANGLE
                    ));
                    continue;
                }
                let groups = islands::groups(&set, profile);
                let bleeds = claims::bleeds(&set, &groups);
                layouts.push((size, image_uses, bleeds, set));
                layouts.last().expect("just pushed")
            }
        };
        let (_, _, bleeds, set) = layout;
        for &(triangle, bleed) in bleeds {
            let t = &set.triangles[triangle];
            let u = &set.uses[t.usage];
            let other = &set.uses[set.triangles[bleed.other].usage];
            let entry = found
                .entry((u.primitive.mesh, u.primitive.index, u.texcoord))
                .or_insert_with(|| PrimitiveBleed {
                    primitive: u.primitive.pointer.clone(),
                    texcoord: u.texcoord,
                    triangles: u.primitive.triangles().len(),
                    bleeding: Vec::new(),
                    textures: Vec::new(),
                    meets: Vec::new(),
                });
            let centroid = [0, 1, 2].map(|k| (t.world[0][k] + t.world[1][k] + t.world[2][k]) / 3.0);
            entry.bleeding.push(BleedingTriangle {
                index: t.index,
                centroid,
                reads_level: t.level,
                bleed,
            });
            entry.textures.push(key.name());
            entry.meets.push(other.primitive.pointer.clone());
        }
    }
    for mut b in found.into_values() {
        // Each triangle once, with its lowest-level bleed over every image.
        b.bleeding.sort_by_key(|t| (t.index, t.bleed.level));
        b.bleeding.dedup_by_key(|t| t.index);
        for list in [&mut b.textures, &mut b.meets] {
            list.sort();
            list.dedup();
        }
        analysis.bleeds.push(b);
    }
    analysis
}

#[cfg(test)]
pub(crate) mod tests;
