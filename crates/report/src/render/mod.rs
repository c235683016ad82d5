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
    /// One self-contained HTML page ([`crate::html`]), without pictures.
    Html,
}

impl std::str::FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "human" => Ok(Format::Human),
            "json" => Ok(Format::Json),
            "sarif" => Ok(Format::Sarif),
            "html" => Ok(Format::Html),
            other => Err(format!(
                "unknown format `{other}` (use human, json, sarif or html)"
            )),
        }
    }
}

/// Renders `reports` in `format`. JSON gives an array with one report per
/// input, in the order given; SARIF gives one log with one run; HTML one
/// page with a section per input. Human text leaves out the reports of
/// unreadable inputs (the CLI prints their error on stderr); the page shows
/// their error.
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
        Format::Html => {
            let docs: Vec<crate::Rule> = rules.iter().map(crate::Rule::doc).collect();
            let checker = tool.strip_prefix("celkit ").unwrap_or(tool);
            let models: Vec<crate::html::ModelPage> = reports
                .iter()
                .map(|r| {
                    if let Some(error) = r.read_error() {
                        let mut page = crate::html::ModelPage::new(r.uri.clone());
                        page.error = Some(error.to_string());
                        return page;
                    }
                    let mut page = crate::html::ModelPage::new(r.uri.clone())
                        .with_check(crate::html::Checked::new(checker, r, &docs[..]));
                    page.notes.push(
                        "No pictures here: `celkit report` adds a picture of where each finding is."
                            .into(),
                    );
                    page
                })
                .collect();
            crate::html::page(
                &format!("{tool} report"),
                &models,
                &format!("{tool} {}", env!("CARGO_PKG_VERSION")),
            )
        }
    }
}
