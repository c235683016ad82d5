//! `celkit report`: one self-contained HTML page for one model or a batch:
//! the lint, the lines check and the texcheck of the textures the materials
//! name, together, each finding with its picture from the preview; the
//! page itself is `cel_report::html`. Glue only: the checkers check, the
//! preview makes the pictures, the page lays them out.

mod checks;
mod pictures;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::Result;
use cel_profile::Profile;
use cel_report::html::{page, ModelPage};
use cel_report::{FilterOptions, Rule};

use crate::cache::{whole_run, Replay};
use crate::common::{self, FileStatus};
use crate::invocation::BuildArgs;
use crate::progress::Progress;
use crate::project::{self, Profiles, RuleArgs};
use crate::{guard, models};

use checks::check_model;
use pictures::picture_model;
pub use pictures::PictureSizes;

/// `celkit report` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit report samples/character_mistakes.gltf -o report.html
  celkit report assets/ -o assets-report.html --jobs 2
  celkit report model.glb -o report.html --ignore COLOR_UNPAINTED --deny warnings

One page for one model or a batch (a batch opens with an index, worst first): the
findings of lint, lines check and texcheck (of the ilm / line textures the materials
name) grouped by mesh and severity, each with a picture of where it is, the COLOR_0
histograms, a turntable and every debug view with its legend. Everything is inside
the file: open it in any browser, offline.
Exit codes: 0 no errors, 1 errors (or warnings under --deny warnings), 2 a file could not be read.")]
pub struct Args {
    /// glTF / GLB files, or folders to search for them.
    #[arg(required = true)]
    paths: Vec<PathBuf>,
    /// The HTML page to write.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: PathBuf,
    /// Profile: a built-in name (ggxrd, ggxrd-multiplicative) or a JSON file
    /// (default: celkit.toml's `profile`, else ggxrd).
    #[arg(long, value_name = "NAME|FILE")]
    profile: Option<String>,
    /// Rule codes of any of the three checkers.
    #[command(flatten)]
    rules: RuleArgs,
    /// Side of the four views (front, back, sides) the finding pictures are cropped from,
    /// pixels (default: celkit.toml's `report.size`, else 800).
    #[arg(long, value_name = "PIXELS")]
    size: Option<u32>,
    /// Samples per pixel of every picture: 1, 4 or 16 (default: celkit.toml's
    /// `report.ssaa`, else 4).
    #[arg(long)]
    ssaa: Option<u32>,
    /// Models checked at once (0: one per core); the page is the same for any value.
    #[arg(long, short = 'j', default_value_t = 0)]
    jobs: usize,
    #[command(flatten)]
    root: models::RootArg,
    #[command(flatten)]
    build: BuildArgs,
}

/// The rules of all three checkers, for the filters and the explanations.
pub fn all_rules() -> Vec<Rule> {
    let lint = cel_lint::RULES.iter().map(Rule::doc);
    let lines = cel_lines::RULES.iter().map(Rule::doc);
    let texcheck = cel_texpack::RULES.iter().map(Rule::doc);
    let mut rules: Vec<Rule> = lint.chain(lines).chain(texcheck).collect();
    // LINE_DIAGONAL is both a lines-check and a texcheck code: filter by it once.
    let mut seen = std::collections::BTreeSet::new();
    rules.retain(|r| seen.insert(r.code));
    rules
}

/// Checks and pictures one model: its part of the page, and whether a
/// checker could not run.
pub fn report_model(
    loader: &models::ModelLoader,
    path: &Path,
    profile: &Profile,
    filter: &FilterOptions,
    sizes: &PictureSizes,
) -> Result<(ModelPage<'static>, bool)> {
    let checked = check_model(loader, path, profile, filter)?;
    picture_model(checked, profile, sizes)
}

/// The page of `pages` (a model that could not be read becomes its error).
pub fn render_page(files: &[PathBuf], pages: Vec<Result<(ModelPage<'static>, bool)>>) -> String {
    let models: Vec<ModelPage> = files
        .iter()
        .zip(pages)
        .map(|(path, result)| match result {
            Ok((page, _)) => page,
            Err(error) => {
                let mut page = ModelPage::new(path.display().to_string());
                page.error = Some(format!("{error:#}"));
                page
            }
        })
        .collect();
    let title = match files {
        [one] => format!(
            "celkit report: {}",
            one.file_name().unwrap_or_default().to_string_lossy()
        ),
        many => format!("celkit report: {} models", many.len()),
    };
    page(
        &title,
        &models,
        &format!("celkit {}", env!("CARGO_PKG_VERSION")),
    )
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let profiles = Profiles::new(args.profile.as_deref())?;
    let flags = args.rules.flags();
    flags.check(&all_rules())?;
    let loader = models::ModelLoader::new(&args.root, &args.paths)?;
    let files = common::collect_inputs(&args.paths, &["gltf", "glb"])?;
    // Each model's profile, rules and picture sizes: the flags over celkit.toml's.
    let mut per_model = Vec::new();
    for path in &files {
        let mut report = project::settings_for(path)?.report;
        report.size = report.size.or_flag(args.size);
        report.ssaa = report.ssaa.or_flag(args.ssaa);
        let sizes = PictureSizes::of(&report)?;
        let (filter, deny) = flags.for_file(path)?;
        per_model.push((path, profiles.for_file(path)?, filter, deny, sizes));
    }
    let inputs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    common::refuse_outputs_over(&inputs, &[&args.output], false)?;
    loader.note_files_of(&files);
    guard::check_output(&args.output)?;
    // The page is one output of every model: the whole run is one unit.
    let shared = profiles.files();
    let shared: Vec<&Path> = shared.iter().map(PathBuf::as_path).collect();
    whole_run(&inputs, &shared, || {
        write_report(&args, &loader, &files, &per_model)
    })
}

/// Each model's path, profile, findings filter, `--deny warnings` and picture sizes.
type PerModel<'a> = (&'a PathBuf, Arc<Profile>, FilterOptions, bool, PictureSizes);

/// Checks and pictures every model and writes the page.
fn write_report(
    args: &Args,
    loader: &models::ModelLoader,
    files: &[PathBuf],
    per_model: &[PerModel],
) -> Result<Replay> {
    let progress = Progress::new("report", files.len());
    let results =
        common::run_parallel(per_model, args.jobs, |(path, profile, filter, _, sizes)| {
            let result = report_model(loader, path, profile, filter, sizes);
            progress.tick();
            result
        });
    progress.finish();
    let statuses: Vec<(PathBuf, FileStatus)> = per_model
        .iter()
        .zip(&results)
        .map(|((path, _, _, deny, _), result)| {
            let status = match result {
                Err(error) => {
                    log!("celkit: error: {error:#}");
                    FileStatus::Unreadable
                }
                Ok((page, incomplete)) => {
                    for note in page.notes.iter().filter(|_| *incomplete) {
                        log!("celkit: {}: {note}", path.display());
                    }
                    if *incomplete {
                        FileStatus::Unreadable
                    } else if page.fails(*deny) {
                        FileStatus::Failed
                    } else {
                        FileStatus::Ok
                    }
                }
            };
            (path.to_path_buf(), status)
        })
        .collect();
    common::write_atomic(&args.output, render_page(files, results).as_bytes())?;
    Ok(Replay {
        notes: vec![format!("wrote {}", args.output.display())],
        exit: common::summarise_code(&statuses),
        ..Replay::default()
    })
}
