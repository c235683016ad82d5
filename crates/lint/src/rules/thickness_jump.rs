//! `THICKNESS_JUMP`: mesh edges along which the outline thickness changes by
//! more than `tolerances.thickness_jump`, so the line weight pops instead of
//! tapering. Each edge is counted once (edges are collected as sorted pairs
//! and de-duplicated).

use cel_profile::Profile;
use cel_report::{Finding, Location, LocationKind};

use super::{f, finding, num};
use crate::PrimitiveView;

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let thickness = profile.vertex_color.outline_thickness;
    let tolerance = profile.tolerances.thickness_jump;
    let a = |i: u32| view.control(i as usize, thickness);
    let mut edges = Vec::new();
    let mut worst = 0f32;
    for t in view.triangles.iter() {
        for (p, q) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            let jump = (a(p) - a(q)).abs();
            if jump > tolerance {
                worst = worst.max(jump);
                edges.push((p.min(q), p.max(q)));
            }
        }
    }
    if edges.is_empty() {
        return None;
    }
    edges.sort_unstable();
    edges.dedup();
    let total_edges = view.triangles.len() as u64 * 3 / 2;
    let mut location = Location::new(LocationKind::Edge, total_edges.max(edges.len() as u64));
    for &(p, _) in &edges {
        location.add_vertex(p as usize, view.prim.positions[p as usize]);
    }
    Some(
        finding(
            "THICKNESS_JUMP",
            format!(
                "outline thickness ({}) jumps by up to {} along {} edge(s) (tolerance {}): the line weight pops",
                thickness.channel.letter(),
                num(worst),
                edges.len(),
                num(tolerance)
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "maxJump": f(worst),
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
