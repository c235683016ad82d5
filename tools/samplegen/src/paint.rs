//! Vertex-colour painting of the clean character (CONVENTIONS.md §1), as
//! smooth fields of the position and the lattice row, so coincident corners
//! (UV seams, hard edges, poles) always agree and A changes gently along every
//! edge. Tolerances come from the profile's formulas:
//!
//! - B is raised under the nose, but never past
//!   [`b_limit`]: half the outline's world width at the nearest target
//!   distance, so the hull is never pushed deeper than its width can show.
//! - A never falls below [`a_floor`], so the outline stays at least one pixel
//!   wide at every target distance.

use cel_profile::{Profile, VertexColor};
use glam::Vec3;

use crate::body::{self, smoothstep, Piece, ARMPIT, HEAD_CENTRE, HEAD_RADII, UNDER_NOSE};
use crate::det;

/// The share of the outline's width that the hull's depth offset may use.
pub const BURY_MARGIN: f32 = 0.5;

/// Largest B whose hull offset stays within [`BURY_MARGIN`] of the outline's
/// world width at every target distance, for thickness `a` and distance `g`.
pub fn b_limit(profile: &Profile, a: f32, g: f32) -> f32 {
    let fov = profile.target.fov_deg.to_radians();
    let width = profile
        .target
        .distances
        .iter()
        .map(|&d| profile.outline_width_world(a, g, d, fov))
        .fold(f32::INFINITY, f32::min);
    BURY_MARGIN * width / profile.outline.z_max
}

/// Smallest A (in steps of 0.01) whose outline stays at least one pixel wide
/// up to the farthest target distance, for distance coefficient `g`.
pub fn a_floor(profile: &Profile, g: f32) -> f32 {
    let far = profile
        .target
        .distances
        .iter()
        .fold(0.0f32, |m, &d| m.max(d));
    (1..=100)
        .map(|k| k as f32 / 100.0)
        .find(|&a| {
            profile
                .outline_subpixel_distance(a, g, 1.0)
                .is_none_or(|d| d > far * 1.05)
        })
        .unwrap_or(1.0)
}

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

fn bump(p: Vec3, centre: Vec3, radius: f32) -> f32 {
    det::exp(-(p - centre).length_squared() / (radius * radius))
}

/// Armpit crease weight (either side).
fn armpit(p: Vec3) -> f32 {
    let mirrored = Vec3::new(-ARMPIT.x, ARMPIT.y, ARMPIT.z);
    bump(p, ARMPIT, 0.035).max(bump(p, mirrored, 0.035))
}

/// The controls of the clean character at position `p`, lattice row `t`.
pub fn paint(piece: Piece, p: Vec3, t: f32, profile: &Profile) -> VertexColor {
    let mut c = VertexColor::standard(&profile.vertex_color);
    let g = c.outline_distance;
    match piece {
        Piece::Head => {
            let h = ((p.y - HEAD_CENTRE.y) / HEAD_RADII.y).clamp(-1.0, 1.0);
            // Thick at the cheek, tapering like a pen stroke to the chin.
            c.outline_thickness = if h >= 0.0 {
                lerp(0.62, 0.5, smoothstep(0.0, 0.7, h))
            } else {
                lerp(0.62, 0.4, smoothstep(-0.15, -0.95, h))
            };
            // Self-shadow under the jaw.
            c.shadow_offset = 1.0 - 0.45 * smoothstep(-0.5, -0.9, h);
            // Erase the crease line under the nose.
            c.outline_z_offset = 0.35 * bump(p, UNDER_NOSE, 0.018);
        }
        Piece::Hair => {
            let dir = ((p - HEAD_CENTRE) / HEAD_RADII).normalize();
            c.shadow_offset = 1.0 - 0.2 * body::face_mask(dir);
            c.outline_thickness = 0.55 + 0.08 * smoothstep(0.0, 0.8, dir.y);
        }
        Piece::Bangs | Piece::BackHair | Piece::HairTuft => {
            c.shadow_offset = 1.0 - 0.25 * (1.0 - smoothstep(0.0, 0.3, t));
            // No B at the roots: a strand's root lies on the cap, so any
            // push there hides its line against the cap (OUTLINE_BURIED).
            c.outline_thickness = lerp(0.56, 0.42, t);
        }
        Piece::Torso => {
            c.shadow_offset =
                1.0 - 0.4 * bump(Vec3::Y * p.y, Vec3::Y * 0.51, 0.015) - 0.45 * armpit(p);
            c.outline_thickness = 0.5 + 0.1 * bump(Vec3::Y * p.y, Vec3::Y * 0.50, 0.02);
        }
        Piece::ArmLeft | Piece::ArmRight => {
            c.shadow_offset = 1.0 - 0.45 * armpit(p);
            let row = crate::atlas::arm_region(1.0).island_row(t);
            c.outline_thickness =
                0.5 + 0.08 * det::exp(-((row - body::CUFF_RIMS[1]) / 6.0).powi(2));
        }
        Piece::HandLeft | Piece::HandRight => {
            let side = if piece == Piece::HandLeft { 1.0 } else { -1.0 };
            let centre = body::hand_centre(side);
            let inward = (p - centre).normalize_or_zero().dot(Vec3::X * -side);
            let palm = smoothstep(0.2, 0.9, inward);
            c.shadow_offset = 1.0 - 0.4 * palm;
            c.outline_thickness = 0.5 - 0.06 * palm;
        }
    }
    c.outline_thickness = c.outline_thickness.max(a_floor(profile, g));
    // Keep clear of the limit by more than 8-bit rounding of A and B can move it.
    c.outline_z_offset = c
        .outline_z_offset
        .min(0.97 * b_limit(profile, c.outline_thickness, g));
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn b_limit_keeps_the_hull_offset_within_half_the_width() {
        let p = Profile::ggxrd();
        let b = b_limit(&p, 0.5, 0.5);
        let fov = p.target.fov_deg.to_radians();
        let near = p.outline_width_world(0.5, 0.5, p.target.distances[0], fov);
        assert!((p.outline_z_offset(b) - 0.5 * near).abs() < 1e-6);
        assert!(b_limit(&p, 1.0, 0.5) > b);
    }

    #[test]
    fn a_floor_is_the_first_thickness_visible_at_every_distance() {
        let p = Profile::ggxrd();
        let a = a_floor(&p, 0.5);
        let far = 8.0;
        assert!(p
            .outline_subpixel_distance(a, 0.5, 1.0)
            .is_none_or(|d| d > far));
        let below = p.outline_subpixel_distance(a - 0.01, 0.5, 1.0).unwrap();
        assert!(below <= far * 1.05, "{below}");
    }

    #[test]
    fn head_tapers_from_cheek_to_chin() {
        let p = Profile::ggxrd();
        let cheek = paint(
            Piece::Head,
            HEAD_CENTRE + Vec3::new(0.07, -0.01, 0.06),
            0.55,
            &p,
        );
        let chin = paint(
            Piece::Head,
            HEAD_CENTRE + Vec3::new(0.0, -0.1, 0.1),
            0.95,
            &p,
        );
        assert!(cheek.outline_thickness > chin.outline_thickness + 0.15);
        let nose = paint(Piece::Head, UNDER_NOSE, 0.55, &p);
        assert!(nose.outline_z_offset > 0.05);
        assert_eq!(cheek.outline_distance, 0.5);
    }
}
