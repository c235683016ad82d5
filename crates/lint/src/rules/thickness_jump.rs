//! `THICKNESS_JUMP`: mesh edges along which the outline thickness A changes
//! faster than `tolerances.thickness_jump` per unit of length
//! (`tolerances.thickness_jump_per`: a pixel of the target view from the
//! farthest target distance by default, [`Profile::thickness_jump_length`]),
//! so the line weight pops instead of tapering. Judged per length, the same
//! painted gradient gives the same verdict on a coarse or a dense mesh, and a
//! step across one short edge is a jump however small the mesh. Each edge is
//! counted once (welded across split corners); edges shorter than the
//! coincident-corner distance are split corners, which `CONTROL_SEAM` judges.

use cel_profile::{Control, LengthUnit, Profile};
use cel_report::{Field, Finding, Location, LocationKind, Shape};

use super::{distance, f, finding, num, SHARED_BY};
use crate::scan::EdgeInputs;
use crate::topology::Edge;
use crate::PrimitiveView;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "maxChangePerLength",
        Shape::Number,
        "the largest change of the thickness per unit of `per` along an edge",
    ),
    Field::new(
        "maxStep",
        Shape::Number,
        "the largest change of the thickness across one edge",
    ),
    Field::new(
        "tolerance",
        Shape::Number,
        "the change per unit allowed (profile `tolerances.thickness_jump`)",
    ),
    Field::new(
        "per",
        Shape::OneOf(&["target_pixel", "world_unit"]),
        "the unit of length (profile `tolerances.thickness_jump_per`)",
    ),
    Field::new(
        "firstEdges",
        Shape::List(&Shape::Tuple(2, &Shape::Count)),
        "the first edges over the tolerance, each as its two vertex indices",
    ),
    SHARED_BY,
];

/// What the rule gathers in the pass over the edges.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Tally {
    /// The largest change per unit of length over the tolerance.
    worst: f32,
    /// The largest step in A across one such edge.
    worst_step: f32,
    /// Those edges' vertices (of the first side), lower first.
    edges: Vec<[u32; 2]>,
    /// The control read, the tolerance and the unit of length per world unit.
    thickness: Option<Control>,
    tolerance: f32,
    per_world_unit: f32,
}

impl Tally {
    /// An empty tally under `profile`.
    pub fn new(profile: &Profile) -> Self {
        Tally {
            thickness: Some(profile.vertex_color.outline_thickness),
            tolerance: profile.tolerances.thickness_jump,
            // The unit of length is a fixed multiple of a world unit: one formula call.
            per_world_unit: profile.thickness_jump_length(1.0),
            ..Tally::default()
        }
    }

    /// Looks at edge `e`: the step in A along its first side, per length.
    #[inline]
    pub fn edge(&mut self, e: &Edge, inputs: &EdgeInputs) {
        let Some(thickness) = self.thickness else {
            return;
        };
        let [p, q] = e.sides;
        let step = (inputs.control(p, thickness) - inputs.control(q, thickness)).abs();
        if step <= crate::view::ZERO {
            return;
        }
        let length = self.per_world_unit * distance(inputs.position(p), inputs.position(q));
        let rate = step / length;
        if rate > self.tolerance {
            self.worst = self.worst.max(rate);
            self.worst_step = self.worst_step.max(step);
            self.edges.push([p.min(q), p.max(q)]);
        }
    }

    /// Adds the tally of the edges after this one's.
    pub fn merge(&mut self, later: Tally) {
        self.worst = self.worst.max(later.worst);
        self.worst_step = self.worst_step.max(later.worst_step);
        self.edges.extend(later.edges);
    }
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let scan = view.edge_scan()?;
    let thickness = profile.vertex_color.outline_thickness;
    let tolerance = profile.tolerances.thickness_jump;
    let position = |i: u32| view.prim.positions[i as usize];
    let tally = &scan.jump;
    let (worst, worst_step) = (tally.worst, tally.worst_step);
    if tally.edges.is_empty() {
        return None;
    }
    let mut edges: Vec<(u32, u32, u32)> = tally
        .edges
        .iter()
        .map(|&[p, q]| (view.source_vertex(p), view.source_vertex(q), p))
        .collect();
    edges.sort_unstable();
    let total_edges = scan.count;
    let mut location = Location::new(LocationKind::Edge, total_edges.max(edges.len() as u64));
    for &(source, _, p) in &edges {
        location.add_vertex(source as usize, position(p));
    }
    let unit = match profile.tolerances.thickness_jump_per {
        LengthUnit::TargetPixel => format!(
            "px at the target view from {} m",
            num(profile.farthest_target_distance())
        ),
        LengthUnit::WorldUnit => "world unit".to_string(),
    };
    Some(
        finding(
            "THICKNESS_JUMP",
            format!(
                "outline thickness ({}) changes by up to {} per {unit} along {} edge(s) (up to {} across one edge; tolerance {}): the line weight pops",
                thickness.channel.letter(),
                num(worst),
                edges.len(),
                num(worst_step),
                num(tolerance)
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "maxChangePerLength": f(worst),
            "maxStep": f(worst_step),
            "tolerance": f(tolerance),
            "per": profile.tolerances.thickness_jump_per,
            "firstEdges": edges.iter().take(Location::MAX_SAMPLES).map(|e| [e.0, e.1]).collect::<Vec<_>>(),
        }))
        .with_location(location)
        .with_hint(format!(
            "spread the change of {} over a longer stretch of the line so it tapers",
            thickness.channel.letter()
        )),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    /// A `size`×`size` grid one world unit wide, A rising linearly with x
    /// by `gradient` per world unit from 0.2.
    fn ramp(size: usize, gradient: f32, scale: f32) -> cel_scene::Primitive {
        let mut prim = clean_grid(size);
        for (p, c) in prim.positions.iter_mut().zip(&mut prim.colors[0].values) {
            *p = p.map(|v| v * scale);
            c[3] = 0.2 + gradient * p[0];
        }
        prim
    }

    #[test]
    fn a_sudden_step_in_a_gives_it_the_gentle_taper_does_not() {
        // 2 cm wide: each edge about 1.3 px at the farthest target view.
        let mut prim = clean_grid(4);
        for p in &mut prim.positions {
            *p = p.map(|v| v * 0.02);
        }
        assert!(run(super::check, &prim).is_none());
        // Vertex 12 is the centre of the 5×5 grid: six edges meet there.
        prim.colors[0].values[12][3] = 1.0;
        let f = run(super::check, &prim).expect("finding");
        assert!(f.message.contains("6 edge(s)"), "{}", f.message);
    }

    #[test]
    fn the_same_gradient_gives_the_same_verdict_at_any_density() {
        // A strip 1 cm wide: at 8 m, 1080 rows and 30°, about 2.5 px.
        let width = 0.01;
        let profile = cel_profile::Profile::ggxrd();
        let px_per_unit = profile.thickness_jump_length(width) / width;
        let tolerance = profile.tolerances.thickness_jump;
        // A per world unit of a steep ramp (1.5× the tolerance per pixel)
        // and a gentle one (half of it).
        let steep = 1.5 * tolerance * px_per_unit;
        let gentle = 0.5 * tolerance * px_per_unit;
        assert!(0.2 + steep * width <= 1.0);
        for size in [4, 16] {
            let f = run(super::check, &ramp(size, steep, width));
            assert!(f.is_some(), "steep ramp on a {size}×{size} grid");
            assert!(
                run(super::check, &ramp(size, gentle, width)).is_none(),
                "{size}"
            );
        }
    }
}
