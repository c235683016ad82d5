//! The first surface along a ray, for the burial test: a bounding-volume
//! hierarchy over world-space triangles (binary, split at the median
//! centroid of the longest axis, up to four triangles a leaf), traversed
//! nearer child first, each leaf triangle tested with the Möller–Trumbore
//! ray–triangle intersection (1997). Triangles that face away from the ray
//! are skipped unless double-sided, as the engine culls them.
//!
//! One query, the closest hit, is all celkit asks of a ray; the BVH crates
//! on crates.io either pull a second linear-algebra library (bvh: nalgebra)
//! or a newer glam than the workspace's and a GPU-oriented builder (obvhs),
//! so the hundred lines live here. The hit distance does not depend on the
//! tree's shape, so the answer is the same for any build order.

use glam::Vec3;

/// One occluding triangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Occluder {
    /// Corners, counter-clockwise seen from the front.
    pub corners: [Vec3; 3],
    /// Drawn from both sides (the material's `doubleSided`).
    pub double_sided: bool,
}

#[derive(Debug, Clone, Copy)]
struct Node {
    min: Vec3,
    max: Vec3,
    /// Leaf: first triangle; inner: index of the left child (right is next to it).
    first: u32,
    /// Leaf: triangle count; inner: 0.
    count: u32,
}

/// The hierarchy and its triangles (reordered so each leaf's are contiguous).
#[derive(Debug, Clone, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    triangles: Vec<Occluder>,
}

const LEAF_SIZE: usize = 4;

/// Most triangles one ray tests. A ray through a real model tests a few
/// dozen; thousands of triangles on one ray's path are folded or corrupt
/// geometry (a fuzzed file took a second for 10k vertices), and the ray is
/// given up rather than let the cost grow with the square of the mesh.
pub const MAX_TESTS_PER_RAY: usize = 4096;

impl Bvh {
    /// Builds the hierarchy over `triangles`.
    pub fn build(mut triangles: Vec<Occluder>) -> Bvh {
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(2 * triangles.len() / LEAF_SIZE + 1),
            triangles: Vec::new(),
        };
        let n = triangles.len();
        if n > 0 {
            bvh.nodes.push(bounds(&triangles, 0, n));
            bvh.split(&mut triangles, 0, 0, n);
        }
        bvh.triangles = triangles;
        bvh
    }

    fn split(&mut self, triangles: &mut [Occluder], node: usize, lo: usize, hi: usize) {
        if hi - lo <= LEAF_SIZE {
            return;
        }
        let centroid = |t: &Occluder| (t.corners[0] + t.corners[1] + t.corners[2]) / 3.0;
        let (cmin, cmax) = triangles[lo..hi].iter().map(centroid).fold(
            (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
            |(a, b), c| (a.min(c), b.max(c)),
        );
        let extent = cmax - cmin;
        let axis = if extent.x >= extent.y && extent.x >= extent.z {
            0
        } else if extent.y >= extent.z {
            1
        } else {
            2
        };
        if extent[axis] <= 0.0 {
            return; // every centroid at one point: one leaf
        }
        let mid = (lo + hi) / 2;
        triangles[lo..hi].select_nth_unstable_by(mid - lo, |a, b| {
            centroid(a)[axis].total_cmp(&centroid(b)[axis])
        });
        let left = self.nodes.len();
        self.nodes.push(bounds(triangles, lo, mid));
        self.nodes.push(bounds(triangles, mid, hi));
        self.nodes[node].first = left as u32;
        self.nodes[node].count = 0;
        self.split(triangles, left, lo, mid);
        self.split(triangles, left + 1, mid, hi);
    }

    /// The distance along the unit `direction` from `origin` to the first
    /// surface the engine draws, if any lies closer than `max`; `None` too
    /// for a ray given up after [`MAX_TESTS_PER_RAY`] triangle tests.
    pub fn first_hit(&self, origin: Vec3, direction: Vec3, max: f32) -> Option<f32> {
        if self.nodes.is_empty() {
            return None;
        }
        let inverse = direction.recip();
        let mut best = max;
        let mut tests = 0usize;
        let mut stack = vec![0usize];
        while let Some(i) = stack.pop() {
            let node = self.nodes[i];
            if slab(node.min, node.max, origin, inverse) >= best {
                continue;
            }
            if node.count > 0 {
                let first = node.first as usize;
                tests += node.count as usize;
                if tests > MAX_TESTS_PER_RAY {
                    return None;
                }
                for t in &self.triangles[first..first + node.count as usize] {
                    if let Some(d) = intersect(t, origin, direction) {
                        best = best.min(d);
                    }
                }
                continue;
            }
            let (l, r) = (node.first as usize, node.first as usize + 1);
            let (dl, dr) = (
                slab(self.nodes[l].min, self.nodes[l].max, origin, inverse),
                slab(self.nodes[r].min, self.nodes[r].max, origin, inverse),
            );
            // Nearer child on top of the stack.
            if dl <= dr {
                stack.extend([r, l]);
            } else {
                stack.extend([l, r]);
            }
        }
        (best < max).then_some(best)
    }
}

fn bounds(triangles: &[Occluder], lo: usize, hi: usize) -> Node {
    let (min, max) = triangles[lo..hi].iter().flat_map(|t| t.corners).fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(a, b), c| (a.min(c), b.max(c)),
    );
    Node {
        min,
        max,
        first: lo as u32,
        count: (hi - lo) as u32,
    }
}

/// Entry distance of the ray into the box, infinity on a miss.
fn slab(min: Vec3, max: Vec3, origin: Vec3, inverse: Vec3) -> f32 {
    let t0 = (min - origin) * inverse;
    let t1 = (max - origin) * inverse;
    let near = t0.min(t1).max_element().max(0.0);
    let far = t0.max(t1).min_element();
    // NaN (a zero direction component on the slab's plane) counts as a hit.
    if near <= far || far.is_nan() || near.is_nan() {
        near
    } else {
        f32::INFINITY
    }
}

/// Möller–Trumbore: the ray parameter of the hit, for triangles the engine
/// draws from this side.
fn intersect(t: &Occluder, origin: Vec3, direction: Vec3) -> Option<f32> {
    let [a, b, c] = t.corners;
    let (e1, e2) = (b - a, c - a);
    if !t.double_sided && e1.cross(e2).dot(direction) >= 0.0 {
        return None; // seen from behind: culled
    }
    let p = direction.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-12 {
        return None;
    }
    let inv = 1.0 / det;
    let s = origin - a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = direction.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let d = e2.dot(q) * inv;
    (d > 0.0).then_some(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad(z: f32, double_sided: bool) -> Vec<Occluder> {
        let p = |x: f32, y: f32| Vec3::new(x, y, z);
        vec![
            Occluder {
                corners: [p(-1.0, -1.0), p(1.0, -1.0), p(1.0, 1.0)],
                double_sided,
            },
            Occluder {
                corners: [p(-1.0, -1.0), p(1.0, 1.0), p(-1.0, 1.0)],
                double_sided,
            },
        ]
    }

    #[test]
    fn a_ray_through_thousands_of_stacked_triangles_is_given_up() {
        // Quads facing away from the ray, stacked along it, then one it sees.
        let stack = |n: usize| {
            let mut all: Vec<Occluder> =
                (0..n).flat_map(|i| quad(i as f32 * 1e-3, false)).collect();
            all.extend(quad(n as f32 * 1e-3, true));
            Bvh::build(all)
        };
        let (origin, up) = (Vec3::new(0.1, 0.2, -1.0), Vec3::Z);
        let few = stack(100).first_hit(origin, up, 10.0).expect("seen");
        assert!((few - 1.1).abs() < 1e-4, "{few}");
        assert_eq!(stack(MAX_TESTS_PER_RAY).first_hit(origin, up, 10.0), None);
    }

    #[test]
    fn the_nearest_front_face_is_hit_and_back_faces_are_culled() {
        let mut tris = quad(0.0, false);
        tris.extend(quad(-2.0, false));
        // Many small triangles far away, so the tree has inner nodes.
        for i in 0..40 {
            tris.extend(quad(-10.0 - i as f32, false));
        }
        let bvh = Bvh::build(tris);
        let down = Vec3::new(0.0, 0.0, -1.0);
        let hit = bvh
            .first_hit(Vec3::new(0.2, 0.3, 5.0), down, 100.0)
            .unwrap();
        assert!((hit - 5.0).abs() < 1e-5, "{hit}");
        // From below, every quad faces away: all culled.
        assert_eq!(
            bvh.first_hit(Vec3::new(0.2, 0.3, -100.0), -down, 200.0),
            None
        );
        // Outside the quads' extent: a miss.
        assert_eq!(bvh.first_hit(Vec3::new(3.0, 0.0, 5.0), down, 100.0), None);
        // Closer than `max` only.
        assert_eq!(bvh.first_hit(Vec3::new(0.2, 0.3, 5.0), down, 4.0), None);
        let two = Bvh::build(quad(0.0, true));
        assert!(two
            .first_hit(Vec3::new(0.0, 0.1, -3.0), -down, 10.0)
            .is_some());
    }
}
