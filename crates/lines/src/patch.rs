//! Closed patches: the border of a texel rectangle mapped onto a closed
//! curve (an ellipse, a closed Bézier chain), the "muscle bulge" of
//! CONVENTIONS.md §6. Each side of the rectangle takes a share of the curve
//! in proportion to its length; rings of vertices follow the curve at the
//! paper margin outside the border, the border's outer and inner edges, and
//! the paper margin inside it. Between rings the patch is quads whose edges
//! run along the drawn line; the interior, which carries only paper, is
//! triangulated by spade's constrained Delaunay triangulation with the
//! innermost ring as constraint edges, so the topology follows the line.

use spade::{ConstrainedDelaunayTriangulation, HasPosition, Point2, Triangulation};

use crate::adaptive::stations;
use crate::curve::{add_scaled, dense_from_points, WidthProfile};
use crate::strip::{LineMesh, Tolerance};
use crate::LinesError;

/// The closed curve of a patch, in the XY plane (the patch faces +Z).
#[derive(Debug, Clone, PartialEq)]
pub enum ClosedShape {
    /// An ellipse with `center`, semi-axes `radii`, rotated by `rotation` radians.
    Ellipse {
        /// Centre.
        center: [f64; 2],
        /// Semi-axes along X and Y before rotation.
        radii: [f64; 2],
        /// Rotation, radians counter-clockwise.
        rotation: f64,
    },
    /// A closed cubic Bézier chain: 3n + 1 points with the last equal to the
    /// first, or 3n points whose last segment wraps back to the first point.
    Bezier(Vec<[f64; 2]>),
}

/// The texel rectangle whose border the patch carries.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RectTarget {
    /// Texture `[width, height]`.
    pub texture: [u32; 2],
    /// Top-left texel of the box.
    pub min: [u32; 2],
    /// Bottom-right texel, exclusive.
    pub max: [u32; 2],
    /// Border thickness in texels.
    pub thickness: u32,
    /// Paper texels carried on each side of the border.
    pub margin: u32,
}

/// Dense samples of the closed shape, counter-clockwise, without the closing duplicate.
fn shape_points(shape: &ClosedShape, place: &str) -> Result<Vec<[f64; 3]>, LinesError> {
    let mut points = match shape {
        ClosedShape::Ellipse {
            center,
            radii,
            rotation,
        } => {
            if !center.iter().chain([rotation]).all(|c| c.is_finite()) {
                return Err(LinesError::spec(
                    format!("{place}.ellipse"),
                    "centre and rotation must be finite",
                ));
            }
            if !(radii[0] > 0.0 && radii[1] > 0.0 && radii.iter().all(|r| r.is_finite())) {
                return Err(LinesError::spec(
                    format!("{place}.ellipse.radii"),
                    "must be positive",
                ));
            }
            let (s, c) = rotation.sin_cos();
            (0..1024)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / 1024.0;
                    let (x, y) = (radii[0] * a.cos(), radii[1] * a.sin());
                    [center[0] + c * x - s * y, center[1] + s * x + c * y, 0.0]
                })
                .collect::<Vec<_>>()
        }
        ClosedShape::Bezier(given) => {
            if given.iter().flatten().any(|c| !c.is_finite()) {
                return Err(LinesError::spec(
                    format!("{place}.bezier"),
                    "every point must be finite",
                ));
            }
            // 3n + 1 points ending on the first, or 3n points that wrap back to it.
            let mut p = given.clone();
            let closed = p.len() >= 4 && p[0] == p[p.len() - 1] && (p.len() - 1).is_multiple_of(3);
            if !closed && p.len() >= 3 && p.len().is_multiple_of(3) {
                p.push(p[0]);
            }
            let n = p.len();
            if n < 4 || !(n - 1).is_multiple_of(3) || p[0] != p[n - 1] {
                return Err(LinesError::spec(
                    format!("{place}.bezier"),
                    format!(
                        "{} points: a closed cubic Bézier chain needs 3n + 1 points with the last \
                         equal to the first, or 3n points that wrap back to the first",
                        given.len()
                    ),
                ));
            }
            let mut out = Vec::new();
            for seg in (0..n - 1).step_by(3) {
                for k in 0..128 {
                    let t = k as f64 / 128.0;
                    let u = 1.0 - t;
                    let w = [u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t];
                    let mut q = [0.0; 3];
                    for (i, wk) in w.iter().enumerate() {
                        q[0] += p[seg + i][0] * wk;
                        q[1] += p[seg + i][1] * wk;
                    }
                    out.push(q);
                }
            }
            out
        }
    };
    let area: f64 = (0..points.len())
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % points.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum();
    if area.is_nan() || area.abs() <= 1e-18 {
        return Err(LinesError::spec(place, "the closed curve encloses no area"));
    }
    if area < 0.0 {
        points.reverse();
    }
    Ok(points)
}

#[derive(Debug, Clone, Copy)]
struct PatchVertex {
    position: Point2<f64>,
    uv: [f64; 2],
}

impl HasPosition for PatchVertex {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.position
    }
}

/// A built patch: the mesh and the ring edges that are constraints.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchMesh {
    /// The triangles.
    pub mesh: LineMesh,
    /// Every ring edge, as vertex-index pairs; each is an edge of the triangulation.
    pub constraints: Vec<[u32; 2]>,
}

impl RectTarget {
    fn check(&self, place: &str) -> Result<(), LinesError> {
        let [w, h] = self.texture;
        let m = self.margin;
        let side =
            (self.max[0].saturating_sub(self.min[0])).min(self.max[1].saturating_sub(self.min[1]));
        if self.thickness == 0 {
            return Err(LinesError::spec(
                format!("{place}.rect.width"),
                "a line needs at least 1 texel",
            ));
        }
        if 2 * (self.thickness + m) >= side {
            return Err(LinesError::spec(
                format!("{place}.rect"),
                "the box is too small for its border and margins",
            ));
        }
        if self.min[0] < m || self.min[1] < m || self.max[0] + m > w || self.max[1] + m > h {
            return Err(LinesError::spec(
                format!("{place}.rect"),
                format!("the box and its {m}-texel margin are outside the {w}×{h} texture"),
            ));
        }
        Ok(())
    }

    /// Texel coordinates of the point at fraction `f` of side `side` (0 top, 1 right,
    /// 2 bottom, 3 left) of the ring inset `d` texels into the box.
    fn ring_point(&self, side: usize, f: f64, d: f64) -> [f64; 2] {
        let (x0, y0) = (self.min[0] as f64 + d, self.min[1] as f64 + d);
        let (x1, y1) = (self.max[0] as f64 - d, self.max[1] as f64 - d);
        match side {
            0 => [x0 + f * (x1 - x0), y0],
            1 => [x1, y0 + f * (y1 - y0)],
            2 => [x1 - f * (x1 - x0), y1],
            _ => [x0, y1 - f * (y1 - y0)],
        }
    }
}

fn inside(polygon: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut inside = false;
    let n = polygon.len();
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            inside = !inside;
        }
    }
    inside
}

/// Builds the patch carrying `rect`'s border onto `shape` with line weight
/// `width` (world units), stations chosen within `tolerance`.
pub fn build_patch(
    shape: &ClosedShape,
    rect: &RectTarget,
    width: f64,
    tolerance: Tolerance,
    place: &str,
) -> Result<PatchMesh, LinesError> {
    rect.check(place)?;
    if !(width.is_finite() && width > 0.0) {
        return Err(LinesError::spec(
            format!("{place}.width"),
            "must be a positive line weight",
        ));
    }
    let points = shape_points(shape, place)?;
    let dense = dense_from_points(
        points,
        [0.0, 0.0, 1.0],
        &WidthProfile::constant(width),
        true,
        place,
    )?;
    let n = dense.points.len();
    let per_texel = width / rect.thickness as f64;
    let (t, m) = (rect.thickness as f64, rect.margin as f64);
    let insets = [-m, 0.0, t, t + m];
    let reach = (t + m) * per_texel;
    // Sides share the curve in proportion to their lengths.
    let (bw, bh) = (
        (rect.max[0] - rect.min[0]) as f64,
        (rect.max[1] - rect.min[1]) as f64,
    );
    let starts = [0.0, bw, bw + bh, 2.0 * bw + bh, 2.0 * (bw + bh)].map(|l| l / (2.0 * (bw + bh)));
    let index_of = |f: f64| -> usize {
        if f >= 1.0 {
            return n;
        }
        dense.s.partition_point(|&s| s < f).min(n - 1)
    };
    // (side, dense index, fraction along the side); each side starts exactly at its corner.
    let mut ring_stations: Vec<(usize, usize, f64)> = Vec::new();
    for side in 0..4 {
        let (fa, fb) = (starts[side], starts[side + 1]);
        let (a, b) = (index_of(fa), index_of(fb));
        let chosen = stations(
            &dense,
            a,
            b.max(a + 1),
            tolerance.chord,
            tolerance.width,
            &|_| reach,
        );
        for (i, &k) in chosen[..chosen.len() - 1].iter().enumerate() {
            let f = if i == 0 {
                0.0
            } else {
                ((dense.s[k % n] - fa) / (fb - fa)).clamp(0.0, 1.0)
            };
            ring_stations.push((side, k % n, f));
        }
    }
    // Rings of vertices at each inset, sharing the stations.
    let mut mesh = LineMesh::default();
    let count = ring_stations.len();
    let mut inner_world = Vec::with_capacity(count);
    for &d in &insets {
        for &(side, k, f) in &ring_stations {
            let texel = rect.ring_point(side, f, d);
            let p = add_scaled(dense.points[k], dense.across[k], d * per_texel);
            mesh.positions.push([p[0] as f32, p[1] as f32, 0.0]);
            mesh.normals.push([0.0, 0.0, 1.0]);
            mesh.uvs.push([
                (texel[0] / rect.texture[0] as f64) as f32,
                (texel[1] / rect.texture[1] as f64) as f32,
            ]);
            if d == insets[3] {
                inner_world.push([p[0], p[1]]);
            }
        }
    }
    // Bands between consecutive rings: quads whose edges follow the line.
    let mut constraints = Vec::new();
    for r in 0..insets.len() as u32 - 1 {
        for i in 0..count as u32 {
            let j = (i + 1) % count as u32;
            let (o0, o1) = (r * count as u32 + i, r * count as u32 + j);
            let (n0, n1) = (o0 + count as u32, o1 + count as u32);
            mesh.indices.extend([o0, o1, n0, n0, o1, n1]);
            constraints.push([o0, o1]);
            if r == insets.len() as u32 - 2 {
                constraints.push([n0, n1]);
            }
        }
    }
    let folded = mesh.indices.chunks_exact(3).find(|t| {
        let [a, b, c] = [0, 1, 2].map(|k| mesh.positions[t[k] as usize]);
        (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]) <= 0.0
    });
    if let Some(t) = folded {
        let p = mesh.positions[t[0] as usize];
        return Err(LinesError::Triangulation {
            place: place.to_string(),
            reason: format!(
                "the rings fold over near ({:.4}, {:.4}): the border and its inner margin ({} texels, {:.4} \
                 world units) are wider than the curve's radius of curvature there (a kink in the \
                 curve has none)",
                p[0],
                p[1],
                rect.thickness + rect.margin,
                reach
            ),
        });
    }
    // Interior: paper only. Its own vertices on the innermost ring, with UVs
    // mapped affinely from the model into the paper inside the border, so no
    // interior triangle is degenerate in UV; triangulated by a constrained
    // Delaunay triangulation whose constraint edges are the innermost ring.
    let lo = |k: usize| {
        inner_world
            .iter()
            .map(|p| p[k])
            .fold(f64::INFINITY, f64::min)
    };
    let hi = |k: usize| {
        inner_world
            .iter()
            .map(|p| p[k])
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let (wx0, wy0, wx1, wy1) = (lo(0), lo(1), hi(0), hi(1));
    let inset = insets[3] + 0.5;
    let (px0, py0) = (rect.min[0] as f64 + inset, rect.min[1] as f64 + inset);
    let (px1, py1) = (rect.max[0] as f64 - inset, rect.max[1] as f64 - inset);
    let triangulation_error = |reason: String| LinesError::Triangulation {
        place: place.to_string(),
        reason,
    };
    let mut cdt: ConstrainedDelaunayTriangulation<PatchVertex> =
        ConstrainedDelaunayTriangulation::new();
    let mut handles = Vec::with_capacity(count);
    for p in &inner_world {
        let uv = [
            (px0 + (p[0] - wx0) / (wx1 - wx0).max(1e-30) * (px1 - px0)) / rect.texture[0] as f64,
            (py0 + (p[1] - wy0) / (wy1 - wy0).max(1e-30) * (py1 - py0)) / rect.texture[1] as f64,
        ];
        let before = cdt.num_vertices();
        let handle = cdt
            .insert(PatchVertex {
                position: Point2::new(p[0], p[1]),
                uv,
            })
            .map_err(|e| triangulation_error(format!("{e:?}")))?;
        if cdt.num_vertices() == before {
            return Err(triangulation_error(
                "two vertices of the inner ring coincide: the border is wider than the curve allows".into(),
            ));
        }
        handles.push(handle);
    }
    for i in 0..count {
        let (a, b) = (handles[i], handles[(i + 1) % count]);
        if cdt.try_add_constraint(a, b).is_empty() && !cdt.exists_constraint(a, b) {
            return Err(triangulation_error(
                "the inner ring crosses itself: the border is wider than the curve's inner radius allows".into(),
            ));
        }
    }
    let base = mesh.positions.len() as u32;
    for v in cdt.vertices() {
        let d = v.data();
        mesh.positions
            .push([d.position.x as f32, d.position.y as f32, 0.0]);
        mesh.normals.push([0.0, 0.0, 1.0]);
        mesh.uvs.push([d.uv[0] as f32, d.uv[1] as f32]);
    }
    for i in 0..count {
        constraints.push([
            base + handles[i].index() as u32,
            base + handles[(i + 1) % count].index() as u32,
        ]);
    }
    for face in cdt.inner_faces() {
        let vs = face.vertices();
        let c = vs.iter().fold([0.0, 0.0], |acc, v| {
            [acc[0] + v.position().x / 3.0, acc[1] + v.position().y / 3.0]
        });
        if inside(&inner_world, c) {
            mesh.indices
                .extend(vs.iter().map(|v| base + v.fix().index() as u32));
        }
    }
    mesh.segments = ring_stations.len();
    Ok(PatchMesh { mesh, constraints })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    fn rect() -> RectTarget {
        RectTarget {
            texture: [256, 256],
            min: [32, 140],
            max: [96, 200],
            thickness: 2,
            margin: 1,
        }
    }

    fn check_valid(patch: &PatchMesh) {
        let mesh = &patch.mesh;
        assert!(!mesh.indices.is_empty());
        let mut edges = HashSet::new();
        let mut uv_sign = None;
        for t in mesh.indices.chunks_exact(3) {
            let p = |i: u32| mesh.positions[i as usize];
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
            assert!(area > 1e-12, "flipped or degenerate triangle {t:?}: {area}");
            let q = |i: u32| mesh.uvs[i as usize];
            let (a, b, c) = (q(t[0]), q(t[1]), q(t[2]));
            let uv_area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
            assert!(uv_area.abs() > 1e-12, "degenerate UV triangle {t:?}");
            let sign = uv_area > 0.0;
            assert_eq!(
                *uv_sign.get_or_insert(sign),
                sign,
                "UV winding flips at {t:?}"
            );
            for (x, y) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                edges.insert((x.min(y), x.max(y)));
            }
        }
        for [a, b] in &patch.constraints {
            assert!(
                edges.contains(&((*a).min(*b), (*a).max(*b))),
                "constraint {a}-{b} missing"
            );
        }
    }

    #[test]
    fn ellipse_patch_is_valid_with_every_constraint_edge() {
        let shape = ClosedShape::Ellipse {
            center: [0.0, 0.0],
            radii: [1.0, 0.6],
            rotation: 0.3,
        };
        let patch = build_patch(
            &shape,
            &rect(),
            0.03,
            Tolerance {
                chord: 2e-3,
                width: 1.0,
            },
            "p",
        )
        .unwrap();
        check_valid(&patch);
        assert_eq!(patch.constraints.len(), 5 * patch.mesh.segments);
    }

    #[test]
    fn closed_bezier_patch_is_valid() {
        let k = 0.55;
        let shape = ClosedShape::Bezier(vec![
            [1.0, 0.0],
            [1.0, k],
            [k, 1.0],
            [0.0, 1.0],
            [-k, 1.0],
            [-1.0, k],
            [-1.0, 0.0],
            [-1.0, -k],
            [-k, -1.0],
            [0.0, -1.0],
            [k, -1.0],
            [1.0, -k],
            [1.0, 0.0],
        ]);
        check_valid(
            &build_patch(
                &shape,
                &rect(),
                0.05,
                Tolerance {
                    chord: 1e-3,
                    width: 1.0,
                },
                "p",
            )
            .unwrap(),
        );
    }

    #[test]
    fn a_chain_of_3n_points_wraps_to_the_first() {
        let k = 0.55;
        let shape = ClosedShape::Bezier(vec![
            [1.0, 0.0],
            [1.0, k],
            [k, 1.0],
            [0.0, 1.0],
            [-k, 1.0],
            [-1.0, k],
            [-1.0, 0.0],
            [-1.0, -k],
            [-k, -1.0],
            [0.0, -1.0],
            [k, -1.0],
            [1.0, -k],
        ]);
        check_valid(
            &build_patch(
                &shape,
                &rect(),
                0.05,
                Tolerance {
                    chord: 1e-3,
                    width: 1.0,
                },
                "p",
            )
            .unwrap(),
        );
        let Err(e) = build_patch(
            &ClosedShape::Bezier(vec![[0.0, 0.0]; 5]),
            &rect(),
            0.05,
            Tolerance {
                chord: 1e-3,
                width: 1.0,
            },
            "p",
        ) else {
            panic!("5 points accepted");
        };
        assert!(e.to_string().contains("5 points"), "{e}");
    }

    #[test]
    fn too_wide_a_border_is_refused() {
        let shape = ClosedShape::Ellipse {
            center: [0.0, 0.0],
            radii: [0.1, 0.05],
            rotation: 0.0,
        };
        let Err(e) = build_patch(
            &shape,
            &rect(),
            0.2,
            Tolerance {
                chord: 1e-3,
                width: 1.0,
            },
            "patches[0]",
        ) else {
            panic!("a border wider than the curve was accepted");
        };
        assert!(e.to_string().starts_with("patches[0]"), "{e}");
    }
}
