//! The `lint` stage: lint both samples, reports in JSON, SARIF and text.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use cel_profile::Profile;
use cel_report::render::{render, Format};
use cel_report::{FilterOptions, Report};

use super::DemoPaths;
use crate::commands::lint::lint_file;
use crate::common;

/// Lints `path` with the default profile and writes the report in every
/// format into the output folder as `<stem>.lint.{json,sarif,txt}`.
pub fn lint_and_write(paths: &DemoPaths, path: &Path) -> Result<(Report, Vec<PathBuf>)> {
    let profile = Profile::ggxrd();
    let report = lint_file(&paths.loader, path, &profile, &FilterOptions::default())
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
        let out = paths.output(&format!("{stem}.lint.{ext}"));
        let text = render(format, reports, cel_lint::RULES, "celkit lint", false);
        common::write_atomic(&out, text.as_bytes())?;
        written.push(out);
    }
    Ok((report, written))
}

/// The counts of a report and the codes of its errors and warnings, for the console.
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

/// The stage.
pub fn stage(paths: &DemoPaths) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for path in [paths.clean_sample(), paths.mistakes_sample()] {
        let (report, files) = lint_and_write(paths, &path)?;
        info!("lint {}: {}", path.display(), summary_line(&report));
        written.extend(files);
    }
    Ok(written)
}
