//! `THICKNESS_JUMP`: mesh edges along which the outline thickness changes by
//! more than `tolerances.thickness_jump`, so the line weight pops instead of
//! tapering. Each edge is counted once (edges are collected as sorted pairs
//! and de-duplicated).

use cel_profile::Profile;
use cel_report::{Finding, Location, LocationKind};

use super::{f, finding, num};
use crate::PrimitiveView;

/// What the triangle pass gathers for this rule.
#[derive(Debug, Default)]
pub(crate) struct Tally {
    /// The thickness channel.
    channel: usize,
    /// The profile's tolerance.
    tolerance: f32,
    /// Every edge whose jump exceeds it, as a sorted pair (after
    /// [`Tally::finish`]: ascending, each once).
    edges: Vec<(u32, u32)>,
    /// The largest such jump.
    worst: f32,
}

impl Tally {
    /// An empty tally under `profile`.
    pub fn new(profile: &Profile) -> Self {
        Tally {
            channel: profile.vertex_color.outline_thickness.channel.index(),
            tolerance: profile.tolerances.thickness_jump,
            ..Tally::default()
        }
    }

    /// Looks at the edges of triangle `t`, whose corners' `COLOR_0` values are `rgba`.
    #[inline]
    pub fn triangle(&mut self, t: &[u32; 3], rgba: [&[f32; 4]; 3]) {
        for (p, q) in [(0, 1), (1, 2), (2, 0)] {
            let jump = (rgba[p][self.channel] - rgba[q][self.channel]).abs();
            if jump > self.tolerance {
                self.worst = self.worst.max(jump);
                self.edges.push((t[p].min(t[q]), t[p].max(t[q])));
            }
        }
    }

    /// Adds the tally of the chunk after this one.
    pub fn merge(&mut self, later: Tally) {
        self.worst = self.worst.max(later.worst);
        self.edges.extend(later.edges);
    }

    /// Counts each edge once.
    pub fn finish(&mut self) {
        use rayon::slice::ParallelSliceMut;
        self.edges.par_sort_unstable();
        self.edges.dedup();
    }
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let thickness = profile.vertex_color.outline_thickness;
    let tolerance = profile.tolerances.thickness_jump;
    let Tally { edges, worst, .. } = &view.triangle_scan()?.jumps;
    if edges.is_empty() {
        return None;
    }
    let total_edges = view.triangles.len() as u64 * 3 / 2;
    let mut location = Location::new(LocationKind::Edge, total_edges.max(edges.len() as u64));
    for &(p, _) in edges {
        location.add_vertex(p as usize, view.prim.positions[p as usize]);
    }
    Some(
        finding(
            "THICKNESS_JUMP",
            format!(
                "outline thickness ({}) jumps by up to {} along {} edge(s) (tolerance {}): the line weight pops",
                thickness.channel.letter(),
                num(*worst),
                edges.len(),
                num(tolerance)
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "maxJump": f(*worst),
            "tolerance": f(tolerance),
            "firstEdges": edges.iter().take(Location::MAX_SAMPLES).map(|e| [e.0, e.1]).collect::<Vec<_>>(),
        }))
        .with_location(location)
        .with_hint("spread the change of thickness over several edges so the line tapers"),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn a_sudden_step_in_a_gives_it_the_gentle_taper_does_not() {
        let mut prim = clean_grid(4);
        assert!(run(super::check, &prim).is_none());
        // Vertex 12 is the centre of the 5×5 grid: six edges meet there.
        prim.colors[0].values[12][3] = 1.0;
        let f = run(super::check, &prim).expect("finding");
        assert!(f.message.contains("6 edge(s)"), "{}", f.message);
    }
}
