//! `cel-bench render`: one frame of the 100k-triangle benchmark sphere
//! (built in code with the layout of `../shared/peers/make_big_mesh.py`),
//! 1024×1024, 4× supersampling, on a 2-thread pool, timed for celkit's
//! renderer with hull, post and no outlines, against the llvmpipe peer
//! (`../shared/peers/llvmpipe_render.py --samples 4 --per-sample`,
//! `LP_NUM_THREADS=2`) on the sphere GLB the peer's script writes, in the
//! same run. Both frame the bounding sphere at `R / sin(fov/2)`, fov 30°.
//! Writes `target/bench/render/render.csv` and a chart of ms per renderer
//! and outline (`render.svg`, `render.png`), each a point with the spread
//! over rounds.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use cel_preview::geometry::Geometry;
use cel_preview::shapes::bumpy_sphere;
use cel_preview::{bounding_sphere, render, Model, OutlineMode, RenderOptions};

use crate::{chart, stats};

/// `cel-bench render` arguments.
#[derive(clap::Args)]
pub struct RenderArgs {
    /// Rounds: each round times every method once (a median of 3 frames),
    /// celkit and the peer alternating, so load drift on a shared machine
    /// hits both alike; the median over rounds is reported.
    #[arg(long, default_value_t = 5)]
    runs: usize,
    /// Output size (square).
    #[arg(long, default_value_t = 1024)]
    size: u32,
    /// Threads for both renderers.
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// Folder of the peer scripts.
    #[arg(long, default_value = "../shared/peers")]
    peers: PathBuf,
    /// Skip the llvmpipe peer (celkit only).
    #[arg(long)]
    no_peer: bool,
}

struct Row {
    method: String,
    outline: &'static str,
    ms: f64,
    /// Fastest and slowest round.
    spread: [f64; 2],
}

/// The peer on `glb` at the benchmark's size, 4 samples each shaded, on
/// `--threads` threads; the caller adds frames, outline and output.
fn peer_command(args: &RenderArgs, glb: &Path) -> Command {
    let mut command = Command::new("python3");
    command
        .arg(args.peers.join("llvmpipe_render.py"))
        .arg(glb)
        .args([
            "--size",
            &args.size.to_string(),
            "--samples",
            "4",
            "--per-sample",
        ])
        .env("LP_NUM_THREADS", args.threads.to_string());
    command
}

/// Makes `options` frame `model` as the peer does: the bounding sphere at
/// `R / sin(fov/2)`, no margin.
pub fn frame_like_the_peer(model: &Model, options: &mut RenderOptions) -> Result<()> {
    let (_, radius) = bounding_sphere(model).context("empty model")?;
    options.camera.distance = Some(radius / (options.camera.fov_deg.to_radians() * 0.5).sin());
    Ok(())
}

fn peer_ms(args: &RenderArgs, glb: &Path, outline: &str) -> Result<f64> {
    let output = peer_command(args, glb)
        .args([
            "--frames",
            &args.runs.max(3).to_string(),
            "--outline",
            outline,
        ])
        .output()
        .context("cannot run python3 for the llvmpipe peer")?;
    let stdout = String::from_utf8_lossy(&output.stdout);
    let line = stdout.lines().last().unwrap_or("");
    let ms = line
        .split_whitespace()
        .find_map(|f| f.strip_prefix("ms_per_frame_median="))
        .and_then(|v| v.parse().ok());
    match ms {
        Some(ms) => Ok(ms),
        None => bail!(
            "llvmpipe peer gave no timing (see its README for the install steps): {}",
            String::from_utf8_lossy(&output.stderr)
                .lines()
                .last()
                .unwrap_or("")
        ),
    }
}

/// Runs the render benchmark.
pub fn run(args: RenderArgs) -> Result<()> {
    let out = Path::new("target/bench/render");
    std::fs::create_dir_all(out)?;
    let profile = cel_profile::Profile::ggxrd();
    let sphere = bumpy_sphere(250, 201, 0.04);
    let triangles = sphere.triangles().len() as f64;
    let model = Model::from_geometry(Geometry::from_primitives(&[sphere], &profile));
    let mut options = RenderOptions {
        width: args.size,
        height: args.size,
        ssaa: 4,
        ..RenderOptions::default()
    };
    frame_like_the_peer(&model, &mut options)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()?;
    let glb = Path::new("target/peers/sphere_100k.glb");
    if !args.no_peer && !glb.exists() {
        let status = Command::new("python3")
            .arg(args.peers.join("make_big_mesh.py"))
            .args(["--out-dir", "target/peers", "--only", "100k"])
            .status()
            .context("cannot run make_big_mesh.py")?;
        if !status.success() {
            bail!("make_big_mesh.py failed");
        }
    }
    let modes = [
        (OutlineMode::Hull, "hull"),
        (OutlineMode::Post, "post"),
        (OutlineMode::None, "none"),
    ];
    let mut times: Vec<(String, &'static str, Vec<f64>)> = Vec::new();
    let mut record = |method: &str, outline: &'static str, ms: f64| match times
        .iter_mut()
        .find(|(m, o, _)| m == method && *o == outline)
    {
        Some(entry) => entry.2.push(ms),
        None => times.push((method.to_string(), outline, vec![ms])),
    };
    for round in 0..args.runs.max(1) {
        for (outline, name) in modes {
            let o = RenderOptions {
                outline,
                ..options.clone()
            };
            pool.install(|| render(&model, &profile, &o))?; // warm-up
            let ms = stats::time_ms(3, || {
                pool.install(|| render(&model, &profile, &o).expect("renders"));
            });
            record("celkit", name, ms);
        }
        if !args.no_peer {
            for name in ["hull", "none"] {
                record("llvmpipe", name, peer_ms(&args, glb, name)?);
            }
        }
        eprintln!("round {} of {} done", round + 1, args.runs.max(1));
    }
    let rows: Vec<Row> = times
        .into_iter()
        .map(|(method, outline, ms)| Row {
            method,
            outline,
            spread: [
                ms.iter().cloned().fold(f64::INFINITY, f64::min),
                ms.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            ],
            ms: stats::median(&ms),
        })
        .collect();
    let samples = (args.size as f64).powi(2) * 4.0;
    let mut csv = String::from(
        "method,outline,threads,size,samples_per_pixel,ms,ms_min,ms_max,triangles_per_s,samples_per_s,x,name\n",
    );
    for (k, r) in rows.iter().enumerate() {
        csv += &format!(
            "{},{},{},{},4,{:.2},{:.2},{:.2},{:.0},{:.0},{},{} {}\n",
            r.method,
            r.outline,
            args.threads,
            args.size,
            r.ms,
            r.spread[0],
            r.spread[1],
            triangles / (r.ms / 1e3),
            samples / (r.ms / 1e3),
            k,
            r.method,
            r.outline
        );
    }
    let csv_path = out.join("render.csv");
    std::fs::write(&csv_path, &csv)?;
    print!("{csv}");
    let hull = |m: &str| {
        rows.iter()
            .find(|r| r.method == m && r.outline == "hull")
            .map(|r| r.ms)
    };
    if let (Some(c), Some(l)) = (hull("celkit"), hull("llvmpipe")) {
        println!("ratio celkit/llvmpipe (hull, 4x) = {:.3}", c / l);
    }
    if !args.no_peer {
        agreement(&args, glb, out)?;
    }
    println!("machine: {}", stats::machine());
    let chart = chart::scatter::Scatter {
        title:
            "render: ms per 1024² 4× frame, 100k-triangle sphere (bars: fastest to slowest round)",
        x: ("x", "renderer and outline"),
        y: ("ms", "ms per frame (median of rounds)"),
        y_spread: Some(("ms_min", "ms_max")),
        x_spread: None,
        series: "method",
        label: None,
        filter: &[],
        log_x: false,
        log_y: false,
        join: false,
        categories: Some("name"),
    };
    chart::scatter::draw(&csv_path, chart, &out.join("render"))?;
    Ok(())
}

/// One untimed frame of each renderer without outlines, compared pixel by
/// pixel (see `render_agreement`); written to `render_agreement.csv`.
fn agreement(args: &RenderArgs, glb: &Path, out: &Path) -> Result<()> {
    let png = out.join("llvmpipe_none.png");
    let status = peer_command(args, glb)
        .args(["--frames", "1", "--outline", "none", "-o"])
        .arg(&png)
        .output()
        .context("cannot run python3 for the llvmpipe peer")?;
    if !status.status.success() {
        bail!(
            "llvmpipe peer failed: {}",
            String::from_utf8_lossy(&status.stderr)
        );
    }
    let a = crate::render_agreement::compare(glb, &png, args.size)?;
    let csv = format!(
        "pixels,silhouette_iou,lit_agreement,disagreeing_pixels\n{},{:.5},{:.5},{}\n",
        a.pixels, a.silhouette_iou, a.lit_agreement, a.disagreeing
    );
    std::fs::write(out.join("render_agreement.csv"), &csv)?;
    println!(
        "agreement with llvmpipe (no outline, 4x): silhouette IoU {:.4}, lit/shadow {:.4} of shared model pixels ({} differ)",
        a.silhouette_iou, a.lit_agreement, a.disagreeing
    );
    Ok(())
}
