//! The Motomura line measurement (CONVENTIONS.md §6): render a set of
//! curves (circle, ellipse, S-curve, straight lines at 0°, 10°, 30°, 45°)
//! four ways — (i) Motomura strips sampling a texel row, bilinear; (ii) the
//! same strips, nearest; (iii) the curve painted into an ordinary texture
//! covering the screen, aliased; (iv) the same painted curve anti-aliased —
//! at texture sizes 64² to 2048², each against the analytic coverage
//! reference (16×16 sub-samples per pixel). Then minification, 0.25 to 1
//! pixel per texel, where plain bilinear flickers, with two remedies: box
//! mipmaps (trilinear) and the area line filter of
//! `cel_sampling::line_filter`. Metrics in [`metrics`]; every frame is
//! rendered at eight sub-pixel camera shifts. CSV and charts go to
//! `target/bench/lines/`.

pub(crate) mod curves;
pub(crate) mod metrics;
mod raster;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use cel_lines::curve::{Curve, CurveKind, WidthProfile};
use cel_lines::strip::{build_strip, RowTarget, Tolerance};
use cel_sampling::line_filter::{line_sample, Footprint};
use cel_sampling::{Texture, Wrap};

use crate::chart::{draw, Chart};
use crate::stats::{machine, time_ms};
use curves::{DistanceIndex, TestCurve};

/// `cel-bench lines` arguments.
#[derive(clap::Args)]
pub struct LinesArgs {
    /// Output folder.
    #[arg(long, default_value = "target/bench/lines")]
    out: PathBuf,
    /// Fewer shifts, sizes and curves, for a quick look.
    #[arg(long)]
    quick: bool,
}

/// Screen size in pixels.
const SCREEN: usize = 192;

/// How a frame is rendered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Method {
    StripBilinear,
    StripNearest,
    StripMip,
    StripArea,
    PaintedAliased,
    PaintedAa,
}

impl Method {
    fn name(self) -> &'static str {
        match self {
            Method::StripBilinear => "strip-bilinear",
            Method::StripNearest => "strip-nearest",
            Method::StripMip => "strip-mip",
            Method::StripArea => "strip-area-filter",
            Method::PaintedAliased => "painted-aliased",
            Method::PaintedAa => "painted-antialiased",
        }
    }
}

/// A strip in screen pixels with its row texture.
struct StripFrame {
    positions: Vec<[f64; 2]>,
    uvs: Vec<[f32; 2]>,
    indices: Vec<u32>,
    texture: Texture,
    mips: Option<cel_sampling::MipChain>,
}

fn row_texture(n: u32, row: u32, thickness: u32) -> Texture {
    Texture::from_fn(n, n, |_, y| {
        if (row..row + thickness).contains(&y) {
            [0.0; 4]
        } else {
            [1.0; 4]
        }
    })
}

fn strip_frame(
    curve: &TestCurve,
    n: u32,
    thickness: u32,
    width: f64,
    mips: bool,
) -> Result<StripFrame> {
    let mut points: Vec<[f64; 3]> = curve.points.iter().map(|p| [p[0], p[1], 0.0]).collect();
    if curve.closed {
        points.push(points[0]);
    }
    let c = Curve {
        kind: CurveKind::Polyline,
        points,
        up: [0.0, 0.0, 1.0],
        width: WidthProfile::constant(width),
    };
    let row = n / 2 - thickness / 2;
    let target = RowTarget {
        texture: [n, n],
        row,
        thickness,
        columns: [0.0, n as f64],
        margin: 1,
    };
    let mesh = build_strip(
        &c,
        &target,
        Tolerance {
            chord: 0.05,
            width: 0.01,
        },
        curve.name,
    )?;
    let texture = row_texture(n, row, thickness);
    Ok(StripFrame {
        positions: mesh
            .positions
            .iter()
            .map(|p| [p[0] as f64, p[1] as f64])
            .collect(),
        uvs: mesh.uvs,
        indices: mesh.indices,
        mips: mips.then(|| cel_sampling::MipChain::new(&texture)),
        texture,
    })
}

fn render_strip(frame: &StripFrame, method: Method, shift: [f64; 2]) -> Vec<f32> {
    let mut image = vec![0.0f32; SCREEN * SCREEN];
    let positions: Vec<[f64; 2]> = frame
        .positions
        .iter()
        .map(|p| [p[0] + shift[0], p[1] + shift[1]])
        .collect();
    raster::rasterize(&positions, &frame.uvs, &frame.indices, SCREEN, |f| {
        let t = &frame.texture;
        let value = match method {
            Method::StripNearest => t.nearest(f.uv, Wrap::Repeat, Wrap::Clamp)[0],
            Method::StripMip => frame.mips.as_ref().expect("mips built").sample(
                f.uv,
                f.derivatives,
                Wrap::Repeat,
                Wrap::Clamp,
            )[0],
            Method::StripArea => {
                let d = f.derivatives;
                line_sample(
                    t,
                    f.uv,
                    Footprint::from_derivatives(d[0], d[1], d[2], d[3]),
                    Wrap::Repeat,
                    Wrap::Clamp,
                )[0]
            }
            _ => t.bilinear(f.uv, Wrap::Repeat, Wrap::Clamp)[0],
        };
        image[f.pixel] = 1.0 - value;
    });
    image
}

/// The curve painted into an `n`² texture covering the screen.
fn painted_texture(curve: &TestCurve, n: u32, width: f64, antialiased: bool) -> Texture {
    let texel = SCREEN as f64 / n as f64;
    let index = DistanceIndex::new(curve, [0.0, 0.0], SCREEN as f64, width / 2.0 + 2.0 * texel);
    Texture::from_fn(n, n, |x, y| {
        let d = index.distance([(x as f64 + 0.5) * texel, (y as f64 + 0.5) * texel]);
        let ink = if antialiased {
            // Box-filtered coverage of the texel from the distance (the usual analytic AA).
            ((width / 2.0 - d) / texel + 0.5).clamp(0.0, 1.0)
        } else if d <= width / 2.0 {
            1.0
        } else {
            0.0
        };
        let v = (1.0 - ink) as f32;
        [v, v, v, 1.0]
    })
}

fn render_painted(texture: &Texture, shift: [f64; 2]) -> Vec<f32> {
    let mut image = vec![0.0f32; SCREEN * SCREEN];
    for y in 0..SCREEN {
        for x in 0..SCREEN {
            let q = [x as f64 + 0.5 - shift[0], y as f64 + 0.5 - shift[1]];
            let uv = [(q[0] / SCREEN as f64) as f32, (q[1] / SCREEN as f64) as f32];
            image[y * SCREEN + x] = 1.0 - texture.bilinear(uv, Wrap::Clamp, Wrap::Clamp)[0];
        }
    }
    image
}

/// One measured configuration, averaged over the curves.
#[derive(Default, Clone)]
struct Row {
    staircase: f64,
    width_error: f64,
    width_variation: f64,
    flicker: f64,
    render_ms: f64,
}

fn shifts(quick: bool) -> Vec<[f64; 2]> {
    let k = if quick { 4 } else { 8 };
    (0..k)
        .map(|i| [i as f64 / k as f64, (i as f64 * 0.618_034).fract()])
        .collect()
}

/// The reference of one curve at one line width, for every camera shift:
/// the shift, its stations, and the reference profile there.
struct Reference<'a> {
    curve: &'a TestCurve,
    width: f64,
    shifts: Vec<Shifted>,
}

type Shifted = ([f64; 2], Vec<([f64; 2], [f64; 2])>, metrics::Profile);

impl<'a> Reference<'a> {
    fn new(curve: &'a TestCurve, width: f64, shifts: &[[f64; 2]]) -> Self {
        let shifts = shifts
            .iter()
            .map(|&shift| {
                let stations = metrics::stations(curve, shift);
                let image = curves::reference(curve, shift, SCREEN, width);
                let profile = metrics::profile(&image, SCREEN, &stations, width / 2.0 + 3.0);
                (shift, stations, profile)
            })
            .collect();
        Reference {
            curve,
            width,
            shifts,
        }
    }
}

/// Measures `render(shift)` against the reference at every shift.
fn measure(reference: &Reference, runs: usize, render: &dyn Fn([f64; 2]) -> Vec<f32>) -> Row {
    let reach = reference.width / 2.0 + 3.0;
    let mut per_shift = Vec::new();
    let mut sums = [0.0; 3];
    let count = reference.shifts.len() as f64;
    for (shift, stations, expected) in &reference.shifts {
        let got = metrics::profile(&render(*shift), SCREEN, stations, reach);
        let c = metrics::compare(&got, expected);
        for k in 0..3 {
            sums[k] += c[k] / count;
        }
        per_shift.push(got);
    }
    Row {
        staircase: sums[0],
        width_error: sums[1],
        width_variation: sums[2],
        flicker: metrics::flicker(&per_shift),
        render_ms: time_ms(runs, || {
            std::hint::black_box(render([0.0, 0.0]));
        }),
    }
}

fn average(rows: &[Row]) -> Row {
    let n = rows.len().max(1) as f64;
    let mut out = Row::default();
    for r in rows {
        out.staircase += r.staircase / n;
        out.width_error += r.width_error / n;
        out.width_variation += r.width_variation / n;
        out.flicker += r.flicker / n;
        out.render_ms += r.render_ms / n;
    }
    out
}

fn csv_row(out: &mut String, experiment: &str, method: Method, n: u32, px_per_texel: f64, r: &Row) {
    let kib = (n as f64 * n as f64) / 1024.0;
    writeln!(
        out,
        "{experiment},{},{n},{kib:.1},{px_per_texel:.4},{:.5},{:.5},{:.5},{:.5},{:.4}",
        method.name(),
        r.staircase,
        r.width_error,
        r.width_variation,
        r.flicker,
        r.render_ms
    )
    .expect("writing to a String");
}

/// Line width on screen for the texture-size sweep, px.
const SWEEP_WIDTH: f64 = 2.5;

fn sweep_sizes(args: &LinesArgs, curves: &[TestCurve], csv: &mut String) -> Result<()> {
    let sizes: &[u32] = if args.quick {
        &[64, 256, 1024]
    } else {
        &[64, 128, 256, 512, 1024, 2048]
    };
    let shifts = shifts(args.quick);
    let references: Vec<Reference> = curves
        .iter()
        .map(|c| Reference::new(c, SWEEP_WIDTH, &shifts))
        .collect();
    for &n in sizes {
        for method in [
            Method::StripBilinear,
            Method::StripNearest,
            Method::PaintedAliased,
            Method::PaintedAa,
        ] {
            let mut rows = Vec::new();
            for reference in &references {
                let curve = reference.curve;
                let row = match method {
                    Method::PaintedAliased | Method::PaintedAa => {
                        let t = painted_texture(curve, n, SWEEP_WIDTH, method == Method::PaintedAa);
                        measure(reference, 3, &|s| render_painted(&t, s))
                    }
                    _ => {
                        let frame = strip_frame(curve, n, 2, SWEEP_WIDTH, false)?;
                        measure(reference, 3, &|s| render_strip(&frame, method, s))
                    }
                };
                rows.push(row);
            }
            let px_per_texel = match method {
                Method::PaintedAliased | Method::PaintedAa => SCREEN as f64 / n as f64,
                _ => SWEEP_WIDTH / 2.0,
            };
            csv_row(csv, "sizes", method, n, px_per_texel, &average(&rows));
            eprintln!("lines: size {n} {} done", method.name());
        }
    }
    Ok(())
}

fn sweep_minification(args: &LinesArgs, curves: &[TestCurve], csv: &mut String) -> Result<()> {
    let ratios: &[f64] = if args.quick {
        &[0.25, 0.5, 1.0]
    } else {
        &[0.25, 0.35, 0.5, 0.7, 1.0]
    };
    let shifts = shifts(args.quick);
    let thickness = 4;
    for &r in ratios {
        let width = thickness as f64 * r;
        let references: Vec<Reference> = curves
            .iter()
            .map(|c| Reference::new(c, width, &shifts))
            .collect();
        for method in [
            Method::StripBilinear,
            Method::StripNearest,
            Method::StripMip,
            Method::StripArea,
            Method::PaintedAa,
        ] {
            let mut rows = Vec::new();
            let mut n = 256;
            for reference in &references {
                let curve = reference.curve;
                let row = if method == Method::PaintedAa {
                    n = (SCREEN as f64 / r).round() as u32;
                    let t = painted_texture(curve, n, width, true);
                    measure(reference, 3, &|s| render_painted(&t, s))
                } else {
                    let frame =
                        strip_frame(curve, 256, thickness, width, method == Method::StripMip)?;
                    measure(reference, 3, &|s| render_strip(&frame, method, s))
                };
                rows.push(row);
            }
            csv_row(csv, "minification", method, n, r, &average(&rows));
            eprintln!("lines: {r} px/texel {} done", method.name());
        }
    }
    Ok(())
}

/// Writes `rows` of `experiment` from the full CSV into their own CSV.
fn split_csv(full: &str, experiment: &str, path: &Path) -> Result<()> {
    let mut text = crate::csv::LINES.header();
    for line in full
        .lines()
        .skip(1)
        .filter(|l| l.starts_with(&format!("{experiment},")))
    {
        text.push_str(line);
        text.push('\n');
    }
    crate::csv::write(path, &crate::csv::LINES, &text)
}

/// `cel-bench lines`.
pub fn run(args: LinesArgs) -> Result<()> {
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("{}: cannot create", args.out.display()))?;
    let mut all = curves::all(SCREEN as f64);
    if args.quick {
        all.retain(|c| ["circle", "s-curve", "line-30"].contains(&c.name));
    }
    let mut csv = crate::csv::LINES.header();
    sweep_sizes(&args, &all, &mut csv)?;
    sweep_minification(&args, &all, &mut csv)?;
    crate::csv::write(&args.out.join("lines.csv"), &crate::csv::LINES, &csv)?;
    let sizes = args.out.join("sizes.csv");
    let minification = args.out.join("minification.csv");
    split_csv(&csv, "sizes", &sizes)?;
    split_csv(&csv, "minification", &minification)?;
    std::fs::write(args.out.join("machine.txt"), format!("{}\n", machine()))?;
    let errors = [
        ("staircase_px", "centre-line staircase error (px)"),
        ("width_error_px", "width error (px)"),
        ("width_variation_px", "width variation along the line (px)"),
        ("flicker_px", "flicker across sub-pixel shifts (px)"),
    ];
    for (column, title) in errors {
        for (x, log_x, stem) in [("texture_kib", true, "memory"), ("render_ms", true, "time")] {
            let chart = Chart {
                title,
                x,
                y: column,
                series: "method",
                log_x,
                log_y: false,
            };
            draw(
                &sizes,
                &chart,
                &args.out.join(format!("{stem}_vs_{column}.svg")),
            )?;
        }
        let chart = Chart {
            title,
            x: "px_per_texel",
            y: column,
            series: "method",
            log_x: false,
            log_y: false,
        };
        draw(
            &minification,
            &chart,
            &args.out.join(format!("minification_{column}.svg")),
        )?;
    }
    eprintln!("lines: wrote {} on {}", args.out.display(), machine());
    Ok(())
}
