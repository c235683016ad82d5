//! The generator's checker: measures, on the data as written (after byte
//! quantisation), the conventions the clean character promises, with the
//! profile's formulas and tolerances. The tests assert them and the README
//! quotes the figures.

use std::collections::HashMap;

use cel_profile::{Profile, VertexColor};

use crate::character::{to_byte, ColorFormat, PieceData};
use crate::normals::position_key;
use crate::paint::b_limit;

/// Figures for one piece.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Figures {
    /// Largest change of A along one edge per unit of its length, in the
    /// profile's `tolerances.thickness_jump_per` (what `THICKNESS_JUMP` judges).
    pub max_jump: f32,
    /// Largest disagreement of coincident corners on any channel.
    pub max_seam: f32,
    /// Smallest A.
    pub min_a: f32,
    /// Largest B.
    pub max_b: f32,
    /// Largest B as a share of [`b_limit`] at that vertex (≤ 1 is within margin).
    pub max_b_share: f32,
    /// Smallest and largest R.
    pub r_range: [f32; 2],
    /// Smallest and largest G.
    pub g_range: [f32; 2],
    /// Angle between the shading normals of coincident corners, degrees.
    pub max_crease_deg: f32,
}

/// The colours as a reader decodes them from the written accessor.
pub fn stored_colors(data: &PieceData) -> Option<Vec<[f32; 4]>> {
    match data.format {
        ColorFormat::Float => Some(data.colors.clone()),
        ColorFormat::Byte => Some(
            data.colors
                .iter()
                .map(|c| c.map(|v| to_byte(v) as f32 / 255.0))
                .collect(),
        ),
        ColorFormat::FloatRgb => Some(
            data.colors
                .iter()
                .map(|c| [c[0], c[1], c[2], 1.0])
                .collect(),
        ),
        ColorFormat::Missing => None,
    }
}

/// Measures one piece.
pub fn measure(data: &PieceData, profile: &Profile) -> Figures {
    let colors = stored_colors(data).unwrap_or_default();
    let controls: Vec<VertexColor> = colors
        .iter()
        .map(|&c| VertexColor::from_rgba(c, &profile.vertex_color))
        .collect();
    let mut f = Figures {
        min_a: f32::INFINITY,
        r_range: [f32::INFINITY, f32::NEG_INFINITY],
        g_range: [f32::INFINITY, f32::NEG_INFINITY],
        ..Figures::default()
    };
    for tri in data.surface.triangles() {
        for k in 0..3 {
            let (i, j) = (tri[k], tri[(k + 1) % 3]);
            if let (Some(a), Some(b)) = (controls.get(i), controls.get(j)) {
                let length = data.surface.positions[i].distance(data.surface.positions[j]);
                if length > 0.0 {
                    let change = (a.outline_thickness - b.outline_thickness).abs();
                    f.max_jump = f
                        .max_jump
                        .max(change / profile.thickness_jump_length(length));
                }
            }
        }
    }
    let mut first: HashMap<[u32; 3], usize> = HashMap::new();
    for (i, &p) in data.surface.positions.iter().enumerate() {
        let j = *first.entry(position_key(p)).or_insert(i);
        if let (Some(a), Some(b)) = (colors.get(i), colors.get(j)) {
            for k in 0..4 {
                f.max_seam = f.max_seam.max((a[k] - b[k]).abs());
            }
        }
        let (n, m) = (data.normals[i], data.normals[j]);
        let dot = n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
        f.max_crease_deg = f
            .max_crease_deg
            .max(dot.clamp(-1.0, 1.0).acos().to_degrees());
    }
    for c in &controls {
        f.min_a = f.min_a.min(c.outline_thickness);
        f.max_b = f.max_b.max(c.outline_z_offset);
        let limit = b_limit(profile, c.outline_thickness, c.outline_distance);
        f.max_b_share = f.max_b_share.max(c.outline_z_offset / limit);
        f.r_range = [
            f.r_range[0].min(c.shadow_offset),
            f.r_range[1].max(c.shadow_offset),
        ];
        f.g_range = [
            f.g_range[0].min(c.outline_distance),
            f.g_range[1].max(c.outline_distance),
        ];
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::Piece;
    use crate::character::clean_pieces;
    use crate::paint::a_floor;

    #[test]
    fn clean_character_keeps_every_promise_of_the_profile() {
        let profile = Profile::ggxrd();
        let tol = profile.tolerances;
        let floor = a_floor(&profile, 0.5);
        for data in clean_pieces(&profile) {
            let name = data.piece.name();
            let f = measure(&data, &profile);
            assert!(f.max_jump <= tol.thickness_jump * 0.5, "{name}: {f:?}");
            assert_eq!(f.max_seam, 0.0, "{name}: coincident corners disagree");
            assert!(f.min_a >= floor - 0.5 / 255.0, "{name}: {f:?}");
            assert!(f.max_b_share <= 1.0, "{name}: {f:?}");
            assert!(f.r_range[0] > 0.3 && f.r_range[1] == 1.0, "{name}: {f:?}");
            assert!((f.g_range[0] - 0.5).abs() < 0.003, "{name}: {f:?}");
            assert_eq!(f.g_range[0], f.g_range[1], "{name}");
            let colors = stored_colors(&data).unwrap();
            assert!(colors.iter().any(|c| *c != colors[0]), "{name}: unpainted");
            if data.outline.is_none() {
                assert!(
                    f.max_crease_deg < tol.hull_crack_angle_deg,
                    "{name}: hard edge without outline normals: {f:?}"
                );
            }
        }
    }

    #[test]
    fn hard_edges_exist_where_outline_normals_are_written() {
        let profile = Profile::ggxrd();
        for data in clean_pieces(&profile) {
            let f = measure(&data, &profile);
            assert_eq!(
                data.outline.is_some(),
                f.max_crease_deg > 20.0,
                "{}: {f:?}",
                data.piece.name()
            );
            assert_eq!(data.outline.is_some(), data.piece.has_hard_edges());
        }
    }

    #[test]
    fn the_nose_raises_b_and_strand_roots_on_the_cap_do_not() {
        let profile = Profile::ggxrd();
        let pieces = clean_pieces(&profile);
        let head = measure(&pieces[Piece::Head.mesh()], &profile);
        assert!(head.max_b > 0.05, "{head:?}");
        for piece in [Piece::Bangs, Piece::BackHair, Piece::Torso] {
            let f = measure(&pieces[piece.mesh()], &profile);
            assert_eq!(f.max_b, 0.0, "{}: {f:?}", piece.name());
        }
    }
}

/// Ink test of the sample's line texture at atlas texel `(x, y)` (wrapping).
fn inked(lines: &[f32], x: f32, y: f32) -> bool {
    let size = crate::grid::ATLAS as i64;
    let (tx, ty) = (
        (x.floor() as i64).rem_euclid(size),
        (y.floor() as i64).rem_euclid(size),
    );
    cel_ink::is_ink(lines[(ty * size + tx) as usize])
}

/// The smallest world distance between neighbouring texel rows or columns
/// over the triangles whose centroid lies on line ink (from each triangle's
/// texel-to-model Jacobian), or `None` when no triangle carries a line.
pub fn line_texel_spacing(surface: &crate::grid::Surface, lines: &[f32]) -> Option<f32> {
    let size = crate::grid::ATLAS as f32;
    let mut smallest: Option<f32> = None;
    for [a, b, c] in surface.triangles() {
        let t = [a, b, c].map(|i| glam::Vec2::from(surface.uvs[i]) * size);
        let centre = (t[0] + t[1] + t[2]) / 3.0;
        if !inked(lines, centre.x, centre.y) {
            continue;
        }
        let p = [a, b, c].map(|i| surface.positions[i]);
        let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
        let det = e1.x * e2.y - e2.x * e1.y;
        if det.abs() < 1e-9 {
            continue;
        }
        let (q1, q2) = (p[1] - p[0], p[2] - p[0]);
        // Columns of the Jacobian: model offset per texel along x and along y.
        let along_x = (q1 * e2.y - q2 * e1.y) / det;
        let along_y = (q2 * e1.x - q1 * e2.x) / det;
        let spacing = along_x.length().min(along_y.length());
        smallest = Some(smallest.map_or(spacing, |s| s.min(spacing)));
    }
    smallest
}

/// Where a UV seam runs through the line texture: one point of a seam
/// edge as each of its two sides maps it, and whether each reads ink.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeamSample {
    /// Texel coordinates on the first side.
    pub a: [f32; 2],
    /// Texel coordinates on the second side.
    pub b: [f32; 2],
    /// Ink under the first side.
    pub ink_a: bool,
    /// Ink under the second side.
    pub ink_b: bool,
}

/// A position's exact bits, so equal positions meet in one map entry.
type PositionKey = [u32; 3];

/// Every quarter texel along every UV-seam edge (an edge between two
/// positions that appears in two triangles with different UVs), both sides
/// sampled at the same places along the edge.
pub fn seam_ink(surface: &crate::grid::Surface, lines: &[f32]) -> Vec<SeamSample> {
    let size = crate::grid::ATLAS as f32;
    // Edge between two positions (in key order) → its UV ends as each triangle maps them.
    let mut sides: HashMap<(PositionKey, PositionKey), Vec<[glam::Vec2; 2]>> = HashMap::new();
    for tri in surface.triangles() {
        for k in 0..3 {
            let (i, j) = (tri[k], tri[(k + 1) % 3]);
            let (ki, kj) = (
                position_key(surface.positions[i]),
                position_key(surface.positions[j]),
            );
            if ki == kj {
                continue;
            }
            let uv = |v: usize| glam::Vec2::from(surface.uvs[v]) * size;
            let (key, ends) = if ki < kj {
                ((ki, kj), [uv(i), uv(j)])
            } else {
                ((kj, ki), [uv(j), uv(i)])
            };
            sides.entry(key).or_default().push(ends);
        }
    }
    let mut samples = Vec::new();
    for pair in sides.values().filter(|p| p.len() == 2 && p[0] != p[1]) {
        let ([a0, a1], [b0, b1]) = (pair[0], pair[1]);
        let steps = ((a1 - a0).length().max((b1 - b0).length()) * 4.0)
            .ceil()
            .max(1.0) as usize;
        for s in 0..=steps {
            let f = s as f32 / steps as f32;
            let (a, b) = (a0 + (a1 - a0) * f, b0 + (b1 - b0) * f);
            samples.push(SeamSample {
                a: a.to_array(),
                b: b.to_array(),
                ink_a: inked(lines, a.x, a.y),
                ink_b: inked(lines, b.x, b.y),
            });
        }
    }
    samples.sort_by(|x, y| x.a.partial_cmp(&y.a).unwrap_or(std::cmp::Ordering::Equal));
    samples
}

/// The atlas texel rows where a line crosses a UV seam of `surface` (both
/// sides of the seam read ink), sorted.
pub fn lines_across_seams(surface: &crate::grid::Surface, lines: &[f32]) -> Vec<u32> {
    let mut rows: Vec<u32> = seam_ink(surface, lines)
        .iter()
        .filter(|s| s.ink_a && s.ink_b)
        .map(|s| s.a[1].floor() as u32)
        .collect();
    rows.sort_unstable();
    rows.dedup();
    rows
}

#[cfg(test)]
mod line_tests {
    use super::*;
    use crate::body::Piece;
    use crate::character::clean_pieces;

    fn lines() -> Vec<f32> {
        crate::atlas::render_lines(&crate::atlas::line_spec())
    }

    #[test]
    fn line_texels_cover_a_pixel_at_the_farthest_target_distance() {
        let profile = Profile::ggxrd();
        let t = &profile.target;
        let far = t.distances.iter().fold(0.0f32, |m, &d| m.max(d));
        let pixel = 1.0
            / cel_profile::formulas::world_to_pixels(
                1.0,
                far,
                t.fov_deg.to_radians(),
                t.resolution[1] as f32,
            );
        let lines = lines();
        let mut carrying = Vec::new();
        for data in clean_pieces(&profile) {
            if let Some(spacing) = line_texel_spacing(&data.surface, &lines) {
                carrying.push(data.piece);
                assert!(
                    spacing > pixel * 1.05,
                    "{}: texel spacing {spacing} under a line, pixel {pixel}",
                    data.piece.name()
                );
            }
        }
        assert_eq!(
            carrying,
            [Piece::Head, Piece::Torso, Piece::ArmLeft, Piece::ArmRight]
        );
    }

    #[test]
    fn texel_spacing_of_a_known_quad() {
        // 0.5 m × 0.2 m mapped onto 10 × 4 inked texels: 5 cm per texel both ways,
        // then stretched to 2.5 cm per texel across.
        let mut lines = vec![1.0; 256 * 256];
        for y in 0..4 {
            for x in 0..10 {
                lines[y * 256 + x] = 0.0;
            }
        }
        let uv = |x: f32, y: f32| [x / 256.0, y / 256.0];
        let mut surface = crate::grid::Surface {
            positions: vec![
                glam::Vec3::ZERO,
                glam::Vec3::new(0.5, 0.0, 0.0),
                glam::Vec3::new(0.0, 0.2, 0.0),
            ],
            uvs: vec![uv(0.0, 0.0), uv(10.0, 0.0), uv(0.0, 4.0)],
            groups: vec![0; 3],
            t: vec![0.0; 3],
            indices: vec![0, 1, 2],
        };
        assert!((line_texel_spacing(&surface, &lines).unwrap() - 0.05).abs() < 1e-6);
        surface.uvs[2] = uv(0.0, 8.0);
        assert!((line_texel_spacing(&surface, &lines).unwrap() - 0.025).abs() < 1e-6);
    }

    /// The atlas rows every ring line of `piece` inks.
    fn ring_rows(piece: Piece) -> Vec<u32> {
        let (t, a) = (crate::atlas::TORSO.y, crate::atlas::arm_region(1.0).y);
        let rows = |first: f32| [first as u32, first as u32 + 1];
        match piece {
            Piece::Torso => [crate::atlas::COLLAR_LINE_ROW]
                .into_iter()
                .chain(crate::atlas::BELT_ROWS)
                .flat_map(|y| rows(t + y))
                .collect(),
            Piece::ArmLeft | Piece::ArmRight => rows(a + crate::atlas::CUFF_LINE_ROW).to_vec(),
            _ => Vec::new(),
        }
    }

    #[test]
    fn ring_lines_run_on_across_the_uv_seam() {
        let profile = Profile::ggxrd();
        let lines = lines();
        for data in clean_pieces(&profile) {
            let name = data.piece.name();
            let samples = seam_ink(&data.surface, &lines);
            let jumps: Vec<_> = samples.iter().filter(|s| s.ink_a != s.ink_b).collect();
            assert!(
                jumps.is_empty(),
                "{name}: the line jumps at the seam: {:?}",
                &jumps[..1]
            );
            assert_eq!(
                lines_across_seams(&data.surface, &lines),
                ring_rows(data.piece),
                "{name}"
            );
        }
    }

    #[test]
    fn a_ring_that_stops_short_of_the_seam_or_on_one_side_is_caught() {
        // The twins that fail: the belt's top line stopping a texel short of
        // the seam on both sides, or ending one texel early on the right.
        let profile = Profile::ggxrd();
        let torso = &clean_pieces(&profile)[Piece::Torso.mesh()];
        let y = crate::atlas::TORSO.y + crate::atlas::BELT_ROWS[0];
        let with_belt = |from: u32, to: u32| {
            let mut spec = crate::atlas::line_spec();
            let segments = spec["segments"].as_array_mut().unwrap();
            segments.retain(|s| s["from"][1] != y as u32);
            segments.push(
                serde_json::json!({ "from": [from, y as u32], "to": [to, y as u32], "width": 2 }),
            );
            crate::atlas::render_lines(&spec)
        };
        let short = with_belt(2, 126);
        let crossing = lines_across_seams(&torso.surface, &short);
        assert!(!crossing.contains(&(y as u32)), "{crossing:?}");
        let one_sided = with_belt(0, 127);
        assert!(seam_ink(&torso.surface, &one_sided)
            .iter()
            .any(|s| s.ink_a != s.ink_b));
    }
}
