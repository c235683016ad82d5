//! Charts from CSV files: one SVG line chart of column Y against column X,
//! one line per value of a series column, optionally with a dashed linear
//! reference (Y proportional to X) through one series' first point. Every
//! area's charts go through this, so the charts are always drawn from the
//! CSV, never from memory.

/// Builds `$builder`'s coordinates on linear or logarithmic axes and runs
/// the macro `$plot` on the chart context (plotters gives each of the four
/// combinations its own type, so the drawing code is expanded for each).
macro_rules! on_axes {
    ($builder:expr, $x:expr, $y:expr, $log_x:expr, $log_y:expr, $plot:ident) => {
        match ($log_x, $log_y) {
            (false, false) => $plot!($builder.build_cartesian_2d($x, $y)?),
            (true, false) => $plot!($builder.build_cartesian_2d(($x).log_scale(), $y)?),
            (false, true) => $plot!($builder.build_cartesian_2d($x, ($y).log_scale())?),
            (true, true) => {
                $plot!($builder.build_cartesian_2d(($x).log_scale(), ($y).log_scale())?)
            }
        }
    };
}
pub(crate) use on_axes;

pub mod font;
pub mod output;
pub mod scatter;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use plotters::prelude::*;

/// `cel-bench chart` arguments.
#[derive(clap::Args)]
pub struct ChartArgs {
    /// The CSV file (header row, comma-separated).
    csv: PathBuf,
    /// X column.
    #[arg(long)]
    x: String,
    /// Y column.
    #[arg(long)]
    y: String,
    /// Column whose values name the lines.
    #[arg(long)]
    series: String,
    /// Output SVG.
    #[arg(short, long)]
    output: PathBuf,
    /// Logarithmic X axis.
    #[arg(long)]
    log_x: bool,
    /// Logarithmic Y axis.
    #[arg(long)]
    log_y: bool,
}

/// A chart to draw.
pub struct Chart<'a> {
    /// Title.
    pub title: &'a str,
    /// X column (and axis label).
    pub x: &'a str,
    /// Y column (and axis label).
    pub y: &'a str,
    /// Series column.
    pub series: &'a str,
    /// Log X.
    pub log_x: bool,
    /// Log Y.
    pub log_y: bool,
}

/// Reads a CSV into a header and rows of strings.
pub fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<String>>)> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<String> = lines
        .next()
        .context("empty CSV")?
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
        .collect();
    Ok((header, rows))
}

/// Draws `chart` from the CSV at `csv` into the SVG at `output`.
pub fn draw(csv: &Path, chart: &Chart, output: &Path) -> Result<()> {
    draw_with_linear(csv, chart, None, output)
}

/// Like [`draw`], with a dashed line proportional to X through the first
/// (smallest X) point of series `linear_through`, when given: on log axes,
/// how a method whose cost grows linearly with X would continue.
pub fn draw_with_linear(
    csv: &Path,
    chart: &Chart,
    linear_through: Option<&str>,
    output: &Path,
) -> Result<()> {
    font::ensure()?;
    let (header, rows) = read_csv(csv)?;
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .with_context(|| format!("no column `{name}` in {}", csv.display()))
    };
    let (xi, yi, si) = (col(chart.x)?, col(chart.y)?, col(chart.series)?);
    let mut series: BTreeMap<String, Vec<(f64, f64)>> = BTreeMap::new();
    for row in &rows {
        let (Some(x), Some(y)) = (
            row.get(xi).and_then(|v| v.parse().ok()),
            row.get(yi).and_then(|v| v.parse().ok()),
        ) else {
            continue;
        };
        let (x, y): (f64, f64) = (x, y);
        if (chart.log_x && x <= 0.0)
            || (chart.log_y && y <= 0.0)
            || !x.is_finite()
            || !y.is_finite()
        {
            continue;
        }
        series
            .entry(row.get(si).cloned().unwrap_or_default())
            .or_default()
            .push((x, y));
    }
    if series.is_empty() {
        bail!(
            "no plottable rows for {} against {} in {}",
            chart.y,
            chart.x,
            csv.display()
        );
    }
    for points in series.values_mut() {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    let linear: Option<(String, Vec<(f64, f64)>)> = match linear_through {
        None => None,
        Some(name) => {
            let &(x0, y0) = series
                .get(name)
                .and_then(|points| points.first())
                .with_context(|| format!("no series `{name}` in {}", csv.display()))?;
            let xs = series.values().flatten().map(|p| p.0);
            let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            });
            Some((
                format!("linear in {} (through {name})", chart.x),
                vec![(lo, y0 * lo / x0), (hi, y0 * hi / x0)],
            ))
        }
    };
    let all = series
        .values()
        .flatten()
        .chain(linear.iter().flat_map(|(_, points)| points));
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let pad = |a: f64, b: f64, log: bool| {
        if log {
            (a / 1.5, b * 1.5)
        } else {
            let d = (b - a).abs().max(1e-9) * 0.05;
            (a - d, b + d)
        }
    };
    let (x0, x1) = pad(x0, x1, chart.log_x);
    let (y0, y1) = pad(y0, y1, chart.log_y);
    let root = SVGBackend::new(output, (800, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut builder = ChartBuilder::on(&root);
    builder
        .caption(chart.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60);
    macro_rules! plot {
        ($ctx:expr) => {{
            let mut ctx = $ctx;
            ctx.configure_mesh()
                .x_desc(chart.x)
                .y_desc(chart.y)
                .draw()?;
            for (i, (name, points)) in series.iter().enumerate() {
                let color = Palette99::pick(i).mix(0.9);
                ctx.draw_series(LineSeries::new(
                    points.iter().copied(),
                    color.stroke_width(2),
                ))?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
                });
                ctx.draw_series(points.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
            }
            if let Some((label, points)) = &linear {
                let style = BLACK.mix(0.6).stroke_width(1);
                ctx.draw_series(DashedLineSeries::new(points.iter().copied(), 6, 4, style))?
                    .label(label.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], style));
            }
            ctx.configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()?;
        }};
    }
    on_axes!(builder, x0..x1, y0..y1, chart.log_x, chart.log_y, plot);
    root.present()?;
    Ok(())
}

/// `cel-bench chart`.
pub fn run(args: ChartArgs) -> Result<()> {
    let title = format!("{} vs {}", args.y, args.x);
    let chart = Chart {
        title: &title,
        x: &args.x,
        y: &args.y,
        series: &args.series,
        log_x: args.log_x,
        log_y: args.log_y,
    };
    draw(&args.csv, &chart, &args.output)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_an_svg_from_a_csv() {
        let dir = std::env::temp_dir().join(format!("cel-bench-chart-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("t.csv");
        std::fs::write(&csv, "method,size,ms\na,1,2\na,2,3\nb,1,4\n").unwrap();
        let svg = dir.join("t.svg");
        let chart = Chart {
            title: "t",
            x: "size",
            y: "ms",
            series: "method",
            log_x: false,
            log_y: false,
        };
        draw(&csv, &chart, &svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(
            text.contains("<svg") && text.contains("\na\n") && text.contains("\nb\n"),
            "{text}"
        );
        assert!(draw(&csv, &Chart { y: "nope", ..chart }, &svg).is_err());
    }

    #[test]
    fn the_linear_reference_runs_through_the_first_point_of_its_series() {
        let dir = std::env::temp_dir().join(format!("cel-bench-linear-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("t.csv");
        std::fs::write(&csv, "method,size,ms\na,10,2\na,1000,500\nb,10,4\n").unwrap();
        let svg = dir.join("t.svg");
        let chart = Chart {
            title: "t",
            x: "size",
            y: "ms",
            series: "method",
            log_x: true,
            log_y: true,
        };
        let polylines = |text: &str| text.matches("<polyline").count();
        draw(&csv, &chart, &svg).unwrap();
        let plain = std::fs::read_to_string(&svg).unwrap();
        draw_with_linear(&csv, &chart, Some("a"), &svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.contains("linear in size (through a)"), "{text}");
        assert!(!plain.contains("linear in"));
        // Dashes: many short segments.
        assert!(polylines(&text) > polylines(&plain) + 5, "{text}");
        assert!(draw_with_linear(&csv, &chart, Some("c"), &svg).is_err());
    }
}
