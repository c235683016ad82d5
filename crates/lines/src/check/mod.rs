//! The UV-layout check (`celkit lines check`): which triangles sample line
//! ink, and the faults of the layout under those lines, one rule per file.
//! Findings point at the primitive's `TEXCOORD_n` attribute and list
//! triangle indices with a texel each; the texture rule points at the texture.

mod degenerate;
mod flipped;
pub mod footprint;
mod minification;
mod oblique;
pub mod rules;
mod seam;
mod width;

use cel_profile::Profile;
use cel_report::{Finding, Location, LocationKind, Sample};
use cel_scene::Primitive;

use crate::runs::Runs;
use footprint::TriangleInk;

pub use rules::RULES;

/// What every layout rule reads.
pub struct Layout<'a> {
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

impl Layout<'_> {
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

/// Checks the layout of `primitive` (UV set `texcoord`) against the line mask
/// analysed in `runs`. Returns no finding when the primitive has no such UV set.
pub fn check_primitive(
    primitive: &Primitive,
    texcoord: usize,
    runs: &Runs,
    profile: &Profile,
) -> Vec<Finding> {
    let layout = Layout {
        primitive,
        triangles: footprint::triangles(primitive, texcoord, runs),
        runs,
        profile,
        pointer: primitive.attribute_pointer(&format!("TEXCOORD_{texcoord}")),
        texcoord,
    };
    let mut findings = Vec::new();
    findings.extend(oblique::check(&layout));
    findings.extend(width::check(&layout));
    findings.extend(seam::check(&layout));
    findings.extend(minification::check(&layout));
    findings.extend(flipped::check(&layout));
    findings.extend(degenerate::check(&layout));
    findings
}

/// Checks the line texture itself (`pointer` names it; empty for an image file).
pub fn check_texture(runs: &Runs, pointer: &str) -> Vec<Finding> {
    crate::texels::diagonal_finding(runs, pointer)
        .into_iter()
        .collect()
}

#[cfg(test)]
pub(crate) mod testmesh {
    //! Meshes built in code for the rule tests: a grid of quads in UV and on the model.
    use cel_scene::Primitive;

    use cel_profile::Profile;
    use cel_report::Finding;

    use super::{footprint, Layout};
    use crate::runs::Runs;
    use crate::LineMask;

    /// Runs one rule on `p` against [`mask`] under the default profile.
    pub fn run(p: &Primitive, rule: impl Fn(&Layout) -> Vec<Finding>) -> Vec<Finding> {
        let runs = mask();
        let profile = Profile::ggxrd();
        let layout = Layout {
            primitive: p,
            triangles: footprint::triangles(p, 0, &runs),
            runs: &runs,
            profile: &profile,
            pointer: "/p".into(),
            texcoord: 0,
        };
        rule(&layout)
    }

    /// A 64×64 mask with one horizontal line of 2 rows at rows 30..32, columns 8..56.
    pub fn mask() -> Runs {
        let mut m = LineMask::filled(64, 64, 1.0);
        for y in 30..32 {
            for x in 8..56 {
                m.set(x, y, 0.0);
            }
        }
        Runs::analyse(&m)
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
