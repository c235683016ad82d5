//! `celkit texcheck`: texture findings (sizes, colour tags, ranges,
//! shadow-threshold shares, Motomura line faults) in the lint's formats,
//! with an optional overlay picture of where.

use crate::cache::Done;
use crate::checker::{reads_itself, Caching, ReportArgs};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Result};
use cel_profile::Profile;
use cel_report::{FilterOptions, Report};
use cel_texpack::check::texture_overlay;
use cel_texpack::{check_texture, read_image, CheckInput, Compression, Preset, ReadLimits, RULES};

use super::presets::Presets;
use super::IMAGE_EXTENSIONS;
use crate::project::Profiles;
use crate::{batch_outputs, common, guard};

/// `celkit texcheck` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit texcheck ilm.png --preset ggxrd-ilm --overlay ilm_overlay.png
  celkit texcheck textures/ --preset ggxrd-ilm --format sarif -o texcheck.sarif --jobs 4
  celkit texcheck orm.png --preset orm --ignore TEX_NOT_POWER_OF_TWO --deny warnings
  celkit texcheck --explain LINE_DIAGONAL

Overlay colours: red diagonal-only line contact, magenta isolated ink, orange line thinner
than a texel, cyan out of range, blue permanent shadow, yellow always lit.
Exit codes: 0 no errors, 1 errors (or warnings under --deny warnings), 2 a file could not be read.")]
pub struct TexcheckArgs {
    /// Textures, or folders to search for images.
    #[arg(required_unless_present = "explain")]
    paths: Vec<PathBuf>,
    /// Preset: a built-in name, a preset JSON file, or a preset of celkit.toml's
    /// `pack.preset-dirs` (default: celkit.toml's `pack.preset`, else ggxrd-ilm).
    #[arg(long, value_name = "NAME|FILE")]
    preset: Option<String>,
    /// Profile whose shade formula judges the shadow threshold (default:
    /// celkit.toml's `profile`, else ggxrd).
    #[arg(long, value_name = "NAME|FILE")]
    profile: Option<String>,
    /// Write a PNG marking where the findings are (a folder when checking several files).
    #[arg(long, value_name = "FILE|DIR")]
    overlay: Option<PathBuf>,
    #[command(flatten)]
    report: ReportArgs,
}

/// Checks one texture, writing its overlay to `overlay` when given.
pub fn check_file(
    path: &Path,
    preset: &Preset,
    profile: &Profile,
    filter: &FilterOptions,
    overlay: Option<&Path>,
    limits: ReadLimits,
) -> Result<Report> {
    let decoded = read_image(path, limits).map_err(|e| anyhow!(e))?;
    let uri = path.display().to_string();
    let (mut report, marks) = check_texture(CheckInput {
        decoded: &decoded,
        preset,
        profile,
        uri: &uri,
    });
    filter.apply(&mut report);
    if let Some(out) = overlay {
        let pixels = texture_overlay(&decoded.raster, preset, &marks);
        super::write_png(out, &pixels, Compression::default())?;
    }
    Ok(report)
}

/// `celkit texcheck`.
pub fn texcheck(args: TexcheckArgs) -> Result<ExitCode> {
    let report = &args.report;
    if let Some(done) = report.explain(RULES) {
        return done;
    }
    let presets = Presets::new(args.preset.as_deref(), Some("ggxrd-ilm"))?;
    let profiles = Profiles::new(args.profile.as_deref())?;
    report.check_rule_flags(RULES)?;
    let files = common::collect_inputs(&args.paths, IMAGE_EXTENSIONS)?;
    report.refuse_output_over(&files.iter().map(PathBuf::as_path).collect::<Vec<_>>())?;
    // One overlay file for one texture; for several, a folder mirroring theirs.
    let overlays: Vec<Option<PathBuf>> = match &args.overlay {
        None => vec![None; files.len()],
        Some(overlay) if files.len() == 1 => vec![Some(overlay.clone())],
        Some(overlay) => {
            if overlay.is_file() {
                bail!("--overlay: checking several files needs a folder, not a file");
            }
            batch_outputs::mirrored_outputs(&files, &args.paths, overlay, |rel| {
                let stem = rel.file_stem().unwrap_or_default().to_string_lossy();
                rel.with_file_name(format!("{stem}.overlay.png"))
            })?
            .into_iter()
            .map(Some)
            .collect()
        }
    };
    for overlay in overlays.iter().flatten() {
        guard::check_output(overlay)?;
    }
    let overlay_for = |path: &Path| -> Option<&Path> {
        let i = files.iter().position(|f| f == path)?;
        overlays[i].as_deref()
    };
    let shared: Vec<PathBuf> = presets
        .files()
        .into_iter()
        .chain(profiles.files())
        .collect();
    let caching = Caching {
        shared: shared.iter().map(PathBuf::as_path).collect(),
        reads: &reads_itself,
        writes: &|path| {
            overlay_for(path)
                .map(Path::to_path_buf)
                .into_iter()
                .collect()
        },
    };
    report.run_batch("texcheck", &files, RULES, caching, |path, filter| {
        let limits = report.memory.read_limits();
        let (preset, profile) = (presets.for_file(path)?, profiles.for_file(path)?);
        let overlay = overlay_for(path);
        Ok(Done {
            value: check_file(path, &preset, &profile, filter, overlay, limits)?,
            wrote: overlay.map(Path::to_path_buf).into_iter().collect(),
        })
    })
}
