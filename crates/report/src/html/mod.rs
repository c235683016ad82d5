//! The HTML report: one self-contained page (pictures inlined as `data:`
//! URIs, style inline, a few lines of plain script for filtering, nothing
//! fetched) for one model or a batch. It renders reports plus pictures: the
//! checkers' findings grouped by mesh and severity, each with its picture,
//! message, hint, values as small tables and the rule's explanation; the
//! lint's `COLOR_0` statistics as histograms; a turntable; debug views with
//! their legends; for a batch, an index of the models, worst first. The
//! pictures are PNG bytes made by whoever calls it (the preview); this module
//! only lays them out. The same input gives the same bytes.
//!
//! ```
//! use cel_report::html::{page, Checked, ModelPage};
//! use cel_report::{Finding, Report, Rule, Severity};
//! let rules = [Rule { code: "COLOR_MISSING", default_severity: Severity::Error,
//!     summary: "no COLOR_0", explanation: "The shader reads white.", values: &[], check: () }];
//! let mut report = Report::new("m.gltf");
//! report.push(Finding::new("COLOR_MISSING", Severity::Error, "no COLOR_0")
//!     .at_pointer("/meshes/0/primitives/0/attributes/COLOR_0"));
//! let model = ModelPage::new("m.gltf").with_check(Checked::new("lint", &report, &rules));
//! let html = page("celkit report", &[model], "celkit 0.1.0");
//! assert!(html.starts_with("<!DOCTYPE html>") && html.contains("COLOR_MISSING"));
//! assert!(html.contains("The shader reads white."));
//! ```

mod card;
mod charts;
mod escape;
mod index;
mod model;

pub use escape::{escape, png_data_uri, with_code};

use std::borrow::Cow;

use crate::{Counts, Report, Rule, Severity};

/// A picture on the page: PNG bytes, their size in pixels, and what it shows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Picture {
    /// The PNG file's bytes.
    pub png: Vec<u8>,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Text for readers who cannot see it (`alt`).
    pub alt: String,
    /// The caption under it (what view, how many places it shows).
    pub caption: String,
}

/// What a legend swatch looks like.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Swatch {
    /// One colour, sRGB bytes.
    Colour([u8; 3]),
    /// A ramp through these colours (sRGB bytes), left to right.
    Ramp(Vec<[u8; 3]>),
}

/// One line of a legend: a swatch and what it means.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LegendEntry {
    /// The colour or ramp.
    pub swatch: Swatch,
    /// What it means (`error: a listed place`, `0 → 1`).
    pub label: String,
}

/// What the colours of a picture mean.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Legend {
    /// What the picture shows (`COLOR_0 A (outline thickness)`).
    pub title: String,
    /// Every colour it uses.
    pub entries: Vec<LegendEntry>,
}

/// A debug view: its pictures (one, or one per side) and their legend.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct View {
    /// The pictures, side by side.
    pub pictures: Vec<Picture>,
    /// What their colours mean.
    pub legend: Legend,
}

/// One checker's report on the page, with the rules that explain its codes
/// and a picture per finding (aligned with `report.findings`; `None` where
/// there is none). The report and rules are borrowed or owned.
#[derive(Debug, Clone)]
pub struct Checked<'a> {
    /// The checker, as its command is called (`lint`, `lines check`, `texcheck`).
    pub checker: String,
    /// What it found.
    pub report: Cow<'a, Report>,
    /// Its rule table (code, summary, explanation), for the explanations.
    pub rules: Cow<'a, [Rule]>,
    /// The picture of each finding.
    pub pictures: Vec<Option<Picture>>,
}

impl<'a> Checked<'a> {
    /// A borrowed report without pictures.
    pub fn new(checker: impl Into<String>, report: &'a Report, rules: &'a [Rule]) -> Self {
        Checked::owning(checker, Cow::Borrowed(report), Cow::Borrowed(rules))
    }

    /// A report without pictures, owned or borrowed.
    pub fn owning(
        checker: impl Into<String>,
        report: Cow<'a, Report>,
        rules: Cow<'a, [Rule]>,
    ) -> Self {
        Checked {
            checker: checker.into(),
            report,
            rules,
            pictures: Vec::new(),
        }
    }

    /// With a picture per finding.
    pub fn with_pictures(mut self, pictures: Vec<Option<Picture>>) -> Self {
        self.pictures = pictures;
        self
    }
}

/// Everything the page says about one model.
#[derive(Debug, Clone)]
pub struct ModelPage<'a> {
    /// The model file, as the user named it.
    pub uri: String,
    /// Why it could not be checked, if it could not be read.
    pub error: Option<String>,
    /// The checkers' reports.
    pub checks: Vec<Checked<'a>>,
    /// Sentences about the run (a checker that did not apply, and why).
    pub notes: Vec<String>,
    /// A small picture for the batch index.
    pub thumbnail: Option<Picture>,
    /// The shaded model turning round.
    pub turntable: Option<Picture>,
    /// What the colours of the finding pictures mean.
    pub picture_legends: Vec<Legend>,
    /// Debug views with their legends.
    pub views: Vec<View>,
}

impl<'a> ModelPage<'a> {
    /// A page for `uri` with nothing on it yet.
    pub fn new(uri: impl Into<String>) -> Self {
        ModelPage {
            uri: uri.into(),
            error: None,
            checks: Vec::new(),
            notes: Vec::new(),
            thumbnail: None,
            turntable: None,
            picture_legends: Vec::new(),
            views: Vec::new(),
        }
    }

    /// Adds a checker's report.
    pub fn with_check(mut self, check: Checked<'a>) -> Self {
        self.checks.push(check);
        self
    }

    /// True when the model fails the gate: it could not be read, or any
    /// checker found an error (or a warning, with `deny_warnings`).
    pub fn fails(&self, deny_warnings: bool) -> bool {
        self.error.is_some() || self.checks.iter().any(|c| c.report.fails(deny_warnings))
    }

    /// Finding counts over every checker.
    pub fn counts(&self) -> Counts {
        let mut counts = Counts::default();
        for check in &self.checks {
            let c = check.report.counts();
            counts.errors += c.errors;
            counts.warnings += c.warnings;
            counts.infos += c.infos;
            counts.hints += c.hints;
        }
        counts
    }
}

const STYLE: &str = include_str!("style.css");
const SCRIPT: &str = include_str!("filter.js");

/// Every severity, most serious first.
const SEVERITIES: [Severity; 4] = [
    Severity::Error,
    Severity::Warning,
    Severity::Info,
    Severity::Hint,
];

/// The whole page: `title`, then (for several models) the index, then each
/// model's section; `generator` names the tool in the footer.
pub fn page(title: &str, models: &[ModelPage], generator: &str) -> String {
    let mut html = String::new();
    html.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    html.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
    html.push_str(&format!("<title>{}</title>\n", escape(title)));
    html.push_str(&format!("<style>\n{STYLE}</style>\n</head>\n<body>\n"));
    html.push_str(&format!(
        "<header><h1>{}</h1></header>\n<main>\n",
        escape(title)
    ));
    html.push_str(&filters(models));
    if models.len() > 1 {
        html.push_str(&index::index(models));
    }
    for (i, model) in models.iter().enumerate() {
        html.push_str(&model::section(model, &format!("m{i}")));
    }
    html.push_str(&format!(
        "</main>\n<footer>Written by {}.</footer>\n<script>\n{SCRIPT}</script>\n</body>\n</html>\n",
        escape(generator)
    ));
    html
}

/// The filter bar: a box per severity with its count, and a rule picker.
fn filters(models: &[ModelPage]) -> String {
    let mut counts = Counts::default();
    let mut codes: Vec<&str> = Vec::new();
    for model in models {
        let c = model.counts();
        counts.errors += c.errors;
        counts.warnings += c.warnings;
        counts.infos += c.infos;
        counts.hints += c.hints;
        for check in &model.checks {
            codes.extend(check.report.findings.iter().map(|f| f.code.as_str()));
        }
    }
    codes.sort_unstable();
    codes.dedup();
    if codes.is_empty() {
        return String::new();
    }
    let mut html = String::from("<form class=\"filters\" id=\"filters\"><span>Show</span>");
    for severity in SEVERITIES {
        let n = severity_count(&counts, severity);
        html.push_str(&format!(
            "<label class=\"sev-{0}\"><input type=\"checkbox\" name=\"severity\" value=\"{0}\" checked> {0} ({n})</label>",
            severity.name()
        ));
    }
    html.push_str("<label>rule <select id=\"rule\"><option value=\"\">all rules</option>");
    for code in codes {
        html.push_str(&format!("<option>{}</option>", escape(code)));
    }
    html.push_str("</select></label></form>\n");
    html
}

/// The count of one severity.
fn severity_count(counts: &Counts, severity: Severity) -> usize {
    match severity {
        Severity::Error => counts.errors,
        Severity::Warning => counts.warnings,
        Severity::Info => counts.infos,
        Severity::Hint => counts.hints,
    }
}

/// `2 errors · 6 warnings · 8 infos` as badges (or `no findings`).
fn count_badges(counts: &Counts) -> String {
    let parts: Vec<String> = SEVERITIES
        .iter()
        .filter(|&&s| severity_count(counts, s) > 0)
        .map(|&s| {
            let n = severity_count(counts, s);
            let noun = match (s, n) {
                (Severity::Error, 1) => "error",
                (Severity::Error, _) => "errors",
                (Severity::Warning, 1) => "warning",
                (Severity::Warning, _) => "warnings",
                (Severity::Info, 1) => "info",
                (Severity::Info, _) => "infos",
                (Severity::Hint, 1) => "hint",
                (Severity::Hint, _) => "hints",
            };
            format!("<span class=\"badge sev-{}\">{n} {noun}</span>", s.name())
        })
        .collect();
    if parts.is_empty() {
        "<span class=\"badge clean\">no findings</span>".to_string()
    } else {
        parts.join(" ")
    }
}

/// An `<img>` of a picture, its size given so the page does not jump.
fn img(picture: &Picture, class: &str) -> String {
    format!(
        "<img class=\"{class}\" src=\"{}\" width=\"{}\" height=\"{}\" alt=\"{}\">",
        png_data_uri(&picture.png),
        picture.width,
        picture.height,
        escape(&picture.alt)
    )
}

/// A picture with its caption.
fn figure(picture: &Picture, class: &str) -> String {
    format!(
        "<figure class=\"{class}\">{}<figcaption>{}</figcaption></figure>",
        img(picture, "shot"),
        escape(&picture.caption)
    )
}

/// A legend as a list of swatches.
fn legend(legend: &Legend) -> String {
    let mut html = String::from("<ul class=\"legend\">");
    for entry in &legend.entries {
        let style = match &entry.swatch {
            Swatch::Colour(c) => format!("background:{}", css_colour(*c)),
            Swatch::Ramp(stops) => format!(
                "background:linear-gradient(to right,{})",
                stops
                    .iter()
                    .map(|c| css_colour(*c))
                    .collect::<Vec<_>>()
                    .join(",")
            ),
        };
        let wide = matches!(entry.swatch, Swatch::Ramp(_));
        html.push_str(&format!(
            "<li><span class=\"swatch{}\" style=\"{style}\"></span>{}</li>",
            if wide { " ramp" } else { "" },
            escape(&entry.label)
        ));
    }
    html.push_str("</ul>");
    html
}

/// `#rrggbb`.
fn css_colour([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Finding, Location, LocationKind};

    const RULES: &[Rule] = &[
        Rule {
            code: "SEAM",
            default_severity: Severity::Error,
            summary: "split corners disagree",
            explanation: "Weld the `COLOR_0` values.",
            values: &[],
            check: (),
        },
        Rule {
            code: "TINY",
            default_severity: Severity::Warning,
            summary: "too thin",
            explanation: "Raise A.",
            values: &[],
            check: (),
        },
    ];

    fn lint() -> Report {
        let mut r = Report::new("m.gltf");
        r.names = crate::Names::new(
            [("/meshes/0".to_string(), "head".to_string())].into(),
            [('A', "outline_thickness")],
        );
        let mut location = Location::new(LocationKind::Vertex, 100);
        location.add_vertex(7, [0.5, 1.0, -0.25]);
        r.push(
            Finding::new("TINY", Severity::Warning, "thin <script>alert(1)</script>")
                .at_pointer("/meshes/1/primitives/0/attributes/COLOR_0"),
        );
        r.push(
            Finding::new("SEAM", Severity::Error, "seam")
                .at_pointer("/meshes/0/primitives/0/attributes/COLOR_0")
                .with_location(location)
                .with_values(serde_json::json!({"channels": {"A": {"maxDifference": 0.15}}}))
                .with_hint("run `celkit bake`"),
        );
        r.info.insert(
            "primitives".into(),
            serde_json::json!([{"pointer": "/meshes/0/primitives/0", "vertices": 100, "triangles": 50,
                "color": {"format": "VEC4 FLOAT", "channels": {"A": {"control": "outline_thickness",
                "min": 0.4, "max": 0.6, "mean": 0.5, "histogram": [0,0,0,0,40,60,0,0,0,0],
                "standard": 0.5, "atStandard": 0.6}}}}]),
        );
        r
    }

    fn picture(caption: &str) -> Picture {
        Picture {
            png: vec![137, 80, 78, 71],
            width: 4,
            height: 2,
            alt: "a view".into(),
            caption: caption.into(),
        }
    }

    #[test]
    fn findings_are_grouped_by_mesh_then_severity_with_their_picture_and_explanation() {
        let lint = lint();
        let mut texture = Report::new("ilm.png");
        texture.push(Finding::new("TINY", Severity::Warning, "a texel"));
        let model = ModelPage::new("m.gltf")
            .with_check(
                Checked::new("lint", &lint, RULES)
                    .with_pictures(vec![None, Some(picture("back · 1 of 1"))]),
            )
            .with_check(Checked::new("texcheck", &texture, RULES));
        let html = page("t", &[model], "celkit test");
        let head = html.find("<h3>Mesh 0 · head</h3>").expect("mesh 0 by name");
        let mesh1 = html.find("<h3>Mesh 1</h3>").expect("mesh 1");
        let tex = html.find("<h3>Texture ilm.png</h3>").expect("the texture");
        assert!(head < mesh1 && mesh1 < tex);
        let seam = html.find("data-rule=\"SEAM\"").unwrap();
        assert!(head < seam && seam < mesh1, "SEAM is under mesh 0");
        assert!(html[head..seam].contains("<h4>Errors (1)</h4>"));
        // The picture, inlined, with its size and caption; the other card has none.
        assert!(html.contains("<img class=\"shot\" src=\"data:image/png;base64,iVBORw==\" width=\"4\" height=\"2\" alt=\"a view\">"));
        assert!(html.contains("<figcaption>back · 1 of 1</figcaption>"));
        assert_eq!(html.matches("finding sev-warning no-picture").count(), 2);
        // Words, tables, the hint's command, the explanation one click away.
        assert!(html.contains("mesh “head” (mesh 0), primitive 0, COLOR_0: 1 of 100 vertices"));
        assert!(html.contains("<td>A (outline thickness)</td><td class=\"n\">0.15</td>"));
        assert!(html.contains("<strong>Fix:</strong> run <code>celkit bake</code>"));
        assert!(html.contains("<details class=\"rule\"><summary>What SEAM means</summary><p><strong>Split corners disagree.</strong> Weld the <code>COLOR_0</code> values.</p></details>"));
        // The charts of mesh 0's colours; the contents table; the filters.
        assert_eq!(html.matches("<svg class=\"chart\"").count(), 1);
        assert!(html.contains("<a href=\"#m0-g0\">Mesh 0 · head</a>"));
        assert!(html.contains("<option>SEAM</option><option>TINY</option>"));
        // Hostile text is text; the page's only script is its own.
        assert!(html.contains("thin &lt;script&gt;alert(1)&lt;/script&gt;"));
        assert_eq!(html.matches("<script>").count(), 1);
        assert!(!html.contains("http"));
    }

    #[test]
    fn the_same_reports_give_the_same_bytes_and_a_batch_is_indexed_worst_first() {
        let lint = lint();
        let clean = Report::new("clean.gltf");
        let pages = || {
            let models = vec![
                ModelPage::new("clean.gltf").with_check(Checked::new("lint", &clean, RULES)),
                ModelPage::new("m.gltf").with_check(Checked::new("lint", &lint, RULES)),
                {
                    let mut broken = ModelPage::new("broken.gltf");
                    broken.error = Some("broken.gltf: not JSON".into());
                    broken
                },
            ];
            page("batch", &models, "celkit test")
        };
        let html = pages();
        assert_eq!(html, pages());
        let index = &html[html.find("<table class=\"index\">").unwrap()..];
        let rows: Vec<usize> = ["#m2", "#m1", "#m0"]
            .iter()
            .map(|a| index.find(&format!("href=\"{a}\"")).unwrap())
            .collect();
        assert!(
            rows[0] < rows[1] && rows[1] < rows[2],
            "unreadable, then errors, then clean"
        );
        assert!(html.contains("Could not be checked: broken.gltf: not JSON"));
        assert!(html.contains("<span class=\"badge clean\">no findings</span>"));
    }
}
