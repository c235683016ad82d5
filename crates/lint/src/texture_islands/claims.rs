//! Where two islands need the same texels, level by level.
//!
//! A triangle reads every mip level from 0 up to the highest its sampler
//! uses for it ([`super::triangles`]; nearer the camera it reads the lower
//! ones). Reading level L it needs every level-0 texel under the level-L
//! texels it reads to hold its island's colour, and it needs what it reads
//! at lower levels too. So, from level 0 up, each level's texels are
//! claimed by the groups (islands, stacked ones merged) that read them
//! there and by the groups that need them from below (the claims of the
//! four texels under each, carried up). A texel read at its level and
//! claimed by two groups is a bleed: whatever it holds, one of them shows
//! the other's colour. Every triangle reading a conflicted texel bleeds; so
//! does every triangle that needs, from below, a conflicted texel read by
//! another group. Claims that meet only as needs from below meet, if at
//! all, at a lower level, where they are found.
//!
//! The cost is two footprint passes per triangle and level it reads, one
//! pass over each level's texels, and a last pass over each triangle's own
//! footprint; a level's claims are dropped once the next one is built.

use std::collections::{BTreeMap, HashMap};

use super::footprint::{reach, Level};
use super::triangles::TriangleSet;

/// No group.
const NONE: u32 = u32::MAX;

/// The groups claiming each texel of a level: the first one, and the first
/// other one where there is one (enough to tell one group from several,
/// and to name another).
struct Groups {
    first: Vec<u32>,
    second: BTreeMap<u32, u32>,
}

impl Groups {
    fn new(texels: usize) -> Self {
        Groups {
            first: vec![NONE; texels],
            second: BTreeMap::new(),
        }
    }

    fn add(&mut self, texel: usize, group: u32) {
        let first = &mut self.first[texel];
        if *first == NONE {
            *first = group;
        } else if *first != group {
            self.second.entry(texel as u32).or_insert(group);
        }
    }

    /// The claiming groups of `texel`, first and another.
    fn of(&self, texel: usize) -> [Option<u32>; 2] {
        let first = Some(self.first[texel]).filter(|&g| g != NONE);
        [first, self.second.get(&(texel as u32)).copied()]
    }
}

/// The conflicted texels of one level, with the groups reading each, and a
/// bit per texel for the quick "no" most lookups get.
struct Conflicts {
    readers: HashMap<u32, [Option<u32>; 2]>,
    bits: Vec<u64>,
}

impl Conflicts {
    fn new(readers: HashMap<u32, [Option<u32>; 2]>, texels: usize) -> Self {
        let mut bits = vec![0u64; texels.div_ceil(64)];
        for &texel in readers.keys() {
            bits[texel as usize / 64] |= 1 << (texel % 64);
        }
        Conflicts { readers, bits }
    }

    fn at(&self, texel: usize) -> Option<&[Option<u32>; 2]> {
        if self.bits[texel / 64] & (1 << (texel % 64)) == 0 {
            return None;
        }
        self.readers.get(&(texel as u32))
    }
}

/// A triangle's filter reads texels another island needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bleed {
    /// The lowest mip level where it happens.
    pub level: u32,
    /// A level-0 texel where it happens.
    pub texel: [u32; 2],
    /// A triangle (index in the set) of the other island.
    pub other: usize,
    /// This triangle reaches the texel across the texture's edge.
    pub across_edge: bool,
}

/// The filter radius of a triangle's sampler, in texels.
fn radius(set: &TriangleSet, triangle: usize) -> f64 {
    if set.uses[set.triangles[triangle].usage].sampling.nearest {
        0.5
    } else {
        1.0
    }
}

/// Calls `found` with each texel triangle `i` reads at `level`.
fn read(set: &TriangleSet, i: usize, level: &Level, found: impl FnMut(usize, bool)) {
    let t = &set.triangles[i];
    let wrap = set.uses[t.usage].sampling.wrap;
    reach(&t.texel, level, wrap, radius(set, i), found);
}

/// Every triangle of `set` that bleeds, with its first bleed (lowest
/// level), in set order; `groups[i]` is triangle i's group, the lowest
/// triangle index in it.
pub fn bleeds(set: &TriangleSet, groups: &[u32]) -> Vec<(usize, Bleed)> {
    let n = set.triangles.len();
    let mut found: Vec<Option<Bleed>> = vec![None; n];
    let top = set.triangles.iter().map(|t| t.level).max().unwrap_or(0);
    // Per level: conflicted texel → the groups reading it there.
    let mut conflicts: Vec<Conflicts> = Vec::new();
    let mut below: Option<(Level, Groups)> = None;
    for number in 0..=top {
        let level = Level::new(set.size, number);
        let readers_of = |i: &usize| set.triangles[*i].level >= number;
        let mut claims = Groups::new(level.texels());
        // Level 0 has nothing below: its claims are its reads.
        let mut reads = (number > 0).then(|| Groups::new(level.texels()));
        if let Some((lower, lower_claims)) = &below {
            for (texel, &group) in lower_claims.first.iter().enumerate() {
                if group != NONE {
                    claims.add(level.above(lower, texel), group);
                }
            }
            for (&texel, &group) in &lower_claims.second {
                claims.add(level.above(lower, texel as usize), group);
            }
        }
        for i in (0..n).filter(readers_of) {
            read(set, i, &level, |texel, _| {
                claims.add(texel, groups[i]);
                if let Some(r) = &mut reads {
                    r.add(texel, groups[i]);
                }
            });
        }
        let reads_of = |texel: usize| match &reads {
            Some(r) => r.of(texel),
            None => claims.of(texel),
        };
        let conflicted: HashMap<u32, [Option<u32>; 2]> = claims
            .second
            .keys()
            .map(|&texel| (texel, reads_of(texel as usize)))
            .filter(|(_, readers)| readers[0].is_some())
            .collect();
        if !conflicted.is_empty() {
            // Every triangle reading a conflicted texel bleeds.
            for i in (0..n).filter(readers_of) {
                if found[i].is_some() {
                    continue;
                }
                // The first conflicted texel names the bleed; any reached
                // across the edge marks it so.
                read(set, i, &level, |texel, across| {
                    if !conflicted.contains_key(&(texel as u32)) {
                        return;
                    }
                    let other = claims
                        .of(texel)
                        .into_iter()
                        .flatten()
                        .find(|&g| g != groups[i]);
                    match (&mut found[i], other) {
                        (Some(bleed), Some(_)) => bleed.across_edge |= across,
                        (None, Some(other)) => {
                            found[i] = Some(Bleed {
                                level: number,
                                texel: level.base_texel(texel),
                                other: other as usize,
                                across_edge: across,
                            })
                        }
                        (_, None) => {}
                    }
                });
            }
        }
        conflicts.push(Conflicts::new(conflicted, level.texels()));
        below = Some((level, claims));
    }
    drop(below);
    // Triangles reading lower levels: a conflicted texel above their own,
    // read there by another group.
    if conflicts.iter().skip(1).any(|c| !c.readers.is_empty()) {
        for i in 0..n {
            if found[i].is_some() {
                continue;
            }
            let t = &set.triangles[i];
            let own = Level::new(set.size, t.level);
            let mut first: Option<Bleed> = None;
            read(set, i, &own, |texel, across| {
                for number in t.level + 1..=top {
                    if first.is_some_and(|b| b.level <= number) {
                        break;
                    }
                    let level = Level::new(set.size, number);
                    let above = level.above(&own, texel);
                    let Some(readers) = conflicts[number as usize].at(above) else {
                        continue;
                    };
                    if let Some(other) = readers.iter().flatten().find(|&&g| g != groups[i]) {
                        first = Some(Bleed {
                            level: number,
                            texel: level.base_texel(above),
                            other: *other as usize,
                            across_edge: across,
                        });
                        break;
                    }
                }
            });
            found[i] = first;
        }
    }
    found
        .into_iter()
        .enumerate()
        .filter_map(|(i, b)| Some((i, b?)))
        .collect()
}
