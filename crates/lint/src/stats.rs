//! Per-primitive statistics for `Report.info`: for every `COLOR_0` channel
//! its min, max, mean, a ten-bin histogram over [0, 1] and the share of
//! vertices at the profile's standard value; plus counts of vertices,
//! triangles and coincident corners.

use cel_profile::{Channel, Profile};
use cel_report::{Field, Shape};
use serde_json::{json, Map, Value};

use crate::scan::VertexTally;
use crate::PrimitiveView;

/// The primitive modes, as `info.primitives[].mode` names them.
pub const MODES: &[&str] = &[
    "Points",
    "Lines",
    "LineLoop",
    "LineStrip",
    "Triangles",
    "TriangleStrip",
    "TriangleFan",
];

/// The keys of one `COLOR_0` channel's statistics.
const CHANNEL: &[Field] = &[
    Field::new(
        "control",
        Shape::Text,
        "the control the profile keeps in the channel (`outline_thickness`, …)",
    ),
    Field::new(
        "min",
        Shape::OrNull(&Shape::Number),
        "the smallest finite value (null: none is finite)",
    ),
    Field::new(
        "max",
        Shape::OrNull(&Shape::Number),
        "the largest finite value (null: none is finite)",
    ),
    Field::new("mean", Shape::Number, "the mean of the finite values"),
    Field::new(
        "histogram",
        Shape::Tuple(BINS, &Shape::Count),
        "vertices per tenth of [0, 1] (values outside in the end bins)",
    ),
    Field::new(
        "standard",
        Shape::Number,
        "the profile's standard value of the control",
    ),
    Field::new(
        "atStandard",
        Shape::Share,
        "the share of vertices at the standard value",
    ),
];

/// The keys of one `info.primitives[]` entry.
const PRIMITIVE: &[Field] = &[
    Field::new("pointer", Shape::Text, "the primitive's JSON pointer"),
    Field::new("mode", Shape::OneOf(MODES), "the primitive's mode"),
    Field::new(
        "vertices",
        Shape::Count,
        "vertices the primitive's indices use",
    ),
    Field::new("triangles", Shape::Count, "triangles"),
    Field::new(
        "coincidentCorners",
        Shape::Object(&[
            Field::new(
                "groups",
                Shape::Count,
                "places where split corners coincide",
            ),
            Field::new("vertices", Shape::Count, "vertices in those groups"),
        ]),
        "split corners: vertices at one place",
    ),
    Field::new(
        "outlineNormals",
        Shape::Bool,
        "the primitive has `_OUTLINE_NORMAL`",
    ),
    Field::new(
        "color",
        Shape::Object(&[
            Field::new(
                "pointer",
                Shape::Text,
                "the `COLOR_0` attribute's JSON pointer",
            ),
            Field::new("format", Shape::Text, "its stored format"),
            Field::new(
                "channels",
                Shape::Channels(&Shape::Object(CHANNEL)),
                "each channel's statistics",
            ),
        ]),
        "`COLOR_0` statistics (left out without `COLOR_0`)",
    )
    .optional(),
];

/// The keys of a lint report's `info`.
pub const INFO: &[Field] = &[
    Field::new(
        "notChecked",
        Shape::List(&Shape::Text),
        "what a scene rule could not look at, and why",
    )
    .optional(),
    Field::new("profile", Shape::Text, "the profile's name"),
    Field::new(
        "primitives",
        Shape::List(&Shape::Object(PRIMITIVE)),
        "one entry per primitive, in document order",
    ),
    Field::new(
        "loaderNotes",
        Shape::List(&Shape::Text),
        "what the loader tolerated",
    )
    .optional(),
];

/// Histogram bins over [0, 1].
pub const BINS: usize = 10;

/// A value counts as standard within half an 8-bit step (inclusive, with
/// float slack: 128/255 is the byte encoding of 0.5).
const AT_STANDARD: f32 = 0.5 / 255.0 + 1e-6;

/// Statistics of one channel.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelStats {
    /// Smallest finite value.
    pub min: f32,
    /// Largest finite value.
    pub max: f32,
    /// Mean of the finite values.
    pub mean: f64,
    /// Counts per tenth of [0, 1] (values outside go to the end bins).
    pub histogram: [u64; BINS],
    /// Share of vertices at the standard value.
    pub at_standard: f64,
}

/// [`ChannelStats`] in the making, filled value by value (in the shared
/// pass over `COLOR_0`, or by [`channel_stats`]).
#[derive(Debug, Clone)]
pub(crate) struct ChannelTally {
    channel: usize,
    standard: f32,
    min: f32,
    max: f32,
    sum: f64,
    finite: usize,
    histogram: [u64; BINS],
    at_standard: usize,
    values: usize,
}

impl ChannelTally {
    /// An empty tally of `channel` against `standard`.
    pub fn new(channel: Channel, standard: f32) -> Self {
        ChannelTally {
            channel: channel.index(),
            standard,
            min: f32::INFINITY,
            max: f32::NEG_INFINITY,
            sum: 0.0,
            finite: 0,
            histogram: [0; BINS],
            at_standard: 0,
            values: 0,
        }
    }

    /// The statistics.
    pub fn stats(&self) -> ChannelStats {
        let finite = self.finite > 0;
        ChannelStats {
            min: if finite { self.min } else { f32::NAN },
            max: if finite { self.max } else { f32::NAN },
            mean: if finite {
                self.sum / self.finite as f64
            } else {
                0.0
            },
            histogram: self.histogram,
            at_standard: if self.values > 0 {
                self.at_standard as f64 / self.values as f64
            } else {
                0.0
            },
        }
    }
}

impl VertexTally for ChannelTally {
    #[inline]
    fn vertex(&mut self, _i: usize, rgba: &[f32; 4]) {
        self.values += 1;
        let v = rgba[self.channel];
        if !v.is_finite() {
            return;
        }
        self.finite += 1;
        self.sum += v as f64;
        self.min = self.min.min(v);
        self.max = self.max.max(v);
        // The floor of a positive number by truncation; below 0 to the first bin.
        let x = v * BINS as f32;
        let bin = if x > 0.0 {
            (x as usize).min(BINS - 1)
        } else {
            0
        };
        self.histogram[bin] += 1;
        if (v - self.standard).abs() <= AT_STANDARD {
            self.at_standard += 1;
        }
    }

    fn merge(&mut self, later: Self) {
        self.values += later.values;
        self.finite += later.finite;
        self.sum += later.sum;
        self.min = self.min.min(later.min);
        self.max = self.max.max(later.max);
        for (bin, more) in self.histogram.iter_mut().zip(later.histogram) {
            *bin += more;
        }
        self.at_standard += later.at_standard;
    }
}

/// Statistics of `channel` of `values` against `standard`.
pub fn channel_stats(values: &[[f32; 4]], channel: Channel, standard: f32) -> ChannelStats {
    let mut tally = ChannelTally::new(channel, standard);
    for (i, v) in values.iter().enumerate() {
        tally.vertex(i, v);
    }
    tally.stats()
}

/// The `info.primitives[]` entry of one primitive.
pub fn primitive_stats(view: &PrimitiveView, profile: &Profile) -> Value {
    let mut entry = Map::new();
    entry.insert("pointer".into(), json!(view.prim.pointer));
    entry.insert("mode".into(), json!(format!("{:?}", view.prim.mode)));
    entry.insert("vertices".into(), json!(view.len()));
    entry.insert("triangles".into(), json!(view.triangles.len()));
    entry.insert(
        "coincidentCorners".into(),
        json!({
            "groups": view.corners.group_count(),
            "vertices": view.corners.grouped_vertices(),
        }),
    );
    entry.insert(
        "outlineNormals".into(),
        json!(view.prim.outline_normals.is_some()),
    );
    if let (Some(color), Some(scan)) = (view.color, view.color_scan()) {
        let mut channels = Map::new();
        let controls = profile.vertex_color.controls();
        for ((name, control), tally) in controls.iter().zip(&scan.channels) {
            let s = tally.stats();
            channels.insert(
                control.channel.letter().to_string(),
                json!({
                    "control": name,
                    "min": finite_or_null(s.min),
                    "max": finite_or_null(s.max),
                    "mean": s.mean,
                    "histogram": s.histogram,
                    "standard": control.standard,
                    "atStandard": s.at_standard,
                }),
            );
        }
        entry.insert(
            "color".into(),
            json!({
                "pointer": color.pointer,
                "format": color.format.describe(),
                "channels": channels,
            }),
        );
    }
    Value::Object(entry)
}

fn finite_or_null(v: f32) -> Value {
    if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_max_mean_histogram_and_standard_share() {
        let values = vec![
            [0.0, 0.0, 0.0, 0.5],
            [0.0, 0.0, 0.0, 0.5],
            [0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 0.0, 0.05],
        ];
        let s = channel_stats(&values, Channel::A, 0.5);
        assert_eq!(s.min, 0.05);
        assert_eq!(s.max, 1.0);
        assert!((s.mean - 0.5125).abs() < 1e-6);
        assert_eq!(s.histogram[0], 1);
        assert_eq!(s.histogram[5], 2);
        assert_eq!(s.histogram[9], 1);
        assert_eq!(s.at_standard, 0.5);
    }

    #[test]
    fn byte_encoded_half_counts_as_the_standard_half() {
        // Regression: 128/255 in a UNSIGNED_BYTE accessor missed 0.5 by float rounding.
        let values = vec![[0.0, 128.0 / 255.0, 0.0, 127.0 / 255.0]];
        assert_eq!(channel_stats(&values, Channel::G, 0.5).at_standard, 1.0);
        assert_eq!(channel_stats(&values, Channel::A, 0.5).at_standard, 1.0);
    }

    #[test]
    fn non_finite_values_are_left_out() {
        let values = vec![[f32::NAN; 4], [0.25; 4]];
        let s = channel_stats(&values, Channel::R, 1.0);
        assert_eq!(s.min, 0.25);
        assert_eq!(s.histogram.iter().sum::<u64>(), 1);
    }
}
