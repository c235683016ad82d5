//! `COLOR_RANGE`: `COLOR_0` values outside [0, 1], NaN or infinite. Every
//! channel is control data in [0, 1] (CONVENTIONS.md §1); normalized integers
//! cannot leave it, so in practice this finds float accessors.

use cel_profile::{Channel, Profile};
use cel_report::{Field, Finding, Shape};

use super::{f, finding, SHARED_BY};
use crate::scan::{Flagged, VertexTally};
use crate::PrimitiveView;

/// What the pass over `COLOR_0` gathers for this rule.
#[derive(Debug, Clone)]
pub(crate) struct Tally {
    /// Vertices of the primitive (values past them are counted, not located).
    vertices: usize,
    /// NaN or infinite components.
    non_finite: usize,
    /// Smallest and largest finite value per channel.
    low: [f32; 4],
    high: [f32; 4],
    /// Vertices with a value outside [0, 1] or not finite.
    bad: Flagged,
}

impl Tally {
    /// An empty tally for a primitive of `vertices` vertices.
    pub fn new(vertices: usize) -> Self {
        Tally {
            vertices,
            non_finite: 0,
            low: [f32::INFINITY; 4],
            high: [f32::NEG_INFINITY; 4],
            bad: Flagged::default(),
        }
    }
}

impl VertexTally for Tally {
    #[inline]
    fn vertex(&mut self, i: usize, v: &[f32; 4]) {
        let mut wrong = false;
        for (k, &x) in v.iter().enumerate() {
            if !x.is_finite() {
                self.non_finite += 1;
                wrong = true;
            } else {
                self.low[k] = self.low[k].min(x);
                self.high[k] = self.high[k].max(x);
                wrong |= !(0.0..=1.0).contains(&x);
            }
        }
        if wrong && i < self.vertices {
            self.bad.add(i);
        }
    }

    fn merge(&mut self, later: Tally) {
        self.non_finite += later.non_finite;
        for k in 0..4 {
            self.low[k] = self.low[k].min(later.low[k]);
            self.high[k] = self.high[k].max(later.high[k]);
        }
        self.bad.merge(later.bad);
    }
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "channels",
        Shape::Channels(&Shape::Object(&[
            Field::new(
                "min",
                Shape::Number,
                "the smallest finite value of the channel",
            ),
            Field::new(
                "max",
                Shape::Number,
                "the largest finite value of the channel",
            ),
        ])),
        "each channel with a finite value outside [0, 1]",
    ),
    Field::new(
        "nonFinite",
        Shape::Count,
        "NaN or infinite values, over every channel",
    ),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, _profile: &Profile) -> Option<Finding> {
    let color = view.color?;
    let Tally {
        non_finite,
        low,
        high,
        bad,
        ..
    } = &view.color_scan()?.range;
    let non_finite = *non_finite;
    if bad.is_empty() {
        return None;
    }
    let channels: serde_json::Map<String, serde_json::Value> = Channel::ALL
        .iter()
        .filter(|c| low[c.index()] < 0.0 || high[c.index()] > 1.0)
        .map(|c| {
            (
                c.letter().to_string(),
                serde_json::json!({ "min": f(low[c.index()]), "max": f(high[c.index()]) }),
            )
        })
        .collect();
    let location = view.flagged_location(bad);
    Some(
        finding(
            "COLOR_RANGE",
            format!(
                "COLOR_0 leaves [0, 1] on {} of {} vertices{}",
                location.count,
                location.total,
                if non_finite > 0 {
                    format!(" ({non_finite} NaN or infinite values)")
                } else {
                    String::new()
                }
            ),
        )
        .at_pointer(&color.pointer)
        .with_values(serde_json::json!({ "channels": channels, "nonFinite": non_finite }))
        .with_location(location)
        .with_hint("clamp the painted values to [0, 1] and check the export's colour conversion"),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn values_above_one_and_nan_give_it_the_clean_twin_does_not() {
        let mut prim = clean_grid(3);
        assert!(run(super::check, &prim).is_none());
        prim.colors[0].values[2][3] = 1.5;
        prim.colors[0].values[5][0] = f32::NAN;
        let f = run(super::check, &prim).expect("finding");
        let loc = f.location.unwrap();
        assert_eq!(loc.count, 2);
        assert_eq!(loc.first[0].index, Some(2));
        assert_eq!(f.values.as_ref().unwrap()["channels"]["A"]["max"], 1.5);
        assert_eq!(f.values.unwrap()["nonFinite"], 1);
    }
}
