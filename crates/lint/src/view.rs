//! What every rule reads about one primitive, computed once: its triangles,
//! the coincident-corner groups, the vertex colour as the shader reads it
//! ([`VertexColor::read_rgba`], the reading the preview renders with), and
//! what the rules gather in the shared passes over the colours and the
//! triangles ([`crate::scan`]). All of it is built at once, in parallel.

use std::borrow::Cow;

use cel_profile::{Control, Profile, VertexColor, VertexColorLayout};
use cel_report::{Location, LocationKind};
use cel_scene::{ColorSet, Primitive};

use crate::burial::Surroundings;
use crate::corners::Corners;
use crate::rules::outline_subpixel::Widths;
use crate::scan::{
    ColorScan, EdgeInputs, EdgeScan, Flagged, PaintedScan, SurfaceArea, TriangleScan,
};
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
    /// `COLOR_0` values when usable (see [`PrimitiveView::painted`]).
    painted: Option<&'a [[f32; 4]]>,
    /// Whether the usable `COLOR_0` has an alpha channel.
    painted_alpha: bool,
    /// The profile's vertex-colour channels and standard values.
    layout: VertexColorLayout,
    /// The pass over `COLOR_0`, when there is one.
    colors: Option<ColorScan<'a>>,
    /// The pass over the triangles, when the colours are usable.
    triangle_scan: Option<TriangleScan>,
    /// Welded vertices and the pass over the edges, computed on first use.
    welded: std::sync::OnceLock<(Topology, Option<EdgeScan>)>,
    /// The profile the view was prepared under.
    profile: &'a Profile,
    /// The drawn model around the primitive (for `OUTLINE_BURIED`).
    pub surroundings: Option<Surroundings<'a>>,
    /// For a primitive reduced to the vertices its indices reference, the
    /// accessor index of each vertex ([`crate::units`]).
    sources: Option<&'a [u32]>,
}

impl<'a> PrimitiveView<'a> {
    /// Prepares `prim` under `profile`: the corner index, the triangle list
    /// and the shared passes, in parallel.
    pub fn new(prim: &'a Primitive, profile: &'a Profile) -> Self {
        let color = prim.color0();
        let painted = color
            .filter(|c| c.format.is_valid_color() && c.values.len() == prim.positions.len())
            .map(|c| c.values.as_slice());
        let bounds = crate::corners::bounds(&prim.positions);
        let (corners, (triangles, colors, triangle_scan)) = rayon::join(
            || match relative_tolerance(bounds, profile) {
                Some(tolerance) => Corners::build_within(&prim.positions, tolerance, bounds),
                // A primitive without extent (every position the same) has no seams to speak of.
                None => Corners::default(),
            },
            || {
                let triangles = triangles_of(prim);
                let colors = color
                    .map(|c| ColorScan::run(c, prim.positions.len(), painted.is_some(), profile));
                let triangle_scan = painted.map(|values| {
                    // The surface shares need areas only when some vertex is flagged.
                    let with_area = colors
                        .as_ref()
                        .and_then(|c| c.painted.as_ref())
                        .is_some_and(|p| {
                            !p.shadow.dark.is_empty() || !p.no_outline.none.is_empty()
                        });
                    let stored = (values, color.is_some_and(|c| c.has_alpha()));
                    TriangleScan::run(&triangles, &prim.positions, stored, with_area, profile)
                });
                (triangles, colors, triangle_scan)
            },
        );
        PrimitiveView {
            prim,
            color,
            triangles,
            corners,
            painted,
            painted_alpha: color.is_some_and(|c| c.has_alpha()),
            layout: profile.vertex_color,
            colors,
            triangle_scan,
            welded: std::sync::OnceLock::new(),
            profile,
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

    /// Welded vertices ([`Topology`]).
    pub fn topology(&self) -> &Topology {
        &self.welded().0
    }

    /// The pass over the welded edges, for a painted triangle primitive.
    pub(crate) fn edge_scan(&self) -> Option<&EdgeScan> {
        self.welded().1.as_ref()
    }

    /// Welds the vertices and runs the pass over the edges now (they are
    /// otherwise computed on first use, by whichever rule asks first).
    pub fn prepare_edges(&self) {
        self.welded();
    }

    fn welded(&self) -> &(Topology, Option<EdgeScan>) {
        self.welded.get_or_init(|| {
            let topology = Topology::of(self.len(), &self.corners);
            let edges = self.painted.filter(|_| self.is_triangles()).map(|values| {
                let widths = Widths::of(self, &topology, &self.corners, self.profile);
                let inputs = EdgeInputs {
                    positions: &self.prim.positions,
                    values,
                    has_alpha: self.painted_alpha,
                    thickness: self.layout.outline_thickness,
                    widths: widths.as_ref(),
                };
                let mut scan = EdgeScan::run(&topology, &self.triangles, &inputs, self.profile);
                scan.widths = widths;
                scan
            });
            (topology, edges)
        })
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
        draws_outline(self.control(i, profile.vertex_color.outline_thickness))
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

    /// The pass over `COLOR_0`, when the primitive has one.
    pub(crate) fn color_scan(&self) -> Option<&ColorScan<'a>> {
        self.colors.as_ref()
    }

    /// What the rules on painted colours gathered, when the colours are usable.
    pub(crate) fn painted_scan(&self) -> Option<&PaintedScan<'a>> {
        self.colors.as_ref()?.painted.as_ref()
    }

    /// The pass over the triangles, when the colours are usable.
    pub(crate) fn triangle_scan(&self) -> Option<&TriangleScan> {
        self.triangle_scan.as_ref()
    }

    /// True when the shader draws an outline at some vertex.
    pub fn any_outline(&self) -> bool {
        match self.painted_scan() {
            Some(scan) => scan.no_outline.none.count < self.len() as u64,
            // Every vertex reads the same without usable colours.
            None => {
                !self.is_empty() && draws_outline(self.control(0, self.layout.outline_thickness))
            }
        }
    }

    /// The vertex location of `flagged`.
    pub(crate) fn flagged_location(&self, flagged: &Flagged) -> Location {
        let mut location = Location::new(LocationKind::Vertex, self.len() as u64);
        for &i in &flagged.first {
            location.add_vertex(
                self.source_vertex(i) as usize,
                self.prim.positions[i as usize],
            );
        }
        location.count = flagged.count;
        location
    }

    /// Surface share of the `flagged` vertices: by area (the `picked` part
    /// of the triangle pass's areas), or by vertex count for a mesh without area.
    pub(crate) fn surface_share(
        &self,
        flagged: &Flagged,
        picked: impl Fn(&SurfaceArea) -> f64,
    ) -> f64 {
        match self.triangle_scan().and_then(|t| t.area.as_ref()) {
            Some(area) if area.total > 0.0 => picked(area) / area.total,
            _ if self.is_empty() => 0.0,
            _ => flagged.count as f64 / self.len() as f64,
        }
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

/// True when outline thickness `a` draws an outline (above 0; NaN does not).
pub(crate) fn draws_outline(a: f32) -> bool {
    a > ZERO
}

/// The coincident-corner distance: the profile's fraction of the mesh's
/// bounding-box diagonal; `None` for a primitive without extent.
fn relative_tolerance(bounds: Option<([f32; 3], [f32; 3])>, profile: &Profile) -> Option<f32> {
    let diagonal = bounds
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
pub(crate) fn triangles_of(prim: &Primitive) -> Cow<'_, [[u32; 3]]> {
    let n = prim.positions.len() as u32;
    if let (cel_scene::Mode::Triangles, Some(indices)) = (prim.mode, &prim.indices) {
        let (triangles, rest) = indices.as_chunks::<3>();
        // The largest index, not a test per index: a loop without an early
        // exit, which the compiler vectorizes (this reads every index).
        let largest = indices.iter().fold(0, |m, &i| m.max(i));
        if rest.is_empty() && (indices.is_empty() || largest < n) {
            return Cow::Borrowed(triangles);
        }
    }
    Cow::Owned(prim.triangles())
}
