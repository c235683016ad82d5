//! What every rule reads about one primitive, computed once: its triangles,
//! the coincident-corner groups, per-vertex surface area, and the vertex
//! colour as the shader reads it ([`VertexColor::read_rgba`], the reading the
//! preview renders with).

use std::borrow::Cow;

use cel_profile::{Control, Profile, VertexColor};
use cel_report::{Location, LocationKind};
use cel_scene::{ColorSet, Primitive};

use crate::burial::Surroundings;
use crate::corners::Corners;
use crate::topology::Topology;

/// One primitive prepared for the rules.
#[derive(Debug)]
pub struct PrimitiveView<'a> {
    /// The primitive.
    pub prim: &'a Primitive,
    /// `COLOR_0`, if present.
    pub color: Option<&'a ColorSet>,
    /// Triangles as vertex-index triples (empty for points and lines),
    /// borrowed from the index buffer when it is a plain triangle list.
    pub triangles: Cow<'a, [[u32; 3]]>,
    /// Coincident corners (same position within the profile's tolerance).
    pub corners: Corners,
    /// A third of the area of every triangle touching each vertex, computed
    /// on first use (only the surface-share rules need it).
    vertex_area: std::sync::OnceLock<Vec<f32>>,
    /// `COLOR_0` values when usable (see [`PrimitiveView::painted`]).
    painted: Option<&'a [[f32; 4]]>,
    /// Whether the usable `COLOR_0` has an alpha channel.
    painted_alpha: bool,
    /// Welded vertices and edges, computed on first use.
    topology: std::sync::OnceLock<Topology>,
    /// The drawn model around the primitive (for `OUTLINE_BURIED`).
    pub surroundings: Option<Surroundings<'a>>,
    /// For a primitive reduced to the vertices its indices reference, the
    /// accessor index of each vertex ([`crate::units`]).
    sources: Option<&'a [u32]>,
}

impl<'a> PrimitiveView<'a> {
    /// Prepares `prim` under `profile`'s tolerances.
    pub fn new(prim: &'a Primitive, profile: &Profile) -> Self {
        // The corner index and the triangle list are independent: build both at once.
        let (corners, triangles) = rayon::join(
            || match relative_tolerance(prim, profile) {
                Some(tolerance) => Corners::build(&prim.positions, tolerance),
                // A primitive without extent (every position the same) has no seams to speak of.
                None => Corners::default(),
            },
            || triangles_of(prim),
        );
        let color = prim.color0();
        let painted = color
            .filter(|c| c.format.is_valid_color() && c.values.len() == prim.positions.len())
            .map(|c| c.values.as_slice());
        PrimitiveView {
            prim,
            color,
            triangles,
            corners,
            vertex_area: std::sync::OnceLock::new(),
            painted,
            painted_alpha: color.is_some_and(|c| c.has_alpha()),
            topology: std::sync::OnceLock::new(),
            surroundings: None,
            sources: None,
        }
    }

    /// The same view with the drawn model around it and, for a reduced
    /// primitive, the accessor index of each of its vertices.
    pub fn in_context(
        mut self,
        surroundings: Option<Surroundings<'a>>,
        sources: Option<&'a [u32]>,
    ) -> Self {
        self.surroundings = surroundings;
        self.sources = sources;
        self
    }

    /// The accessor index of vertex `i`: what findings report.
    pub fn source_vertex(&self, i: u32) -> u32 {
        self.sources.map_or(i, |s| s[i as usize])
    }

    /// Welded vertices, edges and neighbours ([`Topology`]).
    pub fn topology(&self) -> &Topology {
        self.topology.get_or_init(|| Topology::build(self))
    }

    /// True for triangle primitives, the only ones that get outlines.
    pub fn is_triangles(&self) -> bool {
        self.prim.mode.is_triangles()
    }

    /// Vertex count.
    pub fn len(&self) -> usize {
        self.prim.positions.len()
    }

    /// True for a primitive without vertices.
    pub fn is_empty(&self) -> bool {
        self.prim.positions.is_empty()
    }

    /// The painted colours, when `COLOR_0` exists in a format glTF allows and
    /// has one value per vertex: the data the value rules look at.
    pub fn painted(&self) -> Option<&'a [[f32; 4]]> {
        self.painted
    }

    /// The RGBA a shader reads at vertex `i` ([`VertexColor::read_rgba`];
    /// a `COLOR_0` the rules cannot use reads as none).
    pub fn rgba(&self, i: usize) -> [f32; 4] {
        VertexColor::read_rgba(self.painted.map(|values| values[i]), self.painted_alpha)
    }

    /// The value of `control` at vertex `i`.
    pub fn control(&self, i: usize, control: Control) -> f32 {
        control.read(self.rgba(i))
    }

    /// True when the shader draws an outline at vertex `i` (thickness above 0).
    pub fn has_outline(&self, i: usize, profile: &Profile) -> bool {
        self.control(i, profile.vertex_color.outline_thickness) > ZERO
    }

    /// A vertex location over this primitive from `indices` (sorted here,
    /// so the first places are the lowest indices).
    pub fn vertex_location(&self, mut indices: Vec<u32>) -> Location {
        indices.sort_unstable();
        indices.dedup();
        let mut location = Location::new(LocationKind::Vertex, self.len() as u64);
        for i in indices {
            let i = i as usize;
            location.add_vertex(
                self.source_vertex(i as u32) as usize,
                self.prim.positions[i],
            );
        }
        location
    }

    /// A third of the area of every triangle touching each vertex.
    pub fn vertex_area(&self) -> &[f32] {
        self.vertex_area.get_or_init(|| {
            let mut area_of = vec![0.0f32; self.len()];
            for t in self.triangles.iter() {
                let area = triangle_area(self.prim, t);
                if area.is_finite() {
                    for &v in t {
                        area_of[v as usize] += area / 3.0;
                    }
                }
            }
            area_of
        })
    }

    /// Like [`PrimitiveView::vertex_location`], for vertices that come in
    /// coincident groups: the count is every vertex, the first places are
    /// the lowest-indexed vertex of each distinct position, so the samples
    /// show different corners rather than copies of one.
    pub fn corner_location(&self, mut indices: Vec<u32>) -> Location {
        indices.sort_unstable();
        indices.dedup();
        let mut location = Location::new(LocationKind::Vertex, self.len() as u64);
        location.count = indices.len() as u64;
        let mut seen: Vec<[f32; 3]> = Vec::new();
        for i in indices {
            let position = self.prim.positions[i as usize];
            if !seen.contains(&position) {
                seen.push(position);
                location.first.push(cel_report::Sample {
                    index: Some(self.source_vertex(i) as u64),
                    position: Some(position),
                    texel: None,
                });
                if location.first.len() == Location::MAX_SAMPLES {
                    break;
                }
            }
        }
        location
    }

    /// Surface share (by area, or by vertex count for a mesh without area)
    /// of the vertices where `pick` holds.
    pub fn surface_share(&self, pick: impl Fn(usize) -> bool) -> f64 {
        let vertex_area = self.vertex_area();
        let total: f64 = vertex_area.iter().map(|&a| a as f64).sum();
        if total > 0.0 {
            let picked: f64 = (0..self.len())
                .filter(|&i| pick(i))
                .map(|i| vertex_area[i] as f64)
                .sum();
            picked / total
        } else if self.is_empty() {
            0.0
        } else {
            (0..self.len()).filter(|&i| pick(i)).count() as f64 / self.len() as f64
        }
    }
}

/// Normals shorter than this count as zero.
const MIN_NORMAL_LENGTH: f32 = 1e-6;

/// True for a normal the hull can use: finite and not zero-length.
pub(crate) fn usable_normal(n: &[f32; 3]) -> bool {
    n.iter().all(|c| c.is_finite())
        && (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() > MIN_NORMAL_LENGTH
}

/// Values at or below this count as 0 (half of one 8-bit step).
pub const ZERO: f32 = 0.5 / 255.0;

/// The coincident-corner distance: the profile's fraction of the mesh's
/// bounding-box diagonal; `None` for a primitive without extent.
fn relative_tolerance(prim: &Primitive, profile: &Profile) -> Option<f32> {
    let diagonal = prim
        .bounds()
        .map(|(min, max)| {
            ((max[0] - min[0]).powi(2) + (max[1] - min[1]).powi(2) + (max[2] - min[2]).powi(2))
                .sqrt()
        })
        .unwrap_or(0.0);
    let tolerance = profile.tolerances.seam_position * diagonal;
    (tolerance > 0.0 && tolerance.is_finite()).then_some(tolerance)
}

/// The triangles of `prim`: borrowed from an indexed triangle list whose
/// indices are all in range, else built by [`Primitive::triangles`].
fn triangles_of(prim: &Primitive) -> Cow<'_, [[u32; 3]]> {
    let n = prim.positions.len() as u32;
    if let (cel_scene::Mode::Triangles, Some(indices)) = (prim.mode, &prim.indices) {
        let (triangles, rest) = indices.as_chunks::<3>();
        if rest.is_empty() && indices.iter().all(|&i| i < n) {
            return Cow::Borrowed(triangles);
        }
    }
    Cow::Owned(prim.triangles())
}

fn triangle_area(prim: &Primitive, t: &[u32; 3]) -> f32 {
    let [a, b, c] = t.map(|v| prim.positions[v as usize]);
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}
