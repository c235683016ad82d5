//! The curve file of `celkit lines strip` and the asset it becomes: one mesh
//! per strip or patch, with `TEXCOORD_0`, `NORMAL`, and `COLOR_0` at the
//! profile's standard values, so the strips lint clean and render with
//! standard shading and outlines.
//!
//! ```json
//! { "texture_size": [256, 256],
//!   "tolerance": { "pixels": 0.5 },
//!   "texture": "ilm_lines.png",
//!   "curves": [ { "name": "brow", "row": 64, "thickness": 2, "columns": [16, 240],
//!                 "bezier": [[0,0],[0.3,0.2],[0.7,0.2],[1,0]], "width": [[0,0],[0.5,0.01],[1,0]] } ],
//!   "patches": [ { "name": "bulge", "rect": { "min": [32,140], "max": [96,200], "width": 2 },
//!                  "ellipse": { "center": [0,0], "radii": [0.1,0.06] }, "width": 0.008 } ] }
//! ```
//! Points are `[x, y]` (flat, facing +Z) or `[x, y, z]` with an `up` direction.
//! The tolerance is in pixels at the profile's target view (nearest target
//! distance) or in world units (`{ "world": 0.001 }`).

use cel_profile::{Profile, VertexColor};
use cel_scene::{NewAsset, NewColor, NewMaterial, NewMesh, NewTexture};
use serde::Deserialize;

use crate::curve::{Curve, CurveKind, WidthProfile};
use crate::patch::{build_patch, ClosedShape, RectTarget};
use crate::strip::{build_strip, LineMesh, RowTarget, Tolerance};
use crate::LinesError;

/// A tolerance as written in the file.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "lowercase")]
pub enum ToleranceSpec {
    /// Pixels at the profile's target view and nearest target distance.
    Pixels(f64),
    /// World units.
    World(f64),
}

impl ToleranceSpec {
    /// The tolerance in world units under `profile`.
    pub fn world(&self, profile: &Profile) -> Result<f64, LinesError> {
        let (value, what) = match *self {
            ToleranceSpec::Pixels(p) => (p, "pixels"),
            ToleranceSpec::World(w) => (w, "world"),
        };
        if !(value.is_finite() && value > 0.0) {
            return Err(LinesError::spec(
                format!("tolerance.{what}"),
                "must be a positive number",
            ));
        }
        Ok(match *self {
            ToleranceSpec::World(w) => w,
            ToleranceSpec::Pixels(p) => {
                let t = &profile.target;
                let distance = t.distances.iter().copied().fold(f32::INFINITY, f32::min);
                let distance = if distance.is_finite() {
                    distance
                } else {
                    profile.outline.d_ref
                };
                let px_per_world = cel_profile::formulas::world_to_pixels(
                    1.0,
                    distance,
                    t.fov_deg.to_radians(),
                    t.resolution[1] as f32,
                );
                p / px_per_world as f64
            }
        })
    }
}

/// A width: one number or `[fraction, width]` keys.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum WidthSpec {
    /// Constant.
    Constant(f64),
    /// Keys along the arc length.
    Keys(Vec<[f64; 2]>),
}

/// One strip in the file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveSpec {
    /// Mesh name.
    pub name: String,
    /// First ink row of the line in the texture.
    pub row: u32,
    /// Ink rows (default 2).
    #[serde(default = "two")]
    pub thickness: u32,
    /// Texel columns the curve's length maps onto (default the whole row).
    #[serde(default)]
    pub columns: Option<[f64; 2]>,
    /// Polyline points.
    #[serde(default)]
    pub polyline: Option<Vec<Vec<f64>>>,
    /// Cubic Bézier chain points.
    #[serde(default)]
    pub bezier: Option<Vec<Vec<f64>>>,
    /// Surface normal for 3-D curves (default +Z).
    #[serde(default)]
    pub up: Option<[f64; 3]>,
    /// Line weight in world units.
    pub width: WidthSpec,
}

/// The closed curve of a patch in the file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EllipseSpec {
    /// Centre.
    pub center: [f64; 2],
    /// Semi-axes.
    pub radii: [f64; 2],
    /// Rotation in degrees.
    #[serde(default)]
    pub rotation_deg: f64,
}

/// The rectangle of a patch in the file (texel units, max exclusive).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RectSpec {
    /// Top-left texel.
    pub min: [u32; 2],
    /// Bottom-right texel, exclusive.
    pub max: [u32; 2],
    /// Border thickness in texels.
    pub width: u32,
}

/// One closed patch in the file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PatchSpec {
    /// Mesh name.
    pub name: String,
    /// The texel rectangle whose border is the line.
    pub rect: RectSpec,
    /// An ellipse…
    #[serde(default)]
    pub ellipse: Option<EllipseSpec>,
    /// …or a closed cubic Bézier chain of `[x, y]` points (3n + 1 ending on the first, or 3n wrapping to it).
    #[serde(default)]
    pub bezier: Option<Vec<[f64; 2]>>,
    /// Line weight in world units.
    pub width: f64,
}

/// A whole curve file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurvesFile {
    /// The line texture's `[width, height]`.
    pub texture_size: [u32; 2],
    /// Chord and width tolerance.
    pub tolerance: ToleranceSpec,
    /// Optional line-texture URI for the material (`extras.celkit.ilmTexture`).
    #[serde(default)]
    pub texture: Option<String>,
    /// Open strips.
    #[serde(default)]
    pub curves: Vec<CurveSpec>,
    /// Closed patches.
    #[serde(default)]
    pub patches: Vec<PatchSpec>,
}

fn two() -> u32 {
    2
}

/// What was built for one curve or patch.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct BuiltSummary {
    /// Mesh name.
    pub name: String,
    /// `strip` or `patch`.
    pub kind: &'static str,
    /// Segments along the curve.
    pub segments: usize,
    /// Vertices.
    pub vertices: usize,
    /// Triangles.
    pub triangles: usize,
    /// Largest chord error, world units.
    pub chord_error: f64,
    /// Largest width error, world units.
    pub width_error: f64,
}

/// The built asset and its per-mesh summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Built {
    /// The asset to write with [`cel_scene::write_new_asset`].
    pub asset: NewAsset,
    /// One entry per mesh.
    pub summary: Vec<BuiltSummary>,
    /// The tolerance used, world units.
    pub tolerance: f64,
}

fn points(raw: &[Vec<f64>], place: &str) -> Result<Vec<[f64; 3]>, LinesError> {
    raw.iter()
        .enumerate()
        .map(|(i, p)| match p.as_slice() {
            [x, y] => Ok([*x, *y, 0.0]),
            [x, y, z] => Ok([*x, *y, *z]),
            _ => Err(LinesError::spec(
                format!("{place}[{i}]"),
                "a point is [x, y] or [x, y, z]",
            )),
        })
        .collect()
}

impl CurvesFile {
    /// Parses a curve file; `origin` names it in errors.
    pub fn from_json(text: &str, origin: &str) -> Result<Self, LinesError> {
        serde_json::from_str(text).map_err(|source| LinesError::Parse {
            origin: origin.to_string(),
            source,
        })
    }

    /// Builds every strip and patch.
    pub fn build(&self, profile: &Profile) -> Result<Built, LinesError> {
        let tol = self.tolerance.world(profile)?;
        let tolerance = Tolerance {
            chord: tol,
            width: tol,
        };
        let [tw, _] = self.texture_size;
        if self.curves.is_empty() && self.patches.is_empty() {
            return Err(LinesError::spec(
                "curves",
                "the file has no curves and no patches",
            ));
        }
        let mut meshes: Vec<(String, &'static str, LineMesh)> = Vec::new();
        for (i, c) in self.curves.iter().enumerate() {
            let place = format!("curves[{i}]");
            let (kind, raw) = match (&c.polyline, &c.bezier) {
                (Some(p), None) => (CurveKind::Polyline, p),
                (None, Some(b)) => (CurveKind::Bezier, b),
                _ => {
                    return Err(LinesError::spec(
                        &place,
                        "needs exactly one of `polyline` and `bezier`",
                    ))
                }
            };
            let key = if kind == CurveKind::Polyline {
                "polyline"
            } else {
                "bezier"
            };
            let width = match &c.width {
                WidthSpec::Constant(w) => {
                    WidthProfile::checked(vec![(0.0, *w)], &format!("{place}.width"))?
                }
                WidthSpec::Keys(k) => WidthProfile::checked(
                    k.iter().map(|p| (p[0], p[1])).collect(),
                    &format!("{place}.width"),
                )?,
            };
            let curve = Curve {
                kind,
                points: points(raw, &format!("{place}.{key}"))?,
                up: c.up.unwrap_or([0.0, 0.0, 1.0]),
                width,
            };
            let row = RowTarget {
                texture: self.texture_size,
                row: c.row,
                thickness: c.thickness,
                columns: c.columns.unwrap_or([0.0, tw as f64]),
                margin: 1,
            };
            meshes.push((
                c.name.clone(),
                "strip",
                build_strip(&curve, &row, tolerance, &place)?,
            ));
        }
        for (i, p) in self.patches.iter().enumerate() {
            let place = format!("patches[{i}]");
            let shape = match (&p.ellipse, &p.bezier) {
                (Some(e), None) => ClosedShape::Ellipse {
                    center: e.center,
                    radii: e.radii,
                    rotation: e.rotation_deg.to_radians(),
                },
                (None, Some(b)) => ClosedShape::Bezier(b.clone()),
                _ => {
                    return Err(LinesError::spec(
                        &place,
                        "needs exactly one of `ellipse` and `bezier`",
                    ))
                }
            };
            let rect = RectTarget {
                texture: self.texture_size,
                min: p.rect.min,
                max: p.rect.max,
                thickness: p.rect.width,
                margin: 1,
            };
            let built = build_patch(
                &shape,
                &rect,
                p.width,
                Tolerance {
                    chord: tol,
                    width: f64::INFINITY,
                },
                &place,
            )?;
            meshes.push((p.name.clone(), "patch", built.mesh));
        }
        let layout = &profile.vertex_color;
        let color = VertexColor::standard(layout).to_rgba(layout);
        let material = self.texture.as_ref().map(|uri| NewMaterial {
            name: "lines".into(),
            base_color_factor: [1.0; 4],
            ilm: Some(NewTexture {
                uri: uri.clone(),
                texcoord: 0,
                nearest: false,
            }),
            ..Default::default()
        });
        let mut asset = NewAsset {
            generator: "celkit lines strip".into(),
            meshes: Vec::new(),
            materials: material.into_iter().collect(),
        };
        let mut summary = Vec::new();
        for (name, kind, mesh) in meshes {
            summary.push(BuiltSummary {
                name: name.clone(),
                kind,
                segments: mesh.segments,
                vertices: mesh.positions.len(),
                triangles: mesh.indices.len() / 3,
                chord_error: mesh.error.chord,
                width_error: mesh.error.width,
            });
            asset.meshes.push(NewMesh {
                name,
                material: (!asset.materials.is_empty()).then_some(0),
                color: Some(NewColor::F32(vec![color; mesh.positions.len()])),
                normals: Some(mesh.normals),
                texcoords: vec![mesh.uvs],
                positions: mesh.positions,
                indices: mesh.indices,
                outline_normals: None,
            });
        }
        Ok(Built {
            asset,
            summary,
            tolerance: tol,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = r#"{ "texture_size": [256, 256], "tolerance": { "pixels": 0.5 },
      "curves": [ { "name": "brow", "row": 64, "columns": [16, 240],
                    "bezier": [[0,0],[0.3,0.2],[0.7,0.2],[1,0]], "width": [[0,0],[0.5,0.01],[1,0]] },
                  { "name": "seam", "row": 80, "thickness": 3, "polyline": [[0,0,0],[0,0.5,0.2],[0,1,0]],
                    "up": [1, 0, 0], "width": 0.004 } ],
      "patches": [ { "name": "bulge", "rect": { "min": [32,140], "max": [96,200], "width": 2 },
                     "ellipse": { "center": [0,0], "radii": [0.1,0.06] }, "width": 0.008 } ] }"#;

    #[test]
    fn builds_every_mesh_with_standard_colour() {
        let profile = Profile::ggxrd();
        let built = CurvesFile::from_json(FILE, "c.json")
            .unwrap()
            .build(&profile)
            .unwrap();
        assert_eq!(built.asset.meshes.len(), 3);
        assert_eq!(built.summary[0].kind, "strip");
        assert_eq!(built.summary[2].kind, "patch");
        let layout = &profile.vertex_color;
        assert_eq!(
            VertexColor::standard(layout).to_rgba(layout),
            [1.0, 0.5, 0.0, 0.5]
        );
        for (mesh, s) in built.asset.meshes.iter().zip(&built.summary) {
            assert_eq!(mesh.texcoords[0].len(), mesh.positions.len());
            assert_eq!(
                mesh.color,
                Some(NewColor::F32(vec![
                    [1.0, 0.5, 0.0, 0.5];
                    mesh.positions.len()
                ]))
            );
            assert!(s.chord_error <= built.tolerance, "{s:?}");
        }
        // Half a pixel at 1 m, 30° and 1080 rows is about 0.25 mm.
        assert!((built.tolerance - 0.5 * 2.0 * (15f64.to_radians().tan()) / 1080.0).abs() < 1e-6);
    }

    #[test]
    fn file_errors_name_their_place() {
        let e = CurvesFile::from_json(
            &FILE.replace(
                "\"bezier\": [[0,0],[0.3,0.2],[0.7,0.2],[1,0]]",
                "\"bezier\": [[0,0],[1]]",
            ),
            "c.json",
        )
        .unwrap()
        .build(&Profile::ggxrd())
        .unwrap_err();
        assert!(e.to_string().starts_with("curves[0].bezier[1]"), "{e}");
        let e = CurvesFile::from_json(
            r#"{ "texture_size": [8, 8], "tolerance": { "pixels": 0 } }"#,
            "c.json",
        )
        .unwrap()
        .build(&Profile::ggxrd())
        .unwrap_err();
        assert!(e.to_string().starts_with("tolerance.pixels"), "{e}");
    }
}
