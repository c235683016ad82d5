//! `celkit pack`: separate maps into one channel-packed RGBA PNG, from flags
//! or from a job file of many packs run in parallel.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Result};
use cel_texpack::{
    pack_files, parse_slot_file, read_job_file, Compression, Depth, PackJob, PackOptions, Preset,
    ResizeFilter, SlotInput, CHANNELS,
};

use super::presets::Presets;
use crate::cache::{Done, Reads, Units};
use crate::common::{self, FileStatus};
use crate::guard;
use crate::invocation::BuildArgs;
use crate::limits::MemoryArg;

/// `celkit pack` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit pack --preset ggxrd-ilm --r spec.png --g shadow.png --b ease.png --a lines.png -o ilm.png
  celkit pack --preset orm --r ao.png --g rough.png --b metal.png -o orm.png --depth 16
  celkit pack --preset unity-mask --r metal.png --g ao.png --const b=1 --a rough.png -o mask.png
  celkit pack --preset ggxrd-ilm --r maps.png:r --g maps.png:g --b maps.png:b --const a=1 -o ilm.png
  celkit pack --job packs.json --jobs 4

A slot is FILE or FILE:CHANNEL (r, g, b, a, luma; default: the preset's source channel).
Presets: ggxrd-ilm, orm, unity-mask, mra, rma, or a preset JSON file.
Exit codes: 0 packed, 2 an input could not be read or packed (no output written).")]
pub struct PackArgs {
    /// Preset: a built-in name, a preset JSON file, or a preset of celkit.toml's
    /// `pack.preset-dirs` (default: celkit.toml's `pack.preset`).
    #[arg(long, value_name = "NAME|FILE")]
    preset: Option<String>,
    /// Source of the output's red channel.
    #[arg(long, value_name = "FILE[:CH]")]
    r: Option<String>,
    /// Source of the output's green channel.
    #[arg(long, value_name = "FILE[:CH]")]
    g: Option<String>,
    /// Source of the output's blue channel.
    #[arg(long, value_name = "FILE[:CH]")]
    b: Option<String>,
    /// Source of the output's alpha channel.
    #[arg(long, value_name = "FILE[:CH]")]
    a: Option<String>,
    /// A constant for a slot, CH=VALUE with VALUE in [0, 1] (repeatable).
    #[arg(long = "const", value_name = "CH=VALUE")]
    constants: Vec<String>,
    /// Resample inputs of another size to the first input's size with this filter
    /// (nearest, triangle, catmull-rom, lanczos3); without it sizes must match.
    #[arg(long, value_name = "FILTER", value_parser = |s: &str| ResizeFilter::parse(s).ok_or(format!("unknown filter `{s}`")))]
    resize: Option<ResizeFilter>,
    /// Output bit depth, 8 or 16 (default: 16 when any input is 16-bit, else 8).
    #[arg(long, value_parser = super::parse_depth)]
    depth: Option<Depth>,
    /// PNG compression: fastest, fast, balanced, high.
    #[arg(long, default_value = "fast", value_parser = super::parse_compression)]
    compression: Compression,
    /// The packed PNG.
    #[arg(
        short = 'o',
        long = "output",
        value_name = "FILE",
        required_unless_present = "job"
    )]
    output: Option<PathBuf>,
    /// A job file listing many packs (JSON, see the README).
    #[arg(long, value_name = "FILE", conflicts_with_all = ["preset", "r", "g", "b", "a", "constants", "output"])]
    job: Option<PathBuf>,
    /// Packs run at once (0: one per core).
    #[arg(long, short = 'j', default_value_t = 0)]
    jobs: usize,
    /// Allow the output to replace one of the inputs.
    #[arg(long)]
    overwrite: bool,
    #[command(flatten)]
    memory: MemoryArg,
    #[command(flatten)]
    build: BuildArgs,
}

/// `celkit pack`.
pub fn pack(args: PackArgs) -> Result<ExitCode> {
    let mut jobs = match &args.job {
        Some(file) => {
            guard::reading_input(file);
            read_job_file(file).map_err(|e| anyhow!(e))?
        }
        None => vec![job_from_flags(&args)?],
    };
    for job in &mut jobs {
        job.options.limits.memory = args.memory.max_memory;
        if let Some(preset) = &job.preset_file {
            guard::reading(preset);
        }
    }
    // Every input of every pack is noted before any pack writes, and no two
    // packs may share an output.
    for (i, job) in jobs.iter().enumerate() {
        common::refuse_outputs_over(&slot_files(job), &[], args.overwrite)?;
        let same = |other: &PackJob| guard::same_output(&other.output, &job.output);
        if let Some(earlier) = jobs[..i].iter().find(|o| same(o)) {
            bail!(
                "two packs write {} (also written as {}): give each pack its own output",
                job.output.display(),
                earlier.output.display()
            );
        }
    }
    let units = Units::new(&[], &[])?;
    let progress = crate::progress::Progress::new("pack", jobs.len());
    let results = common::run_parallel(&jobs, args.jobs, |job| {
        let files = slot_files(job);
        // The job as resolved (preset, slots, options, output) keys it, so
        // editing one pack of a job file leaves the others cached.
        let result = units.run(
            &files,
            &[format!("{job:?}")],
            || {
                let preset = job.preset_file.iter().cloned();
                Reads::Listed(
                    files
                        .iter()
                        .map(|p| p.to_path_buf())
                        .chain(preset)
                        .collect(),
                )
            },
            || {
                run_job(job, args.compression)?;
                Ok(Done {
                    value: (),
                    wrote: vec![job.output.clone()],
                })
            },
        );
        progress.tick();
        result.map(|_| ())
    });
    progress.finish();
    units.finish();
    let mut statuses = Vec::new();
    for (job, result) in jobs.iter().zip(results) {
        match result {
            Ok(()) => {
                info!("celkit: wrote {}", job.output.display());
                statuses.push((job.output.clone(), FileStatus::Ok));
            }
            Err(error) => {
                log!("celkit: error: {error:#}");
                statuses.push((job.output.clone(), FileStatus::Unreadable));
            }
        }
    }
    Ok(common::summarise(&statuses))
}

/// The files a pack reads.
fn slot_files(job: &PackJob) -> Vec<&Path> {
    job.inputs
        .iter()
        .filter_map(|i| match i {
            Some(SlotInput::File { path, .. }) => Some(path.as_path()),
            _ => None,
        })
        .collect()
}

fn run_job(job: &PackJob, compression: Compression) -> Result<()> {
    guard::check_output(&job.output)?;
    let pixels = pack_files(&job.preset, &job.inputs, &job.options)
        .map_err(|e| anyhow!("packing {}: {e}", job.output.display()))?;
    super::write_png(&job.output, &pixels, compression)
}

fn job_from_flags(args: &PackArgs) -> Result<PackJob> {
    let presets = Presets::new(args.preset.as_deref(), None)?;
    let preset = presets.top_level()?.ok_or_else(|| {
        anyhow!("no preset: give --preset NAME|FILE, or `preset` under [pack] in celkit.toml")
    })?;
    let preset_file = presets.file_of(&preset);
    let mut inputs: [Option<SlotInput>; 4] =
        [&args.r, &args.g, &args.b, &args.a].map(|s| s.as_deref().map(parse_slot_file));
    for pair in &args.constants {
        let (ch, value) = pair
            .split_once('=')
            .ok_or_else(|| anyhow!("--const {pair}: expected CH=VALUE, e.g. a=1"))?;
        let index = CHANNELS
            .iter()
            .position(|c| ch.len() == 1 && ch.starts_with(*c))
            .ok_or_else(|| anyhow!("--const {pair}: the channel is r, g, b or a"))?;
        let value: f32 = value
            .trim()
            .parse()
            .ok()
            .filter(|v: &f32| (0.0..=1.0).contains(v))
            .ok_or_else(|| anyhow!("--const {pair}: the value is a number in [0, 1]"))?;
        if inputs[index].is_some() {
            bail!("--const {pair}: slot {ch} already has an input");
        }
        inputs[index] = Some(SlotInput::Constant(value));
    }
    Ok(PackJob {
        preset: Preset::clone(&preset),
        preset_file,
        inputs,
        options: PackOptions {
            resize: args.resize,
            depth: args.depth,
            ..PackOptions::default()
        },
        output: args.output.clone().expect("clap requires -o without --job"),
    })
}
