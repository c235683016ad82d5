//! Renderers: the same findings as human text, validator-shaped JSON, or SARIF.

mod human;
mod json;
mod sarif;
mod uri;

pub use human::human;
pub use json::{json, report_json};
pub use sarif::{sarif, SARIF_SCHEMA};
pub use uri::artifact_uri;

/// The output formats every checker offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Format {
    /// Compiler-like text for a person.
    #[default]
    Human,
    /// The Khronos glTF-Validator report shape, with celkit's fields added.
    Json,
    /// SARIF 2.1.0 for CI code scanning.
    Sarif,
}

impl std::str::FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "human" => Ok(Format::Human),
            "json" => Ok(Format::Json),
            "sarif" => Ok(Format::Sarif),
            other => Err(format!(
                "unknown format `{other}` (use human, json or sarif)"
            )),
        }
    }
}

/// Renders `reports` in `format`. JSON gives an array with one report per
/// input, in the order given; SARIF gives one log with one run. Human text
/// leaves out the reports of unreadable inputs (the CLI prints their error
/// on stderr).
pub fn render<C>(
    format: Format,
    reports: &[crate::Report],
    rules: &[crate::Rule<C>],
    tool: &str,
    color: bool,
) -> String {
    match format {
        Format::Human => human(reports, color),
        Format::Json => {
            let value = json(reports, tool);
            let mut text =
                serde_json::to_string_pretty(&value).expect("JSON values always serialise");
            text.push('\n');
            text
        }
        Format::Sarif => {
            let mut text = serde_json::to_string_pretty(&sarif(reports, rules, tool))
                .expect("JSON values always serialise");
            text.push('\n');
            text
        }
    }
}
