//! What the three checkers (`lint`, `texcheck`, `lines check`) share: their
//! report flags, `--explain`, and the batch run — every file checked in
//! parallel with a progress count, one report per input printed in input
//! order in the chosen format (an unreadable input as a report of its read
//! error), and one summary with the exit code.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Result};
use cel_report::render::{render, Format};
use cel_report::{FilterOptions, Report, Rule};

use crate::common::{self, FileStatus};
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
    /// the rule flags over the config's rules for it), then hands each
    /// result to `finish` in input order (to write per-file extras such as
    /// overlays) for its report; prints one report per file (a file that
    /// failed gives [`Report::unreadable`] with its error, and so does a
    /// folder that could not be walked) and the summary, and returns
    /// 0 clean, 1 failing findings, 2 any file unreadable.
    pub fn run_batch<T: Send, C>(
        &self,
        label: &'static str,
        files: &[PathBuf],
        rules: &[Rule<C>],
        check: impl Fn(&Path, &FilterOptions) -> Result<T> + Sync + Send,
        mut finish: impl FnMut(&Path, T) -> Result<Report>,
    ) -> Result<ExitCode> {
        let flags = self.rule_flags();
        let per_file: Vec<(&PathBuf, (FilterOptions, bool))> = files
            .iter()
            .map(|f| Ok((f, flags.for_file(f)?)))
            .collect::<Result<_>>()?;
        let progress = Progress::new(label, files.len());
        let results = common::run_parallel(&per_file, self.jobs, |(path, (filter, _))| {
            let result = check(path, filter);
            progress.tick();
            result
        });
        progress.finish();
        let mut reports = Vec::new();
        let mut statuses = Vec::new();
        for ((path, (_, deny)), result) in per_file.into_iter().zip(results) {
            match result.and_then(|checked| finish(path, checked)) {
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
