//! The UV-layout check (`celkit lines check`): which triangles sample line
//! ink, and the faults of the layout under those lines, one rule per file,
//! with the rule table in `rules.rs`. Findings point at the primitive's
//! `TEXCOORD_n` attribute and list triangle indices with a texel each; the
//! texture rule points at the texture. [`check_scene`] runs it all on a
//! scene; the functions here run it on one primitive or one texture.

mod degenerate;
mod diagonal;
mod flipped;
pub mod footprint;
mod minification;
mod no_texcoord;
mod oblique;
pub mod rules;
mod scene;
mod seam;
mod seam_edges;
mod stops_at_seam;
mod width;

use cel_ink::Runs;
use cel_profile::Profile;
use cel_report::{Finding, Location, LocationKind, Sample};
use cel_scene::Primitive;

use footprint::{LayoutTooLarge, TriangleInk};

pub use rules::{LinesCheck, RULES};
pub use scene::{check_scene, MaskOptions, SceneCheck, INFO};

/// What every layout rule reads: a primitive's UV layout over the line mask.
pub struct UvLayout<'a> {
    /// The primitive.
    pub primitive: &'a Primitive,
    /// Its triangles with the ink they sample.
    pub triangles: Vec<TriangleInk>,
    /// The line mask's runs.
    pub runs: &'a Runs,
    /// The profile (target view, tolerances).
    pub profile: &'a Profile,
    /// JSON pointer of the `TEXCOORD_n` attribute.
    pub pointer: String,
    /// `n` of `TEXCOORD_n`.
    pub texcoord: usize,
}

impl<'a> UvLayout<'a> {
    /// The layout of `primitive`'s UV set `texcoord` over the mask analysed
    /// in `runs`; refused when it is too large to check
    /// ([`footprint::scan_limit`]).
    pub fn new(
        primitive: &'a Primitive,
        texcoord: usize,
        runs: &'a Runs,
        profile: &'a Profile,
    ) -> Result<Self, LayoutTooLarge> {
        Ok(UvLayout {
            primitive,
            triangles: footprint::triangles(primitive, texcoord, runs)?,
            runs,
            profile,
            pointer: primitive.attribute_pointer(&format!("TEXCOORD_{texcoord}")),
            texcoord,
        })
    }

    /// The triangles that sample ink (within half a texel).
    pub fn under_lines(&self) -> impl Iterator<Item = &TriangleInk> {
        self.triangles.iter().filter(|t| !t.near.is_empty())
    }

    /// A triangle location over the primitive's triangles from `places`
    /// (triangle, texel to show), in triangle order.
    pub fn location<'t>(
        &self,
        places: impl Iterator<Item = (&'t TriangleInk, [u32; 2])>,
    ) -> Location {
        let mut location = Location::new(LocationKind::Triangle, self.triangles.len() as u64);
        for (t, texel) in places {
            location.add(Sample {
                index: Some(t.index as u64),
                position: Some(t.centroid()),
                texel: Some(texel),
            });
        }
        location
    }
}

/// The findings of the primitive rules on `primitive` (UV set `texcoord`):
/// when there are any, its layout cannot be checked.
pub fn check_preconditions(primitive: &Primitive, texcoord: usize) -> Vec<Finding> {
    RULES
        .iter()
        .filter_map(|rule| match rule.check {
            LinesCheck::Primitive(check) => check(primitive, texcoord),
            _ => None,
        })
        .collect()
}

/// The findings of the layout rules on `layout`, in rule order.
pub fn check_layout(layout: &UvLayout) -> Vec<Finding> {
    let mut findings = Vec::new();
    for rule in RULES {
        match rule.check {
            LinesCheck::Layout(check) => findings.extend(check(layout)),
            LinesCheck::LayoutPerLine(check) => findings.extend(check(layout)),
            LinesCheck::Texture(_) | LinesCheck::Primitive(_) => {}
        }
    }
    findings
}

/// Checks `primitive` (UV set `texcoord`, positions as they are) against
/// the line mask analysed in `runs`: the primitive rules, then, when they
/// find nothing, the layout rules.
pub fn check_primitive(
    primitive: &Primitive,
    texcoord: usize,
    runs: &Runs,
    profile: &Profile,
) -> Result<Vec<Finding>, LayoutTooLarge> {
    let blocked = check_preconditions(primitive, texcoord);
    if !blocked.is_empty() {
        return Ok(blocked);
    }
    Ok(check_layout(&UvLayout::new(
        primitive, texcoord, runs, profile,
    )?))
}

/// Checks the line texture itself (`pointer` names it; empty for an image file).
pub fn check_texture(runs: &Runs, pointer: &str) -> Vec<Finding> {
    RULES
        .iter()
        .filter_map(|rule| match rule.check {
            LinesCheck::Texture(check) => check(runs, pointer),
            _ => None,
        })
        .collect()
}

#[cfg(test)]
pub(crate) mod testmesh {
    //! Meshes built in code for the rule tests: a grid of quads in UV and on the model.
    use cel_scene::Primitive;

    use cel_profile::Profile;
    use cel_report::Finding;

    use super::UvLayout;
    use crate::LineMask;
    use cel_ink::Runs;

    /// Runs one rule on `p` against [`mask`] under the default profile.
    pub fn run(p: &Primitive, rule: impl Fn(&UvLayout) -> Vec<Finding>) -> Vec<Finding> {
        let runs = mask();
        let profile = Profile::ggxrd();
        rule(&UvLayout::new(p, 0, &runs, &profile).expect("test layouts are small"))
    }

    /// A 64×64 mask with one horizontal line of 2 rows at rows 30..32, columns 8..56.
    pub fn mask() -> Runs {
        let mut m = LineMask::filled(64, 64, 1.0);
        for y in 30..32 {
            for x in 8..56 {
                m.set(x, y, 0.0);
            }
        }
        m.runs()
    }

    /// A strip of `n` quads along the line: UV rails at rows 29 and 33, model
    /// width `scale` world units per texel across, length `length`.
    pub fn strip(n: usize, length: f32, scale: f32) -> Primitive {
        let mut positions = Vec::new();
        let mut uvs = Vec::new();
        for i in 0..=n {
            let f = i as f32 / n as f32;
            let u = (4.0 + 56.0 * f) / 64.0;
            positions.push([length * f, 2.0 * scale, 0.0]);
            uvs.push([u, 29.0 / 64.0]);
            positions.push([length * f, -2.0 * scale, 0.0]);
            uvs.push([u, 33.0 / 64.0]);
        }
        let mut indices = Vec::new();
        for i in 0..n as u32 {
            let (l0, r0, l1, r1) = (2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3);
            indices.extend([r0, r1, l0, l0, r1, l1]);
        }
        let mut p = Primitive::from_positions(positions);
        p.texcoords = vec![uvs];
        p.indices = Some(indices);
        p
    }

    /// A triangle lattice over the line whose edges all run 30° off the
    /// texel rows (at 30°, 90° and 150°): topology unrelated to the line.
    pub fn lattice() -> Primitive {
        let s = 5.0f32;
        let (b, a) = ([s * 0.866_025_4, s * 0.5], [0.0, s]);
        let n = 12;
        let mut positions = Vec::new();
        let mut uvs = Vec::new();
        for i in 0..=n {
            for j in 0..=n {
                let (i, j) = (i as f32, j as f32);
                let t = [4.0 + i * b[0] + j * a[0], 4.0 + i * b[1] + j * a[1] - 20.0];
                positions.push([t[0] / 64.0, t[1] / 64.0, 0.0]);
                uvs.push([t[0] / 64.0, t[1] / 64.0]);
            }
        }
        let id = |i: u32, j: u32| i * (n + 1) + j;
        let mut indices = Vec::new();
        for i in 0..n {
            for j in 0..n {
                indices.extend([id(i, j), id(i + 1, j), id(i, j + 1)]);
                indices.extend([id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        let mut p = Primitive::from_positions(positions);
        p.texcoords = vec![uvs];
        p.indices = Some(indices);
        p
    }
}
