//! `celkit render`: the CPU preview. Glue only: flags into
//! `cel_preview::RenderOptions` (each model's own light where no `--light`
//! is given), models loaded with `cel_scene`, PNGs written atomically, one
//! summary for a batch.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::{anyhow, bail, Context, Result};
use cel_config::{RenderSettings, Source, Sourced};
use cel_preview::{
    render_sheet_observed, render_views_observed, CameraOptions, DebugView, Image, Lighting, Model,
    PreviewError, RenderOptions, RowsDone,
};
use cel_profile::Profile;
use cel_scene::Scene;
use glam::Vec3;

mod flags;

use flags::{DebugFlag, LineFilterFlag, OutlineFlag, ViewFlag};

use crate::batch_outputs::mirrored_outputs;
use crate::cache::{Done, Reads, Units};
use crate::common::{collect_inputs, refuse_outputs_over, summarise, write_atomic, FileStatus};
use crate::guard;
use crate::invocation::BuildArgs;
use crate::limits::MemoryArg;
use crate::models::{ModelLoader, RootArg};
use crate::progress::Progress;
use crate::project::{self, Profiles};

/// `celkit render` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit render samples/character.gltf -o character.png
  celkit render samples/character.gltf -o sheet.png --sheet 8 --size 256x256
  celkit render model.glb -o views.png --debug all --findings lint.json
  celkit render models/ -o renders/ --ssaa 16 --outline post

Exit codes: 0 every model rendered, 2 a model or option could not be used.")]
pub struct Args {
    /// Models (.gltf/.glb) or folders of them.
    #[arg(required = true)]
    paths: Vec<PathBuf>,
    /// Output PNG; a folder when several models are given (one <name>.png each).
    #[arg(short, long)]
    output: PathBuf,
    /// Output size, WIDTHxHEIGHT (per view with --sheet; default: celkit.toml's
    /// `render.size`, else 1024x1024).
    #[arg(long)]
    size: Option<String>,
    /// Samples per pixel: 1, 4 or 16 (default: `render.ssaa`, else 4).
    #[arg(long)]
    ssaa: Option<u32>,
    /// Outline method (default: `render.outline`, else hull).
    #[arg(long, value_enum)]
    outline: Option<OutlineFlag>,
    /// Line-mask filter (default: `render.line-filter`, else bilinear).
    #[arg(long, value_enum)]
    line_filter: Option<LineFilterFlag>,
    /// Camera direction (default: `render.view`, else front).
    #[arg(long, value_enum)]
    view: Option<ViewFlag>,
    /// Extra yaw about +Y, degrees (default: `render.yaw`, else 0).
    #[arg(long, allow_negative_numbers = true)]
    yaw: Option<f32>,
    /// Elevation, degrees (default: `render.pitch`, else 0).
    #[arg(long, allow_negative_numbers = true)]
    pitch: Option<f32>,
    /// Vertical field of view, degrees (default: `render.fov`, else 30).
    #[arg(long, allow_negative_numbers = true)]
    fov: Option<f32>,
    /// Camera distance from the centre of the bounds (default: frame the model).
    #[arg(long, allow_negative_numbers = true)]
    distance: Option<f32>,
    /// Light direction towards the light, world space, and optional colour:
    /// X,Y,Z[,R,G,B]. Without it each model's own light (extras.celkit.light)
    /// is used, else 0.3,0.6,0.7 white.
    #[arg(long, allow_hyphen_values = true)]
    light: Option<String>,
    /// Ambient colour R,G,B (multiplies the SSS tint in shadow; default:
    /// `render.ambient`, else 1,1,1).
    #[arg(long)]
    ambient: Option<String>,
    /// Background R,G,B,A, linear (default: `render.background`, else 0.6,0.6,0.62,1).
    #[arg(long)]
    background: Option<String>,
    /// A turntable of N views on one contact sheet.
    #[arg(long)]
    sheet: Option<u32>,
    /// Debug view, or `all` for every view as OUTPUT-<view>.png.
    #[arg(long, value_enum)]
    debug: Option<DebugFlag>,
    /// A lint JSON report whose findings the `findings` view paints.
    #[arg(long, conflicts_with = "lint")]
    findings: Option<PathBuf>,
    /// Lint each model (under --profile) and paint its findings in the
    /// `findings` view, instead of reading a report with --findings.
    #[arg(long)]
    lint: bool,
    /// Profile: a built-in name or a JSON file (default: celkit.toml's `profile`, else ggxrd).
    #[arg(long)]
    profile: Option<String>,
    /// Threads (0 = one per core).
    #[arg(long, default_value_t = 0)]
    jobs: usize,
    /// Allow writing over an input file.
    #[arg(long)]
    overwrite: bool,
    #[command(flatten)]
    root: RootArg,
    #[command(flatten)]
    memory: MemoryArg,
    #[command(flatten)]
    build: BuildArgs,
}

fn numbers(by: &str, text: &str, counts: &[usize]) -> Result<Vec<f32>> {
    let values: Vec<f32> = text
        .split(',')
        .map(|v| v.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| anyhow!("{by} {text}: expected comma-separated numbers"))?;
    if !counts.contains(&values.len()) || values.iter().any(|v| !v.is_finite()) {
        bail!("{by} {text}: expected {counts:?} finite numbers");
    }
    Ok(values)
}

fn parse_size(by: &str, text: &str) -> Result<(u32, u32)> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| anyhow!("{by} {text}: expected WIDTHxHEIGHT, e.g. 1024x1024"))?;
    let parse = |v: &str| {
        v.trim()
            .parse::<u32>()
            .map_err(|_| anyhow!("{by} {text}: expected WIDTHxHEIGHT"))
    };
    Ok((parse(w)?, parse(h)?))
}

/// A named value of celkit.toml's `[render]`, read as its flag reads it.
fn named<T: clap::ValueEnum>(setting: &Sourced<String>, flag: &str, key: &str) -> Result<T> {
    T::from_str(&setting.value, true).map_err(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value().map(|p| p.get_name().to_string()))
            .collect();
        anyhow!(
            "{}: `{}` is not one of {}",
            setting.blame(flag, key),
            setting.value,
            names.join(", ")
        )
    })
}

/// A flag's value as it is spelled on the command line (and in celkit.toml).
fn spelled<T: clap::ValueEnum>(value: Option<T>) -> Option<String> {
    let possible = value?.to_possible_value()?;
    Some(possible.get_name().to_string())
}

/// `render` with the flags given over it: each flag wins over celkit.toml.
pub(crate) fn with_flags(args: &Args, mut render: RenderSettings) -> RenderSettings {
    render.size = render.size.or_flag(args.size.clone());
    render.ssaa = render.ssaa.or_flag(args.ssaa);
    render.outline = render.outline.or_flag(spelled(args.outline));
    render.line_filter = render.line_filter.or_flag(spelled(args.line_filter));
    render.view = render.view.or_flag(spelled(args.view));
    render.yaw = render.yaw.or_flag(args.yaw);
    render.pitch = render.pitch.or_flag(args.pitch);
    render.fov = render.fov.or_flag(args.fov);
    render.ambient = render.ambient.or_flag(args.ambient.clone());
    render.background = render.background.or_flag(args.background.clone());
    render
}

/// The options of one model: its effective `[render]` settings (the flags
/// over celkit.toml's), checked as a whole by `RenderOptions::validate`;
/// an error names the flag or the config line it came from.
pub(crate) fn options(
    render: &RenderSettings,
    light: Option<&str>,
    distance: Option<f32>,
) -> Result<RenderOptions> {
    let r = render;
    let (width, height) = parse_size(&r.size.blame("--size", "render.size"), &r.size.value)?;
    let ambient = numbers(
        &r.ambient.blame("--ambient", "render.ambient"),
        &r.ambient.value,
        &[3],
    )?;
    let mut lighting = Lighting {
        ambient: [ambient[0], ambient[1], ambient[2]],
        ..Lighting::default()
    };
    if let Some(text) = light {
        let light = numbers("--light", text, &[3, 6])?;
        lighting.direction = Vec3::new(light[0], light[1], light[2]);
        if light.len() == 6 {
            lighting.colour = [light[3], light[4], light[5]];
        }
    }
    let by = r.background.blame("--background", "render.background");
    let background = numbers(&by, &r.background.value, &[4])?;
    let outline: OutlineFlag = named(&r.outline, "--outline", "render.outline")?;
    let filter: LineFilterFlag = named(&r.line_filter, "--line-filter", "render.line-filter")?;
    let view: ViewFlag = named(&r.view, "--view", "render.view")?;
    let options = RenderOptions {
        width,
        height,
        ssaa: r.ssaa.value,
        outline: outline.into(),
        line_filter: filter.into(),
        camera: CameraOptions {
            view: view.into(),
            yaw_deg: r.yaw.value,
            pitch_deg: r.pitch.value,
            fov_deg: r.fov.value,
            distance,
            ..CameraOptions::default()
        },
        lighting,
        background: [background[0], background[1], background[2], background[3]],
        ..RenderOptions::default()
    };
    options.validate().map_err(|e| setting_error(e, r))?;
    Ok(options)
}

/// Names the flag, or the line of celkit.toml, behind an option error.
fn setting_error(error: PreviewError, r: &RenderSettings) -> anyhow::Error {
    if let PreviewError::Option { field, reason } = &error {
        let by = match *field {
            "width/height" => r.size.blame("--size", "render.size"),
            "ssaa" => r.ssaa.blame("--ssaa", "render.ssaa"),
            "camera.fov_deg" => r.fov.blame("--fov", "render.fov"),
            "camera.yaw_deg/pitch_deg" => match r.yaw.source {
                Source::File { .. } => r.yaw.blame("--yaw", "render.yaw"),
                _ => r.pitch.blame("--yaw/--pitch", "render.pitch"),
            },
            _ => return flag_error(error),
        };
        return anyhow!("{by}: {reason}");
    }
    anyhow!(error)
}

/// Names the flag behind an option error.
fn flag_error(error: PreviewError) -> anyhow::Error {
    if let PreviewError::Option { field, reason } = &error {
        let flag = match *field {
            "width/height" => "--size",
            "ssaa" => "--ssaa",
            "camera.fov_deg" => "--fov",
            "camera.yaw_deg/pitch_deg" => "--yaw/--pitch",
            "camera.distance" => "--distance",
            "lighting.direction" => "--light",
            "sheet" => "--sheet",
            _ => "--light/--ambient/--background",
        };
        return anyhow!("{flag}: {reason}");
    }
    anyhow!(error)
}

fn debug_views(args: &Args) -> Vec<Option<DebugView>> {
    match args.debug {
        None => vec![None],
        Some(flag) => flag.views().into_iter().map(Some).collect(),
    }
}

/// `out.png` + `normals` → `out-normals.png`.
fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("render");
    path.with_file_name(format!("{stem}-{suffix}.png"))
}

/// The PNG each of `views` of one model goes to, for the output `output`.
fn targets(output: &Path, views: &[Option<DebugView>]) -> Vec<PathBuf> {
    views
        .iter()
        .map(|view| match (views.len(), view) {
            (1, _) | (_, None) => output.to_path_buf(),
            (_, Some(v)) => with_suffix(output, &v.name()),
        })
        .collect()
}

/// Where the `findings` view's findings come from.
#[derive(Clone, Copy)]
pub(crate) enum Findings<'a> {
    /// No findings: the view shows lit and shadow only.
    None,
    /// A lint report file (`--findings`).
    Report(&'a Path),
    /// The lint, run on the model (`--lint`).
    Lint,
}

/// What every model of a run is rendered with.
pub(crate) struct Frames<'a> {
    /// The frame's options.
    pub options: &'a RenderOptions,
    /// One picture per view (`None`: the shaded colour).
    pub views: &'a [Option<DebugView>],
    /// A turntable contact sheet of this many views.
    pub sheet: Option<u32>,
    /// The options' light was given (`--light`): a model's own light is
    /// not used.
    pub light_given: bool,
    /// Told as rows of the output are finished, for progress.
    pub rows_done: RowsDone<'a>,
}

/// The options for `scene`: its stored light (`extras.celkit.light`) in
/// place of the options' unless a light was given; says on stderr which.
fn options_for(scene: &Scene, frames: &Frames) -> RenderOptions {
    let mut options = frames.options.clone();
    let Some(stored) = &scene.light else {
        return options;
    };
    let path = scene.path.display();
    if frames.light_given {
        info!(
            "{path}: --light given; the model's light ({}) is not used",
            stored.pointer
        );
        return options;
    }
    options.lighting = options.lighting.with_stored(stored);
    info!(
        "{path}: light from {}: direction {:?}, colour {:?}",
        stored.pointer, stored.direction, stored.color
    );
    options
}

/// Why writing the views of a model stopped: the preview's reason (said
/// with the flag it concerns), or writing a picture.
enum Failure {
    Preview(PreviewError),
    Other(anyhow::Error),
}

impl From<PreviewError> for Failure {
    fn from(e: PreviewError) -> Failure {
        Failure::Preview(e)
    }
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Failure {
        Failure::Other(e)
    }
}

/// Renders one loaded model into the PNG(s) under `output`; returns what it wrote.
pub(crate) fn render_one(
    scene: &Scene,
    output: &Path,
    profile: &Profile,
    frames: &Frames,
    findings: Findings,
) -> Result<Vec<PathBuf>> {
    let path = &scene.path;
    let options = &options_for(scene, frames);
    let (views, sheet) = (frames.views, frames.sheet);
    let mut model = Model::from_scene(scene, profile)?;
    for note in scene.notes.iter().chain(&model.geometry.notes) {
        info!("{}: note: {note}", path.display());
    }
    match findings {
        Findings::None => {}
        Findings::Report(report) => {
            let marks = model.load_findings(report, path)?;
            info!(
                "{}: {} finding(s) read from {}, {} not on a drawn primitive",
                path.display(),
                marks.messages,
                report.display(),
                marks.unplaced
            );
        }
        Findings::Lint => {
            let report = cel_lint::lint_scene(scene, profile, &path.display().to_string());
            let marks = model.mark_findings(std::slice::from_ref(&report));
            info!(
                "{}: lint found {} finding(s), {} not on a drawn primitive",
                path.display(),
                marks.messages,
                marks.unplaced
            );
        }
    }
    let preview_error = |e| match e {
        PreviewError::Empty { reason, .. } => {
            anyhow!("{}: nothing to render: {reason}", path.display())
        }
        other => flag_error(other),
    };
    let targets = targets(output, views);
    let mut written = Vec::new();
    let Some(n) = sheet else {
        // The views of one frame share its set-up and rasterization.
        render_views_observed(
            &model,
            profile,
            options,
            views,
            frames.rows_done,
            |k, image: Image| -> Result<(), Failure> {
                write_atomic(&targets[k], &image.to_png()?)?;
                written.push(targets[k].clone());
                Ok(())
            },
        )
        .map_err(|e| match e {
            Failure::Preview(e) => preview_error(e),
            Failure::Other(e) => e,
        })?;
        return Ok(written);
    };
    for (view, target) in views.iter().zip(targets) {
        let o = RenderOptions {
            debug: *view,
            ..options.clone()
        };
        let image = render_sheet_observed(&model, profile, &o, n, frames.rows_done)
            .map_err(preview_error)?;
        write_atomic(&target, &image.to_png()?)?;
        written.push(target);
    }
    Ok(written)
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let views = debug_views(&args);
    let profiles = Profiles::new(args.profile.as_deref())?;
    if let Some(report) = &args.findings {
        if !report.is_file() {
            bail!("--findings {}: no such file", report.display());
        }
        guard::reading(report);
    }
    let loader = ModelLoader::new(&args.root, &args.paths)?.with_memory(args.memory);
    let inputs = collect_inputs(&args.paths, &["gltf", "glb"])?;
    // Each model's options and profile: the flags over celkit.toml's for it.
    let mut per_model = Vec::new();
    for input in &inputs {
        let render = with_flags(&args, project::settings_for(input)?.render);
        let options = options(&render, args.light.as_deref(), args.distance)?;
        per_model.push((options, profiles.for_file(input)?));
    }
    let text = args.output.as_os_str().to_string_lossy();
    let to_folder = inputs.len() > 1
        || args.paths.iter().any(|p| p.is_dir())
        || args.output.is_dir()
        || text.ends_with('/');
    if to_folder && args.output.is_file() {
        bail!(
            "-o {}: several models need an output folder",
            args.output.display()
        );
    }
    let outputs = if to_folder {
        // `Box/glTF/Box.gltf` → `Box/glTF/Box.gltf.png`: the model's own
        // name, so `x.gltf` and `x.glb` beside it stay apart too.
        mirrored_outputs(&inputs, &args.paths, &args.output, |rel| {
            let mut name = rel.as_os_str().to_owned();
            name.push(".png");
            PathBuf::from(name)
        })?
    } else {
        vec![args.output.clone()]
    };
    // Every file any model reads is known before the first PNG is written,
    // and no PNG may land on one of them.
    let refs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    refuse_outputs_over(&refs, &[], args.overwrite)?;
    loader.note_files_of(&inputs);
    for output in &outputs {
        for target in targets(output, &views) {
            guard::check_output(&target)?;
        }
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs)
        .build()
        .context("cannot start the worker threads")?;
    // Progress in output rows over every frame of the run; shown for a
    // batch and for a long single job (a sheet, every debug view, 16×).
    let frames_of = |o: &RenderOptions| {
        (views.len() as u64) * u64::from(args.sheet.unwrap_or(1)) * u64::from(o.height)
    };
    let rows: u64 = per_model.iter().map(|(o, _)| frames_of(o)).sum();
    let long = inputs.len() > 1
        || views.len() > 1
        || args.sheet.is_some_and(|n| n > 1)
        || per_model.iter().any(|(o, _)| o.ssaa >= 16);
    let progress = Progress::of("render", rows, "rows", long);
    let profile_files = profiles.files();
    let shared: Vec<&Path> = profile_files
        .iter()
        .map(PathBuf::as_path)
        .chain(args.findings.as_deref())
        .collect();
    let units = Units::new(&["paths", "output"], &shared)?;
    let mut results = Vec::new();
    for ((input, output), (options, profile)) in inputs.iter().zip(&outputs).zip(&per_model) {
        let model_rows = AtomicU64::new(0);
        let rows_done = |n: u32| {
            model_rows.fetch_add(u64::from(n), Ordering::Relaxed);
            progress.add(u64::from(n));
        };
        let frames = Frames {
            options,
            views: &views,
            sheet: args.sheet,
            light_given: args.light.is_some(),
            rows_done: &rows_done,
        };
        let pngs: Vec<String> = targets(output, &views)
            .iter()
            .map(|p| p.display().to_string())
            .collect();
        let outcome = units.run(
            &[input],
            &pngs,
            || Reads::Listed(loader.files_of(input)),
            || {
                let wrote = pool.install(|| {
                    render_one(
                        &loader.load(input)?,
                        output,
                        profile,
                        &frames,
                        match (&args.findings, args.lint) {
                            (Some(report), _) => Findings::Report(report),
                            (None, true) => Findings::Lint,
                            (None, false) => Findings::None,
                        },
                    )
                })?;
                Ok(Done { value: (), wrote })
            },
        );
        // A model restored from the cache (or one that failed) counts whole.
        progress.add(frames_of(options).saturating_sub(model_rows.load(Ordering::Relaxed)));
        match outcome {
            Ok(done) => {
                for f in done.wrote {
                    info!("{}: wrote {}", input.display(), f.display());
                }
                results.push((input.clone(), FileStatus::Ok));
            }
            Err(error) => {
                log!("celkit: error: {error:#}");
                results.push((input.clone(), FileStatus::Unreadable));
            }
        }
    }
    progress.finish();
    units.finish();
    Ok(summarise(&results))
}
