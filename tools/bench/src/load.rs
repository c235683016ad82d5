//! `load` area: `Scene::load` (read + decode of every attribute) of
//! generated grid assets against the `gltf` crate reading the same GLB and
//! decoding the same attributes with its readers, and plain `fs::read` as
//! the floor. Throughput is MB/s of buffer data (median of several runs);
//! peak memory is the VmHWM of a child process that does one load.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use cel_scene::{synthetic_grid, write_new_asset, Scene};

use crate::chart::{self, Chart};
use crate::stats::{machine, time_ms};

/// `cel-bench load` arguments.
#[derive(clap::Args)]
#[command(
    after_help = "Example:\n  cargo run --release -p cel-bench -- load --sizes 10000,1000000 --runs 5"
)]
pub struct LoadArgs {
    /// Vertex counts of the generated grid assets.
    #[arg(long, value_delimiter = ',', default_value = "10000,100000,1000000")]
    sizes: Vec<usize>,
    /// Timed runs per method and size; the median is reported.
    #[arg(long, default_value_t = 5)]
    runs: usize,
    /// Output folder for the assets, the CSV and the chart.
    #[arg(long, default_value = "target/bench/load")]
    out: PathBuf,
    /// Internal: do one load with METHOD of FILE in this process and print its peak memory.
    #[arg(long, hide = true, num_args = 2, value_names = ["METHOD", "FILE"])]
    child: Option<Vec<String>>,
}

const METHODS: &[&str] = &["celkit", "gltf-crate", "fs-read"];

/// Reads and decodes `path` with the `gltf` crate: positions, normals,
/// every UV set and colour set, indices, into owned vectors.
fn gltf_crate_load(path: &Path) -> Result<usize> {
    let bytes = std::fs::read(path)?;
    let gltf = gltf::Gltf::from_slice(&bytes)?;
    let blob = gltf.blob.as_deref().context("no BIN chunk")?;
    let mut kept = 0usize;
    for mesh in gltf.meshes() {
        for prim in mesh.primitives() {
            let reader = prim.reader(|_| Some(blob));
            let positions: Vec<[f32; 3]> = reader.read_positions().context("positions")?.collect();
            let normals: Vec<[f32; 3]> = reader
                .read_normals()
                .map(|n| n.collect())
                .unwrap_or_default();
            let mut uvs = Vec::new();
            for set in 0.. {
                match reader.read_tex_coords(set) {
                    Some(t) => uvs.push(t.into_f32().collect::<Vec<[f32; 2]>>()),
                    None => break,
                }
            }
            let colours: Vec<[f32; 4]> = reader
                .read_colors(0)
                .map(|c| c.into_rgba_f32().collect())
                .unwrap_or_default();
            let indices: Vec<u32> = reader
                .read_indices()
                .map(|i| i.into_u32().collect())
                .unwrap_or_default();
            kept += positions.len() + normals.len() + uvs.len() + colours.len() + indices.len();
            std::hint::black_box((&positions, &normals, &uvs, &colours, &indices));
        }
    }
    Ok(kept)
}

fn run_method(method: &str, path: &Path) -> Result<()> {
    match method {
        "celkit" => {
            std::hint::black_box(Scene::load(path)?);
        }
        "gltf-crate" => {
            std::hint::black_box(gltf_crate_load(path)?);
        }
        "fs-read" => {
            std::hint::black_box(std::fs::read(path)?);
        }
        other => bail!("unknown method {other}"),
    }
    Ok(())
}

/// Peak resident memory of this process so far, in KiB (Linux `VmHWM`).
fn vm_hwm_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn child(method: &str, file: &str) -> Result<()> {
    let before = vm_hwm_kib().context("no /proc/self/status")?;
    run_method(method, Path::new(file))?;
    let after = vm_hwm_kib().context("no /proc/self/status")?;
    println!("{before} {after}");
    Ok(())
}

/// (peak, peak added by the load) in MiB, measured in a fresh child process.
fn peak_memory(method: &str, path: &Path) -> Result<(f64, f64)> {
    let out = Command::new(std::env::current_exe()?)
        .arg("load")
        .arg("--child")
        .arg(method)
        .arg(path)
        .output()?;
    if !out.status.success() {
        bail!(
            "memory child failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let text = String::from_utf8(out.stdout)?;
    let mut it = text.split_whitespace().map(|v| v.parse::<f64>());
    let (Some(Ok(before)), Some(Ok(after))) = (it.next(), it.next()) else {
        bail!("memory child printed {text:?}");
    };
    Ok((after / 1024.0, (after - before) / 1024.0))
}

/// Runs the area.
pub fn run(args: LoadArgs) -> Result<()> {
    if let Some(c) = &args.child {
        return child(&c[0], &c[1]);
    }
    std::fs::create_dir_all(&args.out)?;
    let mut csv = crate::csv::LOAD.header();
    println!("machine: {}", machine());
    for &vertices in &args.sizes {
        let path = args.out.join(format!("grid_{vertices}.glb"));
        write_new_asset(&synthetic_grid(vertices), &path)?;
        let buffer_mb = Scene::load(&path)?.buffer_len(0) as f64 / 1e6;
        let mut celkit_ms = f64::NAN;
        for &method in METHODS {
            run_method(method, &path)?; // warm the page cache
            let ms = time_ms(args.runs, || {
                run_method(method, &path).expect("loaded once already")
            });
            let (peak, added) = peak_memory(method, &path)?;
            let mbps = buffer_mb / (ms / 1e3);
            let ratio = added * 1.048_576 / buffer_mb;
            if method == "celkit" {
                celkit_ms = ms;
            }
            println!(
                "{vertices:>8} vertices {method:<10} {buffer_mb:7.1} MB  {ms:8.2} ms  {mbps:7.0} MB/s  peak {peak:6.1} MiB (+{added:.1}, {ratio:.2}x buffer)  celkit speed-up {:.2}x",
                ms / celkit_ms
            );
            csv.push_str(&format!("{vertices},{method},{buffer_mb:.3},{ms:.3},{mbps:.1},{peak:.1},{added:.1},{ratio:.3}\n"));
        }
    }
    let csv_path = args.out.join("load.csv");
    crate::csv::write(&csv_path, &crate::csv::LOAD, &csv)?;
    let chart_path = args.out.join("load_throughput.svg");
    chart::draw(
        &csv_path,
        &Chart {
            title: "glTF load + decode throughput (MB/s of buffer data)",
            x: "vertices",
            y: "mb_per_s",
            series: "method",
            log_x: true,
            log_y: false,
        },
        &chart_path,
    )?;
    println!("wrote {} and {}", csv_path.display(), chart_path.display());
    Ok(())
}
