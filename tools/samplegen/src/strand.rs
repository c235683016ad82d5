//! Hair strands: flattened tubes swept along quadratic Bézier curves
//! (position, tangent, and a frame from the tangent and the direction out of
//! the head), closed to a point at the root, inside the hair cap, and at the
//! tip. Each strand is its own lattice on an 8 × 32 texel slot of the atlas.

use std::f32::consts::{PI, TAU};

use glam::Vec3;

use crate::atlas;
use crate::body::{skull, HEAD_CENTRE};
use crate::det;
use crate::grid::{build, columns, rows, Surface};

/// A hair strand: a flattened tube swept along a quadratic Bézier, closed to
/// a point at the root (inside the cap) and at the tip.
#[derive(Debug, Clone, Copy)]
pub struct Strand {
    /// Root, inside the hair cap.
    pub root: Vec3,
    /// Bézier control point.
    pub control: Vec3,
    /// Tip.
    pub tip: Vec3,
    /// Half-width across the strand.
    pub width: f32,
    /// Half-thickness.
    pub thickness: f32,
}

impl Strand {
    fn place(&self, t: f32, s: f32) -> Vec3 {
        let u = 1.0 - t;
        let p = self.root * u * u + self.control * 2.0 * u * t + self.tip * t * t;
        let tangent = ((self.control - self.root) * u + (self.tip - self.control) * t).normalize();
        let out = (p - HEAD_CENTRE).normalize();
        let side = tangent.cross(out).normalize();
        let normal = side.cross(tangent).normalize();
        let profile = if t <= 0.0 || t >= 1.0 {
            0.0
        } else if t < 0.25 {
            det::sin(t / 0.25 * PI * 0.5)
        } else {
            det::powf(1.0 - (t - 0.25) / 0.75, 0.8)
        };
        let phi = TAU * s;
        p + (side * (self.width * det::cos(phi)) + normal * (self.thickness * det::sin(phi)))
            * profile
    }
}

fn strand_between(root_dir: Vec3, tip: Vec3, bulge: f32, width: f32, thickness: f32) -> Strand {
    let root = HEAD_CENTRE + skull(root_dir.normalize()) * 0.97;
    let mid = (root + tip) * 0.5 - HEAD_CENTRE;
    Strand {
        root,
        control: HEAD_CENTRE + mid.normalize() * bulge,
        tip,
        width,
        thickness,
    }
}

/// The strands over the forehead.
pub fn bangs() -> Vec<Strand> {
    (0..atlas::BANGS)
        .map(|i| {
            let a = -0.6 + 0.3 * i as f32;
            let tip = HEAD_CENTRE
                + Vec3::new(
                    det::sin(a) * 0.085,
                    0.03 - 0.012 * (i % 2) as f32,
                    0.112 * det::cos(a),
                );
            strand_between(
                Vec3::new(det::sin(a) * 0.5, 0.85, det::cos(a) * 0.5),
                tip,
                0.135,
                0.03,
                0.008,
            )
        })
        .collect()
}

/// The strands down the back.
pub fn back_strands() -> Vec<Strand> {
    (0..atlas::BACK_STRANDS)
        .map(|i| {
            let a = PI - 0.6 + 0.24 * i as f32;
            let tip = HEAD_CENTRE + Vec3::new(det::sin(a) * 0.1, -0.16, det::cos(a) * 0.12);
            strand_between(
                Vec3::new(det::sin(a) * 0.6, 0.75, det::cos(a) * 0.6),
                tip,
                0.145,
                0.036,
                0.011,
            )
        })
        .collect()
}

/// The tuft standing up from the crown, curling forward.
pub fn tuft() -> Strand {
    strand_between(
        Vec3::new(0.05, 1.0, 0.1),
        HEAD_CENTRE + Vec3::new(0.012, 0.165, 0.07),
        0.175,
        0.012,
        0.004,
    )
}

/// One lattice holding every strand of `list`, in atlas slots from `first_slot`.
pub fn strands(list: &[Strand], first_slot: usize) -> Surface {
    let mut all = Surface::default();
    for (k, strand) in list.iter().enumerate() {
        let r = atlas::strand_region(first_slot + k);
        all.append(build(
            r,
            &rows(r.h, 4.0, &[], &[]),
            &columns(r.w, 1.0, &[]),
            |t, s| strand.place(t, s),
        ));
    }
    all
}
