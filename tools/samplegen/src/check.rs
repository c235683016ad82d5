//! The generator's checker: measures, on the data as written (after byte
//! quantisation), the conventions the clean character promises, with the
//! profile's formulas and tolerances. The tests assert them and the README
//! quotes the figures.

use std::collections::HashMap;

use cel_profile::Profile;

use crate::character::{to_byte, ColorFormat, PieceData};
use crate::normals::position_key;
use crate::paint::{b_limit, Controls};

/// Figures for one piece.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Figures {
    /// Largest change of A along one edge.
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
    let controls: Vec<Controls> = colors
        .iter()
        .map(|&c| Controls::from_rgba(c, profile))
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
                f.max_jump = f.max_jump.max((a.thickness - b.thickness).abs());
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
        f.min_a = f.min_a.min(c.thickness);
        f.max_b = f.max_b.max(c.z_offset);
        let limit = b_limit(profile, c.thickness, c.distance);
        f.max_b_share = f.max_b_share.max(c.z_offset / limit);
        f.r_range = [f.r_range[0].min(c.shadow), f.r_range[1].max(c.shadow)];
        f.g_range = [f.g_range[0].min(c.distance), f.g_range[1].max(c.distance)];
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
    fn strands_and_nose_raise_b() {
        let profile = Profile::ggxrd();
        let pieces = clean_pieces(&profile);
        for piece in [Piece::Head, Piece::Bangs, Piece::BackHair] {
            let f = measure(&pieces[piece.mesh()], &profile);
            assert!(f.max_b > 0.05, "{}: {f:?}", piece.name());
        }
        let torso = measure(&pieces[Piece::Torso.mesh()], &profile);
        assert_eq!(torso.max_b, 0.0);
    }
}
