//! `celkit lines`: Motomura line textures (`texture`), the UV strips and
//! patches that carry them (`strip`), and the check of a UV layout against
//! its line texture (`check`).

use crate::checker::ReportArgs;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Context, Result};
use cel_lines::check::{check_primitive, check_texture, footprint, RULES};
use cel_lines::curves_file::CurvesFile;
use cel_lines::overlay::Overlay;
use cel_lines::runs::Runs;
use cel_lines::{LineMask, TextureSpec};
use cel_profile::{Channel, LineTexture, Profile};
use cel_report::render::{render, Format};
use cel_report::{FilterOptions, Report};
use cel_scene::{CelTexture, Scene};

use super::demo::DemoContext;
use crate::common;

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
    /// Run only the `celkit demo` stage of `lines` on a samples folder.
    #[command(hide = true)]
    DemoStage {
        /// Folder holding the samples.
        #[arg(long)]
        samples: PathBuf,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
    },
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
}

/// `celkit lines strip` arguments.
#[derive(clap::Args)]
pub struct StripArgs {
    /// The JSON curve file.
    curves: PathBuf,
    /// Output `.gltf` (with `<stem>.bin`) or `.glb`.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: PathBuf,
    /// Profile: a built-in name or a JSON file (target view for pixel tolerances, standard COLOR_0).
    #[arg(long, default_value = "ggxrd", value_name = "NAME|FILE")]
    profile: String,
    /// Summary format on stdout: human or json.
    #[arg(long, default_value = "human", value_parser = ["human", "json"])]
    format: String,
    /// Allow the output to replace an input.
    #[arg(long)]
    overwrite: bool,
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
    /// Profile: a built-in name (ggxrd, ggxrd-multiplicative) or a JSON file.
    #[arg(long, default_value = "ggxrd", value_name = "NAME|FILE")]
    profile: String,
    /// Paint the findings on the line texture into this PNG (one input file only).
    #[arg(long, value_name = "FILE")]
    overlay: Option<PathBuf>,
    #[command(flatten)]
    report: ReportArgs,
}

/// Runs the command.
pub fn run(cmd: Command) -> Result<ExitCode> {
    match cmd {
        Command::Texture(args) => texture(args),
        Command::Strip(args) => strip(args),
        Command::Check(args) => check(args),
        Command::DemoStage { samples, out } => {
            std::fs::create_dir_all(&out)
                .with_context(|| format!("{}: cannot create", out.display()))?;
            for file in demo(&DemoContext { samples, out })? {
                println!("{}", file.display());
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).with_context(|| format!("{}: cannot read", path.display()))
}

/// Generates the mask of the spec file at `spec`.
fn generate_file(spec: &Path) -> Result<LineMask> {
    let origin = spec.display().to_string();
    let spec_value = TextureSpec::from_json(&read_text(spec)?, &origin).map_err(|e| anyhow!(e))?;
    cel_lines::generate(&spec_value).map_err(|e| anyhow!("{origin}: {e}"))
}

fn texture(args: TextureArgs) -> Result<ExitCode> {
    common::check_not_input(&args.output, &[&args.spec], args.overwrite)?;
    let mask = generate_file(&args.spec)?;
    let short = cel_lines::texels::non_axis_texels(&Runs::analyse(&mask));
    if let Some([x, y]) = short.first() {
        eprintln!(
            "celkit: warning: {} ink texel(s) are on runs shorter than {} texels (first at ({x}, {y})); they will show as squares when magnified",
            short.len(),
            cel_lines::texels::MIN_RUN
        );
    }
    common::write_atomic(&args.output, &mask.png_bytes())?;
    eprintln!(
        "wrote {} ({}×{})",
        args.output.display(),
        mask.width,
        mask.height
    );
    Ok(ExitCode::SUCCESS)
}

/// Builds the strips of the curve file at `curves` and writes them to `output`.
fn build_strips(
    curves: &Path,
    output: &Path,
    profile: &Profile,
) -> Result<cel_lines::curves_file::Built> {
    let origin = curves.display().to_string();
    let file = CurvesFile::from_json(&read_text(curves)?, &origin).map_err(|e| anyhow!(e))?;
    let built = file.build(profile).map_err(|e| anyhow!("{origin}: {e}"))?;
    if let Some(dir) = output.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    }
    cel_scene::write_new_asset(&built.asset, output).map_err(|e| anyhow!(e))?;
    Ok(built)
}

fn strip(args: StripArgs) -> Result<ExitCode> {
    common::check_not_input(&args.output, &[&args.curves], args.overwrite)?;
    let profile = Profile::resolve(&args.profile).map_err(|e| anyhow!("--profile: {e}"))?;
    let built = build_strips(&args.curves, &args.output, &profile)?;
    let text = if args.format == "json" {
        let mut t = serde_json::to_string_pretty(&serde_json::json!({
            "output": args.output.display().to_string(),
            "tolerance_world": built.tolerance,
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
    };
    common::emit(None, &text)?;
    Ok(ExitCode::SUCCESS)
}

/// Where the line mask of a check comes from.
#[derive(Clone)]
struct MaskChoice {
    file: Option<PathBuf>,
    channel: Channel,
    texcoord: u32,
}

/// A decoded mask with its analysis and the pointer its texture findings use.
struct LoadedMask {
    mask: LineMask,
    runs: Runs,
    pointer: String,
}

fn load_mask(path: &Path, channel: Channel, pointer: String) -> Result<LoadedMask> {
    let mask = LineMask::read(path, channel.index()).map_err(|e| anyhow!(e))?;
    let runs = Runs::analyse(&mask);
    Ok(LoadedMask {
        mask,
        runs,
        pointer,
    })
}

/// The result of checking one file: its report and what an overlay needs.
struct Checked {
    report: Report,
    overlay: Option<(LineMask, Overlay)>,
}

fn check_file(
    path: &Path,
    profile: &Profile,
    choice: &MaskChoice,
    filter: &FilterOptions,
) -> Result<Checked> {
    let scene = Scene::load(path).map_err(|e| anyhow!(e))?;
    let mut report = Report::new(path.display().to_string());
    let mut masks: BTreeMap<String, LoadedMask> = BTreeMap::new();
    if let Some(file) = &choice.file {
        masks.insert(
            String::new(),
            load_mask(file, choice.channel, String::new())?,
        );
    }
    let mut overlay = Overlay::default();
    let mut first_mask: Option<String> = choice.file.as_ref().map(|_| String::new());
    let mut checked = 0;
    for primitive in scene.primitives().filter(|p| p.mode.is_triangles()) {
        let (key, transform) = if choice.file.is_some() {
            (String::new(), None)
        } else {
            let Some(material) = primitive.material.and_then(|m| scene.materials.get(m)) else {
                continue;
            };
            let source = match profile.lines.texture {
                LineTexture::Ilm => &material.ilm_texture,
                LineTexture::Separate => &material.line_texture,
            };
            let Some(source) = source else { continue };
            let key = match source {
                CelTexture::Extras(r) => format!("/textures/{}", r.texture),
                CelTexture::Sidecar(p) => p.display().to_string(),
            };
            if !masks.contains_key(&key) {
                let loaded = match source {
                    CelTexture::Extras(r) => {
                        let image = scene.decode_texture(r.texture).map_err(|e| anyhow!(e))?;
                        let mask = LineMask::from_image(&image, choice.channel.index());
                        let runs = Runs::analyse(&mask);
                        LoadedMask {
                            mask,
                            runs,
                            pointer: key.clone(),
                        }
                    }
                    CelTexture::Sidecar(p) => {
                        eprintln!(
                            "celkit: {}: using the sidecar line texture {}",
                            path.display(),
                            p.display()
                        );
                        load_mask(p, choice.channel, String::new())?
                    }
                };
                masks.insert(key.clone(), loaded);
            }
            let transform = match source {
                CelTexture::Extras(r) => r.transform,
                CelTexture::Sidecar(_) => None,
            };
            (key, transform)
        };
        let loaded = &masks[&key];
        first_mask.get_or_insert(key.clone());
        if primitive.texcoord(choice.texcoord as usize).is_none() {
            report.push(
                cel_report::Finding::new(
                    cel_lines::check::rules::NO_TEXCOORD,
                    cel_report::Severity::Error,
                    format!(
                        "the primitive has no TEXCOORD_{} to sample its line texture with",
                        choice.texcoord
                    ),
                )
                .at_pointer(primitive.pointer.clone()),
            );
            continue;
        }
        checked += 1;
        let placed = in_world(&scene, primitive, transform, choice.texcoord as usize);
        let primitive = &placed;
        report.findings.extend(check_primitive(
            primitive,
            choice.texcoord as usize,
            &loaded.runs,
            profile,
        ));
        if first_mask.as_deref() == Some(key.as_str()) {
            let tris = footprint::triangles(primitive, choice.texcoord as usize, &loaded.runs);
            overlay.add_primitive(
                &primitive.attribute_pointer(&format!("TEXCOORD_{}", choice.texcoord)),
                tris.iter().map(|t| t.texel).collect(),
            );
        }
    }
    if masks.is_empty() {
        bail!(
            "{}: no line texture: no material names one (extras.celkit.{}); pass --texture FILE",
            path.display(),
            match profile.lines.texture {
                LineTexture::Ilm => "ilmTexture",
                LineTexture::Separate => "lineTexture",
            }
        );
    }
    for loaded in masks.values() {
        report
            .findings
            .extend(check_texture(&loaded.runs, &loaded.pointer));
    }
    report
        .info
        .insert("primitives_checked".into(), checked.into());
    report.info.insert(
        "line_textures".into(),
        masks
            .iter()
            .map(|(k, m)| serde_json::json!({ "texture": k, "size": [m.mask.width, m.mask.height], "lines": m.runs.lines }))
            .collect::<Vec<_>>()
            .into(),
    );
    filter.apply(&mut report);
    report.sort();
    let overlay = first_mask
        .and_then(|k| masks.remove(&k))
        .map(|m| (m.mask, overlay));
    Ok(Checked { report, overlay })
}

/// The primitive with its positions in world space, placed by the first node
/// that instances its mesh (widths and pixel sizes are then in world units);
/// unchanged when no node instances it.
/// The primitive as the check sees it: placed by the first node that
/// instances its mesh (posed by its skin if it has one, as the renderer
/// does), and UV set `texcoord` through the line texture's
/// `KHR_texture_transform`, so UVs and texels line up as the renderer
/// samples them.
fn in_world(
    scene: &Scene,
    primitive: &cel_scene::Primitive,
    transform: Option<cel_scene::UvTransform>,
    texcoord: usize,
) -> cel_scene::Primitive {
    let placement = scene
        .first_instance_of(primitive.mesh)
        .map(|instance| instance.place(primitive));
    let mut placed = match placement {
        Some(cel_scene::Placement::Posed(posed)) => *posed,
        Some(cel_scene::Placement::Rigid { world, .. }) => {
            let mut placed = primitive.clone();
            for p in &mut placed.positions {
                *p = world.transform_point3(glam::Vec3::from(*p)).to_array();
            }
            placed
        }
        None => primitive.clone(),
    };
    if let (Some(t), Some(uvs)) = (transform, placed.texcoords.get_mut(texcoord)) {
        for uv in uvs.iter_mut() {
            *uv = t.apply(*uv);
        }
    }
    placed
}

fn check(args: CheckArgs) -> Result<ExitCode> {
    let report = &args.report;
    if let Some(done) = report.explain(RULES) {
        return done;
    }
    let profile = Profile::resolve(&args.profile).map_err(|e| anyhow!("--profile: {e}"))?;
    let filter = report.filter(RULES)?;
    let choice = MaskChoice {
        file: args.texture.clone(),
        channel: args.channel.unwrap_or(profile.lines.channel),
        texcoord: args.texcoord.unwrap_or(profile.lines.texcoord),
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
        common::check_not_input(out, &inputs, false)?;
    }
    report.run_batch(
        "lines check",
        &files,
        RULES,
        |path| check_file(path, &profile, &choice, &filter),
        |_, checked| {
            if let (Some(out), Some((mask, overlay))) = (&args.overlay, &checked.overlay) {
                let image =
                    image::DynamicImage::ImageRgb8(overlay.paint(mask, &checked.report.findings));
                common::write_atomic(out, &cel_lines::encode_png(&image))?;
                eprintln!("wrote {}", out.display());
            }
            Ok(checked.report)
        },
    )
}

fn need(path: PathBuf) -> Result<PathBuf> {
    if path.exists() {
        Ok(path)
    } else {
        bail!(
            "{}: missing from the bundled samples (run the sample generator first)",
            path.display()
        )
    }
}

/// The demo stage: the sample's line texture from `lines.json` (compared with
/// the committed `textures/ilm_lines.png`), strips from `curves.json`, and
/// the check of the clean sample's layout with an overlay.
pub fn demo(ctx: &DemoContext) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let spec = need(ctx.samples.join("lines.json"))?;
    let mask = generate_file(&spec)?;
    let out = ctx.output("ilm_lines.png");
    common::write_atomic(&out, &mask.png_bytes())?;
    written.push(out);
    let committed = need(ctx.samples.join("textures/ilm_lines.png"))?;
    let reference = LineMask::read(&committed, 0).map_err(|e| anyhow!(e))?;
    let differing = if (reference.width, reference.height) == (mask.width, mask.height) {
        let q = |v: f32| (v * 255.0).round() as u8;
        mask.values
            .iter()
            .zip(&reference.values)
            .filter(|(a, b)| q(**a) != q(**b))
            .count()
    } else {
        mask.len().max(1)
    };
    if differing == 0 {
        eprintln!(
            "lines texture: {} matches {}",
            spec.display(),
            committed.display()
        );
    } else {
        eprintln!(
            "lines texture: {differing} texel(s) of {} differ from {}",
            spec.display(),
            committed.display()
        );
    }
    let profile = Profile::ggxrd();
    let strips = ctx.output("strips.gltf");
    // A refused curve file is reported and the stage goes on to the layout check.
    match build_strips(&need(ctx.samples.join("curves.json"))?, &strips, &profile) {
        Ok(built) => {
            eprintln!(
                "lines strip: {} mesh(es), {} segment(s) in all",
                built.summary.len(),
                built.summary.iter().map(|s| s.segments).sum::<usize>()
            );
            written.push(strips.clone());
            written.push(strips.with_extension("bin"));
        }
        Err(error) => eprintln!("lines strip: refused: {error:#}"),
    }
    let sample = need(ctx.clean_sample())?;
    let choice = MaskChoice {
        file: None,
        channel: profile.lines.channel,
        texcoord: profile.lines.texcoord,
    };
    let checked = check_file(&sample, &profile, &choice, &FilterOptions::default())?;
    let reports = std::slice::from_ref(&checked.report);
    for (format, ext) in [(Format::Json, "json"), (Format::Human, "txt")] {
        let out = ctx.output(&format!("character.lines.{ext}"));
        common::write_atomic(
            &out,
            render(format, reports, RULES, "celkit lines check", false).as_bytes(),
        )?;
        written.push(out);
    }
    if let Some((mask, overlay)) = &checked.overlay {
        let out = ctx.output("character.lines-overlay.png");
        let image = image::DynamicImage::ImageRgb8(overlay.paint(mask, &checked.report.findings));
        common::write_atomic(&out, &cel_lines::encode_png(&image))?;
        written.push(out);
    }
    let c = checked.report.counts();
    eprintln!(
        "lines check {}: {} error(s), {} warning(s), {} info(s)",
        sample.display(),
        c.errors,
        c.warnings,
        c.infos
    );
    Ok(written)
}
