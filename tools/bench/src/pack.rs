//! Bench area `pack`: celkit's channel packing against ImageMagick in the
//! same run. Four greyscale PNGs (painted-mask-like content, built here with
//! a fixed seed) are packed into one RGBA PNG by both, at several sizes; the
//! decoded texels must be identical. celkit is timed twice: in-process
//! (decode, pack, encode, write) and as the `celkit pack` process when the
//! binary is found, which is the fair comparison with the `convert` process.
//! A second table measures each PNG compression level: time and size.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, ensure, Context, Result};
use cel_texpack::{
    encode_png, pack_files, ChannelLayout, Compression, Depth, PackOptions, Pixels, Preset,
    SlotInput,
};

use crate::chart::{self, Chart};
use crate::stats::{machine, time_ms};

/// `cel-bench pack` arguments.
#[derive(clap::Args)]
pub struct PackArgs {
    /// Timed runs per measurement (the median is kept).
    #[arg(long, default_value_t = 5)]
    runs: usize,
    /// Texture sizes (square).
    #[arg(long, value_delimiter = ',', default_value = "512,1024,2048")]
    sizes: Vec<u32>,
    /// ImageMagick 6 `convert`.
    #[arg(long, default_value = "/usr/bin/convert")]
    convert: PathBuf,
    /// The celkit binary (default: beside this one).
    #[arg(long)]
    celkit: Option<PathBuf>,
}

/// The ImageMagick command of the comparison, after the input names.
const IM_ARGS: &[&str] = &[
    "-set",
    "colorspace",
    "sRGB",
    "-channel",
    "RGBA",
    "-combine",
    "-strip",
    "-define",
    "png:exclude-chunks=date,time",
    "-define",
    "png:color-type=6",
    "-depth",
    "8",
];

/// A painted-mask-like map: smooth gradients, soft blobs and a little noise
/// (for A: straight ink lines on paper), fixed by `seed`.
fn map(size: u32, seed: u32) -> Pixels {
    let mut bytes = Vec::with_capacity((size * size) as usize);
    for y in 0..size {
        for x in 0..size {
            let hash = (x.wrapping_mul(374_761_393)
                ^ y.wrapping_mul(668_265_263)
                ^ seed.wrapping_mul(2_246_822_519))
            .wrapping_mul(3_266_489_917)
                >> 30;
            let v = if seed == 3 {
                if x % 64 == 7 || y % 96 == 11 {
                    0
                } else {
                    255
                }
            } else {
                let fx = x as f32 / size as f32;
                let fy = y as f32 / size as f32;
                let wave = ((fx * (3 + seed) as f32 * std::f32::consts::TAU).sin()
                    * (fy * 5.0).cos()
                    * 0.5
                    + 0.5)
                    * 200.0;
                (wave as u32 + hash + seed * 20).min(255)
            };
            bytes.push(v as u8);
        }
    }
    Pixels {
        width: size,
        height: size,
        depth: Depth::Eight,
        layout: ChannelLayout::Grey,
        bytes,
    }
}

fn run_command(cmd: &mut Command) -> Result<()> {
    let out = cmd
        .output()
        .with_context(|| format!("cannot run {cmd:?}"))?;
    ensure!(
        out.status.success(),
        "{cmd:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    Ok(())
}

fn rgba8(path: &Path) -> Result<Vec<u8>> {
    Ok(image::open(path)
        .with_context(|| format!("{}", path.display()))?
        .to_rgba8()
        .into_raw())
}

/// `cel-bench pack`.
pub fn run(args: PackArgs) -> Result<()> {
    if !args.convert.exists() {
        bail!(
            "{}: ImageMagick not found (apt-get install imagemagick)",
            args.convert.display()
        );
    }
    let celkit_bin = args.celkit.clone().or_else(|| {
        let sibling = std::env::current_exe().ok()?.with_file_name("celkit");
        sibling.exists().then_some(sibling)
    });
    let dir = PathBuf::from("target/bench/pack");
    std::fs::create_dir_all(&dir)?;
    let preset = Preset::builtin("ggxrd-ilm").expect("built in");
    let mut speed = crate::csv::PACK_SPEED.header();
    let mut summary = Vec::new();
    for &size in &args.sizes {
        let names: Vec<PathBuf> = ["r", "g", "b", "a"]
            .iter()
            .map(|c| dir.join(format!("{c}_{size}.png")))
            .collect();
        for (seed, name) in names.iter().enumerate() {
            std::fs::write(
                name,
                encode_png(&map(size, seed as u32), Compression::Balanced)?,
            )?;
        }
        let ours = dir.join(format!("celkit_{size}.png"));
        let theirs = dir.join(format!("imagemagick_{size}.png"));
        let inputs: [Option<SlotInput>; 4] = std::array::from_fn(|i| {
            Some(SlotInput::File {
                path: names[i].clone(),
                source: None,
            })
        });
        let in_process = || -> Result<()> {
            let px = pack_files(&preset, &inputs, &PackOptions::default())?;
            std::fs::write(&ours, encode_png(&px, Compression::default())?)?;
            Ok(())
        };
        in_process()?;
        let lib_ms = time_ms(args.runs, || in_process().expect("packs"));
        let mut im = Command::new(&args.convert);
        im.args(&names).args(IM_ARGS).arg(&theirs);
        run_command(&mut im)?;
        let im_ms = time_ms(args.runs, || run_command(&mut im).expect("convert runs"));
        ensure!(
            rgba8(&ours)? == rgba8(&theirs)?,
            "{size}²: celkit and ImageMagick texels differ"
        );
        speed.push_str(&format!("imagemagick,{size},{im_ms:.2},1.00\n"));
        speed.push_str(&format!(
            "celkit (library),{size},{lib_ms:.2},{:.2}\n",
            im_ms / lib_ms
        ));
        let mut line = format!(
            "{size}²: ImageMagick {im_ms:.1} ms, celkit library {lib_ms:.1} ms ({:.1}×)",
            im_ms / lib_ms
        );
        if let Some(bin) = &celkit_bin {
            let bin_out = dir.join(format!("celkit_cli_{size}.png"));
            let mut ck = Command::new(bin);
            ck.args(["pack", "--preset", "ggxrd-ilm"]);
            for (flag, name) in ["--r", "--g", "--b", "--a"].iter().zip(&names) {
                ck.arg(flag).arg(name);
            }
            ck.arg("-o").arg(&bin_out);
            run_command(&mut ck)?;
            let cli_ms = time_ms(args.runs, || run_command(&mut ck).expect("celkit runs"));
            ensure!(
                rgba8(&bin_out)? == rgba8(&theirs)?,
                "{size}²: celkit pack and ImageMagick texels differ"
            );
            speed.push_str(&format!(
                "celkit pack (process),{size},{cli_ms:.2},{:.2}\n",
                im_ms / cli_ms
            ));
            line.push_str(&format!(
                ", celkit pack process {cli_ms:.1} ms ({:.1}×)",
                im_ms / cli_ms
            ));
        }
        line.push_str("; decoded texels identical");
        eprintln!("{line}");
        summary.push(line);
        if size == *args.sizes.iter().max().expect("sizes") {
            compression_table(
                &dir,
                &preset,
                &inputs,
                args.runs,
                size,
                std::fs::metadata(&theirs)?.len(),
            )?;
        }
    }
    let csv = dir.join("pack_speed.csv");
    crate::csv::write(&csv, &crate::csv::PACK_SPEED, &speed)?;
    chart::draw(
        &csv,
        &Chart {
            title: "pack four greyscale maps into RGBA: time",
            x: "size",
            y: "ms",
            series: "method",
            log_x: true,
            log_y: true,
        },
        &dir.join("pack_speed.svg"),
    )?;
    let mut text = format!(
        "machine: {}\nruns per point: {} (median)\n",
        machine(),
        args.runs
    );
    for line in summary {
        text.push_str(&line);
        text.push('\n');
    }
    std::fs::write(dir.join("summary.txt"), &text)?;
    print!("{text}");
    Ok(())
}

/// Encode time and file size of each compression level at one size.
fn compression_table(
    dir: &Path,
    preset: &Preset,
    inputs: &[Option<SlotInput>; 4],
    runs: usize,
    size: u32,
    imagemagick_bytes: u64,
) -> Result<()> {
    let px = pack_files(preset, inputs, &PackOptions::default())?;
    let mut csv = crate::csv::PACK_COMPRESSION.header();
    csv.push_str(&format!("imagemagick,{size},,{imagemagick_bytes}\n"));
    for level in Compression::ALL {
        let bytes = encode_png(&px, level)?.len();
        let ms = time_ms(runs, || {
            encode_png(&px, level).expect("encodes");
        });
        csv.push_str(&format!("{},{size},{ms:.2},{bytes}\n", level.name()));
        eprintln!(
            "{size}² {:>8}: encode {ms:7.1} ms, {bytes} bytes",
            level.name()
        );
    }
    crate::csv::write(
        &dir.join("pack_compression.csv"),
        &crate::csv::PACK_COMPRESSION,
        &csv,
    )?;
    Ok(())
}
