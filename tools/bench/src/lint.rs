//! `cel-bench lint`: `celkit lint` (load plus every rule, as a process)
//! against the Khronos glTF-Validator (npm `gltf-validator` in Node) on the
//! same generated assets of several sizes (250k to 16M vertices by default).
//! Both run as processes, as they would in a pipeline, under `/usr/bin/time`:
//! wall time, CPU time (user + system, steadier on a shared machine) and
//! peak resident memory (the largest of the runs). The validator's own
//! measurement of `validateBytes` without Node start-up is kept too (the
//! rival's best case). Medians of several runs. A run that fails or passes
//! the time limit is recorded as such (how long it ran, what it said), not
//! retried. Writes `target/bench/lint/lint.csv` and draws the charts from
//! it, time and memory on log axes with a linear reference.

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
    /// Asset sizes, in vertices (about: the seams add copies).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "250000,1000000,4000000,16000000"
    )]
    sizes: Vec<usize>,
    /// Seconds a run may take before it is stopped and recorded as too slow.
    #[arg(long, default_value_t = 600)]
    timeout: u64,
    /// Folder holding `node_modules/gltf-validator`
    /// (`npm install --prefix target/bench/node gltf-validator`).
    #[arg(long, default_value = "target/bench/node")]
    node_prefix: PathBuf,
}

/// A character-like test asset: a bumpy grid of quads with UVs, split along
/// every fourth column (UV seams: the copies carry the next UV island's
/// coordinates), painted with tapering A, with normals; about `vertices`
/// vertices.
fn asset(vertices: usize) -> NewAsset {
    // A quarter of the columns are copied for the seams.
    let side = ((vertices as f64 / 1.25).sqrt() as usize).max(2);
    let capacity = side * side * 5 / 4;
    let mut positions = Vec::with_capacity(capacity);
    let mut colors = Vec::with_capacity(capacity);
    let mut normals = Vec::with_capacity(capacity);
    let mut uvs = Vec::with_capacity(capacity);
    for y in 0..side {
        for x in 0..side {
            let (u, v) = (x as f32 / side as f32, y as f32 / side as f32);
            positions.push([u, v, 0.05 * (u * 20.0).sin() * (v * 20.0).cos()]);
            normals.push([0.0, 0.0, 1.0]);
            colors.push([1.0, 0.5, 0.0, 0.4 + 0.2 * u]);
            uvs.push([u, v]);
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
                        uvs.push([uvs[v][0] + 0.5, uvs[v][1]]);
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
            texcoords: vec![uvs],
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
    /// Why it failed (exit status and its last words), if it did.
    pub(crate) failure: Option<String>,
}

/// Runs `program args` under `/usr/bin/time`, stopped after `timeout_s`
/// seconds. Exit codes 0 and 1 (findings) are success.
pub(crate) fn timed(program: &Path, args: &[&str], timeout_s: u64) -> Result<Run> {
    let start = Instant::now();
    let out = Command::new("/usr/bin/time")
        .arg("-f")
        .arg("celbench %x %M %U %S")
        .arg("timeout")
        .arg("--signal=KILL")
        .arg(timeout_s.to_string())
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
    let [code, peak, user, system] = fields[..] else {
        bail!("no figures from /usr/bin/time: {stderr}");
    };
    let failure = match code as i32 {
        0 | 1 => None,
        137 => Some(format!("stopped after the {timeout_s} s limit")),
        code => {
            let said = stderr
                .lines()
                .filter(|l| !l.starts_with("celbench ") && !l.trim().is_empty())
                .find(|l| l.contains("FATAL") || l.contains("rror"))
                .or_else(|| stderr.lines().find(|l| !l.trim().is_empty()))
                .unwrap_or("")
                .trim();
            Some(format!("exit {code}: {said}"))
        }
    };
    Ok(Run {
        wall_ms,
        cpu_ms: (user + system) * 1e3,
        peak_kib: peak as u64,
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        failure,
    })
}

/// The runs of one method on one file: medians, the largest peak, and the
/// failure if a run failed (then there is only that run).
#[derive(Default)]
struct Measured {
    wall: Vec<f64>,
    cpu: Vec<f64>,
    /// The validator's own `validateBytes` time.
    own: Vec<f64>,
    peak_kib: u64,
    failure: Option<(String, f64)>,
}

impl Measured {
    fn add(&mut self, run: &Run) {
        self.wall.push(run.wall_ms);
        self.cpu.push(run.cpu_ms);
        self.peak_kib = self.peak_kib.max(run.peak_kib);
        if let Some(why) = &run.failure {
            self.failure = Some((why.clone(), run.wall_ms));
        }
    }

    fn peak_mib(&self) -> f64 {
        self.peak_kib as f64 / 1024.0
    }

    /// The CSV row of `method` (empty figures, and the reason, for a failure).
    fn row(&self, vertices: usize, method: &str, file_mib: f64) -> String {
        match &self.failure {
            None => format!(
                "{vertices},{method},{:.1},{:.1},{:.1},{file_mib:.2},\n",
                median(&self.wall),
                median(&self.cpu),
                self.peak_mib()
            ),
            // The note is the last column and holds no comma, so the
            // plain CSV reader of the charts splits it correctly.
            Some((why, ms)) => format!(
                "{vertices},{method},,,,{file_mib:.2},failed after {:.0} ms (peak {:.0} MiB): {}\n",
                ms,
                self.peak_mib(),
                why.replace([',', '"'], ";")
            ),
        }
    }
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
    let validator_env = format!(
        "GLTF_VALIDATOR={}",
        validator_path.to_str().context("path")?
    );
    let script = script.to_str().context("path")?;

    let mut csv = crate::csv::LINT.header();
    let mut summary = Vec::new();
    for &vertices in &args.sizes {
        let file = out_dir.join(format!("grid_{vertices}.glb"));
        let asset = asset(vertices);
        let real_vertices = asset.meshes[0].positions.len();
        write_new_asset(&asset, &file)?;
        drop(asset);
        let file_mib = std::fs::metadata(&file)?.len() as f64 / (1024.0 * 1024.0);
        let file_str = file.to_str().context("path")?;
        let (mut celkit_runs, mut validator_runs) = (Measured::default(), Measured::default());
        for _ in 0..args.runs.max(1) {
            if celkit_runs.failure.is_none() {
                let run = timed(
                    &celkit,
                    &["lint", file_str, "--format", "json"],
                    args.timeout,
                )?;
                celkit_runs.add(&run);
            }
            if validator_runs.failure.is_none() {
                let run = timed(
                    node,
                    &[&validator_env, "node", script, file_str],
                    args.timeout,
                )?;
                validator_runs.add(&run);
                if run.failure.is_none() {
                    let report: serde_json::Value = serde_json::from_str(run.stdout.trim())
                        .with_context(|| format!("validator output: {}", run.stdout))?;
                    validator_runs
                        .own
                        .push(report["ms"].as_f64().context("validator ms")?);
                }
            }
        }
        csv.push_str(&celkit_runs.row(real_vertices, "celkit lint", file_mib));
        csv.push_str(&validator_runs.row(real_vertices, "gltf-validator", file_mib));
        if validator_runs.failure.is_none() {
            csv.push_str(&format!(
                "{real_vertices},gltf-validator validateBytes only,{:.1},,,{file_mib:.2},\n",
                median(&validator_runs.own)
            ));
        }
        csv.push_str(&format!(
            "{real_vertices},memory budget (1.5 × file),,,{:.1},{file_mib:.2},\n",
            1.5 * file_mib
        ));
        summary.push(describe(
            real_vertices,
            file_mib,
            &celkit_runs,
            &validator_runs,
        ));
    }
    let csv_path = out_dir.join("lint.csv");
    crate::csv::write(&csv_path, &crate::csv::LINT, &csv)?;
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
        let chart = Chart {
            title,
            x: "vertices",
            y,
            series: "method",
            log_x: true,
            log_y: true,
        };
        chart::draw_with_linear(&csv_path, &chart, Some("celkit lint"), &out_dir.join(name))?;
    }
    println!("machine: {}", machine());
    for line in summary {
        println!("{line}");
    }
    println!("CSV and charts in {}", out_dir.display());
    Ok(())
}

/// One line of the printed summary.
fn describe(vertices: usize, file_mib: f64, celkit: &Measured, validator: &Measured) -> String {
    let head = format!("{vertices} vertices ({file_mib:.1} MiB):");
    let Some((cw, cc)) = celkit
        .failure
        .is_none()
        .then(|| (median(&celkit.wall), median(&celkit.cpu)))
    else {
        let (why, ms) = celkit.failure.as_ref().map_or(("", 0.0), |(w, m)| (w, *m));
        return format!("{head} celkit FAILED after {ms:.0} ms: {why}");
    };
    let ours = format!(
        "celkit wall {cw:.0} ms, CPU {cc:.0} ms, peak {:.0} MiB = {:.2}× the file",
        celkit.peak_mib(),
        celkit.peak_mib() / file_mib
    );
    match &validator.failure {
        Some((why, ms)) => format!(
            "{head} {ours}; validator failed after {ms:.0} ms (peak {:.0} MiB): {why}",
            validator.peak_mib()
        ),
        None => {
            let (vw, vc, vo) = (
                median(&validator.wall),
                median(&validator.cpu),
                median(&validator.own),
            );
            format!(
                "{head} {ours}; validator wall {vw:.0} ms ({:.1}×; validateBytes alone {vo:.0} ms, {:.1}×), CPU {vc:.0} ms ({:.1}×), peak {:.0} MiB",
                vw / cw,
                vo / cw,
                vc / cc,
                validator.peak_mib()
            )
        }
    }
}
