//! Bench area `cache`: `celkit --cache DIR` on every valid model of the
//! shared assets, lint then render, against the same two commands without a
//! cache in the same run. Each repetition lays out a fresh copy of the
//! models and times four runs: without a cache, the first run with an empty
//! cache (every model runs and is stored), the second with nothing changed
//! (every model restored), and one after a texture that eight models share
//! changed (those eight run again). Medians of the repetitions go to
//! `target/bench/cache/cache.csv`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{bail, ensure, Context, Result};

use crate::stats::{machine, median};

/// `cel-bench cache` arguments.
#[derive(clap::Args)]
pub struct CacheArgs {
    /// Repetitions (the median of each run is kept).
    #[arg(long, default_value_t = 5)]
    runs: usize,
    /// The shared assets folder (with `models/`).
    #[arg(long, default_value = "../shared/assets")]
    assets: PathBuf,
    /// The celkit binary (default: beside this one).
    #[arg(long)]
    celkit: Option<PathBuf>,
    /// Render size of each model.
    #[arg(long, default_value = "512x512")]
    size: String,
}

/// The texture the eight `Mesh_PrimitivesUV_0{1..8}` models share.
const SHARED_TEXTURE: &str = "AssetGenerator_Mesh_PrimitivesUV/Textures/BaseColor_Plane.png";

/// Copies `from` into `to`, folders and all.
fn copy_tree(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let entry = entry?;
        let target = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_tree(&entry.path(), &target)?;
        } else {
            std::fs::copy(entry.path(), &target)?;
        }
    }
    Ok(())
}

/// Lint and render of `models/` in `dir` (with `--cache cache` when
/// `cached`); the wall time in seconds and the cache's hits and runs.
fn lint_and_render(celkit: &Path, dir: &Path, size: &str, cached: bool) -> Result<(f64, usize)> {
    let cache: &[&str] = if cached { &["--cache", "cache"] } else { &[] };
    let commands: [Vec<&str>; 2] = [
        ["lint", "models", "--format", "json", "-o", "lint.json"].to_vec(),
        ["render", "models", "-o", "renders", "--size", size].to_vec(),
    ];
    let start = Instant::now();
    let mut hits = 0;
    for args in commands {
        let out = Command::new(celkit)
            .args(&args)
            .args(cache)
            .current_dir(dir)
            .output()
            .with_context(|| format!("cannot run {}", celkit.display()))?;
        let code = out.status.code().unwrap_or(-1);
        let stderr = String::from_utf8_lossy(&out.stderr);
        ensure!(code <= 1, "celkit {args:?} exited {code}: {stderr}");
        hits += stderr
            .lines()
            .filter(|l| l.ends_with(": cache hit"))
            .count();
    }
    Ok((start.elapsed().as_secs_f64(), hits))
}

/// Changes one texel of the PNG at `path` (another file, still an image).
fn change_texel(path: &Path) -> Result<()> {
    let mut image = image::open(path)?.to_rgba8();
    image.get_pixel_mut(0, 0).0[0] ^= 0x40;
    image.save(path)?;
    Ok(())
}

/// `cel-bench cache`.
pub fn run(args: CacheArgs) -> Result<()> {
    let celkit = match args.celkit {
        Some(path) => path,
        None => std::env::current_exe()?.with_file_name("celkit"),
    };
    if !celkit.exists() {
        bail!(
            "{}: build celkit first (`cargo build --release`)",
            celkit.display()
        );
    }
    let models = args.assets.join("models");
    if !models.is_dir() {
        bail!("{}: the shared assets are not there", models.display());
    }
    let names = [
        "no cache",
        "first run (empty cache)",
        "second run (nothing changed)",
        "one texture changed",
    ];
    let mut times: [Vec<f64>; 4] = Default::default();
    let mut hits = [0usize; 4];
    for run in 0..args.runs {
        let temp = tempfile::tempdir()?;
        let dir = temp.path();
        copy_tree(&models, &dir.join("models"))?;
        for (i, name) in names.iter().enumerate() {
            if i == 3 {
                change_texel(&dir.join("models").join(SHARED_TEXTURE))?;
            }
            let (seconds, hit) = lint_and_render(&celkit, dir, &args.size, i > 0)?;
            eprintln!(
                "run {}: {name}: {seconds:.2} s, {hit} cache hit(s)",
                run + 1
            );
            times[i].push(seconds);
            hits[i] = hit;
        }
    }
    let medians: Vec<f64> = times.iter().map(|t| median(t)).collect();
    let out_dir = PathBuf::from("target/bench/cache");
    std::fs::create_dir_all(&out_dir)?;
    let mut csv = String::from("run,median_s,min_s,max_s,cache_hits,ratio_to_first\n");
    println!(
        "celkit lint + render of {} with --size {} ({} repetitions, {})",
        models.display(),
        args.size,
        args.runs,
        machine()
    );
    println!("| run | median | range | cache hits | of the first run |");
    println!("|---|---|---|---|---|");
    for (i, name) in names.iter().enumerate() {
        let (min, max) = times[i]
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &t| (a.min(t), b.max(t)));
        let ratio = medians[i] / medians[1];
        csv.push_str(&format!(
            "{name},{:.3},{min:.3},{max:.3},{},{ratio:.4}\n",
            medians[i], hits[i]
        ));
        println!(
            "| {name} | {:.2} s | {min:.2}–{max:.2} s | {} | {:.1} % |",
            medians[i],
            hits[i],
            ratio * 100.0
        );
    }
    std::fs::write(out_dir.join("cache.csv"), csv)?;
    Ok(())
}
