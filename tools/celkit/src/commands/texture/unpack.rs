//! `celkit unpack`: a channel-packed texture into one greyscale PNG per
//! channel, named by the preset's slots.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, Result};
use cel_texpack::{read_image, unpack as split, Compression, Depth, Preset, ReadLimits};

use super::presets::Presets;
use super::IMAGE_EXTENSIONS;
use crate::batch_outputs;
use crate::cache::{Done, Reads, Units};
use crate::common::{self, FileStatus};
use crate::guard;
use crate::invocation::BuildArgs;
use crate::limits::MemoryArg;

/// `celkit unpack` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit unpack ilm.png --preset ggxrd-ilm -o maps/
      writes maps/specular.png, shadow.png, ease.png, lines.png
  celkit unpack textures/ --preset orm -o maps/ --jobs 4
      several inputs: maps/<input name>/<slot>.png

Inverted slots are inverted back (unity-mask writes roughness.png), so unpacking a pack
returns its inputs' samples bit for bit. Exit codes: 0 written, 2 an input could not be read.")]
pub struct UnpackArgs {
    /// Packed textures, or folders of them.
    #[arg(required = true)]
    paths: Vec<PathBuf>,
    /// Preset: a built-in name, a preset JSON file, or a preset of celkit.toml's
    /// `pack.preset-dirs` (default: celkit.toml's `pack.preset`).
    #[arg(long, value_name = "NAME|FILE")]
    preset: Option<String>,
    /// Output folder.
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    output: PathBuf,
    /// Bit depth of the maps, 8 or 16 (default: the packed texture's).
    #[arg(long, value_parser = super::parse_depth)]
    depth: Option<Depth>,
    /// PNG compression: fastest, fast, balanced, high.
    #[arg(long, default_value = "fast", value_parser = super::parse_compression)]
    compression: Compression,
    /// Files unpacked at once (0: one per core).
    #[arg(long, short = 'j', default_value_t = 0)]
    jobs: usize,
    /// Allow an output to replace one of the inputs.
    #[arg(long)]
    overwrite: bool,
    #[command(flatten)]
    memory: MemoryArg,
    #[command(flatten)]
    build: BuildArgs,
}

/// `celkit unpack`.
pub fn unpack(args: UnpackArgs) -> Result<ExitCode> {
    let presets = Presets::new(args.preset.as_deref(), None)?;
    let files = common::collect_inputs(&args.paths, IMAGE_EXTENSIONS)?;
    let inputs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    common::refuse_outputs_over(&inputs, &[], args.overwrite)?;
    // One texture: its maps in the folder; several: a folder per texture,
    // mirroring where the textures are.
    let dirs = if files.len() > 1 {
        batch_outputs::mirrored_outputs(&files, &args.paths, &args.output, |rel| {
            rel.with_extension("")
        })?
    } else {
        vec![args.output.clone()]
    };
    let jobs: Vec<(&PathBuf, &PathBuf)> = files.iter().zip(&dirs).collect();
    let preset_files = presets.files();
    let units = Units::new(
        &["paths", "output"],
        &preset_files
            .iter()
            .map(PathBuf::as_path)
            .collect::<Vec<_>>(),
    )?;
    let progress = crate::progress::Progress::new("unpack", files.len());
    let results = common::run_parallel(&jobs, args.jobs, |(path, dir)| {
        let limits = args.memory.read_limits();
        let result = units.run(
            &[path],
            &[dir.display().to_string()],
            || Reads::Listed(vec![path.to_path_buf()]),
            || {
                let preset = presets.for_file(path)?;
                let wrote = unpack_file(path, dir, &preset, args.depth, args.compression, limits)?;
                Ok(Done { value: (), wrote })
            },
        );
        progress.tick();
        result.map(|done| done.wrote)
    });
    progress.finish();
    units.finish();
    let mut statuses = Vec::new();
    for (path, result) in files.iter().zip(results) {
        match result {
            Ok(written) => {
                for file in written {
                    info!("celkit: wrote {}", file.display());
                }
                statuses.push((path.clone(), FileStatus::Ok));
            }
            Err(error) => {
                log!("celkit: error: {error:#}");
                statuses.push((path.clone(), FileStatus::Unreadable));
            }
        }
    }
    Ok(common::summarise(&statuses))
}

/// Unpacks `path` by `preset` into `dir`/`<slot>.png`.
pub fn unpack_file(
    path: &Path,
    dir: &Path,
    preset: &Preset,
    depth: Option<Depth>,
    compression: Compression,
    limits: ReadLimits,
) -> Result<Vec<PathBuf>> {
    let decoded = read_image(path, limits).map_err(|e| anyhow!(e))?;
    let maps = split(&decoded.raster, preset, depth, path).map_err(|e| anyhow!(e))?;
    // Encode everything first, so a failure writes nothing.
    let mut outputs = Vec::new();
    for map in &maps {
        let out = dir.join(format!("{}.png", map.name));
        guard::check_output(&out)?;
        let bytes = cel_texpack::encode_png(&map.pixels, compression)
            .map_err(|e| anyhow!("{}: {e}", out.display()))?;
        outputs.push((out, bytes));
    }
    let mut written = Vec::new();
    for (out, bytes) in outputs {
        common::write_atomic(&out, &bytes)?;
        written.push(out);
    }
    Ok(written)
}
