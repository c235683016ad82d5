//! What the three checkers (`lint`, `texcheck`, `lines check`) share: their
//! report flags, `--explain`, and the batch run — every file checked in
//! parallel with a progress count, one report per input printed in input
//! order in the chosen format (an unreadable input as a report of its read
//! error), and one summary with the exit code.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Result};
use cel_report::render::{render, Format};
use cel_report::{FilterOptions, Names, Report, Rule};
use serde::{Deserialize, Serialize};

use crate::cache::{Done, Reads, Units};
use crate::common::{self, FileStatus};
use crate::invocation::BuildArgs;
use crate::limits::MemoryArg;
use crate::progress::Progress;
use crate::project::{RuleArgs, RuleFlags};

/// The flags every checker takes.
#[derive(clap::Args)]
pub struct ReportArgs {
    /// Output format.
    #[arg(long, default_value = "human", value_parser = |s: &str| s.parse::<Format>())]
    pub format: Format,
    #[command(flatten)]
    pub rules: RuleArgs,
    /// Files checked at once (0: one per core).
    #[arg(long, short = 'j', default_value_t = 0)]
    pub jobs: usize,
    /// Write the report here instead of stdout.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Print what a rule means (or every rule, without a code) and exit.
    #[arg(long, value_name = "CODE", num_args = 0..=1, default_missing_value = "")]
    pub explain: Option<String>,
    #[command(flatten)]
    pub memory: MemoryArg,
    #[command(flatten)]
    pub build: BuildArgs,
}

impl ReportArgs {
    /// With `--explain`, prints the rule (or every rule) and gives the exit code.
    pub fn explain<C>(&self, rules: &[Rule<C>]) -> Option<Result<ExitCode>> {
        let code = self.explain.as_deref()?;
        Some(explain(code, rules))
    }

    /// The user's `--ignore`/`--only`/`--severity`/`--deny`, as given.
    pub fn rule_flags(&self) -> RuleFlags<'_> {
        self.rules.flags()
    }

    /// Checks the rule flags' codes against `rules` (unknown codes are errors).
    pub fn check_rule_flags<C>(&self, rules: &[Rule<C>]) -> Result<()> {
        self.rule_flags().check(rules).map(drop)
    }

    /// Notes `inputs` as read, and refuses `-o FILE` when it names a folder
    /// or a file the run reads so far (checked again, against everything
    /// the run read, when the report is written).
    pub fn refuse_output_over(&self, inputs: &[&Path]) -> Result<()> {
        let outputs: Vec<&Path> = self.output.as_deref().into_iter().collect();
        common::refuse_outputs_over(inputs, &outputs, false)
    }

    /// Checks `files` in parallel with `check` (given each file's filter:
    /// the rule flags over the config's rules for it; it gives the file's
    /// report and the extras it wrote, such as overlays, and is restored
    /// from the cache when the run has one, as [`Caching`] says), prints one
    /// report per file in input order (a file that failed gives
    /// [`Report::unreadable`] with its error, and so does a folder that could
    /// not be walked) and the summary, and returns 0 clean, 1 failing
    /// findings, 2 any file unreadable.
    pub fn run_batch<C>(
        &self,
        label: &'static str,
        files: &[PathBuf],
        rules: &[Rule<C>],
        caching: Caching,
        check: impl Fn(&Path, &FilterOptions) -> Result<Done<Report>> + Sync + Send,
    ) -> Result<ExitCode> {
        let flags = self.rule_flags();
        let per_file: Vec<(&PathBuf, (FilterOptions, bool))> = files
            .iter()
            .map(|f| Ok((f, flags.for_file(f)?)))
            .collect::<Result<_>>()?;
        // The report's format and file are made from the reports after the
        // checks, so they are no part of a check's key. A file's filter
        // comes from the rule flags (keyed as options) and the config
        // (keyed by its bytes, for every unit).
        let units = Units::new(&["paths", "output", "format", "overlay"], &caching.shared)?;
        let progress = Progress::new(label, files.len());
        let results = common::run_parallel(&per_file, self.jobs, |(path, (filter, _))| {
            let extras: Vec<String> = (caching.writes)(path)
                .iter()
                .map(|p| p.display().to_string())
                .collect();
            let result = units.run(
                &[path],
                &extras,
                || Reads::Listed((caching.reads)(path)),
                || {
                    let done = check(path, filter)?;
                    Ok(Done {
                        value: CachedReport::from(done.value),
                        wrote: done.wrote,
                    })
                },
            );
            progress.tick();
            result.map(|done| Report::from(done.value))
        });
        progress.finish();
        units.finish();
        let mut reports = Vec::new();
        let mut statuses = Vec::new();
        for ((path, (_, deny)), result) in per_file.into_iter().zip(results) {
            match result {
                Ok(report) => {
                    let status = if report.fails(deny) {
                        FileStatus::Failed
                    } else {
                        FileStatus::Ok
                    };
                    statuses.push((path.clone(), status));
                    reports.push(report);
                }
                Err(error) => {
                    let message = format!("{error:#}");
                    log!("celkit: error: {message}");
                    statuses.push((path.clone(), FileStatus::Unreadable));
                    reports.push(Report::unreadable(path.display().to_string(), message));
                }
            }
        }
        for (folder, message) in crate::walk::failures() {
            reports.push(Report::unreadable(folder.display().to_string(), message));
        }
        let any_checked = reports.iter().any(|r| r.read_error().is_none());
        if any_checked || self.format != Format::Human {
            let color = self.output.is_none() && common::use_color_stdout();
            let text = render(
                self.format,
                &reports,
                rules,
                &format!("celkit {label}"),
                color,
            );
            common::emit(self.output.as_deref(), &text)?;
        }
        Ok(common::summarise(&statuses))
    }
}

/// What the checks of a batch read and write besides their reports, for the cache.
pub struct Caching<'a> {
    /// Files every check reads (a profile or preset file, `--texture`).
    pub shared: Vec<&'a Path>,
    /// The files the check of one input reads, listed before it runs.
    pub reads: &'a (dyn Fn(&Path) -> Vec<PathBuf> + Sync),
    /// The files the check of one input may write besides its report (an overlay).
    pub writes: &'a (dyn Fn(&Path) -> Vec<PathBuf> + Sync),
}

/// A check with no files of its own besides `input`.
pub fn reads_itself(input: &Path) -> Vec<PathBuf> {
    vec![input.to_path_buf()]
}

/// A check that writes nothing besides its report.
pub fn writes_nothing(_: &Path) -> Vec<PathBuf> {
    Vec::new()
}

/// A report as the cache keeps it: with the names the JSON leaves out.
#[derive(Serialize, Deserialize)]
struct CachedReport {
    report: Report,
    names: Names,
}

impl From<Report> for CachedReport {
    fn from(mut report: Report) -> CachedReport {
        let names = std::mem::take(&mut report.names);
        CachedReport { report, names }
    }
}

impl From<CachedReport> for Report {
    fn from(cached: CachedReport) -> Report {
        Report {
            names: cached.names,
            ..cached.report
        }
    }
}

/// Prints rule `code` (or every rule, for an empty code) as Markdown.
fn explain<C>(code: &str, rules: &[Rule<C>]) -> Result<ExitCode> {
    let chosen: Vec<&Rule<C>> = rules
        .iter()
        .filter(|r| code.is_empty() || r.code.eq_ignore_ascii_case(code))
        .collect();
    if chosen.is_empty() {
        bail!(
            "unknown rule code `{code}` (known: {})",
            rules.iter().map(|r| r.code).collect::<Vec<_>>().join(", ")
        );
    }
    let text = chosen
        .iter()
        .map(|r| r.to_markdown())
        .collect::<Vec<_>>()
        .join("\n");
    common::emit(None, &text)?;
    Ok(ExitCode::SUCCESS)
}
