//! The `COLOR_0` statistics of the lint report's `info.primitives[]` drawn
//! as small SVG histograms: one chart per channel, ten bins over [0, 1],
//! the profile's standard value marked, min / mean / max beneath.

use serde::Deserialize;
use std::collections::BTreeMap;

use super::escape::escape;
use crate::{number, Names, Report};

/// One channel of a primitive's `COLOR_0`, as the lint's statistics give it.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub(crate) struct ChannelStats {
    pub control: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub mean: Option<f64>,
    pub histogram: Vec<u64>,
    pub standard: Option<f64>,
    pub at_standard: Option<f64>,
}

/// A primitive's `COLOR_0` as the statistics give it.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default)]
pub(crate) struct ColorStats {
    pub format: String,
    pub channels: BTreeMap<String, ChannelStats>,
}

/// One entry of `info.primitives[]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default)]
pub(crate) struct PrimitiveStats {
    pub pointer: String,
    pub vertices: Option<u64>,
    pub triangles: Option<u64>,
    pub color: Option<ColorStats>,
}

/// The primitive statistics of every report that has them, in order.
pub(crate) fn primitive_stats<'a>(
    reports: impl Iterator<Item = &'a Report>,
) -> Vec<PrimitiveStats> {
    reports
        .filter_map(|r| r.info.get("primitives")?.as_array().cloned())
        .flatten()
        .filter_map(|v| serde_json::from_value::<PrimitiveStats>(v).ok())
        .collect()
}

/// The chart colour of a channel letter.
fn channel_colour(letter: &str) -> &'static str {
    match letter {
        "R" => "#c0392b",
        "G" => "#2e8b3e",
        "B" => "#2c5fbf",
        _ => "#5a5a5a",
    }
}

const WIDTH: f64 = 200.0;
const HEIGHT: f64 = 84.0;
const LEFT: f64 = 8.0;
const RIGHT: f64 = 192.0;
const TOP: f64 = 6.0;
const BASE: f64 = 66.0;

/// An x position of value `v` in [0, 1].
fn x_of(v: f64) -> f64 {
    LEFT + (RIGHT - LEFT) * v.clamp(0.0, 1.0)
}

/// One channel's histogram as an inline SVG.
fn histogram_svg(letter: &str, stats: &ChannelStats) -> String {
    let bins = stats.histogram.len().max(1);
    let tallest = stats.histogram.iter().copied().max().unwrap_or(0).max(1) as f64;
    let total: u64 = stats.histogram.iter().sum();
    let colour = channel_colour(letter);
    let bar = (RIGHT - LEFT) / bins as f64;
    let mut svg = format!(
        "<svg class=\"chart\" viewBox=\"0 0 {WIDTH} {HEIGHT}\" width=\"{WIDTH}\" height=\"{HEIGHT}\" role=\"img\" aria-label=\"histogram of {letter}\">"
    );
    for (i, &count) in stats.histogram.iter().enumerate() {
        let h = (BASE - TOP) * count as f64 / tallest;
        let (lo, hi) = (i as f64 / bins as f64, (i + 1) as f64 / bins as f64);
        let share = if total > 0 {
            format!(" ({}%)", number(100.0 * count as f64 / total as f64))
        } else {
            String::new()
        };
        svg.push_str(&format!(
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{colour}\"><title>{}–{}: {count} vertices{share}</title></rect>",
            LEFT + bar * i as f64 + 1.0,
            BASE - h,
            bar - 2.0,
            h,
            number(lo),
            number(hi),
        ));
    }
    svg.push_str(&format!(
        "<line x1=\"{LEFT}\" y1=\"{BASE}\" x2=\"{RIGHT}\" y2=\"{BASE}\" stroke=\"#888\"/>"
    ));
    if let Some(standard) = stats.standard {
        let x = x_of(standard);
        svg.push_str(&format!(
            "<line x1=\"{x:.1}\" y1=\"{TOP}\" x2=\"{x:.1}\" y2=\"{BASE}\" stroke=\"#111\" stroke-dasharray=\"3 2\"><title>standard value {}</title></line>",
            number(standard)
        ));
    }
    for (v, anchor) in [(0.0, "start"), (0.5, "middle"), (1.0, "end")] {
        svg.push_str(&format!(
            "<text x=\"{:.1}\" y=\"{}\" font-size=\"10\" text-anchor=\"{anchor}\" fill=\"#555\">{}</text>",
            x_of(v),
            BASE + 12.0,
            number(v)
        ));
    }
    svg.push_str("</svg>");
    svg
}

/// The four charts of one primitive's `COLOR_0`, each with its caption.
pub(crate) fn colour_charts(color: &ColorStats, names: &Names) -> String {
    let mut html = format!(
        "<div class=\"charts\"><p class=\"format\">COLOR_0 stored as {}; bars: vertices per tenth of [0, 1]; dashed: the standard value</p>",
        escape(&color.format)
    );
    for letter in ["R", "G", "B", "A"] {
        let Some(stats) = color.channels.get(letter) else {
            continue;
        };
        let label = if stats.control.is_empty() {
            names.channel(letter)
        } else {
            format!("{letter} ({})", stats.control.replace('_', " "))
        };
        let described = |v: Option<f64>| v.map(number).unwrap_or_else(|| "–".into());
        let at = stats
            .at_standard
            .map(|s| format!(", {}% at it", number((100.0 * s).round())))
            .unwrap_or_default();
        html.push_str(&format!(
            "<figure class=\"channel\"><figcaption>{}</figcaption>{}<p class=\"stats\">min {} · mean {} · max {}<br>standard {}{at}</p></figure>",
            escape(&label),
            histogram_svg(letter, stats),
            described(stats.min),
            described(stats.mean),
            described(stats.max),
            described(stats.standard),
        ));
    }
    html.push_str("</div>");
    html
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bars_are_as_tall_as_their_share_and_the_standard_is_marked() {
        let stats = ChannelStats {
            control: "outline_thickness".into(),
            histogram: vec![0, 0, 0, 0, 2, 4, 0, 0, 0, 0],
            standard: Some(0.5),
            ..ChannelStats::default()
        };
        let svg = histogram_svg("A", &stats);
        assert_eq!(svg.matches("<rect").count(), 10);
        // The tallest bar reaches the top; the half as tall one half way.
        assert!(
            svg.contains("y=\"6.0\" width=\"16.4\" height=\"60.0\""),
            "{svg}"
        );
        assert!(
            svg.contains("y=\"36.0\" width=\"16.4\" height=\"30.0\""),
            "{svg}"
        );
        assert!(
            svg.contains("<title>0.5–0.6: 4 vertices (66.667%)</title>"),
            "{svg}"
        );
        assert!(svg.contains("x1=\"100.0\" y1=\"6\""), "{svg}");
    }
}
