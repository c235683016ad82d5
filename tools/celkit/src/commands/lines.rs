//! `celkit lines`: Motomura line textures (`texture`), the UV strips and
//! patches that carry them (`strip`), and the check of a UV layout against
//! its line texture (`check`).

use crate::cache::{whole_run, Done, Replay};
use crate::checker::{Caching, ReportArgs};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Context, Result};
use cel_lines::curves_file::CurvesFile;
use cel_lines::{check_scene, LineMask, LinesError, MaskOptions, SceneCheck, TextureSpec, RULES};
use cel_profile::{Channel, Profile};
use cel_report::FilterOptions;
use cel_scene::AssetRoot;

use crate::invocation::BuildArgs;
use crate::project::Profiles;
use crate::{common, guard, models};

/// `celkit lines` subcommands.
#[derive(clap::Subcommand)]
pub enum Command {
    /// Generate a line texture (horizontal and vertical texel lines only) from a JSON spec.
    #[command(after_help = "Example:
  celkit lines texture samples/lines.json -o ilm_lines.png

The spec, in texel units (max exclusive):
  { \"size\": [256, 256], \"paper\": 1.0, \"ink\": 0.0,
    \"segments\": [ { \"from\": [16, 64], \"to\": [240, 64], \"width\": 2 } ],
    \"rects\": [ { \"min\": [32, 140], \"max\": [96, 200], \"width\": 2 } ] }

Exit codes: 0 written, 2 the spec was refused (diagonal segment, line outside the texture, zero width).")]
    Texture(TextureArgs),
    /// Build the UV strips and closed patches that carry texel rows onto curves, as glTF.
    #[command(after_help = "Example:
  celkit lines strip samples/curves.json -o strips.gltf
  celkit lines strip curves.json -o strips.glb --profile ggxrd --format json

Exit codes: 0 written, 2 the curve file was refused.")]
    Strip(StripArgs),
    /// Check a UV layout against its line texture: diagonal texels, topology, width, seams, minification, folds.
    #[command(after_help = "Examples:
  celkit lines check samples/character.gltf
  celkit lines check model.glb --texture lines.png --channel r --texcoord 1 --overlay faults.png
  celkit lines check assets/ --format sarif -o lines.sarif --jobs 4

By default the line mask is the material's ilm texture (extras.celkit.ilmTexture), channel A,
TEXCOORD_0, or what the profile's `lines` section names.
Exit codes: 0 no errors, 1 errors (or warnings under --deny warnings), 2 a file could not be read.")]
    Check(CheckArgs),
}

/// `celkit lines texture` arguments.
#[derive(clap::Args)]
pub struct TextureArgs {
    /// The JSON spec.
    spec: PathBuf,
    /// Output PNG (8-bit greyscale).
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: PathBuf,
    /// Allow the output to replace an input.
    #[arg(long)]
    overwrite: bool,
    #[command(flatten)]
    build: BuildArgs,
}

/// `celkit lines strip` arguments.
#[derive(clap::Args)]
pub struct StripArgs {
    /// The JSON curve file.
    curves: PathBuf,
    /// Output `.gltf` (with `<stem>.bin`) or `.glb`.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: PathBuf,
    /// Profile: a built-in name or a JSON file (target view for pixel tolerances, standard
    /// COLOR_0; default: celkit.toml's `profile`, else ggxrd).
    #[arg(long, value_name = "NAME|FILE")]
    profile: Option<String>,
    /// Summary format on stdout: human or json.
    #[arg(long, default_value = "human", value_parser = ["human", "json"])]
    format: String,
    /// Allow the output to replace an input.
    #[arg(long)]
    overwrite: bool,
    /// The asset root the curve file's `texture` must lie in (default: the
    /// working directory when the curve file lies inside it, else its folder).
    #[command(flatten)]
    root: models::RootArg,
    #[command(flatten)]
    build: BuildArgs,
}

/// `celkit lines check` arguments.
#[derive(clap::Args)]
pub struct CheckArgs {
    /// glTF / GLB files, or folders to search for them.
    #[arg(required_unless_present = "explain")]
    paths: Vec<PathBuf>,
    /// Line texture file to use instead of the material's.
    #[arg(long, value_name = "FILE")]
    texture: Option<PathBuf>,
    /// Channel of the line texture holding the mask (r, g, b, a; default from the profile).
    #[arg(long, value_parser = |s: &str| Channel::parse(s).ok_or_else(|| format!("`{s}` is not r, g, b or a")))]
    channel: Option<Channel>,
    /// UV set that samples the line texture (default from the profile).
    #[arg(long, value_name = "N")]
    texcoord: Option<u32>,
    /// Profile: a built-in name (ggxrd, ggxrd-scaled, ggxrd-multiplicative) or a JSON file
    /// (default: celkit.toml's `profile`, else ggxrd).
    #[arg(long, value_name = "NAME|FILE")]
    profile: Option<String>,
    /// Paint the findings on the line texture into this PNG (one input file only).
    #[arg(long, value_name = "FILE")]
    overlay: Option<PathBuf>,
    #[command(flatten)]
    report: ReportArgs,
    #[command(flatten)]
    root: models::RootArg,
}

/// Runs the command.
pub fn run(cmd: Command) -> Result<ExitCode> {
    match cmd {
        Command::Texture(args) => texture(args),
        Command::Strip(args) => strip(args),
        Command::Check(args) => check(args),
    }
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).with_context(|| format!("{}: cannot read", path.display()))
}

/// Generates the mask of the spec file at `spec`.
pub(crate) fn generate_file(spec: &Path) -> Result<LineMask> {
    let origin = spec.display().to_string();
    let spec_value = TextureSpec::from_json(&read_text(spec)?, &origin).map_err(|e| anyhow!(e))?;
    cel_lines::generate(&spec_value).map_err(|e| anyhow!("{origin}: {e}"))
}

fn texture(args: TextureArgs) -> Result<ExitCode> {
    common::refuse_outputs_over(&[&args.spec], &[&args.output], args.overwrite)?;
    whole_run(&[&args.spec], &[], || {
        let mask = generate_file(&args.spec)?;
        let mut said = Replay::default();
        let short = cel_ink::off_axis_texels(&mask.runs());
        if let Some([x, y]) = short.first() {
            said.warnings.push(format!(
                "celkit: warning: {} ink texel(s) are on runs shorter than {} texels (first at ({x}, {y})); they will show as squares when magnified",
                short.len(),
                cel_ink::MIN_RUN
            ));
        }
        common::write_atomic(&args.output, &mask.png_bytes())?;
        said.notes.push(format!(
            "wrote {} ({}×{})",
            args.output.display(),
            mask.width,
            mask.height
        ));
        Ok(said)
    })
}

/// Builds the strips of the curve file at `curves` and writes them to
/// `output`. The file's `texture` must lie inside `root`; it is written
/// relative to the output's folder.
pub(crate) fn build_strips(
    curves: &Path,
    output: &Path,
    profile: &Profile,
    root: &AssetRoot,
) -> Result<cel_lines::curves_file::Built> {
    let origin = curves.display().to_string();
    let mut file = CurvesFile::from_json(&read_text(curves)?, &origin).map_err(|e| anyhow!(e))?;
    if let Some(texture) = &file.texture {
        let rebased = root
            .rebase_uri(texture, curves, output, "/texture")
            .map_err(|e| anyhow!(e))?;
        file.texture = Some(rebased);
    }
    let built = file.build(profile).map_err(|e| anyhow!("{origin}: {e}"))?;
    common::write_plan(&cel_scene::new_asset_plan(&built.asset, output))?;
    Ok(built)
}

fn strip(args: StripArgs) -> Result<ExitCode> {
    common::refuse_outputs_over(&[&args.curves], &[&args.output], args.overwrite)?;
    let profile = Profiles::new(args.profile.as_deref())?.for_file(&args.curves)?;
    let root = models::ModelLoader::new(&args.root, &[])?.root_for(&args.curves);
    let shared: Vec<&Path> = args
        .profile
        .as_deref()
        .and_then(common::named_file)
        .into_iter()
        .collect();
    whole_run(&[&args.curves], &shared, || {
        Ok(Replay {
            stdout: strip_summary(
                &args,
                &build_strips(&args.curves, &args.output, &profile, &root)?,
            )?,
            ..Replay::default()
        })
    })
}

/// What `lines strip` prints: the meshes it built, as text or JSON.
fn strip_summary(args: &StripArgs, built: &cel_lines::curves_file::Built) -> Result<String> {
    Ok(if args.format == "json" {
        let mut t = serde_json::to_string_pretty(&serde_json::json!({
            "schemaVersion": cel_report::SCHEMA_VERSION,
            "output": args.output.display().to_string(),
            "toleranceWorld": built.tolerance,
            "meshes": built.summary,
        }))?;
        t.push('\n');
        t
    } else {
        let mut t = format!(
            "{}: {} mesh(es), tolerance {:.6} world units\n",
            args.output.display(),
            built.summary.len(),
            built.tolerance
        );
        for s in &built.summary {
            t.push_str(&format!(
                "  {} ({}): {} segment(s), {} vertices, {} triangles, chord error {:.6}, width error {:.6}\n",
                s.name, s.kind, s.segments, s.vertices, s.triangles, s.chord_error, s.width_error
            ));
        }
        t
    })
}

/// Checks the file at `path` and applies the user's filter to its report.
pub(crate) fn check_file(
    loader: &models::ModelLoader,
    path: &Path,
    profile: &Profile,
    options: &MaskOptions,
    filter: &FilterOptions,
) -> Result<SceneCheck> {
    let scene = loader.load(path)?;
    let mut checked = check_scene(&scene, profile, options, &path.display().to_string()).map_err(
        |e| match e {
            LinesError::NoLineTexture { .. } => anyhow!("{e}; pass --texture FILE"),
            e => anyhow!(e),
        },
    )?;
    for sidecar in &checked.sidecars {
        info!(
            "celkit: {}: using the sidecar line texture {}",
            path.display(),
            sidecar.display()
        );
    }
    filter.apply(&mut checked.report);
    Ok(checked)
}

/// Paints the findings of `checked` on its first line texture into `out`
/// (nothing when no primitive was checked against a texture).
pub(crate) fn write_overlay(out: &Path, checked: &SceneCheck) -> Result<bool> {
    let Some((mask, overlay)) = &checked.overlay else {
        return Ok(false);
    };
    let image = image::DynamicImage::ImageRgb8(overlay.paint(mask, &checked.report.findings));
    common::write_atomic(out, &cel_lines::encode_png(&image))?;
    Ok(true)
}

fn check(args: CheckArgs) -> Result<ExitCode> {
    let report = &args.report;
    if let Some(done) = report.explain(RULES) {
        return done;
    }
    let profiles = Profiles::new(args.profile.as_deref())?;
    report.check_rule_flags(RULES)?;
    let loader = models::ModelLoader::new(&args.root, &args.paths)?.with_memory(report.memory);
    let options = MaskOptions {
        texture: args.texture.clone(),
        channel: args.channel,
        texcoord: args.texcoord,
    };
    let files = common::collect_inputs(&args.paths, &["gltf", "glb"])?;
    if args.overlay.is_some() && files.len() != 1 {
        bail!(
            "--overlay paints one file's findings: give exactly one input file ({} given)",
            files.len()
        );
    }
    let inputs: Vec<&Path> = files
        .iter()
        .map(PathBuf::as_path)
        .chain(args.texture.as_deref())
        .collect();
    report.refuse_output_over(&inputs)?;
    if let Some(out) = &args.overlay {
        guard::check_output(out)?;
    }
    let profile_files = profiles.files();
    let caching = Caching {
        shared: profile_files
            .iter()
            .map(PathBuf::as_path)
            .chain(args.texture.as_deref())
            .collect(),
        reads: &|path| loader.files_of(path),
        writes: &|_| args.overlay.iter().cloned().collect(),
    };
    // `--overlay` takes one input, so writing it from the check keeps the
    // order of outputs.
    report.run_batch("lines check", &files, RULES, caching, |path, filter| {
        let checked = check_file(&loader, path, &*profiles.for_file(path)?, &options, filter)?;
        let mut wrote = Vec::new();
        if let Some(out) = &args.overlay {
            if write_overlay(out, &checked)? {
                info!("wrote {}", out.display());
                wrote.push(out.clone());
            }
        }
        Ok(Done {
            value: checked.report,
            wrote,
        })
    })
}
