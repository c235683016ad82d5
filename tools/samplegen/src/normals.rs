//! Vertex normals by angle-weighted averaging of face normals (Thürmer and
//! Wüthrich, "Computing vertex normals from polygonal facets", 1998).
//!
//! Shading normals average over the corners that share a position *and* a
//! smoothing group, so hard edges stay hard and UV-seam copies agree. Outline
//! normals (`_OUTLINE_NORMAL`, CONVENTIONS.md §4) average over every corner at
//! a position, so the inverted hull stays closed across hard edges.

use std::collections::HashMap;

use glam::Vec3;

use crate::grid::Surface;

/// Exact position key; `-0.0` and `0.0` are one key.
pub fn position_key(p: Vec3) -> [u32; 3] {
    [
        (p.x + 0.0).to_bits(),
        (p.y + 0.0).to_bits(),
        (p.z + 0.0).to_bits(),
    ]
}

/// Angle-weighted face normals summed per key of each vertex, normalised.
fn averaged<K: std::hash::Hash + Eq>(surface: &Surface, key: impl Fn(usize) -> K) -> Vec<Vec3> {
    let mut sums: HashMap<K, Vec3> = HashMap::new();
    for tri in surface.triangles() {
        let p = tri.map(|i| surface.positions[i]);
        let face = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        for k in 0..3 {
            let e1 = (p[(k + 1) % 3] - p[k]).normalize_or_zero();
            let e2 = (p[(k + 2) % 3] - p[k]).normalize_or_zero();
            let angle = crate::det::acos(e1.dot(e2).clamp(-1.0, 1.0));
            *sums.entry(key(tri[k])).or_insert(Vec3::ZERO) += face * angle;
        }
    }
    (0..surface.positions.len())
        .map(|i| {
            sums.get(&key(i))
                .copied()
                .unwrap_or(Vec3::Y)
                .normalize_or(Vec3::Y)
        })
        .collect()
}

/// Shading normals: smooth within a smoothing group, hard between groups.
pub fn shading_normals(surface: &Surface) -> Vec<Vec3> {
    averaged(surface, |i| {
        (position_key(surface.positions[i]), surface.groups[i])
    })
}

/// Outline normals: smooth over every corner at one position.
pub fn outline_normals(surface: &Surface) -> Vec<Vec3> {
    averaged(surface, |i| position_key(surface.positions[i]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{build, columns, rows, Region};

    /// A cylinder with a hard rim between its side and its flat caps.
    fn can() -> Surface {
        let rows = rows(12.0, 2.0, &[], &[2.0, 10.0]);
        let cols = columns(16.0, 2.0, &[]);
        let region = Region::new(0.0, 0.0, 16.0, 12.0);
        build(region, &rows, &cols, |t, s| {
            let phi = std::f32::consts::TAU * s;
            // Caps from the poles (rows 1 and 11) to the rims (rows 2 and 10).
            let (r, y) = match region.island_row(t) {
                row if row <= 2.0 => (row - 1.0, 1.0),
                row if row >= 10.0 => (11.0 - row, -1.0),
                row => (1.0, 1.0 - 2.0 * (row - 2.0) / 8.0),
            };
            Vec3::new(r * phi.sin(), y, r * phi.cos())
        })
    }

    #[test]
    fn hard_rim_keeps_side_and_cap_normals_apart() {
        let s = can();
        let n = shading_normals(&s);
        let rim: Vec<usize> = (0..s.positions.len())
            .filter(|&i| s.positions[i].y == 1.0 && s.positions[i].length() > 1.4)
            .collect();
        assert!(rim.len() >= 2);
        let cap = rim.iter().filter(|&&i| n[i].y > 0.99).count();
        let side = rim.iter().filter(|&&i| n[i].y.abs() < 0.01).count();
        assert_eq!(cap + side, rim.len());
        assert!(cap > 0 && side > 0);
    }

    #[test]
    fn outline_normals_bisect_the_hard_rim() {
        let s = can();
        let n = outline_normals(&s);
        for (&p, n) in s.positions.iter().zip(&n) {
            if p.y == 1.0 && p.length() > 1.4 {
                let radial = Vec3::new(p.x, 0.0, p.z).normalize();
                // Between the cap normal (up) and the side normal (out).
                assert!(n.dot(Vec3::Y) > 0.4 && n.dot(radial) > 0.4, "{n:?}");
            }
        }
    }
}
