//! `COLOR_UNPAINTED`: every vertex of the primitive carries the same RGBA,
//! the mark of a mesh that was never painted (or an exporter's default white).

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};

use super::{f, finding, num, SHARED_BY};
use crate::scan::VertexTally;
use crate::PrimitiveView;

/// What the pass over the painted colours gathers for this rule.
#[derive(Debug, Clone, Default)]
pub(crate) struct Tally {
    /// The first value seen.
    first: Option<[f32; 4]>,
    /// True while every value equals it.
    uniform: bool,
}

impl VertexTally for Tally {
    #[inline]
    fn vertex(&mut self, _i: usize, v: &[f32; 4]) {
        match self.first {
            None => (self.first, self.uniform) = (Some(*v), true),
            Some(first) => self.uniform &= *v == first,
        }
    }

    fn merge(&mut self, later: Tally) {
        match (self.first, later.first) {
            (None, _) => *self = later,
            (Some(_), None) => {}
            (Some(first), Some(next)) => self.uniform &= later.uniform && next == first,
        }
    }
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "rgba",
        Shape::Tuple(4, &Shape::Number),
        "the one RGBA every vertex carries",
    ),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, _profile: &Profile) -> Option<Finding> {
    let values = view.painted()?;
    let tally = &view.painted_scan()?.unpainted;
    let first = tally.first?;
    if view.triangles.is_empty() || !tally.uniform {
        return None;
    }
    let white = first == [1.0; 4];
    let shown: Vec<String> = first.iter().map(|&v| num(v)).collect();
    Some(
        finding(
            "COLOR_UNPAINTED",
            format!(
                "all {} vertices carry the same COLOR_0 ({}){}",
                values.len(),
                shown.join(", "),
                if white {
                    ": the exporter's white, thickest outline and no controls painted"
                } else {
                    ""
                }
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({ "rgba": first.map(f) }))
        .with_hint("paint the controls (at least the taper of the outline thickness), or ignore this rule for a prop that uses one value"),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn one_colour_everywhere_gives_it_a_painted_twin_does_not() {
        let mut prim = clean_grid(3);
        assert!(run(super::check, &prim).is_none());
        for v in &mut prim.colors[0].values {
            *v = [1.0; 4];
        }
        let f = run(super::check, &prim).expect("finding");
        assert!(f.message.contains("white"), "{}", f.message);
    }
}
