//! `COLOR_SRGB_SUSPECT`: control channels that an exporter converted from
//! sRGB to linear, as if they were colour. Conventional painted values are
//! simple fractions (multiples of 1/8: 0.25, 0.5, 0.75 …); after the sRGB
//! decode (IEC 61966-2-1) they land on 0.051, 0.214, 0.522 …. A channel is
//! suspect when, of its values away from 0 and 1 (which the decode keeps),
//! at least a fifth of all vertices sit on a decoded image, and more than
//! twice as many as sit on the plain fractions.

use cel_profile::{Channel, Profile};
use cel_report::{Field, Finding, Shape};

use super::{finding, SHARED_BY};
use crate::scan::VertexTally;
use crate::PrimitiveView;
use cel_sampling::srgb_to_linear;

/// How close a value must be to a conventional value to count (about one 8-bit step).
const NEAR: f32 = 0.004;
/// The share of vertices on decoded values that makes a channel suspect.
const MIN_SHARE: f64 = 0.2;

/// Counts of one channel's values near the plain fractions and near their sRGB-decoded images.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Cluster {
    /// Values within [`NEAR`] of a multiple of 1/8 (excluding 0 and 1).
    pub plain: usize,
    /// Values within [`NEAR`] of the sRGB decode of such a multiple.
    pub decoded: usize,
}

fn conventional() -> impl Iterator<Item = f32> {
    (1..8).map(|k| k as f32 / 8.0)
}

/// Which set a value sits near.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Near {
    Plain,
    Decoded,
    Neither,
}

/// What the pass over the painted colours gathers for this rule: how each
/// channel clusters.
#[derive(Debug, Clone)]
pub(crate) struct Tally {
    plain: [f32; 7],
    decoded: [f32; 7],
    /// Per channel, the counts so far.
    counts: [Cluster; 4],
    /// Per channel, the last value's bits and where it sat (painted values
    /// come in runs of equal values).
    last: [Option<(u32, Near)>; 4],
    /// Values looked at.
    values: usize,
}

impl Tally {
    /// An empty tally.
    pub fn new() -> Self {
        // The multiples of 1/8 of `conventional`, as an array.
        let plain: [f32; 7] = std::array::from_fn(|k| (k + 1) as f32 / 8.0);
        Tally {
            plain,
            decoded: plain.map(srgb_to_linear),
            counts: [Cluster::default(); 4],
            last: [None; 4],
            values: 0,
        }
    }

    fn near(&self, v: f32) -> Near {
        let near = |set: &[f32]| set.iter().any(|c| (v - c).abs() <= NEAR);
        if !v.is_finite() || v <= NEAR || v >= 1.0 - NEAR {
            Near::Neither
        } else if self.near_plain(v) {
            Near::Plain
        } else if near(&self.decoded) {
            Near::Decoded
        } else {
            Near::Neither
        }
    }

    /// True when `v` (in (0, 1)) is within [`NEAR`] of a multiple of 1/8:
    /// only the nearest multiple can be, as they are 1/8 apart.
    fn near_plain(&self, v: f32) -> bool {
        let k = ((v * 8.0 + 0.5) as usize).clamp(1, 7);
        (v - self.plain[k - 1]).abs() <= NEAR
    }

    /// The channels that look sRGB-decoded (alpha only when present).
    pub fn suspects(&self, has_alpha: bool) -> Vec<(Channel, Cluster)> {
        Channel::ALL
            .iter()
            .filter(|c| has_alpha || **c != Channel::A)
            .map(|&c| (c, self.counts[c.index()]))
            .filter(|(_, k)| {
                k.decoded as f64 >= MIN_SHARE * self.values as f64 && k.decoded > 2 * k.plain
            })
            .collect()
    }
}

impl VertexTally for Tally {
    #[inline]
    fn vertex(&mut self, _i: usize, v: &[f32; 4]) {
        self.values += 1;
        for (k, &x) in v.iter().enumerate() {
            let bits = x.to_bits();
            let near = match self.last[k] {
                Some((last, near)) if last == bits => near,
                _ => {
                    let near = self.near(x);
                    self.last[k] = Some((bits, near));
                    near
                }
            };
            match near {
                Near::Plain => self.counts[k].plain += 1,
                Near::Decoded => self.counts[k].decoded += 1,
                Near::Neither => {}
            }
        }
    }

    fn merge(&mut self, later: Tally) {
        self.values += later.values;
        for (k, more) in self.counts.iter_mut().zip(later.counts) {
            k.plain += more.plain;
            k.decoded += more.decoded;
        }
    }
}

impl Default for Tally {
    fn default() -> Self {
        Tally::new()
    }
}

fn tally(values: &[[f32; 4]]) -> Tally {
    let mut tally = Tally::new();
    for (i, v) in values.iter().enumerate() {
        tally.vertex(i, v);
    }
    tally
}

/// The channels of `values` that look sRGB-decoded (alpha only when present).
pub fn suspect_channels(values: &[[f32; 4]], has_alpha: bool) -> Vec<(Channel, Cluster)> {
    tally(values).suspects(has_alpha)
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "channels",
        Shape::Channels(&Shape::Object(&[
            Field::new(
                "nearDecoded",
                Shape::Count,
                "values near the sRGB decode of a conventional value (0.5 → 0.214)",
            ),
            Field::new(
                "nearConventional",
                Shape::Count,
                "values near a conventional value (a multiple of 1/8)",
            ),
        ])),
        "each suspect channel",
    ),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, _profile: &Profile) -> Option<Finding> {
    let values = view.painted()?;
    let color = view.color?;
    let suspects = view.painted_scan()?.srgb.suspects(color.has_alpha());
    if suspects.is_empty() {
        return None;
    }
    let letters: Vec<String> = suspects
        .iter()
        .map(|(c, _)| c.letter().to_string())
        .collect();
    let channels: serde_json::Map<String, serde_json::Value> = suspects
        .iter()
        .map(|(c, k)| {
            (
                c.letter().to_string(),
                serde_json::json!({ "nearDecoded": k.decoded, "nearConventional": k.plain }),
            )
        })
        .collect();
    let picked: Vec<usize> = suspects.iter().map(|(c, _)| c.index()).collect();
    let decoded: Vec<f32> = conventional().map(srgb_to_linear).collect();
    let on_decoded: Vec<u32> = (0..values.len())
        .filter(|&i| {
            picked
                .iter()
                .any(|&k| decoded.iter().any(|d| (values[i][k] - d).abs() <= NEAR))
        })
        .map(|i| i as u32)
        .collect();
    Some(
        finding(
            "COLOR_SRGB_SUSPECT",
            format!(
                "COLOR_0 channel(s) {} cluster on sRGB-decoded values (0.5 reads 0.214): the exporter treated control data as colour",
                letters.join(", ")
            ),
        )
        .at_pointer(&color.pointer)
        .with_values(serde_json::json!({ "channels": channels }))
        .with_location(view.vertex_location(on_decoded))
        .with_hint(format!(
            "export vertex colours as linear data, or repair with `celkit bake fix-srgb IN -o OUT --channels {}`",
            letters.join(",")
        )),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn decoded_g_and_a_give_it_naming_both_the_clean_twin_does_not() {
        let mut prim = clean_grid(6);
        // Painted in conventional steps.
        for (i, v) in prim.colors[0].values.iter_mut().enumerate() {
            v[3] = [0.25, 0.5, 0.75][i % 3];
        }
        assert!(run(check, &prim).is_none());
        for v in &mut prim.colors[0].values {
            v[1] = srgb_to_linear(v[1]);
            v[3] = srgb_to_linear(v[3]);
        }
        let f = run(check, &prim).expect("finding");
        assert!(f.message.contains("G, A"), "{}", f.message);
        assert!(f.hint.unwrap().contains("--channels G,A"));
    }

    #[test]
    fn the_nearest_multiple_decides_as_every_multiple_would() {
        let tally = Tally::new();
        for i in 1..100_000 {
            let v = i as f32 / 100_000.0;
            let any = tally.plain.iter().any(|c| (v - c).abs() <= NEAR);
            assert_eq!(tally.near_plain(v), any, "{v}");
        }
    }

    #[test]
    fn a_smooth_gradient_is_not_suspect() {
        let values: Vec<[f32; 4]> = (0..1000)
            .map(|i| {
                let v = i as f32 / 999.0;
                [v, v, v, v]
            })
            .collect();
        assert!(suspect_channels(&values, true).is_empty());
    }
}
