//! `celkit lint`: vertex-colour conventions and outline geometry, as findings.

use crate::cache::Done;
use crate::checker::{writes_nothing, Caching, ReportArgs};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use cel_profile::Profile;
use cel_report::{FilterOptions, Report};

use crate::project::Profiles;
use crate::{common, models};

/// `celkit lint` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit lint samples/character.gltf
  celkit lint assets/ --format json -o lint.json --jobs 4
  celkit lint model.glb --profile ggxrd-multiplicative --ignore COLOR_UNPAINTED --deny warnings
  celkit lint --explain CONTROL_SEAM

Exit codes: 0 no errors, 1 errors (or warnings under --deny warnings), 2 a file could not be read.")]
pub struct Args {
    /// glTF / GLB files, or folders to search for .gltf and .glb files.
    #[arg(required_unless_present = "explain")]
    paths: Vec<PathBuf>,
    /// Profile: a built-in name (ggxrd, ggxrd-scaled, ggxrd-multiplicative) or a JSON file
    /// (default: celkit.toml's `profile`, else ggxrd).
    #[arg(long, value_name = "NAME|FILE")]
    profile: Option<String>,
    #[command(flatten)]
    report: ReportArgs,
    #[command(flatten)]
    root: models::RootArg,
}

/// Loads and lints one file under `profile`, with the user's filters applied.
pub fn lint_file(
    loader: &models::ModelLoader,
    path: &Path,
    profile: &Profile,
    filter: &FilterOptions,
) -> Result<Report> {
    let mut scene = loader.load(path)?;
    // The lint reads the decoded attributes and image headers: free the rest early.
    scene.release_attribute_buffers();
    let mut report = cel_lint::lint_scene(&scene, profile, &path.display().to_string());
    filter.apply(&mut report);
    Ok(report)
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let report = &args.report;
    if let Some(done) = report.explain(cel_lint::RULES) {
        return done;
    }
    let profiles = Profiles::new(args.profile.as_deref())?;
    report.check_rule_flags(cel_lint::RULES)?;
    let loader = models::ModelLoader::new(&args.root, &args.paths)?.with_memory(report.memory);
    let files = common::collect_inputs(&args.paths, &["gltf", "glb"])?;
    report.refuse_output_over(&files.iter().map(PathBuf::as_path).collect::<Vec<_>>())?;
    let profile_files = profiles.files();
    let caching = Caching {
        shared: profile_files.iter().map(PathBuf::as_path).collect(),
        reads: &|path| loader.files_of(path),
        writes: &writes_nothing,
    };
    report.run_batch("lint", &files, cel_lint::RULES, caching, |path, filter| {
        Ok(Done {
            value: lint_file(&loader, path, &*profiles.for_file(path)?, filter)?,
            wrote: Vec::new(),
        })
    })
}
