//! The meshes of the stability scenes, built in code: boxes with split
//! normals at every hard edge (as exporters write them), single-sided cards
//! and ribbons, prisms with few sides, and one `COLOR_0` per vertex from the
//! controls the scene asks for.

use std::f32::consts::TAU;

use cel_profile::{Profile, VertexColor};
use cel_scene::{ColorSet, Primitive};
use glam::Vec3;

/// The four controls of `COLOR_0`: outline thickness A, outline distance G
/// and z-offset B (R, the shadow offset, stays at its standard 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controls {
    /// A: 0 no outline, 0.5 the standard width.
    pub thickness: f32,
    /// G: 0 the width fixed in the world, 1 fixed on screen.
    pub distance: f32,
    /// B: the hull's push away from the eye, in units of `outline.z_max`.
    pub z_offset: f32,
}

impl Controls {
    /// The standard width, fixed on screen (G = 1), no z-offset.
    pub const ON_SCREEN: Controls = Controls {
        thickness: 0.5,
        distance: 1.0,
        z_offset: 0.0,
    };

    /// No outline (A = 0).
    pub const NONE: Controls = Controls {
        thickness: 0.0,
        distance: 1.0,
        z_offset: 0.0,
    };

    /// `COLOR_0` in the ggxrd layout.
    pub fn rgba(self) -> [f32; 4] {
        let layout = Profile::ggxrd().vertex_color;
        let mut c = VertexColor::standard(&layout);
        c.outline_thickness = self.thickness;
        c.outline_distance = self.distance;
        c.outline_z_offset = self.z_offset;
        c.to_rgba(&layout)
    }
}

/// A triangle primitive from positions, normals and indices, every vertex
/// carrying `controls`.
pub fn primitive(
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    indices: Vec<u32>,
    controls: Controls,
) -> Primitive {
    let mut p = Primitive::from_positions(positions);
    p.normals = Some(normals);
    p.indices = Some(indices);
    painted(p, controls)
}

/// `p` with every vertex's `COLOR_0` at `controls` (float VEC4).
pub fn painted(mut p: Primitive, controls: Controls) -> Primitive {
    p.colors = vec![ColorSet::float_rgba(
        &p,
        vec![controls.rgba(); p.positions.len()],
    )];
    p
}

/// A box from `min` to `max`: four vertices per face with the face's
/// normal, so every edge is a hard edge with split normals.
pub fn split_box(min: Vec3, max: Vec3, controls: Controls) -> Primitive {
    let (mut positions, mut normals, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    for axis in 0..3 {
        for side in [-1.0f32, 1.0] {
            let n = Vec3::from_array(std::array::from_fn(|k| if k == axis { side } else { 0.0 }));
            // Two axes across the face, ordered so that u × v = n.
            let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
            let (a, b) = if side > 0.0 { (a, b) } else { (b, a) };
            let base = positions.len() as u32;
            for (i, j) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                let mut p = [0.0; 3];
                p[axis] = if side > 0.0 { max[axis] } else { min[axis] };
                p[a] = if i == 0 { min[a] } else { max[a] };
                p[b] = if j == 0 { min[b] } else { max[b] };
                positions.push(p);
                normals.push(n.to_array());
            }
            indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    primitive(positions, normals, indices, controls)
}

/// A square card `[-half, half]²` in the z = 0 plane facing +Z, `n`×`n`
/// quads, one-sided: an open border all round.
pub fn card(half: f32, n: u32, controls: Controls) -> Primitive {
    let mut p = cel_preview::shapes::tessellated_square(n);
    p.positions
        .iter_mut()
        .for_each(|v| *v = v.map(|c| c * half));
    painted(p, controls)
}

/// A single-sided strand: a ribbon `width` wide following an arc of
/// `length` bent by `bend` radians in the x–y plane, facing +Z.
pub fn ribbon(length: f32, width: f32, bend: f32, controls: Controls) -> Primitive {
    let steps = 24;
    let (mut positions, mut indices) = (Vec::new(), Vec::new());
    let radius = length / bend;
    for k in 0..=steps {
        let a = bend * (k as f32 / steps as f32 - 0.5);
        // The arc's centre line, and its normal in the plane.
        let centre = Vec3::new(
            radius * a.sin(),
            radius * (1.0 - a.cos()) - 0.1 * length,
            0.0,
        );
        let across = Vec3::new(-a.sin(), a.cos(), 0.0) * (width / 2.0);
        positions.push((centre - across).to_array());
        positions.push((centre + across).to_array());
    }
    for k in 0..steps as u32 {
        let (a, b, c, d) = (2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3);
        indices.extend([a, c, d, a, d, b]);
    }
    let count = positions.len();
    primitive(positions, vec![[0.0, 0.0, 1.0]; count], indices, controls)
}

/// A prism of `sides` sides around the y axis, `radius` to its vertices,
/// `height` tall, open at both ends, with smooth normals (each vertex's
/// normal points out from the axis), turned by `turn` radians about y:
/// at `turn` = 0 a vertex points along +X.
pub fn prism(sides: u32, radius: f32, height: f32, turn: f32, controls: Controls) -> Primitive {
    let rings = 4;
    let (mut positions, mut normals, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    for r in 0..=rings {
        let y = height * (r as f32 / rings as f32 - 0.5);
        for s in 0..sides {
            let a = turn + TAU * s as f32 / sides as f32;
            let out = Vec3::new(a.cos(), 0.0, -a.sin());
            positions.push((out * radius + Vec3::Y * y).to_array());
            normals.push(out.to_array());
        }
    }
    for r in 0..rings {
        for s in 0..sides {
            let v = |rr: u32, ss: u32| rr * sides + ss % sides;
            let (a, b, c, d) = (v(r, s), v(r, s + 1), v(r + 1, s), v(r + 1, s + 1));
            indices.extend([a, b, d, a, d, c]);
        }
    }
    primitive(positions, normals, indices, controls)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Six times the signed volume: positive when wound outward.
    fn volume(p: &Primitive) -> f32 {
        p.triangles()
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| Vec3::from(p.positions[i as usize]));
                a.dot(b.cross(c))
            })
            .sum()
    }

    #[test]
    fn the_box_is_closed_outward_and_every_corner_split_three_ways() {
        let b = split_box(Vec3::splat(-0.5), Vec3::splat(0.5), Controls::ON_SCREEN);
        assert!((volume(&b) - 6.0).abs() < 1e-4, "{}", volume(&b));
        assert_eq!(b.positions.len(), 24);
        for t in b.triangles() {
            let [p, q, r] = t.map(|i| Vec3::from(b.positions[i as usize]));
            let n = Vec3::from(b.normals.as_ref().unwrap()[t[0] as usize]);
            assert!(
                (q - p).cross(r - p).dot(n) > 0.0,
                "winding against the normal"
            );
        }
    }

    #[test]
    fn cards_ribbons_and_prisms_face_their_normals() {
        for p in [
            card(0.5, 2, Controls::ON_SCREEN),
            ribbon(1.0, 0.1, 1.0, Controls::ON_SCREEN),
            prism(4, 0.1, 1.0, 0.3, Controls::ON_SCREEN),
        ] {
            let normals = p.normals.clone().unwrap();
            for t in p.triangles() {
                let [a, b, c] = t.map(|i| Vec3::from(p.positions[i as usize]));
                let n = Vec3::from(normals[t[0] as usize]) + Vec3::from(normals[t[1] as usize]);
                assert!((b - a).cross(c - a).dot(n) > 0.0);
            }
        }
    }
}
