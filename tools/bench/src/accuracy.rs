//! `cel-bench accuracy`: error against cost for every method that has a
//! rival, in one run. Outlines (hull, post, none against a 256-sample
//! hull), supersampling (1–64 samples against 256), the Motomura line
//! methods (six ways of drawing one line, through the renderer, over texel
//! densities, row offsets and sub-pixel pans), and the stability scenes of
//! `cel-stability` (measured as their tests measure them, with pictures).
//! Each area writes a CSV of rows (a metric of a method at a setting, with
//! its spread over repeats and its cost), and every chart is drawn from
//! those CSVs as SVG and PNG under `target/bench/accuracy/`.

mod frames;
mod lines;
mod matched_flicker;
mod outlines;
mod stability;
mod supersampling;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use cel_preview::{Model, RenderOptions};
use cel_profile::Profile;

use crate::chart::scatter::{draw, Scatter};
use crate::progress::Steps;
use crate::stats::machine;
use frames::Spread;

/// `cel-bench accuracy` arguments.
#[derive(clap::Args)]
pub struct AccuracyArgs {
    /// Output folder.
    #[arg(long, default_value = "target/bench/accuracy")]
    out: PathBuf,
    /// The shared assets folder (for the avatar).
    #[arg(long, default_value = "../shared/assets")]
    assets: PathBuf,
    /// Fewer sizes, densities, offsets and pans, for a quick look.
    #[arg(long)]
    quick: bool,
    /// Only the stability scenes (`stability.csv`, `stability_*.png`).
    #[arg(long)]
    stability_only: bool,
}

/// One measured metric of one method at one setting.
pub struct Row {
    /// Scene (or, for lines, the samples per pixel).
    pub scene: String,
    /// Setting (frame size, or texel density).
    pub setting: String,
    /// Method.
    pub method: String,
    /// Metric name.
    pub metric: String,
    /// The metric over repeats.
    pub value: Spread,
    /// Milliseconds per frame.
    pub ms: Spread,
    /// Bytes the method keeps (0 where not measured).
    pub bytes: usize,
    /// The point's label on charts.
    pub label: String,
}

fn write_csv(path: &Path, rows: &[Row]) -> Result<()> {
    let mut text = crate::csv::ACCURACY.header();
    for r in rows {
        writeln!(
            text,
            "{},{},{},{},{:.5},{:.5},{:.5},{:.3},{:.3},{:.3},{},{}",
            r.scene,
            r.setting,
            r.method,
            r.metric,
            r.value.value,
            r.value.lo,
            r.value.hi,
            r.ms.value,
            r.ms.lo,
            r.ms.hi,
            r.bytes,
            r.label
        )
        .expect("writing to a String");
    }
    crate::csv::write(path, &crate::csv::ACCURACY, &text)
}

/// A model to measure and how it is viewed.
pub struct Scene {
    /// Name in the CSV.
    pub name: &'static str,
    /// The model.
    pub model: Model,
    /// Camera and lighting (size and samples are set per measurement).
    pub options: RenderOptions,
}

fn load_scene(name: &'static str, path: &Path, profile: &Profile) -> Result<Scene> {
    let scene = cel_scene::Scene::load(path).with_context(|| format!("{}", path.display()))?;
    Ok(Scene {
        name,
        model: Model::from_scene(&scene, profile)?,
        options: RenderOptions::default(),
    })
}

/// The outline and supersampling charts of one scene.
fn outline_charts(out: &Path, scene: &str) -> Result<()> {
    let csv = out.join("outlines.csv");
    for (metric, title) in [
        (
            "boundary_f_score",
            "outline boundary F-score against 256 spp hull (1 = same)",
        ),
        (
            "width_error_px",
            "outline width error against the formula, px",
        ),
    ] {
        let title = format!("{scene}: {title}, against ms per 4× frame");
        draw(
            &csv,
            Scatter {
                title: &title,
                x: ("ms", "ms per frame (bars: fastest to slowest)"),
                y: ("value", metric),
                y_spread: Some(("value_lo", "value_hi")),
                x_spread: Some(("ms_lo", "ms_hi")),
                series: "method",
                label: Some("label"),
                filter: &[("scene", scene), ("metric", metric)],
                log_x: true,
                log_y: false,
                join: false,
                categories: None,
            },
            &out.join(format!("outlines_{scene}_{metric}")),
        )?;
    }
    let title = format!("{scene}: edge RMSE against 256 spp (8-bit levels), against ms per frame");
    draw(
        &out.join("supersampling.csv"),
        Scatter {
            title: &title,
            x: ("ms", "ms per frame (bars: fastest to slowest)"),
            y: ("value", "edge RMSE, levels (bars: spread over pans)"),
            y_spread: Some(("value_lo", "value_hi")),
            x_spread: Some(("ms_lo", "ms_hi")),
            series: "setting",
            label: Some("label"),
            filter: &[("scene", scene)],
            log_x: true,
            log_y: false,
            join: true,
            categories: None,
        },
        &out.join(format!("supersampling_{scene}")),
    )?;
    Ok(())
}

const LINE_METRICS: [(&str, &str); 6] = [
    ("staircase_px", "staircase: RMS centre offset, px"),
    ("width_error_px", "width error, px"),
    ("rise_10_90_px", "edge rise 10–90 %, px"),
    (
        "peak_contrast_error",
        "peak ink against the analytic line's",
    ),
    (
        "flicker_px",
        "flicker: width spread under sub-pixel pans, px",
    ),
    (
        "flicker_ratio",
        "flicker over a perfect line's blurred to the same edge rise",
    ),
];

fn line_charts(out: &Path, samples: &[u32]) -> Result<()> {
    let csv = out.join("lines.csv");
    for (metric, title) in LINE_METRICS {
        for s in samples {
            let scene = format!("{s}spp");
            let t = format!("lines, {s} spp: {title}, by texel density");
            draw(
                &csv,
                Scatter {
                    title: &t,
                    x: ("setting", "px per texel (line 8 px wide)"),
                    y: ("value", title),
                    y_spread: Some(("value_lo", "value_hi")),
                    x_spread: None,
                    series: "method",
                    label: None,
                    filter: &[("scene", &scene), ("metric", metric)],
                    log_x: true,
                    log_y: false,
                    join: true,
                    categories: None,
                },
                &out.join(format!("lines_{s}spp_{metric}")),
            )?;
        }
        let t = format!("lines, 4 spp: {title}, against memory (labels: px per texel)");
        draw(
            &csv,
            Scatter {
                title: &t,
                x: ("bytes", "bytes: mask texture + strip vertices and indices"),
                y: ("value", title),
                y_spread: Some(("value_lo", "value_hi")),
                x_spread: None,
                series: "method",
                label: Some("label"),
                filter: &[("scene", "4spp"), ("metric", metric)],
                log_x: true,
                log_y: false,
                join: true,
                categories: None,
            },
            &out.join(format!("lines_memory_{metric}")),
        )?;
    }
    Ok(())
}

/// Sub-pixel pans: `n` offsets spread over the pixel (golden-ratio steps down).
fn pans(n: usize) -> Vec<[f32; 2]> {
    (0..n)
        .map(|i| [i as f32 / n as f32, (i as f32 * 0.618_034).fract()])
        .collect()
}

/// `cel-bench accuracy`.
pub fn run(args: AccuracyArgs) -> Result<()> {
    let start = Instant::now();
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("{}: cannot create", args.out.display()))?;
    if args.stability_only {
        stability::run(&args.out)?;
        eprintln!(
            "accuracy: stability scenes written to {} in {:.0} s",
            args.out.display(),
            start.elapsed().as_secs_f64()
        );
        return Ok(());
    }
    let profile = Profile::ggxrd();
    let scenes = [
        load_scene("character", Path::new("samples/character.gltf"), &profile)?,
        load_scene(
            "avatar",
            &args
                .assets
                .join("models/VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb"),
            &profile,
        )?,
    ];
    let sizes: &[u32] = if args.quick { &[256] } else { &[512, 1024] };
    let outline_pans = pans(if args.quick { 1 } else { 2 });
    let runs = 3;
    let sweep = if args.quick {
        lines::Sweep {
            densities: vec![0.25, 1.0, 4.0],
            offsets: vec![0, 1],
            pans: pans(2),
            samples: vec![4],
            runs: 1,
        }
    } else {
        lines::Sweep {
            densities: vec![0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0],
            offsets: vec![0, 1, 2, 3],
            pans: pans(3),
            samples: vec![1, 4, 16],
            runs,
        }
    };
    // Steps: each scene at each size, each line density at each sample
    // count, the charts, and the stability scenes.
    let steps = Steps::new(
        "accuracy",
        (scenes.len() * sizes.len() + sweep.densities.len() * sweep.samples.len() + 2) as u64,
    );
    let (mut outline_rows, mut ss_rows) = (Vec::new(), Vec::new());
    for scene in &scenes {
        for &size in sizes {
            let (rows, references) = outlines::measure(scene, &profile, size, &outline_pans, runs)?;
            outline_rows.extend(rows);
            ss_rows.extend(supersampling::measure(
                scene,
                &profile,
                size,
                &outline_pans,
                &references,
                runs,
            )?);
            steps.done(&format!(
                "accuracy: outlines and supersampling, {} at {size}² done ({:.0} s)",
                scene.name,
                start.elapsed().as_secs_f64()
            ));
        }
    }
    write_csv(&args.out.join("outlines.csv"), &outline_rows)?;
    write_csv(&args.out.join("supersampling.csv"), &ss_rows)?;
    let line_rows = lines::measure(&sweep, &profile, &steps)?;
    write_csv(&args.out.join("lines.csv"), &line_rows)?;
    for scene in &scenes {
        outline_charts(&args.out, scene.name)?;
    }
    line_charts(&args.out, &sweep.samples)?;
    steps.done("accuracy: charts drawn");
    stability::run(&args.out)?;
    steps.done(&format!(
        "accuracy: stability scenes done ({:.0} s)",
        start.elapsed().as_secs_f64()
    ));
    let took = start.elapsed().as_secs_f64();
    let about = format!(
        "{}\n{} s for the whole run{}\n",
        machine(),
        took.round(),
        if args.quick { " (--quick)" } else { "" }
    );
    std::fs::write(args.out.join("machine.txt"), &about)?;
    steps.say(&format!(
        "accuracy: wrote {} in {took:.0} s on {}",
        args.out.display(),
        machine()
    ));
    Ok(())
}
