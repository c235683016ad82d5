//! Motomura strips: a straight texel row carried onto a curve. The strip is
//! a quad strip across the curve; `u` runs along the row in proportion to
//! arc length, `v` runs across the row's ink band (plus a paper margin so
//! bilinear filtering has paper to blend with). The line's weight on the
//! model comes from the strip's width, not from the texture (CONVENTIONS.md
//! §6), and a width profile that falls to zero tapers the line to its end.
//! Stations come from [`crate::adaptive::stations`]: the fewest that keep
//! the chord and width errors under the tolerance.

use crate::adaptive::{segment_error, stations, SegmentError};
use crate::curve::{add_scaled, Curve, Dense};
use crate::LinesError;

/// A tapering width never goes below this fraction of the widest point, so
/// the strip's end triangles keep an area.
pub const MIN_TAPER: f64 = 0.05;

/// The texel row a strip samples.
#[derive(Debug, Clone, PartialEq)]
pub struct RowTarget {
    /// Texture `[width, height]` in texels.
    pub texture: [u32; 2],
    /// First ink row of the line.
    pub row: u32,
    /// Ink rows of the line (its thickness in the texture).
    pub thickness: u32,
    /// Texel columns `[start, end]` the curve's length maps onto.
    pub columns: [f64; 2],
    /// Paper rows carried on each side of the ink band.
    pub margin: u32,
}

impl RowTarget {
    /// Checks the row against the texture; `place` names it in errors.
    pub fn check(&self, place: &str) -> Result<(), LinesError> {
        let [w, h] = self.texture;
        if w == 0 || h == 0 {
            return Err(LinesError::spec(
                format!("{place}.texture_size"),
                "must be positive",
            ));
        }
        if self.thickness == 0 {
            return Err(LinesError::spec(
                format!("{place}.thickness"),
                "a line needs at least 1 ink row",
            ));
        }
        if self.row < self.margin || self.row + self.thickness + self.margin > h {
            return Err(LinesError::spec(
                format!("{place}.row"),
                format!(
                    "rows {}..{} (ink {}..{} with {} paper row(s) each side) are outside the {w}×{h} texture",
                    self.row as i64 - self.margin as i64,
                    self.row + self.thickness + self.margin,
                    self.row,
                    self.row + self.thickness,
                    self.margin
                ),
            ));
        }
        let [c0, c1] = self.columns;
        if !(c0.is_finite() && c1.is_finite() && c0 >= 0.0 && c1 <= w as f64 && c0 < c1) {
            return Err(LinesError::spec(
                format!("{place}.columns"),
                format!("[{c0}, {c1}] must be increasing texel columns within 0..{w}"),
            ));
        }
        Ok(())
    }

    /// The `v` coordinate at the centre of the ink band.
    pub fn v_centre(&self) -> f64 {
        (self.row as f64 + self.thickness as f64 / 2.0) / self.texture[1] as f64
    }

    /// Half the strip's extent across the curve for a line weight `width`.
    pub fn extent(&self, width: f64) -> f64 {
        (self.thickness as f64 / 2.0 + self.margin as f64) * width / self.thickness as f64
    }
}

/// Chord and width tolerances, in world units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Largest distance of the curve from the strip's straight segments.
    pub chord: f64,
    /// Largest error of the interpolated line weight.
    pub width: f64,
}

/// Triangle geometry to write: positions, normals, `TEXCOORD_0`, indices.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LineMesh {
    /// Positions.
    pub positions: Vec<[f32; 3]>,
    /// Normals (the curve's up direction).
    pub normals: Vec<[f32; 3]>,
    /// `TEXCOORD_0`.
    pub uvs: Vec<[f32; 2]>,
    /// Triangle indices, counter-clockwise seen from the up direction.
    pub indices: Vec<u32>,
    /// Segments along the curve.
    pub segments: usize,
    /// The largest errors over all segments.
    pub error: SegmentError,
}

impl LineMesh {
    /// The mesh as a triangle primitive with `TEXCOORD_0`, for checking it in code.
    pub fn to_primitive(&self) -> cel_scene::Primitive {
        let mut p = cel_scene::Primitive::from_positions(self.positions.clone());
        p.normals = Some(self.normals.clone());
        p.texcoords = vec![self.uvs.clone()];
        p.indices = Some(self.indices.clone());
        p
    }
}

fn f32x3(p: [f64; 3]) -> [f32; 3] {
    [p[0] as f32, p[1] as f32, p[2] as f32]
}

/// Builds the strip for `curve` sampling `row`, within `tolerance`.
///
/// ```
/// use cel_lines::curve::{Curve, CurveKind, WidthProfile};
/// use cel_lines::strip::{build_strip, RowTarget, Tolerance};
/// let curve = Curve {
///     kind: CurveKind::Polyline,
///     points: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
///     up: [0.0, 0.0, 1.0],
///     width: WidthProfile::constant(0.01),
/// };
/// let row = RowTarget { texture: [64, 64], row: 8, thickness: 2, columns: [0.0, 64.0], margin: 1 };
/// let strip = build_strip(&curve, &row, Tolerance { chord: 1e-4, width: 1e-4 }, "c").unwrap();
/// assert_eq!(strip.segments, 1);
/// assert_eq!(strip.indices.len(), 6);
/// ```
pub fn build_strip(
    curve: &Curve,
    row: &RowTarget,
    tolerance: Tolerance,
    place: &str,
) -> Result<LineMesh, LinesError> {
    row.check(place)?;
    let mut dense = curve.dense(place)?;
    let floor = curve.width.max() * MIN_TAPER;
    for w in &mut dense.width {
        *w = w.max(floor);
    }
    Ok(strip_from_dense(&dense, curve.up, row, tolerance))
}

/// The strip over dense samples (widths already floored).
pub fn strip_from_dense(
    dense: &Dense,
    up: [f64; 3],
    row: &RowTarget,
    tolerance: Tolerance,
) -> LineMesh {
    let extent = |w: f64| row.extent(w);
    let n = dense.points.len();
    let chosen = stations(dense, 0, n - 1, tolerance.chord, tolerance.width, &extent);
    let [tw, th] = [row.texture[0] as f64, row.texture[1] as f64];
    let v_left = (row.row as f64 - row.margin as f64) / th;
    let v_right = (row.row as f64 + row.thickness as f64 + row.margin as f64) / th;
    let up_len = crate::curve::norm(up);
    let normal = f32x3([up[0] / up_len, up[1] / up_len, up[2] / up_len]);
    let mut mesh = LineMesh::default();
    for &k in &chosen {
        let u = (row.columns[0] + dense.s[k] * (row.columns[1] - row.columns[0])) / tw;
        let e = extent(dense.width[k]);
        mesh.positions
            .push(f32x3(add_scaled(dense.points[k], dense.across[k], e)));
        mesh.positions
            .push(f32x3(add_scaled(dense.points[k], dense.across[k], -e)));
        mesh.uvs.push([u as f32, v_left as f32]);
        mesh.uvs.push([u as f32, v_right as f32]);
        mesh.normals.push(normal);
        mesh.normals.push(normal);
    }
    for i in 0..chosen.len() as u32 - 1 {
        let (l0, r0, l1, r1) = (2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3);
        mesh.indices.extend([r0, r1, l0, l0, r1, l1]);
        let e = segment_error(dense, chosen[i as usize], chosen[i as usize + 1], &extent);
        mesh.error.chord = mesh.error.chord.max(e.chord);
        mesh.error.width = mesh.error.width.max(e.width);
    }
    mesh.segments = chosen.len() - 1;
    mesh
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::curve::{CurveKind, WidthProfile};

    /// The surface point of `mesh` at `uv`, by the barycentric weights of the
    /// triangle containing `uv` in UV space.
    pub fn point_at_uv(mesh: &LineMesh, uv: [f64; 2]) -> Option<[f64; 3]> {
        for t in mesh.indices.chunks_exact(3) {
            let q = |i: u32| {
                let u = mesh.uvs[i as usize];
                [u[0] as f64, u[1] as f64]
            };
            let (a, b, c) = (q(t[0]), q(t[1]), q(t[2]));
            let det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
            if det.abs() < 1e-18 {
                continue;
            }
            let l1 = ((uv[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (uv[1] - a[1])) / det;
            let l2 = ((b[0] - a[0]) * (uv[1] - a[1]) - (uv[0] - a[0]) * (b[1] - a[1])) / det;
            let l0 = 1.0 - l1 - l2;
            if l0 >= -1e-9 && l1 >= -1e-9 && l2 >= -1e-9 {
                let p = |i: u32| mesh.positions[i as usize].map(|c| c as f64);
                let (pa, pb, pc) = (p(t[0]), p(t[1]), p(t[2]));
                return Some([0, 1, 2].map(|k| l0 * pa[k] + l1 * pb[k] + l2 * pc[k]));
            }
        }
        None
    }

    fn circle(radius: f64) -> Curve {
        let k = 0.5522847498 * radius;
        let r = radius;
        Curve {
            kind: CurveKind::Bezier,
            points: vec![
                [r, 0.0, 0.0],
                [r, k, 0.0],
                [k, r, 0.0],
                [0.0, r, 0.0],
                [-k, r, 0.0],
                [-r, k, 0.0],
                [-r, 0.0, 0.0],
            ],
            up: [0.0, 0.0, 1.0],
            width: WidthProfile::constant(0.02),
        }
    }

    #[test]
    fn texel_row_lands_on_the_curve_within_tolerance() {
        let row = RowTarget {
            texture: [256, 256],
            row: 100,
            thickness: 2,
            columns: [8.0, 248.0],
            margin: 1,
        };
        let curve = circle(1.0);
        for tol in [1e-3, 1e-2] {
            let mesh = build_strip(
                &curve,
                &row,
                Tolerance {
                    chord: tol,
                    width: tol,
                },
                "c",
            )
            .unwrap();
            assert!(mesh.error.chord <= tol);
            for k in 0..=200 {
                let u = (8.0 + 240.0 * k as f64 / 200.0) / 256.0;
                let p = point_at_uv(&mesh, [u, row.v_centre()]).expect("row inside the strip");
                // The Bézier circle itself is within 3e-4 of the unit circle.
                let d = (crate::curve::norm(p) - 1.0).abs();
                assert!(
                    d <= tol + 3e-4,
                    "tol {tol}: row point {k} is {d} off the curve"
                );
            }
        }
    }

    #[test]
    fn segment_count_falls_as_tolerance_grows() {
        let row = RowTarget {
            texture: [256, 256],
            row: 100,
            thickness: 2,
            columns: [0.0, 256.0],
            margin: 1,
        };
        let counts: Vec<usize> = [1e-4, 1e-3, 1e-2, 5e-2]
            .iter()
            .map(|&t| {
                build_strip(&circle(1.0), &row, Tolerance { chord: t, width: t }, "c")
                    .unwrap()
                    .segments
            })
            .collect();
        assert!(counts.windows(2).all(|w| w[1] < w[0]), "{counts:?}");
    }

    #[test]
    fn taper_narrows_the_strip_and_weight_follows_width() {
        let row = RowTarget {
            texture: [64, 64],
            row: 10,
            thickness: 2,
            columns: [0.0, 64.0],
            margin: 1,
        };
        let curve = Curve {
            kind: CurveKind::Polyline,
            points: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
            up: [0.0, 0.0, 1.0],
            width: WidthProfile::checked(vec![(0.0, 0.04), (1.0, 0.0)], "w").unwrap(),
        };
        let mesh = build_strip(
            &curve,
            &row,
            Tolerance {
                chord: 1e-3,
                width: 1e-3,
            },
            "c",
        )
        .unwrap();
        let n = mesh.positions.len();
        let across = |i: usize| (mesh.positions[i][1] - mesh.positions[i + 1][1]) as f64;
        // Ink band of 2 texels plus 1 margin texel each side: 4 texels for 0.04 world units.
        assert!((across(0) - 0.08).abs() < 1e-6);
        assert!(across(n - 2) > 0.0 && across(n - 2) < 0.01);
        assert!(
            mesh.segments > 1,
            "a taper needs more than one segment at 1e-3"
        );
    }

    #[test]
    fn bad_rows_are_refused() {
        let row = RowTarget {
            texture: [64, 64],
            row: 63,
            thickness: 2,
            columns: [0.0, 64.0],
            margin: 1,
        };
        let e = build_strip(
            &circle(1.0),
            &row,
            Tolerance {
                chord: 1e-3,
                width: 1e-3,
            },
            "curves[0]",
        )
        .unwrap_err();
        assert!(e.to_string().starts_with("curves[0].row"), "{e}");
    }
}
