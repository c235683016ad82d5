//! `cel-bench render`: one frame, 1024×1024, 4 samples each shaded, on a
//! 2-thread pool, timed for celkit's renderer against the llvmpipe peer
//! (`../shared/peers/llvmpipe_render.py --samples 4 --per-sample`,
//! `LP_NUM_THREADS=2`) in the same run, on three models: the 100k-triangle
//! benchmark sphere (untextured; built in code with the layout of
//! `make_big_mesh.py`, the peer reads the GLB that script writes; hull,
//! post and no outline), the bundled sample character (10k triangles,
//! textured) and the sample subdivided to about 100k triangles, both with
//! the hull and against the peer's `--textured` mode. Both frame the
//! bounding sphere at `R / sin(fov/2)`, fov 30°. Each round times every
//! method once, celkit and the peer alternating; besides wall time, each
//! side's CPU time per frame (all threads: celkit's from its threads'
//! schedstat around the frames, the peer's from two runs that differ by 10
//! frames), which a loaded machine disturbs far less.
//!
//! Then whole processes under `/usr/bin/time` (wall time and peak resident
//! memory): `celkit render` of each model at the same settings (load +
//! frame + PNG), and the memory rows at 256², one sample: the sample with
//! its three maps at 2048², with an 8192² RGBA8 base colour, and the
//! gltfpack avatar of the shared assets. Writes `target/bench/render/`
//! `render.csv` (frames, with the peak memory of a whole run),
//! `render_memory.csv`, and a chart of ms per model and method
//! (`render.svg`, `render.png`), each a point with the spread over rounds.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use cel_preview::geometry::Geometry;
use cel_preview::shapes::bumpy_sphere;
use cel_preview::{bounding_sphere, render, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_scene::Scene;

use crate::lint::timed;
use crate::{chart, render_models, stats};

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
    /// The release `celkit` binary timed as a whole process.
    #[arg(long, default_value = "target/release/celkit")]
    celkit: PathBuf,
    /// The gltfpack avatar of the memory rows (skipped when missing).
    #[arg(
        long,
        default_value = "../shared/assets/models/VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb"
    )]
    avatar: PathBuf,
    /// Skip the llvmpipe peer (celkit only).
    #[arg(long)]
    no_peer: bool,
    /// Only these frame models (sphere, character, character_100k); all by default.
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
    /// Skip the whole-process and memory rows.
    #[arg(long)]
    no_process: bool,
}

/// One benchmark model: what celkit renders and the file the peer (and a
/// whole `celkit render`) reads.
struct Bench {
    name: &'static str,
    model: Model,
    file: PathBuf,
    /// The peer's `--textured` mode.
    textured: bool,
    triangles: usize,
}

struct Row {
    method: &'static str,
    model: &'static str,
    outline: &'static str,
    triangles: usize,
    ms: f64,
    /// Fastest and slowest round.
    spread: [f64; 2],
    /// CPU time per frame, all threads.
    cpu_ms: f64,
    process_ms: Option<f64>,
    peak_mb: Option<f64>,
    x: usize,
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

/// Longest a whole render process may take before it counts as failed.
const PROCESS_TIMEOUT_S: u64 = 1800;

/// The peer's median frame time on `bench`, its CPU time per frame (the
/// CPU time of a run with 10 more frames, less that of this run, over 10)
/// and the peak memory of its process, MiB.
fn peer_ms(args: &RenderArgs, bench: &Bench, outline: &str) -> Result<(f64, f64, f64)> {
    let (ms, cpu, peak) = peer_run(args, bench, outline, 3)?;
    let (_, more_cpu, _) = peer_run(args, bench, outline, 13)?;
    Ok((ms, (more_cpu - cpu) / 10.0, peak))
}

/// One peer run of `frames` timed frames: median ms, the process's CPU ms,
/// peak MiB.
fn peer_run(
    args: &RenderArgs,
    bench: &Bench,
    outline: &str,
    frames: usize,
) -> Result<(f64, f64, f64)> {
    let script = args.peers.join("llvmpipe_render.py");
    let (size, frames) = (args.size.to_string(), frames.to_string());
    let mut argv = vec![
        script.to_str().context("peer path")?,
        bench.file.to_str().context("model path")?,
        "--size",
        &size,
        "--samples",
        "4",
        "--per-sample",
        "--threads",
    ];
    let threads = args.threads.to_string();
    argv.extend([threads.as_str(), "--frames", &frames, "--outline", outline]);
    if bench.textured {
        argv.push("--textured");
    }
    let run = timed(Path::new("python3"), &argv, PROCESS_TIMEOUT_S)
        .context("cannot run python3 for the llvmpipe peer (see its README for the install)")?;
    if let Some(why) = &run.failure {
        bail!("llvmpipe peer failed: {why}");
    }
    let line = run.stdout.lines().last().unwrap_or("");
    let ms = line
        .split_whitespace()
        .find_map(|f| f.strip_prefix("ms_per_frame_median="))
        .and_then(|v| v.parse().ok());
    match ms {
        Some(ms) => Ok((ms, run.cpu_ms, run.peak_kib as f64 / 1024.0)),
        None => bail!("llvmpipe peer gave no timing: {line}"),
    }
}

/// A whole `celkit render` of `file` (load + frame + PNG) under
/// `/usr/bin/time`: wall ms and peak resident MiB.
fn celkit_process(args: &RenderArgs, file: &Path, size: u32, ssaa: u32) -> Result<(f64, f64)> {
    let out = Path::new("target/bench/render/process.png");
    let size = format!("{size}x{size}");
    let ssaa = ssaa.to_string();
    let argv = [
        "render",
        file.to_str().context("model path")?,
        "-o",
        out.to_str().context("output path")?,
        "--overwrite",
        "--size",
        &size,
        "--ssaa",
        &ssaa,
        "--outline",
        "hull",
    ];
    let run = timed(&args.celkit, &argv, PROCESS_TIMEOUT_S).with_context(|| {
        format!(
            "cannot run {} (cargo build --release first)",
            args.celkit.display()
        )
    })?;
    if let Some(why) = &run.failure {
        bail!("{} render failed: {why}", args.celkit.display());
    }
    Ok((run.wall_ms, run.peak_kib as f64 / 1024.0))
}

/// The models of the frame rows.
fn benches(args: &RenderArgs, out: &Path, profile: &Profile) -> Result<Vec<Bench>> {
    let sphere = bumpy_sphere(250, 201, 0.04);
    let glb = PathBuf::from("target/peers/sphere_100k.glb");
    if !glb.exists() {
        let status = Command::new("python3")
            .arg(args.peers.join("make_big_mesh.py"))
            .args(["--out-dir", "target/peers", "--only", "100k"])
            .status()
            .context("cannot run make_big_mesh.py")?;
        if !status.success() {
            bail!("make_big_mesh.py failed");
        }
    }
    let mut benches = vec![Bench {
        name: "sphere",
        triangles: sphere.triangles().len(),
        model: Model::from_geometry(Geometry::from_primitives(&[sphere], profile)),
        file: glb,
        textured: false,
    }];
    for (name, file) in [
        ("character", PathBuf::from(render_models::SAMPLE)),
        ("character_100k", render_models::subdivided_sample(out)?),
    ] {
        let scene = Scene::load(&file).with_context(|| file.display().to_string())?;
        benches.push(Bench {
            name,
            triangles: scene.triangle_count(),
            model: Model::from_scene(&scene, profile)?,
            file,
            textured: true,
        });
    }
    Ok(benches)
}

/// Runs the render benchmark.
pub fn run(args: RenderArgs) -> Result<()> {
    let out = Path::new("target/bench/render");
    std::fs::create_dir_all(out)?;
    // `celkit render` frames on the global pool: the same threads as the peer.
    std::env::set_var("RAYON_NUM_THREADS", args.threads.to_string());
    let profile = cel_profile::Profile::ggxrd();
    let mut benches = benches(&args, out, &profile)?;
    if !args.only.is_empty() {
        benches.retain(|b| args.only.iter().any(|o| o == b.name));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()?;
    let modes = [
        (OutlineMode::Hull, "hull"),
        (OutlineMode::Post, "post"),
        (OutlineMode::None, "none"),
    ];
    // Per method, model and outline: wall ms, CPU ms and peak MiB per round.
    type Times = Vec<(&'static str, usize, &'static str, [Vec<f64>; 3])>;
    let mut times: Times = Vec::new();
    let mut record = |method: &'static str, x: usize, outline: &'static str, figures: [f64; 3]| {
        let at = match times
            .iter()
            .position(|(m, b, o, _)| *m == method && *b == x && *o == outline)
        {
            Some(at) => at,
            None => {
                times.push((method, x, outline, Default::default()));
                times.len() - 1
            }
        };
        for (list, v) in times[at].3.iter_mut().zip(figures) {
            list.push(v);
        }
    };
    for round in 0..args.runs.max(1) {
        for (x, bench) in benches.iter().enumerate() {
            let mut options = RenderOptions {
                width: args.size,
                height: args.size,
                ssaa: 4,
                ..RenderOptions::default()
            };
            frame_like_the_peer(&bench.model, &mut options)?;
            // The textured characters: the hull, as users render them.
            let outlines = if bench.textured {
                &modes[..1]
            } else {
                &modes[..]
            };
            for &(outline, name) in outlines {
                let o = RenderOptions {
                    outline,
                    ..options.clone()
                };
                pool.install(|| render(&bench.model, &profile, &o))?; // warm-up
                let (ms, cpu) = stats::time_and_cpu_ms(3, || {
                    pool.install(|| render(&bench.model, &profile, &o).expect("renders"));
                });
                record("celkit", x, name, [ms, cpu, f64::NAN]);
            }
            if !args.no_peer {
                let outlines: &[&'static str] = if bench.textured {
                    &["hull"]
                } else {
                    &["hull", "none"]
                };
                for &name in outlines {
                    let (ms, cpu, peak) = peer_ms(&args, bench, name)?;
                    record("llvmpipe", x, name, [ms, cpu, peak]);
                }
            }
        }
        eprintln!("round {} of {} done", round + 1, args.runs.max(1));
    }
    let mut rows: Vec<Row> = times
        .into_iter()
        .map(|(method, x, outline, [ms, cpu, peak])| Row {
            method,
            model: benches[x].name,
            outline,
            triangles: benches[x].triangles,
            ms: stats::median(&ms),
            spread: [
                ms.iter().cloned().fold(f64::INFINITY, f64::min),
                ms.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            ],
            cpu_ms: stats::median(&cpu),
            process_ms: None,
            peak_mb: (method == "llvmpipe").then(|| stats::median(&peak)),
            x,
        })
        .collect();
    // Whole `celkit render` processes of the hull rows.
    for row in rows
        .iter_mut()
        .filter(|r| r.method == "celkit" && r.outline == "hull" && !args.no_process)
    {
        let file = &benches[row.x].file;
        let runs: Vec<(f64, f64)> = (0..3)
            .map(|_| celkit_process(&args, file, args.size, 4))
            .collect::<Result<_>>()?;
        row.process_ms = Some(stats::median(&runs.iter().map(|r| r.0).collect::<Vec<_>>()));
        row.peak_mb = Some(stats::median(&runs.iter().map(|r| r.1).collect::<Vec<_>>()));
    }
    let csv_path = out.join("render.csv");
    let csv = frame_csv(&args, &rows);
    crate::csv::write(&csv_path, &crate::csv::RENDER, &csv)?;
    print!("{csv}");
    for bench in &benches {
        let hull = |m: &str| {
            rows.iter()
                .find(|r| r.method == m && r.outline == "hull" && r.model == bench.name)
                .map(|r| (r.ms, r.cpu_ms))
        };
        if let (Some(c), Some(l)) = (hull("celkit"), hull("llvmpipe")) {
            println!(
                "ratio celkit/llvmpipe ({}, hull, 4x): wall {:.3}, CPU {:.3}",
                bench.name,
                c.0 / l.0,
                c.1 / l.1
            );
        }
    }
    if !args.no_process {
        memory_rows(&args, out)?;
    }
    if !args.no_peer && benches.first().is_some_and(|b| b.name == "sphere") {
        agreement(&args, &benches[0].file, out)?;
    }
    println!("machine: {}", stats::machine());
    let chart = chart::scatter::Scatter {
        title: "render: ms per 1024² frame, 4 samples each shaded (bars: fastest to slowest round)",
        x: ("x", "model"),
        y: ("ms", "ms per frame (median of rounds)"),
        y_spread: Some(("ms_min", "ms_max")),
        x_spread: None,
        series: "series",
        label: None,
        filter: &[],
        log_x: false,
        log_y: false,
        join: false,
        categories: Some("model"),
    };
    chart::scatter::draw(&csv_path, chart, &out.join("render"))?;
    Ok(())
}

/// The frame rows as CSV.
fn frame_csv(args: &RenderArgs, rows: &[Row]) -> String {
    let samples = (args.size as f64).powi(2) * 4.0;
    let mut csv = crate::csv::RENDER.header();
    let some = |v: Option<f64>| v.map(|v| format!("{v:.1}")).unwrap_or_default();
    for r in rows {
        csv += &format!(
            "{},{},{},{} {},{},{},4,{},{:.2},{:.2},{:.2},{:.2},{:.0},{:.0},{},{},{}\n",
            r.method,
            r.model,
            r.outline,
            r.method,
            r.outline,
            args.threads,
            args.size,
            r.triangles,
            r.ms,
            r.spread[0],
            r.spread[1],
            r.cpu_ms,
            r.triangles as f64 / (r.ms / 1e3),
            samples / (r.ms / 1e3),
            some(r.process_ms),
            some(r.peak_mb),
            r.x
        );
    }
    csv
}

/// The memory rows: whole `celkit render` runs at 256², one sample, of
/// large textures (median of three runs each).
fn memory_rows(args: &RenderArgs, out: &Path) -> Result<()> {
    let mut models = vec![
        (
            "character_maps_2048",
            render_models::resized_sample(
                out,
                "character_2048",
                &[("base", 2048), ("ilm", 2048), ("sss", 2048)],
            )?,
        ),
        (
            "character_base_8192",
            render_models::resized_sample(out, "character_8192", &[("base", 8192)])?,
        ),
    ];
    if args.avatar.exists() {
        models.push(("avatar", args.avatar.clone()));
    } else {
        eprintln!("{} not found: no avatar row", args.avatar.display());
    }
    let mut csv = crate::csv::RENDER_MEMORY.header();
    for (name, file) in models {
        let runs: Vec<(f64, f64)> = (0..3)
            .map(|_| celkit_process(args, &file, 256, 1))
            .collect::<Result<_>>()?;
        let ms = stats::median(&runs.iter().map(|r| r.0).collect::<Vec<_>>());
        let peak = stats::median(&runs.iter().map(|r| r.1).collect::<Vec<_>>());
        csv += &format!("{name},256,1,{ms:.1},{peak:.1}\n");
    }
    crate::csv::write(
        &out.join("render_memory.csv"),
        &crate::csv::RENDER_MEMORY,
        &csv,
    )?;
    print!("{csv}");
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
        "{}{},{:.5},{:.5},{}\n",
        crate::csv::RENDER_AGREEMENT.header(),
        a.pixels,
        a.silhouette_iou,
        a.lit_agreement,
        a.disagreeing
    );
    let kind = &crate::csv::RENDER_AGREEMENT;
    crate::csv::write(&out.join("render_agreement.csv"), kind, &csv)?;
    println!(
        "agreement with llvmpipe (no outline, 4x): silhouette IoU {:.4}, lit/shadow {:.4} of shared model pixels ({} differ)",
        a.silhouette_iou, a.lit_agreement, a.disagreeing
    );
    Ok(())
}
