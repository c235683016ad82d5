//! Error-against-cost charts from CSV: one point per row, coloured by a
//! series column, labelled by a label column, with error bars from spread
//! columns, optionally joined within a series; the x axis may be
//! categories (named by a column at integer positions). Written as SVG and
//! PNG through [`super::output`].

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::output::{svg_and_png, Drawing};
use super::read_csv;

/// What to draw from which columns.
#[derive(Clone, Copy)]
pub struct Scatter<'a> {
    /// Title.
    pub title: &'a str,
    /// X column, and its axis description.
    pub x: (&'a str, &'a str),
    /// Y column, and its axis description.
    pub y: (&'a str, &'a str),
    /// Columns of the low and high end of the y error bar.
    pub y_spread: Option<(&'a str, &'a str)>,
    /// Columns of the low and high end of the x error bar.
    pub x_spread: Option<(&'a str, &'a str)>,
    /// Column whose values colour the points.
    pub series: &'a str,
    /// Column whose values label each point.
    pub label: Option<&'a str>,
    /// Only rows whose column has this value.
    pub filter: &'a [(&'a str, &'a str)],
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Join the points of a series in x order.
    pub join: bool,
    /// The x values are category positions 0, 1, …, named by this column.
    pub categories: Option<&'a str>,
}

struct Point {
    x: f64,
    y: f64,
    x_spread: [f64; 2],
    y_spread: [f64; 2],
    label: String,
}

struct Plot<'a> {
    spec: Scatter<'a>,
    series: BTreeMap<String, Vec<Point>>,
    x_range: [f64; 2],
    y_range: [f64; 2],
    category_names: Vec<String>,
}

fn padded(lo: f64, hi: f64, log: bool) -> [f64; 2] {
    if log {
        [lo / 1.6, hi * 1.6]
    } else {
        let d = (hi - lo).abs().max(1e-9) * 0.08;
        [lo - d, hi + d]
    }
}

impl<'a> Plot<'a> {
    fn from_csv(csv: &Path, spec: Scatter<'a>) -> Result<Self> {
        let (header, rows) = read_csv(csv)?;
        let col = |name: &str| {
            header
                .iter()
                .position(|h| h == name)
                .with_context(|| format!("no column `{name}` in {}", csv.display()))
        };
        let number = |row: &[String], i: usize| row.get(i).and_then(|v| v.parse::<f64>().ok());
        let (xi, yi, si) = (col(spec.x.0)?, col(spec.y.0)?, col(spec.series)?);
        let li = spec.label.map(col).transpose()?;
        let spread = |s: Option<(&str, &str)>| -> Result<Option<(usize, usize)>> {
            s.map(|(a, b)| Ok((col(a)?, col(b)?))).transpose()
        };
        let (xs, ys) = (spread(spec.x_spread)?, spread(spec.y_spread)?);
        let filters: Vec<(usize, &str)> = spec
            .filter
            .iter()
            .map(|(c, v)| Ok((col(c)?, *v)))
            .collect::<Result<_>>()?;
        let ci = spec.categories.map(col).transpose()?;
        let mut series: BTreeMap<String, Vec<Point>> = BTreeMap::new();
        let mut category_names = Vec::new();
        for row in &rows {
            if !filters
                .iter()
                .all(|(c, v)| row.get(*c).map(String::as_str) == Some(*v))
            {
                continue;
            }
            let (Some(x), Some(y)) = (number(row, xi), number(row, yi)) else {
                continue;
            };
            let pair = |s: Option<(usize, usize)>, v: f64| {
                s.and_then(|(a, b)| Some([number(row, a)?, number(row, b)?]))
                    .unwrap_or([v, v])
            };
            let point = Point {
                x,
                y,
                x_spread: pair(xs, x),
                y_spread: pair(ys, y),
                label: li.and_then(|i| row.get(i).cloned()).unwrap_or_default(),
            };
            let usable = |v: f64, log: bool| v.is_finite() && (!log || v > 0.0);
            if !(usable(x, spec.log_x) && usable(y, spec.log_y)) {
                continue;
            }
            if let Some(c) = ci {
                let k = x.round().max(0.0) as usize;
                if category_names.len() <= k {
                    category_names.resize(k + 1, String::new());
                }
                category_names[k] = row.get(c).cloned().unwrap_or_default();
            }
            series
                .entry(row.get(si).cloned().unwrap_or_default())
                .or_default()
                .push(point);
        }
        if series.is_empty() {
            bail!(
                "no plottable rows for {} against {} in {}",
                spec.y.0,
                spec.x.0,
                csv.display()
            );
        }
        for points in series.values_mut() {
            points.sort_by(|a, b| a.x.total_cmp(&b.x));
        }
        let all = || series.values().flatten();
        let low = |v: f64, log: bool| if log { v.max(f64::MIN_POSITIVE) } else { v };
        let x_lo = all()
            .map(|p| low(p.x_spread[0], spec.log_x))
            .fold(f64::INFINITY, f64::min);
        let x_hi = all()
            .map(|p| p.x_spread[1])
            .fold(f64::NEG_INFINITY, f64::max);
        let y_lo = all()
            .map(|p| low(p.y_spread[0], spec.log_y))
            .fold(f64::INFINITY, f64::min);
        let y_hi = all()
            .map(|p| p.y_spread[1])
            .fold(f64::NEG_INFINITY, f64::max);
        let x_range = if ci.is_some() {
            [-0.6, category_names.len() as f64 - 0.4]
        } else {
            padded(x_lo, x_hi, spec.log_x)
        };
        let mut y_range = padded(y_lo, y_hi, spec.log_y);
        if !spec.log_y && y_lo >= 0.0 {
            y_range[0] = y_range[0].max(0.0);
        }
        Ok(Plot {
            spec,
            series,
            x_range,
            y_range,
            category_names,
        })
    }
}

impl Drawing for Plot<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        let spec = &self.spec;
        let mut builder = ChartBuilder::on(root);
        builder
            .caption(spec.title, ("sans-serif", 20))
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(70);
        let ([x0, x1], [y0, y1]) = (self.x_range, self.y_range);
        let names = &self.category_names;
        let category = |x: &f64| {
            let k = x.round();
            if (x - k).abs() < 1e-6 && k >= 0.0 {
                names.get(k as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        };
        macro_rules! plot {
            ($ctx:expr) => {{
                let mut ctx = $ctx;
                let mut mesh = ctx.configure_mesh();
                mesh.x_desc(spec.x.1).y_desc(spec.y.1);
                if spec.categories.is_some() {
                    mesh.x_labels(names.len() * 2 + 1)
                        .x_label_formatter(&category)
                        .disable_x_mesh();
                }
                mesh.draw()?;
                for (i, (name, points)) in self.series.iter().enumerate() {
                    let colour = Palette99::pick(i).mix(0.95);
                    if spec.join {
                        ctx.draw_series(LineSeries::new(
                            points.iter().map(|p| (p.x, p.y)),
                            colour.stroke_width(1),
                        ))?;
                    }
                    for p in points {
                        let bars = [
                            [(p.x, p.y_spread[0]), (p.x, p.y_spread[1])],
                            [(p.x_spread[0], p.y), (p.x_spread[1], p.y)],
                        ];
                        for bar in bars {
                            ctx.draw_series(std::iter::once(PathElement::new(
                                bar.to_vec(),
                                colour.stroke_width(1),
                            )))?;
                        }
                    }
                    ctx.draw_series(
                        points
                            .iter()
                            .map(|p| Circle::new((p.x, p.y), 4, colour.filled())),
                    )?
                    .label(name.as_str())
                    .legend(move |(x, y)| Circle::new((x + 8, y), 4, colour.filled()));
                    ctx.draw_series(points.iter().filter(|p| !p.label.is_empty()).map(|p| {
                        // The label a little right of and above its point, in pixels.
                        EmptyElement::at((p.x, p.y))
                            + Text::new(
                                p.label.clone(),
                                (6, -14),
                                ("sans-serif", 11).into_font().color(&BLACK.mix(0.75)),
                            )
                    }))?;
                }
                ctx.configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()?;
            }};
        }
        super::on_axes!(builder, x0..x1, y0..y1, spec.log_x, spec.log_y, plot);
        Ok(())
    }
}

/// Draws `spec` from the CSV at `csv` into `stem.svg` and `stem.png`.
pub fn draw(csv: &Path, spec: Scatter, stem: &Path) -> Result<[PathBuf; 2]> {
    let plot = Plot::from_csv(csv, spec)?;
    svg_and_png(&plot, (900, 560), stem)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_with_spread_labels_and_categories_from_a_csv() {
        let dir = std::env::temp_dir().join(format!("cel-bench-scatter-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("t.csv");
        std::fs::write(
            &csv,
            "chart,method,ms,lo,hi,err,k,name\nc,a,1,0.5,1.5,0.2,0,first\nc,b,2,2,3,0.1,1,second\nd,a,9,9,9,9,2,third\n",
        )
        .unwrap();
        let spec = Scatter {
            title: "t",
            x: ("ms", "ms per frame"),
            y: ("err", "error"),
            y_spread: None,
            x_spread: Some(("lo", "hi")),
            series: "method",
            label: Some("name"),
            filter: &[("chart", "c")],
            log_x: false,
            log_y: false,
            join: false,
            categories: None,
        };
        let plot = Plot::from_csv(&csv, spec).unwrap();
        assert_eq!(plot.series.len(), 2);
        assert_eq!(plot.series["a"].len(), 1, "the filter drops chart d");
        assert_eq!(plot.series["a"][0].x_spread, [0.5, 1.5]);
        assert!(plot.x_range[0] < 0.5 && plot.x_range[1] > 3.0);
        let categorical = Plot::from_csv(
            &csv,
            Scatter {
                x: ("k", ""),
                categories: Some("name"),
                filter: &[],
                ..spec
            },
        )
        .unwrap();
        assert_eq!(categorical.category_names, ["first", "second", "third"]);
        assert!(Plot::from_csv(
            &csv,
            Scatter {
                y: ("nope", ""),
                ..spec
            }
        )
        .is_err());
        let [svg, png] = draw(&csv, spec, &dir.join("t")).unwrap();
        let text = std::fs::read_to_string(svg).unwrap();
        assert!(text.contains("first") && text.contains("second"), "{text}");
        assert!(std::fs::read(png).unwrap().starts_with(b"\x89PNG"));
    }
}
