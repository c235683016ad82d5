//! The shared traversals of one primitive: every rule and statistic that
//! reads `COLOR_0` value by value does so in one pass over the values
//! ([`ColorScan`]), every rule that reads the triangles in one pass over
//! them ([`TriangleScan`]), and every rule that reads the welded edges in
//! one pass over them ([`EdgeScan`]). Each rule keeps what it gathers in its own tally,
//! defined beside the rule; tallies are filled chunk by chunk in parallel and
//! merged in chunk order, and chunks have a fixed size, so every sum (and so
//! every figure) is the same for any thread count.

use std::ops::Range;

use cel_profile::{Control, Profile, VertexColor};
use cel_report::Location;
use cel_scene::ColorSet;
use rayon::prelude::*;

use crate::rules::{
    always_shadow, color_range, color_srgb_suspect, color_unpainted, no_outline,
    outline_open_border, outline_subpixel, thickness_jump,
};
use crate::stats::ChannelTally;
use crate::topology::{Edge, EdgeTally, Topology};

/// Vertices (or triangles) per unit of parallel work.
const CHUNK: usize = 1 << 16;

/// Folds `0..len` chunk by chunk in parallel, then merges the chunks' results
/// in order; `None` for nothing to fold.
pub(crate) fn fold_chunks<T: Send>(
    len: usize,
    fold: impl Fn(Range<usize>) -> T + Sync,
    mut merge: impl FnMut(&mut T, T),
) -> Option<T> {
    let parts: Vec<T> = (0..len.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| fold(c * CHUNK..((c + 1) * CHUNK).min(len)))
        .collect();
    let mut parts = parts.into_iter();
    let mut all = parts.next()?;
    for part in parts {
        merge(&mut all, part);
    }
    Some(all)
}

/// What one rule gathers vertex by vertex in the [`ColorScan`].
pub(crate) trait VertexTally: Send {
    /// Looks at vertex `i`, whose `COLOR_0` value is `rgba`.
    fn vertex(&mut self, i: usize, rgba: &[f32; 4]);
    /// Adds the tally of the chunk after this one.
    fn merge(&mut self, later: Self);
}

/// Vertices where something holds: how many, and the lowest few.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub(crate) struct Flagged {
    /// How many.
    pub count: u64,
    /// The first [`Location::MAX_SAMPLES`] of them, ascending.
    pub first: Vec<u32>,
}

impl Flagged {
    /// Counts vertex `i` (visited in ascending order).
    pub fn add(&mut self, i: usize) {
        self.count += 1;
        if self.first.len() < Location::MAX_SAMPLES {
            self.first.push(i as u32);
        }
    }

    /// Adds the vertices of the chunk after this one.
    pub fn merge(&mut self, later: Flagged) {
        self.count += later.count;
        let room = Location::MAX_SAMPLES - self.first.len();
        self.first.extend(later.first.into_iter().take(room));
    }

    /// True when no vertex was flagged.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }
}

/// What the one pass over `COLOR_0` found.
pub(crate) struct ColorScan<'p> {
    /// Per control of the profile, in its order: the `Report.info` statistics.
    pub channels: Vec<ChannelTally>,
    /// `COLOR_RANGE`.
    pub range: color_range::Tally,
    /// The rules that read painted colours, when `COLOR_0` is usable
    /// ([`crate::PrimitiveView::painted`]).
    pub painted: Option<PaintedScan<'p>>,
}

/// The tallies of the rules that read usable, painted colours.
pub(crate) struct PaintedScan<'p> {
    /// `COLOR_UNPAINTED`.
    pub unpainted: color_unpainted::Tally,
    /// `COLOR_SRGB_SUSPECT`.
    pub srgb: color_srgb_suspect::Tally,
    /// `ALWAYS_SHADOW`.
    pub shadow: always_shadow::Tally<'p>,
    /// `NO_OUTLINE`.
    pub no_outline: no_outline::Tally,
}

impl<'p> PaintedScan<'p> {
    fn new(profile: &'p Profile) -> Self {
        PaintedScan {
            unpainted: color_unpainted::Tally::default(),
            srgb: color_srgb_suspect::Tally::new(),
            shadow: always_shadow::Tally::new(profile),
            no_outline: no_outline::Tally::new(profile),
        }
    }
}

impl PaintedScan<'_> {
    /// Looks at vertex `i`: `stored` is its `COLOR_0` value as decoded (what
    /// the rules on the data itself read), `read` what a shader reads
    /// ([`cel_profile::VertexColor::read_rgba`], for the rules on controls).
    #[inline]
    fn vertex(&mut self, i: usize, stored: &[f32; 4], read: &[f32; 4]) {
        self.unpainted.vertex(i, stored);
        self.srgb.vertex(i, stored);
        self.shadow.vertex(i, read);
        self.no_outline.vertex(i, read);
    }

    fn merge(&mut self, later: Self) {
        self.unpainted.merge(later.unpainted);
        self.srgb.merge(later.srgb);
        self.shadow.merge(later.shadow);
        self.no_outline.merge(later.no_outline);
    }
}

impl std::fmt::Debug for ColorScan<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ColorScan")
            .field("channels", &self.channels)
            .field("range", &self.range)
            .field("painted", &self.painted.is_some())
            .finish()
    }
}

impl<'p> ColorScan<'p> {
    /// One pass over `color`'s values, for the painted rules too when
    /// `painted` (the values are usable, one per vertex). `vertices` is the
    /// primitive's vertex count.
    pub fn run(color: &ColorSet, vertices: usize, painted: bool, profile: &'p Profile) -> Self {
        let values = &color.values;
        let has_alpha = color.has_alpha();
        let controls = profile.vertex_color.controls();
        let fold = |chunk: Range<usize>| {
            let mut channels: Vec<ChannelTally> = controls
                .iter()
                .map(|(_, c)| ChannelTally::new(c.channel, c.standard))
                .collect();
            let mut range = color_range::Tally::new(vertices);
            let mut rules = painted.then(|| PaintedScan::new(profile));
            for i in chunk {
                let rgba = &values[i];
                for channel in &mut channels {
                    channel.vertex(i, rgba);
                }
                range.vertex(i, rgba);
                if let Some(rules) = &mut rules {
                    let read = VertexColor::read_rgba(Some(*rgba), has_alpha);
                    rules.vertex(i, rgba, &read);
                }
            }
            ColorScan {
                channels,
                range,
                painted: rules,
            }
        };
        fold_chunks(values.len(), fold, |all, later| {
            for (channel, next) in all.channels.iter_mut().zip(later.channels) {
                channel.merge(next);
            }
            all.range.merge(later.range);
            if let (Some(rules), Some(next)) = (&mut all.painted, later.painted) {
                rules.merge(next);
            }
        })
        .unwrap_or_else(|| fold(0..0))
    }
}

/// What the one pass over the triangles found.
#[derive(Debug, Default)]
pub(crate) struct TriangleScan {
    /// Surface areas for the share rules, when any vertex is flagged.
    pub area: Option<SurfaceArea>,
}

/// Surface area (each triangle's area split evenly among its corners), in
/// all and at the corners the share rules flag.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct SurfaceArea {
    /// Of every triangle with a finite area.
    pub total: f64,
    /// At the corners `ALWAYS_SHADOW` flags.
    pub shadow: f64,
    /// At the corners `NO_OUTLINE` flags.
    pub no_outline: f64,
}

impl TriangleScan {
    /// One pass over `triangles` of `positions` painted with `values` (one
    /// per vertex, `has_alpha` as stored); the surface areas only `with_area`.
    pub fn run(
        triangles: &[[u32; 3]],
        positions: &[[f32; 3]],
        (values, has_alpha): (&[[f32; 4]], bool),
        with_area: bool,
        profile: &Profile,
    ) -> Self {
        let fold = |chunk: Range<usize>| {
            let mut area = SurfaceArea::default();
            let mut shadow = always_shadow::Tally::new(profile);
            let no_outline = no_outline::Tally::new(profile);
            for t in &triangles[chunk] {
                // What a shader reads at the corners.
                let read = t.map(|v| VertexColor::read_rgba(Some(values[v as usize]), has_alpha));
                let rgba = [&read[0], &read[1], &read[2]];
                if with_area {
                    let a = triangle_area(t.map(|v| positions[v as usize]));
                    if a.is_finite() {
                        // Each corner gets a third, as if summed per vertex.
                        let third = (a / 3.0) as f64;
                        let dark = rgba.iter().filter(|v| shadow.is_dark(v)).count();
                        let none = rgba.iter().filter(|v| no_outline.has_none(v)).count();
                        area.total += 3.0 * third;
                        area.shadow += third * dark as f64;
                        area.no_outline += third * none as f64;
                    }
                }
            }
            TriangleScan {
                area: with_area.then_some(area),
            }
        };
        fold_chunks(triangles.len(), fold, |all, later| {
            if let (Some(a), Some(b)) = (&mut all.area, later.area) {
                a.total += b.total;
                a.shadow += b.shadow;
                a.no_outline += b.no_outline;
            }
        })
        .unwrap_or_else(|| fold(0..0))
    }
}

/// The area of the triangle with corners `p`.
pub(crate) fn triangle_area([a, b, c]: [[f32; 3]; 3]) -> f32 {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

/// What the rules reading edges look at, besides the edge.
pub(crate) struct EdgeInputs<'a> {
    /// The primitive's positions.
    pub positions: &'a [[f32; 3]],
    /// The usable `COLOR_0` values, one per vertex, and whether they have alpha.
    pub values: &'a [[f32; 4]],
    pub has_alpha: bool,
    /// The outline thickness control.
    pub thickness: Control,
    /// Outline widths, where some vertex is thin (`OUTLINE_SUBPIXEL`).
    pub widths: Option<&'a outline_subpixel::Widths>,
}

impl EdgeInputs<'_> {
    /// The value of `control` that a shader reads at vertex `i`.
    #[inline]
    pub fn control(&self, i: u32, control: Control) -> f32 {
        control.read(VertexColor::read_rgba(
            Some(self.values[i as usize]),
            self.has_alpha,
        ))
    }

    /// The position of vertex `i`.
    #[inline]
    pub fn position(&self, i: u32) -> [f32; 3] {
        self.positions[i as usize]
    }

    /// True when the shader draws an outline at vertex `i`.
    #[inline]
    pub fn has_outline(&self, i: u32) -> bool {
        crate::view::draws_outline(self.control(i, self.thickness))
    }
}

/// What the one pass over the edges found ([`crate::topology::Topology::fold_edges`]).
#[derive(Debug, Default)]
pub(crate) struct EdgeScan {
    /// Edges in all.
    pub count: u64,
    /// `OUTLINE_OPEN_BORDER`.
    pub open: outline_open_border::Tally,
    /// `THICKNESS_JUMP`.
    pub jump: thickness_jump::Tally,
    /// `OUTLINE_SUBPIXEL`: the widths, where some vertex is thin, and the
    /// edges with a thin end.
    pub widths: Option<outline_subpixel::Widths>,
    pub thin: outline_subpixel::Tally,
}

/// One part of the pass: the scan so far and what it reads.
struct EdgeFold<'i, 'a> {
    inputs: &'i EdgeInputs<'a>,
    scan: EdgeScan,
}

impl EdgeTally for EdgeFold<'_, '_> {
    #[inline]
    fn edge(&mut self, edge: &Edge) {
        self.scan.count += 1;
        self.scan.open.edge(edge, self.inputs);
        self.scan.jump.edge(edge, self.inputs);
        if let Some(widths) = self.inputs.widths {
            self.scan.thin.edge(edge, widths);
        }
    }

    fn merge(&mut self, later: Self) {
        self.scan.count += later.scan.count;
        self.scan.open.merge(later.scan.open);
        self.scan.jump.merge(later.scan.jump);
        self.scan.thin.merge(later.scan.thin);
    }
}

impl EdgeScan {
    /// One pass over the edges of `triangles` welded by `topology`.
    pub fn run(
        topology: &Topology,
        triangles: &[[u32; 3]],
        inputs: &EdgeInputs,
        profile: &Profile,
    ) -> EdgeScan {
        let new = || EdgeFold {
            inputs,
            scan: EdgeScan {
                jump: thickness_jump::Tally::new(profile),
                ..EdgeScan::default()
            },
        };
        topology
            .fold_edges(triangles, new)
            .map_or_else(EdgeScan::default, |fold| fold.scan)
    }
}
