//! What the lint looks at as one piece of vertex data: the primitives that
//! share their vertex accessors (VRM and Unity exports give every submesh of
//! a mesh the same `POSITION`, `NORMAL` and `COLOR_0` accessors and its own
//! indices), reduced to the vertices their indices reference.
//!
//! A shared accessor is one piece of data, so it gets one finding per rule,
//! naming every primitive that uses it; and a primitive that references 4 of
//! an accessor's 2479 vertices is judged on those 4, not on all of them.
//! The rules see a [`Unit`]'s primitive like any other: only its referenced
//! vertices, renumbered, with the union of the members' triangles.
//! [`Unit::source_vertex`] maps a renumbered vertex back to its accessor
//! index, which is what the findings report.

use std::borrow::Cow;

use cel_scene::{ColorSet, Mode, Primitive};

/// One piece of vertex data and the primitives that draw it.
#[derive(Debug)]
pub struct Unit<'a> {
    /// The members, in document order (one for an accessor nobody shares).
    pub members: Vec<&'a Primitive>,
    /// The primitive the rules see: the first member, reduced to the
    /// referenced vertices and carrying every member's triangles.
    pub prim: Cow<'a, Primitive>,
    /// For a reduced primitive, the accessor index of each of its vertices.
    sources: Option<Vec<u32>>,
}

impl<'a> Unit<'a> {
    /// One primitive on its own, reduced to the vertices it references.
    pub fn single(prim: &'a Primitive) -> Unit<'a> {
        Unit::of(vec![prim])
    }

    /// The members (all sharing one set of vertex accessors) as one unit.
    fn of(members: Vec<&'a Primitive>) -> Unit<'a> {
        let first = members[0];
        if !first.mode.is_triangles() {
            // Points and lines get the value rules only: every vertex counts.
            return Unit {
                members,
                prim: Cow::Borrowed(first),
                sources: None,
            };
        }
        let n = first.positions.len();
        let used = used_vertices(n, &members);
        if members.len() == 1 && used.iter().all(|&u| u) {
            // The common case, without copying the triangles.
            return Unit {
                members,
                prim: Cow::Borrowed(first),
                sources: None,
            };
        }
        let triangles: Vec<[u32; 3]> = members.iter().flat_map(|p| p.triangles()).collect();
        let sources: Vec<u32> = (0..n as u32).filter(|&v| used[v as usize]).collect();
        let mut renumber = vec![u32::MAX; n];
        for (new, &old) in sources.iter().enumerate() {
            renumber[old as usize] = new as u32;
        }
        let mut prim = reduce(first, &sources);
        prim.mode = Mode::Triangles;
        prim.indices = Some(
            triangles
                .iter()
                .flatten()
                .map(|&v| renumber[v as usize])
                .collect(),
        );
        Unit {
            members,
            prim: Cow::Owned(prim),
            sources: Some(sources),
        }
    }

    /// The accessor index of the rules' vertex `i`.
    pub fn source_vertex(&self, i: u32) -> u32 {
        self.sources.as_ref().map_or(i, |s| s[i as usize])
    }

    /// The accessor indices of the rules' vertices, where they differ.
    pub fn sources(&self) -> Option<&[u32]> {
        self.sources.as_deref()
    }

    /// True when several primitives share this unit's accessors.
    pub fn is_shared(&self) -> bool {
        self.members.len() > 1
    }
}

/// Which of `n` vertices the triangles of `members` reference (marked in
/// parallel: each mark is the same whoever writes it first).
fn used_vertices(n: usize, members: &[&Primitive]) -> Vec<bool> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicBool, Ordering};
    let used: Vec<AtomicBool> = (0..n)
        .into_par_iter()
        .map(|_| AtomicBool::new(false))
        .collect();
    for m in members {
        crate::view::triangles_of(m)
            .par_iter()
            .with_min_len(1 << 14)
            .for_each(|t| {
                for &v in t {
                    used[v as usize].store(true, Ordering::Relaxed);
                }
            });
    }
    // In place (a sequential collect into the same allocation).
    used.into_iter().map(AtomicBool::into_inner).collect()
}

/// The primitives of `primitives` grouped by the vertex accessors they
/// read (every attribute's accessor, and the topology), in the document
/// order of each group's first member.
pub fn units<'a>(primitives: impl Iterator<Item = &'a Primitive>) -> Vec<Unit<'a>> {
    let mut groups: Vec<Vec<&'a Primitive>> = Vec::new();
    let mut index: std::collections::HashMap<Vec<(String, usize)>, usize> = Default::default();
    for prim in primitives {
        match sharing_key(prim) {
            Some(key) => match index.get(&key) {
                Some(&g) => groups[g].push(prim),
                None => {
                    index.insert(key, groups.len());
                    groups.push(vec![prim]);
                }
            },
            None => groups.push(vec![prim]),
        }
    }
    groups.into_iter().map(Unit::of).collect()
}

/// What two primitives must have in common to share vertex data: the
/// accessor of every attribute, and a triangle topology. `None` for a
/// primitive that declares no attributes (built in code) or is not made of
/// triangles: it is never grouped.
fn sharing_key(prim: &Primitive) -> Option<Vec<(String, usize)>> {
    if prim.attributes.is_empty() || !prim.mode.is_triangles() {
        return None;
    }
    let mut key: Vec<(String, usize)> = prim
        .attributes
        .iter()
        .map(|a| (a.name.clone(), a.accessor))
        .collect();
    key.sort();
    Some(key)
}

/// `prim` with only the vertices `keep` (ascending accessor indices).
fn reduce(prim: &Primitive, keep: &[u32]) -> Primitive {
    fn pick<T: Copy>(values: &[T], keep: &[u32]) -> Vec<T> {
        // An attribute shorter than POSITION stays short (the rules check
        // lengths and report it).
        keep.iter()
            .filter_map(|&i| values.get(i as usize).copied())
            .collect()
    }
    Primitive {
        mesh: prim.mesh,
        index: prim.index,
        pointer: prim.pointer.clone(),
        mode: prim.mode,
        material: prim.material,
        positions: pick(&prim.positions, keep),
        normals: prim.normals.as_deref().map(|v| pick(v, keep)),
        tangents: prim.tangents.as_deref().map(|v| pick(v, keep)),
        texcoords: prim.texcoords.iter().map(|t| pick(t, keep)).collect(),
        colors: prim
            .colors
            .iter()
            .map(|c| ColorSet {
                set: c.set,
                values: pick(&c.values, keep),
                format: c.format,
                pointer: c.pointer.clone(),
                accessor: c.accessor,
            })
            .collect(),
        outline_normals: prim.outline_normals.as_deref().map(|v| pick(v, keep)),
        joints: prim.joints.as_deref().map(|v| pick(v, keep)),
        weights: prim.weights.as_deref().map(|v| pick(v, keep)),
        morph_targets: prim.morph_targets,
        indices: None,
        index_format: prim.index_format,
        attributes: prim.attributes.clone(),
    }
}
