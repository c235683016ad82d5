//! The sample character's shapes: a stylised bust built from lathed and swept
//! lattices (deformed ellipsoids, lathe profiles; the hair strands are in
//! [`crate::strand`]).
//! Metres, +Y up, the character faces +Z. Every shape is a closed surface.
//!
//! Each piece owns a rectangle of the 256² texture atlas ([`crate::atlas`]);
//! its lattice rows include the texel rows of the line texture that run over
//! it, so the lines follow rings of mesh edges.

use std::f32::consts::{PI, TAU};

use glam::Vec3;

use crate::atlas;
use crate::det;
use crate::grid::{build, columns, rows, Surface, GUTTER};
use crate::strand::{back_strands, bangs, strands, tuft};

/// The pieces of the character, one glTF mesh (one primitive) each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Piece {
    /// Face and skull.
    Head,
    /// The hair cap.
    Hair,
    /// Strands over the forehead.
    Bangs,
    /// Strands down the back.
    BackHair,
    /// Torso with the neck, a collar and a belt.
    Torso,
    /// The character's left arm (+X), sleeve and cuff.
    ArmLeft,
    /// The character's right arm (−X).
    ArmRight,
    /// Left fist.
    HandLeft,
    /// Right fist.
    HandRight,
    /// A single tuft of hair standing up from the crown.
    HairTuft,
}

impl Piece {
    /// Every piece, in mesh order.
    pub const ALL: [Piece; 10] = [
        Piece::Head,
        Piece::Hair,
        Piece::Bangs,
        Piece::BackHair,
        Piece::Torso,
        Piece::ArmLeft,
        Piece::ArmRight,
        Piece::HandLeft,
        Piece::HandRight,
        Piece::HairTuft,
    ];

    /// Mesh and node name.
    pub fn name(self) -> &'static str {
        match self {
            Piece::Head => "head",
            Piece::Hair => "hair",
            Piece::Bangs => "bangs",
            Piece::BackHair => "back_hair",
            Piece::Torso => "torso",
            Piece::ArmLeft => "arm_left",
            Piece::ArmRight => "arm_right",
            Piece::HandLeft => "hand_left",
            Piece::HandRight => "hand_right",
            Piece::HairTuft => "hair_tuft",
        }
    }

    /// glTF mesh index.
    pub fn mesh(self) -> usize {
        Piece::ALL.iter().position(|&p| p == self).unwrap_or(0)
    }

    /// Material index: 0 skin, 1 hair, 2 cloth.
    pub fn material(self) -> usize {
        match self {
            Piece::Head | Piece::HandLeft | Piece::HandRight => 0,
            Piece::Hair | Piece::Bangs | Piece::BackHair | Piece::HairTuft => 1,
            Piece::Torso | Piece::ArmLeft | Piece::ArmRight => 2,
        }
    }

    /// True where the piece has hard edges (split shading normals), so it
    /// carries `_OUTLINE_NORMAL`.
    pub fn has_hard_edges(self) -> bool {
        matches!(self, Piece::Torso | Piece::ArmLeft | Piece::ArmRight)
    }

    /// The lattice of the piece.
    pub fn surface(self) -> Surface {
        match self {
            Piece::Head => head(),
            Piece::Hair => hair(),
            Piece::Bangs => strands(&bangs(), 0),
            Piece::BackHair => strands(&back_strands(), atlas::BANGS),
            Piece::Torso => torso(),
            Piece::ArmLeft => arm(1.0),
            Piece::ArmRight => arm(-1.0),
            Piece::HandLeft => hand(1.0),
            Piece::HandRight => hand(-1.0),
            Piece::HairTuft => strands(&[tuft()], atlas::TUFT_SLOT),
        }
    }
}

/// Centre of the head ellipsoid.
pub const HEAD_CENTRE: Vec3 = Vec3::new(0.0, 0.655, 0.01);
/// Head half-extents before the jaw narrows.
pub const HEAD_RADII: Vec3 = Vec3::new(0.092, 0.11, 0.1);
/// Where the armpit creases are (left; mirror x for the right).
pub const ARMPIT: Vec3 = Vec3::new(0.15, 0.385, -0.005);
/// The point under the nose where B is raised.
pub const UNDER_NOSE: Vec3 = Vec3::new(0.0, 0.63, 0.112);

/// Direction on the unit sphere for lattice parameters: `t` from the top pole
/// (0) to the bottom pole (1), `s` around from the back (0) through the
/// character's right (0.25) and front (0.5).
pub fn sphere_dir(t: f32, s: f32) -> Vec3 {
    let (theta, phi) = (PI * t, TAU * s);
    let ring = if t <= 0.0 || t >= 1.0 {
        0.0
    } else {
        det::sin(theta)
    };
    let y = if t <= 0.0 {
        1.0
    } else if t >= 1.0 {
        -1.0
    } else {
        det::cos(theta)
    };
    Vec3::new(-ring * det::sin(phi), y, -ring * det::cos(phi))
}

/// The skull and jaw offset from the head centre: an ellipsoid whose lower
/// half narrows into a jaw and pushes the chin forward.
pub fn skull(dir: Vec3) -> Vec3 {
    let low = (-dir.y).max(0.0);
    let jaw = 1.0 - 0.3 * det::powf(low, 1.5);
    let mut p = Vec3::new(
        dir.x * HEAD_RADII.x * jaw,
        dir.y * HEAD_RADII.y,
        dir.z * HEAD_RADII.z * (1.0 - 0.1 * low),
    );
    p.z += 0.018 * low * dir.z.max(0.0);
    p
}

/// Hermite smoothstep from `e0` to `e1` (either order), clamped.
pub fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Head latitude (degrees from the top) at head texel rows, from the
/// island's first row to its last. The rows around the cheek line are
/// spread wider on the model than the rest, so one texel of the line still
/// covers a pixel at the farthest target distance.
const HEAD_LATITUDE: [(f32, [f32; 1]); 4] = [
    (GUTTER, [0.0]),
    (68.0, [90.0]),
    (78.0, [118.0]),
    (128.0 - GUTTER, [180.0]),
];

/// Head: the skull plus a nose bump.
fn head() -> Surface {
    let r = atlas::HEAD;
    let extra = [
        atlas::CHEEK_ROW + atlas::LINE_WIDTH,
        HEAD_LATITUDE[1].0,
        HEAD_LATITUDE[2].0,
    ];
    build(
        r,
        &rows(r.h, 4.0, &extra, &[]),
        &columns(r.w, 4.0, &[]),
        |t, s| {
            let [latitude] = table(&HEAD_LATITUDE, r.island_row(t));
            let dir = sphere_dir(latitude / 180.0, s);
            let nose_dir = Vec3::new(0.0, -0.1, 1.0).normalize();
            let bump = 0.012 * det::exp(-(1.0 - dir.dot(nose_dir)) / 0.02);
            HEAD_CENTRE + skull(dir) + Vec3::Z * bump
        },
    )
}

/// How much of the hair cap lies inside the head (the face and under the jaw).
pub fn face_mask(dir: Vec3) -> f32 {
    let front = smoothstep(0.15, 0.4, dir.z) * (1.0 - smoothstep(0.2, 0.4, dir.y));
    let bottom = smoothstep(-0.3, -0.5, dir.y);
    front.max(bottom)
}

/// Hair cap: the skull scaled out, and pulled inside the head over the face.
fn hair() -> Surface {
    let r = atlas::HAIR;
    build(
        r,
        &rows(r.h, 4.0, &[], &[]),
        &columns(r.w, 4.0, &[]),
        |t, s| {
            let dir = sphere_dir(t, s);
            HEAD_CENTRE + skull(dir) * (1.09 - 0.22 * face_mask(dir))
        },
    )
}

/// Linear interpolation in a keyed table of `(texel row, values…)`.
fn table<const N: usize>(keys: &[(f32, [f32; N])], row: f32) -> [f32; N] {
    let k = keys
        .windows(2)
        .position(|w| row <= w[1].0)
        .unwrap_or(keys.len() - 2);
    let ((r0, a), (r1, b)) = (keys[k], keys[k + 1]);
    let f = ((row - r0) / (r1 - r0)).clamp(0.0, 1.0);
    std::array::from_fn(|i| a[i] + (b[i] - a[i]) * f)
}

/// Torso lathe profile: texel row → (y, half-width x, half-depth z).
const TORSO_PROFILE: [(f32, [f32; 3]); 13] = [
    (GUTTER, [0.63, 0.0, 0.0]),
    (4.0, [0.625, 0.036, 0.036]),
    (28.0, [0.515, 0.04, 0.039]),
    (atlas::COLLAR_RIM, [0.50, 0.055, 0.05]),
    (40.0, [0.47, 0.13, 0.085]),
    (48.0, [0.44, 0.175, 0.10]),
    (56.0, [0.40, 0.18, 0.105]),
    (64.0, [0.34, 0.165, 0.11]),
    (84.0, [0.22, 0.135, 0.09]),
    (100.0, [0.12, 0.14, 0.095]),
    (120.0, [0.03, 0.12, 0.08]),
    (124.0, [0.005, 0.09, 0.06]),
    (128.0 - GUTTER, [0.0, 0.0, 0.0]),
];

/// Torso with neck: a lathe whose collar rim is a hard edge. The neck and
/// collar rows are unwrapped onto a narrower span of the region
/// ([`atlas::torso_span`]), so a texel there covers as much of the small
/// ring as it does further down.
fn torso() -> Surface {
    let r = atlas::TORSO;
    let line_rows = atlas::torso_line_rows();
    let mut surface = build(
        r,
        &rows(r.h, 4.0, &line_rows, &[atlas::COLLAR_RIM]),
        &columns(r.w, 4.0, &atlas::torso_line_columns()),
        |t, s| {
            let [y, rx, rz] = table(&TORSO_PROFILE, r.island_row(t));
            let phi = TAU * s;
            Vec3::new(-rx * det::sin(phi), y, -0.005 - rz * det::cos(phi))
        },
    );
    let atlas_size = crate::grid::ATLAS as f32;
    let centre = (r.x + r.w * 0.5) / atlas_size;
    for uv in &mut surface.uvs {
        let row = uv[1] * atlas_size - r.y;
        // The island keeps its gutter inside the narrower span too.
        uv[0] = centre
            + (uv[0] - centre) * (atlas::torso_span(row) - 2.0 * GUTTER) / (r.w - 2.0 * GUTTER);
    }
    surface
}

/// Arm lathe profile along the arm axis: texel row → (t along the arm, radius).
const ARM_PROFILE: [(f32, [f32; 2]); 10] = [
    (GUTTER, [0.0, 0.0]),
    (4.0, [0.015, 0.035]),
    (12.0, [0.06, 0.048]),
    (56.0, [0.45, 0.04]),
    (96.0, [0.78, 0.036]),
    (100.0, [0.80, 0.036]),
    (104.0, [0.81, 0.05]),
    (114.0, [0.93, 0.049]),
    (120.0, [0.932, 0.03]),
    (128.0 - GUTTER, [0.934, 0.0]),
];

/// The cuff's hard rims (arm texel rows): the sleeve's end, the cuff band's
/// top and bottom. The band spans few rows so that its texels stay at least
/// a pixel wide at the farthest target distance.
pub const CUFF_RIMS: [f32; 3] = [100.0, 104.0, 114.0];
/// Arm length, metres.
const ARM_LENGTH: f32 = 0.42;

/// Shoulder joint and arm direction for `side` = +1 (left) or −1 (right).
pub fn arm_axis(side: f32) -> (Vec3, Vec3) {
    (
        Vec3::new(0.135 * side, 0.445, -0.005),
        Vec3::new(0.3 * side, -1.0, 0.1).normalize(),
    )
}

/// An orthonormal frame around `axis`: (front, across).
fn frame(axis: Vec3) -> (Vec3, Vec3) {
    let front = (Vec3::Z - axis * Vec3::Z.dot(axis)).normalize();
    (front, axis.cross(front))
}

fn arm(side: f32) -> Surface {
    let r = atlas::arm_region(side);
    let (shoulder, axis) = arm_axis(side);
    let (front, across) = frame(axis);
    build(
        r,
        &rows(
            r.h,
            4.0,
            &[atlas::CUFF_LINE_ROW + atlas::LINE_WIDTH],
            &CUFF_RIMS,
        ),
        &columns(r.w, 4.0, &[]),
        |t, s| {
            let [along, radius] = table(&ARM_PROFILE, r.island_row(t));
            let phi = TAU * s;
            shoulder
                + axis * (along * ARM_LENGTH)
                + (across * -det::sin(phi) - front * det::cos(phi)) * radius
        },
    )
}

/// Centre of a fist.
pub fn hand_centre(side: f32) -> Vec3 {
    let (shoulder, axis) = arm_axis(side);
    shoulder + axis * ARM_LENGTH
}

/// A fist: an ellipsoid along the arm axis.
fn hand(side: f32) -> Surface {
    let r = atlas::hand_region(side);
    let (_, axis) = arm_axis(side);
    let (front, across) = frame(axis);
    let centre = hand_centre(side);
    build(
        r,
        &rows(r.h, 4.0, &[], &[]),
        &columns(r.w, 1.0, &[]),
        |t, s| {
            let d = sphere_dir(t, s);
            centre + axis * (-d.y * 0.05) + across * (d.x * 0.03) + front * (-d.z * 0.037)
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::signed_volume;

    #[test]
    fn every_piece_is_closed_and_outward() {
        for piece in Piece::ALL {
            let s = piece.surface();
            assert!(signed_volume(&s) > 0.0, "{}", piece.name());
            for [a, b, c] in s.triangles() {
                let (p, q, r) = (s.positions[a], s.positions[b], s.positions[c]);
                assert!(
                    (q - p).cross(r - p).length() > 1e-9,
                    "{}: degenerate triangle {a} {b} {c}",
                    piece.name()
                );
            }
        }
    }

    #[test]
    fn a_few_thousand_triangles() {
        let total: usize = Piece::ALL
            .iter()
            .map(|p| p.surface().indices.len() / 3)
            .sum();
        assert!((2000..10000).contains(&total), "{total}");
    }
}
