//! UV islands over every primitive sampling one image: two triangles are in
//! one island when they share a corner that is one place on the model (the
//! same world position, within the profile's `seam_position` share of the
//! triangles' extent) and one place in the texture (the same texel
//! coordinates, to 1/256 texel), so a hard edge or a split between
//! primitives keeps an island whole while a UV seam separates two. Islands
//! that cover the same texel centre (stacked, mirrored or instanced UVs)
//! are merged into one group: they are meant to show the same texels.

use cel_profile::Profile;

use super::footprint::{inside, Level};
use super::triangles::TriangleSet;

/// Union–find over triangle indices.
struct Sets(Vec<u32>);

impl Sets {
    fn new(n: usize) -> Self {
        Sets((0..n as u32).collect())
    }

    fn find(&mut self, mut i: u32) -> u32 {
        while self.0[i as usize] != i {
            let parent = self.0[self.0[i as usize] as usize];
            self.0[i as usize] = parent;
            i = parent;
        }
        i
    }

    fn union(&mut self, a: u32, b: u32) {
        let (a, b) = (self.find(a), self.find(b));
        // The smaller root wins, so the result does not depend on the order of unions.
        if a != b {
            let (low, high) = (a.min(b), a.max(b));
            self.0[high as usize] = low;
        }
    }
}

/// The world cell size that counts as one place: the profile's share of the
/// diagonal of the triangles' bounds.
fn cell_size(set: &TriangleSet, profile: &Profile) -> f64 {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in set.triangles.iter().flat_map(|t| t.world) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k] as f64);
            hi[k] = hi[k].max(p[k] as f64);
        }
    }
    let diagonal = (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f64>().sqrt();
    (profile.tolerances.seam_position as f64 * diagonal).max(f64::MIN_POSITIVE)
}

/// A corner as one place on the model (world cell) and one in the texture (1/256 texel).
type CornerKey = ([i64; 3], [i64; 2]);

/// The group of every triangle of `set` (the lowest triangle index in it).
pub fn groups(set: &TriangleSet, profile: &Profile) -> Vec<u32> {
    let n = set.triangles.len();
    let mut sets = Sets::new(n);
    let cell = cell_size(set, profile);
    // Every corner by (place, texel); runs of equal keys are one UV vertex.
    let mut corners: Vec<(CornerKey, u32)> = set
        .triangles
        .iter()
        .enumerate()
        .flat_map(|(i, t)| {
            (0..3).map(move |k| {
                let place = t.world[k].map(|c| (c as f64 / cell).round() as i64);
                let texel = t.texel[k].map(|c| (c * 256.0).round() as i64);
                ((place, texel), i as u32)
            })
        })
        .collect();
    corners.sort_unstable();
    for pair in corners.windows(2) {
        if pair[0].0 == pair[1].0 {
            sets.union(pair[0].1, pair[1].1);
        }
    }
    // Stacked islands: the first triangle covering each texel centre.
    let level = Level::base(set.size);
    let mut owner = vec![u32::MAX; level.texels()];
    for (i, t) in set.triangles.iter().enumerate() {
        let wrap = set.uses[t.usage].sampling.wrap;
        inside(&t.texel, &level, wrap, |texel| {
            let cell = &mut owner[texel];
            if *cell == u32::MAX {
                *cell = i as u32;
            } else {
                sets.union(*cell, i as u32);
            }
        });
    }
    (0..n as u32).map(|i| sets.find(i)).collect()
}
