//! `celkit lint`: vertex-colour conventions and outline geometry, as findings.

use crate::checker::ReportArgs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, Context, Result};
use cel_profile::Profile;
use cel_report::render::{render, Format};
use cel_report::{FilterOptions, Report};
use cel_scene::Scene;

use super::demo::DemoContext;
use crate::common;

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
    /// Profile: a built-in name (ggxrd, ggxrd-multiplicative) or a JSON file.
    #[arg(long, default_value = "ggxrd", value_name = "NAME|FILE")]
    profile: String,
    #[command(flatten)]
    report: ReportArgs,
}

/// Loads and lints one file under `profile`, with the user's filters applied.
pub fn lint_file(path: &Path, profile: &Profile, filter: &FilterOptions) -> Result<Report> {
    let mut scene = Scene::load(path).map_err(|e| anyhow!(e))?;
    // The lint reads only the decoded attributes: free the raw buffers early.
    scene.buffers = Vec::new();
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
    let profile = Profile::resolve(&args.profile).map_err(|e| anyhow!("--profile: {e}"))?;
    let filter = report.filter(cel_lint::RULES)?;
    let files = common::collect_inputs(&args.paths, &["gltf", "glb"])?;
    report.refuse_output_over(&files.iter().map(PathBuf::as_path).collect::<Vec<_>>())?;
    report.run_batch(
        "lint",
        &files,
        cel_lint::RULES,
        |path| lint_file(path, &profile, &filter),
        |_, report| Ok(report),
    )
}

/// Lints `path` with the default profile and writes the report in every
/// format into `ctx.out` as `<stem>.lint.{json,sarif,txt}`.
pub fn demo_reports(ctx: &DemoContext, path: &Path) -> Result<(Report, Vec<PathBuf>)> {
    let profile = Profile::ggxrd();
    let report = lint_file(path, &profile, &FilterOptions::default())
        .with_context(|| format!("linting {}", path.display()))?;
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("model")
        .to_string();
    let mut written = Vec::new();
    let reports = std::slice::from_ref(&report);
    for (format, ext) in [
        (Format::Json, "json"),
        (Format::Sarif, "sarif"),
        (Format::Human, "txt"),
    ] {
        let out = ctx.output(&format!("{stem}.lint.{ext}"));
        let text = render(format, reports, cel_lint::RULES, "celkit lint", false);
        common::write_atomic(&out, text.as_bytes())?;
        written.push(out);
    }
    Ok((report, written))
}

/// One line per finding code with its count, for the demo's console.
pub fn summary_line(report: &Report) -> String {
    let c = report.counts();
    let mut codes: Vec<&str> = report
        .findings
        .iter()
        .filter(|f| f.severity <= cel_report::Severity::Warning)
        .map(|f| f.code.as_str())
        .collect();
    codes.sort_unstable();
    codes.dedup();
    format!(
        "{} error(s), {} warning(s), {} info(s){}",
        c.errors,
        c.warnings,
        c.infos,
        if codes.is_empty() {
            String::new()
        } else {
            format!(": {}", codes.join(", "))
        }
    )
}

/// The demo stage: lint both samples, reports in JSON, SARIF and text.
pub fn demo(ctx: &DemoContext) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for path in [ctx.clean_sample(), ctx.mistakes_sample()] {
        let (report, files) = demo_reports(ctx, &path)?;
        eprintln!("lint {}: {}", path.display(), summary_line(&report));
        written.extend(files);
    }
    Ok(written)
}
