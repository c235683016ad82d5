//! `OUTLINE_SUBPIXEL`: outlines that stay under `target.min_outline_pixels`
//! at the profile's target resolution from the farthest target distance
//! ([`Profile::outline_width_target_pixels`], with the profile's optional
//! pixel clamp `outline.min_px`/`max_px`), which flicker. A pen taper is
//! not one of them: A falling to 0 at the end of a line passes through
//! sub-pixel widths on its way, as the technique wants ("thick at the
//! cheek, thin at the chin"). So the rule looks at line runs, the connected
//! regions with A > 0 (welded across split corners), and reports
//!
//! - a whole run that never reaches the minimum width, and
//! - thin stretches of a wider run that do not lead down to A = 0 (a
//!   uniformly low A, a dip): every thin vertex that cannot be reached from
//!   an A = 0 vertex by a path of thin vertices whose A never falls.
//!
//! The distance where the thinnest of them starts to flicker is the nearest
//! [`Profile::outline_subpixel_distance`] over them.

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};
use rayon::prelude::*;

use super::{f, finding, num, Memo, SHARED_BY};
use crate::corners::Corners;
use crate::topology::{Edge, Topology};
use crate::PrimitiveView;

/// Outline widths per welded vertex, for a primitive where some are thin.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Widths {
    /// Per representative, the widest outline of its copies in target
    /// pixels (0 where none is drawn); other vertices' entries are unused.
    px: Vec<f32>,
    /// `target.min_outline_pixels`.
    min_px: f32,
}

impl Widths {
    /// The widths of `view`'s vertices welded by `topology` and `corners`;
    /// `None` when no welded vertex is thin (or nothing is judged).
    pub fn of(
        view: &PrimitiveView,
        topology: &Topology,
        corners: &Corners,
        profile: &Profile,
    ) -> Option<Widths> {
        let far = farthest(profile)?;
        const CHUNK: usize = 1 << 16;
        let mut px = vec![0f32; view.len()];
        px.par_chunks_mut(CHUNK).enumerate().for_each(|(c, out)| {
            let mut width = Width::new(profile, far);
            for (i, slot) in (c * CHUNK..).zip(out) {
                *slot = 0f32.max(width.at(view, i));
            }
        });
        // A representative takes the widest of its copies.
        for group in corners.groups() {
            let widest = group.iter().map(|&i| px[i as usize]).fold(0.0, f32::max);
            px[group[0] as usize] = widest;
        }
        let widths = Widths {
            px,
            min_px: profile.target.min_outline_pixels,
        };
        let any = (0..view.len() as u32)
            .into_par_iter()
            .any(|v| topology.is_representative(v) && widths.thin(v));
        any.then_some(widths)
    }

    fn lined(&self, v: u32) -> bool {
        self.px[v as usize] > 0.0
    }

    fn thin(&self, v: u32) -> bool {
        self.lined(v) && self.px[v as usize] < self.min_px
    }
}

/// The farthest target distance, when the rule judges anything there.
fn farthest(profile: &Profile) -> Option<f32> {
    let far = profile.target.distances.iter().copied().fold(0.0, f32::max);
    (far > 0.0).then_some(far)
}

/// A vertex's outline width in target pixels from the farthest distance.
struct Width<'p> {
    profile: &'p Profile,
    unit_px: Memo<Box<dyn Fn(f32) -> f32 + 'p>>,
}

impl<'p> Width<'p> {
    fn new(profile: &'p Profile, far: f32) -> Self {
        Width {
            profile,
            unit_px: Memo::new(Box::new(move |g| {
                profile.outline_width_target_pixels_unclamped(1.0, g, far)
            })),
        }
    }

    /// The width at vertex `i` of `view` (0 where no outline is drawn).
    fn at(&mut self, view: &PrimitiveView, i: usize) -> f32 {
        let vc = &self.profile.vertex_color;
        // What the shader reads at the vertex, read once for both controls.
        let rgba = view.rgba(i);
        let a = vc.outline_thickness.read(rgba);
        if crate::view::draws_outline(a) {
            // The width is linear in A (`W·(2·A)·…`) until the profile's
            // pixel clamp: one formula call per value of G, then the clamp.
            let unit = self.unit_px.get(vc.outline_distance.read(rgba));
            self.profile.clamp_outline_pixels(a * unit)
        } else {
            0.0
        }
    }
}

/// What the rule gathers in the pass over the edges: the edges with a thin end.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub(crate) struct Tally {
    edges: Vec<[u32; 2]>,
}

impl Tally {
    /// Looks at edge `e`.
    #[inline]
    pub fn edge(&mut self, e: &Edge, widths: &Widths) {
        if widths.thin(e.a) || widths.thin(e.b) {
            self.edges.push([e.a, e.b]);
        }
    }

    /// Adds the tally of the edges after this one's.
    pub fn merge(&mut self, later: Tally) {
        self.edges.extend(later.edges);
    }
}

/// Thin vertices of `view` (indices of the primitive), split by kind.
#[derive(Debug, Default, PartialEq)]
struct Thin {
    /// Runs that stay thin throughout.
    whole_runs: usize,
    /// Their vertices.
    run_vertices: Vec<u32>,
    /// Thin vertices of wider runs that do not taper to 0.
    low_vertices: Vec<u32>,
}

/// The thin vertices, from the edges with a thin end. A run (a connected
/// region of lined vertices) never reaches the minimum exactly when it is a
/// connected region of thin vertices with no wider neighbour; a thin vertex
/// tapers when a path of thin vertices whose width never falls leads to it
/// from a vertex without a line.
fn thin_vertices(weld: &[u32], widths: &Widths, thin_edges: &[[u32; 2]]) -> Thin {
    let n = weld.len();
    let thin_reps: Vec<u32> = (0..n as u32)
        .filter(|&v| weld[v as usize] == v && widths.thin(v))
        .collect();
    let local = |v: u32| thin_reps.binary_search(&v).ok();
    // Each thin vertex's neighbours, as lists over its local index.
    let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(2 * thin_edges.len());
    for &[a, b] in thin_edges {
        for (from, to) in [(a, b), (b, a)] {
            if let Some(l) = local(from) {
                pairs.push((l as u32, to));
            }
        }
    }
    pairs.sort_unstable();
    let mut starts = vec![0usize; thin_reps.len() + 1];
    for &(l, _) in &pairs {
        starts[l as usize + 1] += 1;
    }
    for i in 1..starts.len() {
        starts[i] += starts[i - 1];
    }
    let neighbours = |l: usize| pairs[starts[l]..starts[l + 1]].iter().map(|&(_, w)| w);
    // Regions of thin vertices, each whole when no neighbour is wider.
    let mut region = vec![u32::MAX; thin_reps.len()];
    let mut whole: Vec<bool> = Vec::new();
    for start in 0..thin_reps.len() {
        if region[start] != u32::MAX {
            continue;
        }
        let id = whole.len() as u32;
        whole.push(true);
        region[start] = id;
        let mut stack = vec![start];
        while let Some(l) = stack.pop() {
            for w in neighbours(l) {
                match local(w) {
                    Some(m) if region[m] == u32::MAX => {
                        region[m] = id;
                        stack.push(m);
                    }
                    Some(_) => {}
                    None if widths.lined(w) => whole[id as usize] = false,
                    None => {}
                }
            }
        }
    }
    // Tapers: thin vertices reached uphill from A = 0.
    let px = |v: u32| widths.px[v as usize];
    let mut tapers = vec![false; thin_reps.len()];
    let mut queue = std::collections::VecDeque::new();
    for (l, taper) in tapers.iter_mut().enumerate() {
        if neighbours(l).any(|w| !widths.lined(w)) {
            *taper = true;
            queue.push_back(l);
        }
    }
    while let Some(l) = queue.pop_front() {
        for w in neighbours(l) {
            if let Some(m) = local(w) {
                if !tapers[m] && px(w) >= px(thin_reps[l]) {
                    tapers[m] = true;
                    queue.push_back(m);
                }
            }
        }
    }
    let mut out = Thin {
        whole_runs: whole.iter().filter(|&&w| w).count(),
        ..Thin::default()
    };
    for i in 0..n as u32 {
        let r = weld[i as usize];
        if !widths.thin(r) {
            continue;
        }
        let l = local(r).expect("a thin representative");
        if whole[region[l] as usize] {
            out.run_vertices.push(i);
        } else if !tapers[l] {
            out.low_vertices.push(i);
        }
    }
    out
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "startsAtDistance",
        Shape::OrNull(&Shape::Number),
        "the camera distance from which the line is under `minPixels` (null: at every distance)",
    )
    .unit("m"),
    Field::new(
        "thinnestPixels",
        Shape::Number,
        "the thinnest outline at `farthestDistance`",
    )
    .unit("px"),
    Field::new(
        "farthestDistance",
        Shape::Number,
        "the farthest target distance",
    )
    .unit("m"),
    Field::new(
        "minPixels",
        Shape::Number,
        "the width asked for (profile `target.min_outline_pixels`)",
    )
    .unit("px"),
    Field::new(
        "wholeRuns",
        Shape::Count,
        "line runs that stay under `minPixels` along their whole length",
    ),
    Field::new("wholeRunVertices", Shape::Count, "vertices of those runs"),
    Field::new(
        "lowVertices",
        Shape::Count,
        "vertices of wider lines that hold a low thickness without tapering to 0",
    ),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let far = farthest(profile)?;
    let scan = view.edge_scan()?;
    let widths = scan.widths.as_ref()?;
    let min_px = profile.target.min_outline_pixels;
    let vc = &profile.vertex_color;
    let thin = thin_vertices(&view.topology().weld, widths, &scan.thin.edges);
    let flagged: Vec<u32> = thin
        .run_vertices
        .iter()
        .chain(&thin.low_vertices)
        .copied()
        .collect();
    if flagged.is_empty() {
        return None;
    }
    let mut width = Width::new(profile, far);
    let mut starts = f32::INFINITY;
    let mut thinnest = f32::INFINITY;
    for &i in &flagged {
        let i = i as usize;
        thinnest = thinnest.min(width.at(view, i));
        let (a, g) = (
            view.control(i, vc.outline_thickness),
            view.control(i, vc.outline_distance),
        );
        if let Some(d) = profile.outline_subpixel_distance(a, g, min_px) {
            starts = starts.min(d);
        }
    }
    let mut kinds = Vec::new();
    if thin.whole_runs > 0 {
        kinds.push(format!(
            "{} whole line run(s) never reach it ({} vertices)",
            thin.whole_runs,
            thin.run_vertices.len()
        ));
    }
    if !thin.low_vertices.is_empty() {
        kinds.push(format!(
            "{} vertices of wider lines hold a low {} that does not taper to 0",
            thin.low_vertices.len(),
            vc.outline_thickness.channel.letter()
        ));
    }
    let location = view.vertex_location(flagged);
    let [w, h] = profile.target.resolution;
    Some(
        finding(
            "OUTLINE_SUBPIXEL",
            format!(
                "on {} of {} vertices the outline stays under {} px at {}×{} from camera distance {} on (down to {} px at {}): {}; it will flicker",
                location.count,
                location.total,
                num(min_px),
                w,
                h,
                num(starts),
                num(thinnest),
                num(far),
                kinds.join(", and ")
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "startsAtDistance": f(starts),
            "thinnestPixels": f(thinnest),
            "farthestDistance": f(far),
            "minPixels": f(min_px),
            "wholeRuns": thin.whole_runs,
            "wholeRunVertices": thin.run_vertices.len(),
            "lowVertices": thin.low_vertices.len(),
        }))
        .with_location(location)
        .with_hint(format!(
            "raise {} (thickness) or {} (distance follow) there, or let the line taper to {} = 0",
            vc.outline_thickness.channel.letter(),
            vc.outline_distance.channel.letter(),
            vc.outline_thickness.channel.letter()
        )),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run, run_with, split_column};

    /// The definition, as a search over every welded vertex's neighbours:
    /// line runs by a depth-first search over lined vertices, tapers by a
    /// breadth-first search uphill from every vertex without a line.
    fn reference_thin(view: &crate::PrimitiveView, widths: &super::Widths) -> super::Thin {
        let weld = &view.topology().weld;
        let n = weld.len();
        let mut neighbours = vec![Vec::new(); n];
        for e in view.topology().edges(&view.triangles) {
            neighbours[e.a as usize].push(e.b);
            neighbours[e.b as usize].push(e.a);
        }
        let px = &widths.px;
        let reps: Vec<u32> = (0..n as u32).filter(|&v| weld[v as usize] == v).collect();
        let lined = |v: u32| px[v as usize] > 0.0;
        let thin = |v: u32| lined(v) && px[v as usize] < widths.min_px;
        let mut run = vec![u32::MAX; n];
        let mut widest: Vec<f32> = Vec::new();
        for &start in &reps {
            if !lined(start) || run[start as usize] != u32::MAX {
                continue;
            }
            let id = widest.len() as u32;
            widest.push(0.0);
            let mut stack = vec![start];
            run[start as usize] = id;
            while let Some(v) = stack.pop() {
                widest[id as usize] = widest[id as usize].max(px[v as usize]);
                for &w in &neighbours[v as usize] {
                    if lined(w) && run[w as usize] == u32::MAX {
                        run[w as usize] = id;
                        stack.push(w);
                    }
                }
            }
        }
        let mut tapers = vec![false; n];
        let mut queue: std::collections::VecDeque<u32> =
            reps.iter().copied().filter(|&v| !lined(v)).collect();
        while let Some(v) = queue.pop_front() {
            for &w in &neighbours[v as usize] {
                if thin(w) && !tapers[w as usize] && px[w as usize] >= px[v as usize] {
                    tapers[w as usize] = true;
                    queue.push_back(w);
                }
            }
        }
        let mut out = super::Thin {
            whole_runs: widest.iter().filter(|&&w| w < widths.min_px).count(),
            ..super::Thin::default()
        };
        for i in 0..n as u32 {
            let r = weld[i as usize];
            if !thin(r) {
                continue;
            }
            if widest[run[r as usize] as usize] < widths.min_px {
                out.run_vertices.push(i);
            } else if !tapers[r as usize] {
                out.low_vertices.push(i);
            }
        }
        out
    }

    #[test]
    fn the_thin_vertices_match_a_search_over_every_neighbour() {
        // A seamed grid painted at random: no line, thin and wide widths,
        // fixed and following G, the seam's copies painted on their own.
        let size = 60;
        let mut state = 0x9e37_79b9_u64;
        let mut pick = |n: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % n as u64) as usize
        };
        let mut seen = [0usize; 3];
        for seed_round in 0..4 {
            let mut prim = clean_grid(size);
            split_column(&mut prim, size, 7 + seed_round * 11);
            split_column(&mut prim, size, 31);
            // Patches of 3×3 vertices share a value, so regions of each kind form.
            let patch: Vec<(f32, f32)> = (0..(size / 3 + 1).pow(2))
                .map(|_| {
                    let a = [0.0, 0.0, 0.03, 0.06, 0.1, 0.1, 0.5, 0.8][pick(8)];
                    (a, [0.0, 0.5, 1.0][pick(3)])
                })
                .collect();
            let row = size + 1;
            for (i, c) in prim.colors[0].values.iter_mut().enumerate() {
                let (x, y) = (i % row, (i / row) % row);
                let (a, g) = patch[(y / 3) * (size / 3 + 1) + x / 3];
                // A jitter so neighbouring values differ, uphill and down.
                c[3] = if a > 0.0 {
                    a + 0.004 * pick(3) as f32
                } else {
                    0.0
                };
                c[1] = g;
            }
            let profile = cel_profile::Profile::ggxrd();
            let view = crate::PrimitiveView::new(&prim, &profile);
            let scan = view.edge_scan().expect("painted triangles");
            let widths = scan.widths.as_ref().expect("some vertex is thin");
            let found = super::thin_vertices(&view.topology().weld, widths, &scan.thin.edges);
            assert_eq!(found, reference_thin(&view, widths), "round {seed_round}");
            let tapered = (0..view.len())
                .filter(|&i| widths.thin(view.topology().weld[i]))
                .count()
                - found.run_vertices.len()
                - found.low_vertices.len();
            seen[0] += found.whole_runs;
            seen[1] += found.low_vertices.len();
            seen[2] += tapered;
        }
        // Every kind of thin vertex came up.
        assert!(seen.iter().all(|&n| n > 0), "{seen:?}");
    }

    /// A 10×1 strip of quads with A by column.
    fn strip(a: impl Fn(usize) -> f32) -> cel_scene::Primitive {
        let mut prim = clean_grid(10);
        for (i, c) in prim.colors[0].values.iter_mut().enumerate() {
            c[3] = a(i % 11);
        }
        prim
    }

    #[test]
    fn a_hairline_dip_in_a_wide_line_gives_it_the_standard_does_not() {
        let mut prim = clean_grid(3);
        assert!(run(super::check, &prim).is_none());
        prim.colors[0].values[5][1] = 0.0; // G = 0: fixed world width.
        prim.colors[0].values[5][3] = 0.1;
        let f = run(super::check, &prim).expect("finding");
        assert!(f.message.contains("does not taper to 0"), "{}", f.message);
        let values = f.values.unwrap();
        assert_eq!(values["lowVertices"], 1);
        let starts = values["startsAtDistance"].as_f64().unwrap();
        let profile = cel_profile::Profile::ggxrd();
        let px = profile.outline_width_target_pixels(0.1, 0.0, starts as f32);
        assert!((px - 1.0).abs() < 1e-3, "{px}");
    }

    #[test]
    fn a_pen_taper_to_zero_is_not_a_finding() {
        // A from 0.55 at one end down to 0 at the other: the last columns
        // are thinner than a pixel at 8 m on their way to 0.
        let taper = strip(|x| 0.55 * (10 - x) as f32 / 10.0);
        assert!(run(super::check, &taper).is_none());
    }

    #[test]
    fn a_uniformly_thin_line_is_a_finding() {
        let thin = strip(|_| 0.2);
        let f = run(super::check, &thin).expect("finding");
        assert!(f.message.contains("1 whole line run(s)"), "{}", f.message);
        // The same line tapering from 0.2 to 0 never reaches a pixel either.
        let thin_taper = strip(|x| 0.2 * (10 - x) as f32 / 10.0);
        assert!(run(super::check, &thin_taper).is_some());
    }
    #[test]
    fn a_pixel_floor_at_the_limit_keeps_a_hairline_from_flickering() {
        let mut prim = clean_grid(3);
        prim.colors[0].values[5][1] = 0.0;
        prim.colors[0].values[5][3] = 0.1;
        let mut profile = cel_profile::Profile::ggxrd();
        assert!(run_with(super::check, &prim, &profile).is_some());
        profile.outline.min_px = Some(profile.target.min_outline_pixels);
        assert!(run_with(super::check, &prim, &profile).is_none());
        // A ceiling under the limit makes every line too thin, the standard ones too.
        profile.outline.min_px = None;
        profile.outline.max_px = Some(0.5);
        let f = run_with(super::check, &clean_grid(3), &profile).expect("finding");
        let location = f.location.unwrap();
        assert_eq!(location.count, location.total);
        assert_eq!(f.values.unwrap()["thinnestPixels"].as_f64(), Some(0.5));
    }
}
