//! `cel-bench lint`: `celkit lint` (load plus every rule, as a process)
//! against the Khronos glTF-Validator (npm `gltf-validator` in Node) on the
//! same generated assets of several sizes, up to a million vertices. Both run
//! as they would in a pipeline; the validator's time is its own measurement
//! of `validateBytes` without Node start-up (the rival's best case). Peak
//! memory is the maximum resident set size from `/usr/bin/time`. Writes
//! `target/bench/lint/lint.csv` and draws the charts from it.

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

/// Runs `command` under `/usr/bin/time -f %M`, returning (wall ms, peak KiB, stdout).
fn timed(program: &Path, args: &[&str]) -> Result<(f64, u64, String)> {
    let start = Instant::now();
    let out = Command::new("/usr/bin/time")
        .arg("-f")
        .arg("peak_kib=%M")
        .arg(program)
        .args(args)
        .output()
        .with_context(|| format!("cannot run {}", program.display()))?;
    let ms = start.elapsed().as_secs_f64() * 1e3;
    let stderr = String::from_utf8_lossy(&out.stderr);
    let peak = stderr
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix("peak_kib="))
        .and_then(|v| v.trim().parse().ok())
        .with_context(|| format!("no peak memory from /usr/bin/time: {stderr}"))?;
    if !matches!(out.status.code(), Some(0 | 1)) {
        bail!("{} failed: {stderr}", program.display());
    }
    Ok((ms, peak, String::from_utf8_lossy(&out.stdout).into_owned()))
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
    let node = Path::new("/usr/bin/env");
    let validator_path = std::fs::canonicalize(&node_modules)?;

    let mut csv = String::from("vertices,method,ms,peak_mib,file_mib\n");
    let mut summary = Vec::new();
    let mut sizes = vec![];
    let mut n = 62_500;
    while n < args.max_vertices {
        sizes.push(n);
        n *= 4;
    }
    sizes.push(args.max_vertices);
    for &vertices in &sizes {
        let file = out_dir.join(format!("grid_{vertices}.glb"));
        let asset = asset(vertices);
        let real_vertices = asset.meshes[0].positions.len();
        write_new_asset(&asset, &file)?;
        let file_mib = std::fs::metadata(&file)?.len() as f64 / (1024.0 * 1024.0);
        let file_str = file.to_str().context("path")?;
        let mut celkit_ms = Vec::new();
        let mut celkit_peak = 0;
        let mut validator_ms = Vec::new();
        let mut validator_peak = 0;
        for _ in 0..args.runs.max(1) {
            let (ms, peak, _) = timed(&celkit, &["lint", file_str, "--format", "json"])?;
            celkit_ms.push(ms);
            celkit_peak = celkit_peak.max(peak);
            let (_, peak, stdout) = timed(
                node,
                &[
                    "GLTF_VALIDATOR=".to_string() + validator_path.to_str().context("path")?,
                    "node".into(),
                    script.to_str().context("path")?.into(),
                    file_str.into(),
                ]
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>(),
            )?;
            let report: serde_json::Value = serde_json::from_str(stdout.trim())
                .with_context(|| format!("validator output: {stdout}"))?;
            validator_ms.push(report["ms"].as_f64().context("validator ms")?);
            validator_peak = validator_peak.max(peak);
        }
        let (c, v) = (median(&celkit_ms), median(&validator_ms));
        let (cp, vp) = (celkit_peak as f64 / 1024.0, validator_peak as f64 / 1024.0);
        csv.push_str(&format!(
            "{real_vertices},celkit lint,{c:.1},{cp:.1},{file_mib:.2}\n"
        ));
        csv.push_str(&format!(
            "{real_vertices},gltf-validator,{v:.1},{vp:.1},{file_mib:.2}\n"
        ));
        summary.push(format!(
            "{real_vertices} vertices ({file_mib:.1} MiB): celkit {c:.0} ms, validator {v:.0} ms, ratio {:.1}×; celkit peak {cp:.0} MiB = {:.2}× file",
            v / c,
            cp / file_mib
        ));
    }
    let csv_path = out_dir.join("lint.csv");
    std::fs::write(&csv_path, &csv)?;
    for (y, title, name) in [
        (
            "ms",
            "celkit lint vs glTF-Validator: time (median)",
            "lint_time.svg",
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
