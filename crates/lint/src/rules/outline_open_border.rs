//! `OUTLINE_OPEN_BORDER`: open borders (edges of one triangle only, after
//! welding split corners) where A > 0. The inverted hull has no back faces
//! beyond such an edge, so it draws no line along it (CONVENTIONS.md §4):
//! cards, planes, single-sided strands and cloth edges lose their outline
//! there although A asks for one. The finding gives the border's length
//! and lists every border edge in its values (`edges`, vertex pairs of the
//! accessor), which the preview's `findings` view paints.

use cel_profile::Profile;
use cel_report::{Field, Finding, Location, LocationKind, Shape};

use super::{distance, f, finding, num, SHARED_BY};
use crate::scan::EdgeInputs;
use crate::topology::Edge;
use crate::PrimitiveView;

/// At most this many border edges are listed in the finding's values.
pub const MAX_LISTED_EDGES: usize = 65_536;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "borderEdges",
        Shape::Count,
        "open border edges that carry an outline",
    ),
    Field::new("borderLength", Shape::Number, "their length in all").unit("m"),
    Field::new(
        "edges",
        Shape::List(&Shape::Tuple(2, &Shape::Count)),
        "the first of them, each as its two vertex indices",
    ),
    Field::new("edgesListed", Shape::Count, "how many `edges` lists"),
    SHARED_BY,
];

/// What the rule gathers in the pass over the edges.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub(crate) struct Tally {
    /// Open edges.
    open: u64,
    /// The first sides of the open edges that carry an outline, in edge order.
    outlined: Vec<[u32; 2]>,
}

impl Tally {
    /// Looks at edge `e`.
    #[inline]
    pub fn edge(&mut self, e: &Edge, inputs: &EdgeInputs) {
        if e.uses != 1 {
            return;
        }
        self.open += 1;
        let [p, q] = e.sides;
        if inputs.has_outline(p) || inputs.has_outline(q) {
            self.outlined.push(e.sides);
        }
    }

    /// Adds the tally of the edges after this one's.
    pub fn merge(&mut self, later: Tally) {
        self.open += later.open;
        self.outlined.extend(later.outlined);
    }
}

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    let scan = view.edge_scan()?;
    let position = |i: u32| view.prim.positions[i as usize];
    let mut edges: Vec<[u32; 2]> = Vec::with_capacity(scan.open.outlined.len());
    // Summed in edge order.
    let mut length = 0f64;
    for &[p, q] in &scan.open.outlined {
        length += distance(position(p), position(q)) as f64;
        let (a, b) = (view.source_vertex(p), view.source_vertex(q));
        edges.push([a.min(b), a.max(b)]);
    }
    if edges.is_empty() {
        return None;
    }
    edges.sort_unstable();
    let all_open = scan.open.open;
    let mut location = Location::new(LocationKind::Edge, scan.count);
    for e in &edges {
        let first = view
            .prim
            .positions
            .get(local_index(view, e[0]) as usize)
            .copied();
        location.add(cel_report::Sample {
            index: Some(e[0] as u64),
            position: first,
            texel: None,
        });
    }
    let a = profile.vertex_color.outline_thickness.channel.letter();
    let listed = edges.len().min(MAX_LISTED_EDGES);
    Some(
        finding(
            "OUTLINE_OPEN_BORDER",
            format!(
                "{} open border edge(s), {} long in all (of {} open edges), carry {a} > 0, but the inverted hull draws no line along an open border",
                edges.len(),
                num(length as f32),
                all_open,
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "borderEdges": edges.len(),
            "borderLength": f(length as f32),
            "edges": &edges[..listed],
            "edgesListed": listed,
        }))
        .with_location(location)
        .with_hint(format!(
            "close the border (give the card a back or a rim), or set {a} = 0 along it so nothing promises a line there"
        )),
    )
}

/// The view's vertex whose accessor index is `source` (the identity for a
/// primitive that was not reduced).
fn local_index(view: &PrimitiveView, source: u32) -> u32 {
    // Accessor indices of a reduced primitive ascend with its own indices.
    let (mut lo, mut hi) = (0u32, view.len() as u32);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if view.source_vertex(mid) < source {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, cube, run};

    #[test]
    fn an_open_plane_with_a_line_gives_it_with_its_length() {
        let plane = clean_grid(4);
        let f = run(super::check, &plane).expect("finding");
        let values = f.values.unwrap();
        assert_eq!(values["borderEdges"], 16);
        assert!((values["borderLength"].as_f64().unwrap() - 4.0).abs() < 1e-5);
        assert_eq!(values["edges"].as_array().unwrap().len(), 16);
        assert!(!f.hint.unwrap().is_empty());
    }

    #[test]
    fn a_closed_cube_does_not_and_a_border_painted_a_zero_does_not() {
        // Split at every hard edge, as exporters write a cube: welded, closed.
        assert!(run(super::check, &cube(0.1)).is_none());
        let mut plane = clean_grid(4);
        for (p, c) in plane.positions.iter().zip(&mut plane.colors[0].values) {
            if p[0] == 0.0 || p[0] == 1.0 || p[1] == 0.0 || p[1] == 1.0 {
                c[3] = 0.0;
            }
        }
        assert!(run(super::check, &plane).is_none());
    }
}
