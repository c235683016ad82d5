//! The seeded-mistake copy of the character: the mistakes a technical artist
//! or an exporter makes with cel-shading vertex data and UV layouts, one per
//! rule of `celkit lint` and one for the seams of `celkit lines check`, each
//! confined to one piece and one attribute so that each finding points at
//! its own accessor. The table in samples/README.md is generated from
//! [`MISTAKES`].

use cel_profile::{Profile, VertexColor};
use glam::Vec3;

use crate::atlas;
use crate::body::{smoothstep, Piece, CUFF_RIMS, HEAD_CENTRE};
use crate::character::{ColorFormat, PieceData};

/// The command whose rule catches a mistake.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Checker {
    /// `celkit lint`.
    Lint,
    /// `celkit lines check`.
    LinesCheck,
}

impl Checker {
    /// The command as the README's table names it.
    pub fn command(self) -> &'static str {
        match self {
            Checker::Lint => "lint",
            Checker::LinesCheck => "lines check",
        }
    }
}

/// One seeded mistake.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mistake {
    /// The rule that must catch it.
    pub code: &'static str,
    /// The command that runs the rule.
    pub checker: Checker,
    /// The piece it is on.
    pub piece: Piece,
    /// The attribute the finding points at (for a missing attribute, where
    /// it would be).
    pub attribute: &'static str,
    /// What was done, and where on the body.
    pub what: &'static str,
}

impl Mistake {
    /// RFC 6901 pointer of the accessor the finding points at.
    pub fn pointer(&self) -> String {
        format!(
            "/meshes/{}/primitives/0/attributes/{}",
            self.piece.mesh(),
            self.attribute
        )
    }
}

/// Every seeded mistake, in mesh order.
pub const MISTAKES: [Mistake; 13] = [
    Mistake {
        checker: Checker::Lint,
        code: "COLOR_RANGE",
        piece: Piece::Head,
        attribute: "COLOR_0",
        what: "Head: R painted up to 1.3 on both cheeks with an additive brush; float COLOR_0 outside [0, 1].",
    },
    Mistake {
        checker: Checker::Lint,
        code: "COLOR_SRGB_SUSPECT",
        piece: Piece::Hair,
        attribute: "COLOR_0",
        what: "Hair cap: R, G and B exported as sRGB colour and decoded to linear; G reads 0.216 instead of 0.5 (A untouched).",
    },
    Mistake {
        checker: Checker::Lint,
        code: "OUTLINE_BURIED",
        piece: Piece::Bangs,
        attribute: "COLOR_0",
        what: "Bangs: B raised to 0.8 along most of each strand to erase crease lines, but A left at about 0.5; the hull sinks behind the forehead.",
    },
    Mistake {
        checker: Checker::Lint,
        code: "TEXTURE_BLEED",
        piece: Piece::Bangs,
        attribute: "TEXCOORD_0",
        what: "Bangs: the first four strands' UV islands stretched to the right edge of their atlas cells, one texel from the next strand's island: each strand's border reads its neighbour's texels.",
    },
    Mistake {
        checker: Checker::Lint,
        code: "COLOR_UNPAINTED",
        piece: Piece::BackHair,
        attribute: "COLOR_0",
        what: "Back hair strands: every vertex at the same RGBA (the standard values); nothing was painted.",
    },
    Mistake {
        checker: Checker::Lint,
        code: "CONTROL_SEAM",
        piece: Piece::Torso,
        attribute: "COLOR_0",
        what: "Torso: A is 0.15 higher on the right-hand copies of the UV seam down the back (below the collar), so the outline tears along the seam.",
    },
    Mistake {
        checker: Checker::LinesCheck,
        code: "LINE_STOPS_AT_SEAM",
        piece: Piece::Torso,
        attribute: "TEXCOORD_0",
        what: "Torso: the neck and collar rows unwrapped two texels wider on each side, so the collar line, drawn for the narrower layout, stops a texel short of the UV seam on both sides: a gap in the line at the back.",
    },
    Mistake {
        checker: Checker::Lint,
        code: "HULL_CRACK",
        piece: Piece::ArmLeft,
        attribute: "NORMAL",
        what: "Left arm: _OUTLINE_NORMAL dropped; the cuff's hard rims split the shading normals where A > 0.",
    },
    Mistake {
        checker: Checker::Lint,
        code: "OUTLINE_OPEN_BORDER",
        piece: Piece::ArmLeft,
        attribute: "COLOR_0",
        what: "Left arm: the cap that closes the cuff's end deleted, so the sleeve ends in an open ring of edges where A is 0.5; the hull draws no line around the cuff's end.",
    },
    Mistake {
        checker: Checker::Lint,
        code: "THICKNESS_JUMP",
        piece: Piece::ArmRight,
        attribute: "COLOR_0",
        what: "Right arm: A steps from 0.5 to 0.9 across one ring of edges at the elbow (a hard brush).",
    },
    Mistake {
        checker: Checker::Lint,
        code: "COLOR_NO_ALPHA",
        piece: Piece::HandLeft,
        attribute: "COLOR_0",
        what: "Left fist: COLOR_0 exported as float VEC3, so A reads 1.0 (the thickest outline).",
    },
    Mistake {
        checker: Checker::Lint,
        code: "COLOR_MISSING",
        piece: Piece::HandRight,
        attribute: "COLOR_0",
        what: "Right fist: the exporter dropped COLOR_0.",
    },
    Mistake {
        checker: Checker::Lint,
        code: "OUTLINE_SUBPIXEL",
        piece: Piece::HairTuft,
        attribute: "COLOR_0",
        what: "Hair tuft on the crown: A painted at 0.25 along the whole strand, so its outline falls under one pixel at the far camera distance and flickers.",
    },
];

/// The sRGB transfer function read backwards: what an exporter does to data
/// it thinks is colour.
pub fn srgb_to_linear(v: f32) -> f32 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        crate::det::powf((v + 0.055) / 1.055, 2.4)
    }
}

/// The atlas size as a float.
const ATLAS: f32 = crate::grid::ATLAS as f32;

/// `TEXTURE_BLEED`: the right edge of the first four bangs' islands moved
/// onto the edge of their cells, one texel from the next strand's island
/// (the last strand keeps its gutter, so only the bangs meet each other).
fn stretch_bangs(uvs: &mut [[f32; 2]]) {
    let g = crate::grid::GUTTER;
    for uv in uvs {
        for k in 0..atlas::BANGS - 1 {
            let cell = atlas::strand_region(k);
            if uv[0] * ATLAS == cell.x + cell.w - g {
                uv[0] = (cell.x + cell.w) / ATLAS;
            }
        }
    }
}

/// `LINE_STOPS_AT_SEAM`: the neck and collar rows (those unwrapped onto
/// the narrow span) spread two texels further on each side, so the island
/// runs a texel past the ends of the collar line drawn for the narrow span
/// (ink to the cell's edge, the island's edge a gutter inside it).
fn widen_neck(uvs: &mut [[f32; 2]]) {
    let r = atlas::TORSO;
    let centre = (r.x + r.w * 0.5) / ATLAS;
    let narrow = atlas::NECK_SPAN - 2.0 * crate::grid::GUTTER;
    for uv in uvs {
        let row = uv[1] * ATLAS - r.y;
        let half = atlas::torso_span(row) * 0.5 - crate::grid::GUTTER;
        if row <= atlas::NECK_SPAN_ROWS[0] && half > 0.0 {
            uv[0] = centre + (uv[0] - centre) * (narrow + 4.0) / narrow;
        }
    }
}

/// `OUTLINE_OPEN_BORDER`: the triangles beyond the cuff's last hard rim
/// (the cap that closes the sleeve's end) deleted, with the vertices only
/// they used, so the sleeve ends in an open ring of edges. The rows are
/// written in order, so what remains is a prefix of every vertex array.
fn open_cuff(data: &mut PieceData) {
    let region = atlas::arm_region(1.0);
    let end = CUFF_RIMS[CUFF_RIMS.len() - 1];
    let s = &mut data.surface;
    let beyond = |i: u32| region.island_row(s.t[i as usize]) > end;
    let kept: Vec<u32> = s
        .indices
        .chunks_exact(3)
        .filter(|tri| !tri.iter().any(|&i| beyond(i)))
        .flatten()
        .copied()
        .collect();
    let used = kept.iter().max().map_or(0, |&i| i as usize + 1);
    s.indices = kept;
    s.positions.truncate(used);
    s.uvs.truncate(used);
    s.groups.truncate(used);
    s.t.truncate(used);
    data.normals.truncate(used);
    data.colors.truncate(used);
}

/// Seeds the mistake of `data`'s piece into it.
pub fn apply(data: &mut PieceData, profile: &Profile) {
    let layout = &profile.vertex_color;
    // Changes the controls of one stored colour.
    let edit = |c: &mut [f32; 4], change: &dyn Fn(&mut VertexColor)| {
        let mut controls = VertexColor::from_rgba(*c, layout);
        change(&mut controls);
        *c = controls.to_rgba(layout);
    };
    let s = &data.surface;
    match data.piece {
        Piece::Head => {
            for (c, p) in data.colors.iter_mut().zip(&s.positions) {
                let cheek = [-1.0f32, 1.0]
                    .map(|side| {
                        let centre = HEAD_CENTRE + Vec3::new(0.062 * side, -0.012, 0.07);
                        crate::det::exp(-(*p - centre).length_squared() / (0.025f32 * 0.025))
                    })
                    .into_iter()
                    .fold(0.0f32, f32::max);
                // Only the brush's footprint, not its far-reaching tail.
                if cheek > 0.1 {
                    edit(c, &|k| k.shadow_offset += 0.3 * cheek);
                }
            }
        }
        Piece::Hair => {
            for c in &mut data.colors {
                for k in [0, 1, 2] {
                    c[k] = srgb_to_linear(c[k]);
                }
            }
        }
        Piece::Bangs => {
            for (c, &t) in data.colors.iter_mut().zip(&s.t) {
                edit(c, &|k| {
                    k.outline_z_offset = 0.8 * (1.0 - smoothstep(0.6, 1.0, t))
                });
            }
            stretch_bangs(&mut data.surface.uvs);
        }
        Piece::BackHair => {
            let standard = VertexColor::standard(layout).to_rgba(layout);
            data.colors.iter_mut().for_each(|c| *c = standard);
        }
        Piece::Torso => {
            let seam_u =
                (atlas::TORSO.x + atlas::TORSO.w - crate::grid::GUTTER) / crate::grid::ATLAS as f32;
            for (c, uv) in data.colors.iter_mut().zip(&s.uvs) {
                if uv[0] == seam_u {
                    edit(c, &|k| k.outline_thickness += 0.15);
                }
            }
            widen_neck(&mut data.surface.uvs);
        }
        Piece::ArmLeft => {
            data.outline = None;
            open_cuff(data);
        }
        Piece::ArmRight => {
            let arm = atlas::arm_region(-1.0);
            for (c, &t) in data.colors.iter_mut().zip(&s.t) {
                if arm.island_row(t) > 56.0 {
                    edit(c, &|k| k.outline_thickness += 0.4);
                }
            }
        }
        Piece::HandLeft => data.format = ColorFormat::FloatRgb,
        Piece::HandRight => data.format = ColorFormat::Missing,
        Piece::HairTuft => data
            .colors
            .iter_mut()
            .for_each(|c| edit(c, &|k| k.outline_thickness = 0.25)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::character::clean_pieces;
    use crate::check::{measure, stored_colors};

    fn seeded() -> (Vec<PieceData>, Vec<PieceData>, Profile) {
        let profile = Profile::ggxrd();
        let clean = clean_pieces(&profile);
        let mut bad = clean.clone();
        bad.iter_mut().for_each(|d| apply(d, &profile));
        (clean, bad, profile)
    }

    #[test]
    fn one_mistake_per_rule_and_accessor_in_mesh_order() {
        let mut seen = std::collections::BTreeSet::new();
        for pair in MISTAKES.windows(2) {
            assert!(pair[0].piece.mesh() <= pair[1].piece.mesh(), "{pair:?}");
        }
        for m in &MISTAKES {
            assert!(seen.insert(m.code), "{} twice", m.code);
            assert!(
                MISTAKES
                    .iter()
                    .filter(|o| o.pointer() == m.pointer() && o.checker == m.checker)
                    .count()
                    == 1,
                "{}: two mistakes on {}",
                m.code,
                m.pointer()
            );
        }
        // Every piece carries one.
        let pieces: std::collections::BTreeSet<usize> =
            MISTAKES.iter().map(|m| m.piece.mesh()).collect();
        assert_eq!(pieces.len(), Piece::ALL.len());
    }

    #[test]
    fn the_layout_mistakes_move_only_their_own_uvs() {
        let (clean, bad, _) = seeded();
        for (c, b) in clean.iter().zip(&bad) {
            let moved = c
                .surface
                .uvs
                .iter()
                .zip(&b.surface.uvs)
                .filter(|(x, y)| x != y)
                .count();
            match c.piece {
                // The four stretched bangs' right-hand columns: 33 rows of vertices each.
                Piece::Bangs => assert_eq!(moved, 4 * 9, "bangs"),
                Piece::Torso => assert!(moved > 0, "torso"),
                _ => assert_eq!(moved, 0, "{}", c.piece.name()),
            }
        }
    }

    #[test]
    fn each_mistake_breaks_its_own_convention() {
        let (clean, bad, profile) = seeded();
        let tol = profile.tolerances;
        let f = |p: Piece| measure(&bad[p.mesh()], &profile);
        assert!(f(Piece::Head).r_range[1] > 1.2);
        assert!((f(Piece::Hair).g_range[1] - srgb_to_linear(128.0 / 255.0)).abs() < 0.003);
        assert!(f(Piece::Bangs).max_b_share > 2.0 / crate::paint::BURY_MARGIN);
        let back = stored_colors(&bad[Piece::BackHair.mesh()]).unwrap();
        assert!(back.iter().all(|c| *c == back[0]));
        assert!(f(Piece::Torso).max_seam >= 0.15 - 1.0 / 255.0);
        assert!(f(Piece::Torso).max_seam > tol.seam_value);
        assert!(f(Piece::Torso).max_jump <= tol.thickness_jump);
        assert!(bad[Piece::ArmLeft.mesh()].outline.is_none());
        assert!(f(Piece::ArmLeft).max_crease_deg > tol.hull_crack_angle_deg);
        assert!(f(Piece::ArmRight).max_jump > tol.thickness_jump);
        assert_eq!(bad[Piece::HandLeft.mesh()].format, ColorFormat::FloatRgb);
        assert_eq!(bad[Piece::HandRight.mesh()].format, ColorFormat::Missing);
        let far = profile
            .target
            .distances
            .iter()
            .fold(0.0f32, |m, &d| m.max(d));
        let tuft = f(Piece::HairTuft);
        assert!(profile.outline_width_target_pixels(tuft.min_a, 0.5, far) < 1.0);
        assert!(
            tuft.max_b_share * crate::paint::BURY_MARGIN < 1.0,
            "tuft buried too"
        );
        // Nothing else moved: the shapes and normals are the clean ones
        // (the open cuff keeps a prefix of the left arm's).
        for (c, b) in clean.iter().zip(&bad) {
            let n = b.surface.positions.len();
            assert_eq!(c.surface.positions[..n], b.surface.positions[..]);
            assert_eq!(c.normals[..n], b.normals[..]);
            if c.piece != Piece::ArmLeft {
                assert_eq!(n, c.surface.positions.len(), "{}", c.piece.name());
            }
        }
    }

    /// Edges used by one triangle, welded by position.
    fn open_edges(data: &PieceData) -> Vec<[usize; 2]> {
        let key = |i: usize| crate::normals::position_key(data.surface.positions[i]);
        let mut count = std::collections::BTreeMap::new();
        for [a, b, c] in data.surface.triangles() {
            for (p, q) in [(a, b), (b, c), (c, a)] {
                let (kp, kq) = (key(p), key(q));
                let edge = if kp < kq { (kp, kq) } else { (kq, kp) };
                count.entry(edge).or_insert((0, [p, q])).0 += 1;
            }
        }
        count
            .into_values()
            .filter(|(n, _)| *n == 1)
            .map(|(_, e)| e)
            .collect()
    }

    #[test]
    fn the_open_cuff_is_one_ring_of_border_edges_with_a_line_asked_for() {
        let (clean, bad, profile) = seeded();
        let arm = &bad[Piece::ArmLeft.mesh()];
        assert!(open_edges(&clean[Piece::ArmLeft.mesh()]).is_empty());
        let border = open_edges(arm);
        // One edge per column of the ring, every one on the cuff's last rim.
        let region = atlas::arm_region(1.0);
        let ring = crate::grid::columns(region.w, 4.0, &[]).len() - 1;
        assert_eq!(border.len(), ring);
        let colors = stored_colors(arm).unwrap();
        for &[p, q] in &border {
            for i in [p, q] {
                assert_eq!(region.island_row(arm.surface.t[i]), CUFF_RIMS[2]);
                let a = VertexColor::from_rgba(colors[i], &profile.vertex_color);
                assert!(a.outline_thickness > 0.4, "{a:?}");
            }
        }
        // No vertex is left unused that the clean arm uses (each pole's
        // seam copy is unused in the clean arm; the first pole's is kept).
        let unused = |d: &PieceData| -> Vec<usize> {
            let used: std::collections::BTreeSet<usize> =
                d.surface.indices.iter().map(|&i| i as usize).collect();
            (0..d.surface.positions.len())
                .filter(|i| !used.contains(i))
                .collect()
        };
        let clean_unused = unused(&clean[Piece::ArmLeft.mesh()]);
        assert!(
            unused(arm).iter().all(|i| clean_unused.contains(i)),
            "{:?} against {clean_unused:?}",
            unused(arm)
        );
        // Every other piece stays closed.
        for d in bad.iter().filter(|d| d.piece != Piece::ArmLeft) {
            assert!(open_edges(d).is_empty(), "{}", d.piece.name());
        }
    }

    #[test]
    fn srgb_mistake_keeps_every_outline_visible() {
        // G at 0.216 thins far outlines; the hair's A must still show at 8 m.
        let (_, bad, profile) = seeded();
        let far = profile
            .target
            .distances
            .iter()
            .fold(0.0f32, |m, &d| m.max(d));
        for c in stored_colors(&bad[Piece::Hair.mesh()]).unwrap() {
            let k = VertexColor::from_rgba(c, &profile.vertex_color);
            let d = profile.outline_subpixel_distance(k.outline_thickness, k.outline_distance, 1.0);
            assert!(d.is_none_or(|d| d > far), "{k:?} goes sub-pixel at {d:?}");
        }
    }
}
