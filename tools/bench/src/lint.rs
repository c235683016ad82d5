//! `cel-bench lint`: `celkit lint` (load plus every rule, as a process)
//! against the Khronos glTF-Validator (npm `gltf-validator` in Node) on the
//! same generated assets of several sizes, up to a million vertices. Both run
//! as processes, as they would in a pipeline, under `/usr/bin/time`: wall
//! time, CPU time (user + system, steadier on a shared machine) and peak
//! resident memory. The validator's own measurement of `validateBytes`
//! without Node start-up is kept too (the rival's best case). Medians of
//! several runs. Writes `target/bench/lint/lint.csv` and draws the charts
//! from it.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use cel_scene::{write_new_asset, NewAsset, NewColor, NewMesh};

use crate::chart::{self, Chart};
use crate::stats::{machine, median};

/// `cel-bench lint` arguments.
#[derive(clap::Args)]
pub struct LintArgs {
    /// Runs per size and method (the median is kept).
    #[arg(long, default_value_t = 5)]
    runs: usize,
    /// Largest asset, in vertices.
    #[arg(long, default_value_t = 1_000_000)]
    max_vertices: usize,
    /// Folder holding `node_modules/gltf-validator`
    /// (`npm install --prefix target/bench/node gltf-validator`).
    #[arg(long, default_value = "target/bench/node")]
    node_prefix: PathBuf,
}

/// A character-like test asset: a bumpy grid of quads split along every
/// fourth column (UV seams), painted with tapering A, about `vertices` vertices.
fn asset(vertices: usize) -> NewAsset {
    // A quarter of the columns are copied for the seams.
    let side = ((vertices as f64 / 1.25).sqrt() as usize).max(2);
    let mut positions = Vec::with_capacity(side * side * 5 / 4);
    let mut colors = Vec::with_capacity(positions.capacity());
    let mut normals = Vec::with_capacity(positions.capacity());
    for y in 0..side {
        for x in 0..side {
            let (u, v) = (x as f32 / side as f32, y as f32 / side as f32);
            positions.push([u, v, 0.05 * (u * 20.0).sin() * (v * 20.0).cos()]);
            normals.push([0.0, 0.0, 1.0]);
            colors.push([1.0, 0.5, 0.0, 0.4 + 0.2 * u]);
        }
    }
    let mut indices = Vec::with_capacity((side - 1) * (side - 1) * 6);
    for y in 0..side - 1 {
        for x in 0..side - 1 {
            let i = (y * side + x) as u32;
            let s = side as u32;
            indices.extend([i, i + 1, i + s + 1, i, i + s + 1, i + s]);
        }
    }
    // Seams: the quads of every fourth column use their own copies of their left corners.
    let mut copy = vec![u32::MAX; side * side];
    for quad in indices.chunks_exact_mut(6) {
        let x = quad[0] as usize % side;
        if x.is_multiple_of(4) && x > 0 {
            for index in quad.iter_mut() {
                let v = *index as usize;
                if v % side == x {
                    if copy[v] == u32::MAX {
                        copy[v] = positions.len() as u32;
                        positions.push(positions[v]);
                        normals.push(normals[v]);
                        colors.push(colors[v]);
                    }
                    *index = copy[v];
                }
            }
        }
    }
    NewAsset {
        generator: "cel-bench lint".into(),
        meshes: vec![NewMesh {
            name: "bench".into(),
            positions,
            normals: Some(normals),
            color: Some(NewColor::F32(colors)),
            indices,
            ..NewMesh::default()
        }],
        materials: Vec::new(),
    }
}

/// One timed process run.
pub(crate) struct Run {
    /// Wall time, ms.
    pub(crate) wall_ms: f64,
    /// User + system CPU time, ms.
    pub(crate) cpu_ms: f64,
    /// Peak resident set, KiB.
    pub(crate) peak_kib: u64,
    /// What it printed on stdout.
    pub(crate) stdout: String,
}

/// Runs `program args` under `/usr/bin/time`.
pub(crate) fn timed(program: &Path, args: &[&str]) -> Result<Run> {
    let start = Instant::now();
    let out = Command::new("/usr/bin/time")
        .arg("-f")
        .arg("celbench %M %U %S")
        .arg(program)
        .args(args)
        .output()
        .with_context(|| format!("cannot run {}", program.display()))?;
    let wall_ms = start.elapsed().as_secs_f64() * 1e3;
    let stderr = String::from_utf8_lossy(&out.stderr);
    let fields: Vec<f64> = stderr
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix("celbench "))
        .map(|l| {
            l.split_whitespace()
                .filter_map(|v| v.parse().ok())
                .collect()
        })
        .unwrap_or_default();
    let [peak, user, system] = fields[..] else {
        bail!("no figures from /usr/bin/time: {stderr}");
    };
    if !matches!(out.status.code(), Some(0 | 1)) {
        bail!("{} failed: {stderr}", program.display());
    }
    Ok(Run {
        wall_ms,
        cpu_ms: (user + system) * 1e3,
        peak_kib: peak as u64,
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
    })
}

/// Runs the suite.
pub fn run(args: LintArgs) -> Result<()> {
    let out_dir = Path::new("target/bench/lint");
    std::fs::create_dir_all(out_dir)?;
    let exe = std::env::current_exe()?;
    let celkit = exe.with_file_name("celkit");
    if !celkit.exists() {
        bail!(
            "{} not found: build it first (`cargo build --release`)",
            celkit.display()
        );
    }
    let node_modules = args.node_prefix.join("node_modules/gltf-validator");
    if !node_modules.exists() {
        bail!(
            "{} not found: `npm install --prefix {} gltf-validator`",
            node_modules.display(),
            args.node_prefix.display()
        );
    }
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("node/validate.js");
    let script = std::fs::canonicalize(script)?;
    let node = Path::new("/usr/bin/env");
    let validator_path = std::fs::canonicalize(&node_modules)?;

    let mut csv = String::from("vertices,method,wall_ms,cpu_ms,peak_mib,file_mib\n");
    let mut summary = Vec::new();
    let mut sizes = vec![];
    let mut n = 62_500;
    while n < args.max_vertices {
        sizes.push(n);
        n *= 4;
    }
    sizes.push(args.max_vertices);
    let validator_env = format!(
        "GLTF_VALIDATOR={}",
        validator_path.to_str().context("path")?
    );
    let script = script.to_str().context("path")?;
    for &vertices in &sizes {
        let file = out_dir.join(format!("grid_{vertices}.glb"));
        let asset = asset(vertices);
        let real_vertices = asset.meshes[0].positions.len();
        write_new_asset(&asset, &file)?;
        let file_mib = std::fs::metadata(&file)?.len() as f64 / (1024.0 * 1024.0);
        let file_str = file.to_str().context("path")?;
        let (mut c_wall, mut c_cpu, mut c_peak) = (Vec::new(), Vec::new(), 0);
        let (mut v_wall, mut v_cpu, mut v_own, mut v_peak) =
            (Vec::new(), Vec::new(), Vec::new(), 0);
        for _ in 0..args.runs.max(1) {
            let run = timed(&celkit, &["lint", file_str, "--format", "json"])?;
            c_wall.push(run.wall_ms);
            c_cpu.push(run.cpu_ms);
            c_peak = c_peak.max(run.peak_kib);
            let run = timed(node, &[&validator_env, "node", script, file_str])?;
            let report: serde_json::Value = serde_json::from_str(run.stdout.trim())
                .with_context(|| format!("validator output: {}", run.stdout))?;
            v_own.push(report["ms"].as_f64().context("validator ms")?);
            v_wall.push(run.wall_ms);
            v_cpu.push(run.cpu_ms);
            v_peak = v_peak.max(run.peak_kib);
        }
        let mib = |kib: u64| kib as f64 / 1024.0;
        let (cw, cc, vw, vc, vo) = (
            median(&c_wall),
            median(&c_cpu),
            median(&v_wall),
            median(&v_cpu),
            median(&v_own),
        );
        csv.push_str(&format!(
            "{real_vertices},celkit lint,{cw:.1},{cc:.1},{:.1},{file_mib:.2}\n",
            mib(c_peak)
        ));
        csv.push_str(&format!(
            "{real_vertices},gltf-validator,{vw:.1},{vc:.1},{:.1},{file_mib:.2}\n",
            mib(v_peak)
        ));
        csv.push_str(&format!(
            "{real_vertices},gltf-validator validateBytes only,{vo:.1},,,{file_mib:.2}\n"
        ));
        summary.push(format!(
            "{real_vertices} vertices ({file_mib:.1} MiB): wall celkit {cw:.0} ms vs validator {vw:.0} ms ({:.1}×; {:.1}× against validateBytes alone, {vo:.0} ms); CPU {cc:.0} vs {vc:.0} ms ({:.1}×); celkit peak {:.0} MiB = {:.2}× the file, validator {:.0} MiB",
            vw / cw,
            vo / cw,
            vc / cc,
            mib(c_peak),
            mib(c_peak) / file_mib,
            mib(v_peak)
        ));
    }
    let csv_path = out_dir.join("lint.csv");
    std::fs::write(&csv_path, &csv)?;
    for (y, title, name) in [
        (
            "wall_ms",
            "celkit lint vs glTF-Validator: wall time (median)",
            "lint_time.svg",
        ),
        (
            "cpu_ms",
            "celkit lint vs glTF-Validator: CPU time (median)",
            "lint_cpu.svg",
        ),
        (
            "peak_mib",
            "celkit lint vs glTF-Validator: peak memory",
            "lint_memory.svg",
        ),
    ] {
        chart::draw(
            &csv_path,
            &Chart {
                title,
                x: "vertices",
                y,
                series: "method",
                log_x: true,
                log_y: true,
            },
            &out_dir.join(name),
        )?;
    }
    println!("machine: {}", machine());
    for line in summary {
        println!("{line}");
    }
    println!("CSV and charts in {}", out_dir.display());
    Ok(())
}
