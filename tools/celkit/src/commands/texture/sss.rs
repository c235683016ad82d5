//! `celkit sss derive`: the SSS texture that reproduces a colour designer's
//! shadow colours under a given ambient light.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, Result};
use cel_report::render::{render, Format};
use cel_texpack::check::render_overlay;
use cel_texpack::{derive_sss, parse_hex_colour, read_image, Compression, SSS_RULES};

use crate::cache::{whole_run, Replay};
use crate::common;
use crate::invocation::BuildArgs;
use crate::limits::MemoryArg;

/// `celkit sss` subcommands.
#[derive(clap::Subcommand)]
pub enum SssCommand {
    /// Derive an SSS texture from base colours and designed shadow colours:
    /// SSS = shadow / (base × ambient), per channel in linear light.
    Derive(DeriveArgs),
}

/// `celkit sss derive` arguments.
#[derive(clap::Args)]
#[command(after_help = "Example:
  celkit sss derive --base base.png --shadow design.png --ambient '#8080a0' -o sss.png --overlay clamped.png

Base, shadow design and SSS are sRGB colour images; the ambient is an sRGB #rrggbb colour.
Where the design is brighter than base × ambient the SSS is clamped to 1 and reported
(SSS_OUT_OF_RANGE, red in the overlay).
Exit codes: 0 written, 1 written but some texels clamped, 2 an input could not be read.")]
pub struct DeriveArgs {
    /// Base colour texture (sRGB).
    #[arg(long, value_name = "FILE")]
    base: PathBuf,
    /// The colour designer's shadow colours (sRGB), the size of the base.
    #[arg(long, value_name = "FILE")]
    shadow: PathBuf,
    /// Ambient light colour, sRGB #rrggbb.
    #[arg(long, value_name = "#RRGGBB")]
    ambient: String,
    /// The SSS texture (RGB PNG, 8-bit, sRGB-encoded).
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: PathBuf,
    /// Write a PNG marking the clamped texels.
    #[arg(long, value_name = "FILE")]
    overlay: Option<PathBuf>,
    /// Findings format.
    #[arg(long, default_value = "human", value_parser = |s: &str| s.parse::<Format>())]
    format: Format,
    /// Allow the output to replace an input.
    #[arg(long)]
    overwrite: bool,
    #[command(flatten)]
    memory: MemoryArg,
    #[command(flatten)]
    build: BuildArgs,
}

/// `celkit sss`.
pub fn sss(cmd: SssCommand) -> Result<ExitCode> {
    match cmd {
        SssCommand::Derive(args) => derive(args),
    }
}

fn derive(args: DeriveArgs) -> Result<ExitCode> {
    let ambient = parse_hex_colour(&args.ambient).ok_or_else(|| {
        anyhow!(
            "--ambient {}: expected an sRGB colour #rrggbb",
            args.ambient
        )
    })?;
    let inputs = [args.base.as_path(), args.shadow.as_path()];
    let outputs: Vec<&Path> = std::iter::once(args.output.as_path())
        .chain(args.overlay.as_deref())
        .collect();
    common::refuse_outputs_over(&inputs, &outputs, args.overwrite)?;
    whole_run(&inputs, &[], || derive_files(&args, ambient))
}

/// Derives and writes the texture (and overlay); what it prints is the replay.
fn derive_files(args: &DeriveArgs, ambient: [f32; 3]) -> Result<Replay> {
    let inputs = [args.base.as_path(), args.shadow.as_path()];
    let mut said = Vec::new();
    let base = read_image(&args.base, args.memory.read_limits()).map_err(|e| anyhow!(e))?;
    let shadow = read_image(&args.shadow, args.memory.read_limits()).map_err(|e| anyhow!(e))?;
    let uri = args.output.display().to_string();
    let result =
        derive_sss(&base.raster, &shadow.raster, ambient, inputs, &uri).map_err(|e| anyhow!(e))?;
    super::write_png(&args.output, &result.pixels, Compression::default())?;
    said.push(format!("celkit: wrote {}", args.output.display()));
    if let Some(overlay) = &args.overlay {
        let pixels = render_overlay(&design_rgb8(&shadow.raster), &result.marks);
        super::write_png(overlay, &pixels, Compression::default())?;
        said.push(format!("celkit: wrote {}", overlay.display()));
    }
    let reports = [result.report];
    let text = render(
        args.format,
        &reports,
        SSS_RULES,
        "celkit sss derive",
        // Kept in a cache entry, the text is replayed to any stdout: no colour.
        common::use_color_stdout() && crate::invocation::cache_dir().is_none(),
    );
    let printed = !reports[0].findings.is_empty() || args.format != Format::Human;
    Ok(Replay {
        stdout: if printed { text } else { String::new() },
        warnings: Vec::new(),
        notes: said,
        exit: if reports[0].fails(false) {
            common::EXIT_FINDINGS
        } else {
            common::EXIT_OK
        },
    })
}

/// The design as 8-bit RGB triples, the overlay's background.
pub fn design_rgb8(raster: &cel_texpack::Raster) -> Vec<[u8; 3]> {
    use cel_texpack::{Depth, Source};
    let planes: Vec<Vec<u16>> = [Source::R, Source::G, Source::B]
        .into_iter()
        .map(|s| {
            raster
                .plane(s)
                .expect("R, G, B exist")
                .to_depth(Depth::Eight)
                .values
        })
        .collect();
    (0..planes[0].len())
        .map(|i| [planes[0][i] as u8, planes[1][i] as u8, planes[2][i] as u8])
        .collect()
}
