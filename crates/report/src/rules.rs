//! How every checker declares its rules: one [`Rule`] per code, with its
//! default severity, its documentation and the function that looks for it,
//! in one table per checker. The filters, the renderers, `--explain` and the
//! generated `docs/RULES.md` ([`RulesDoc`]) read the same tables, so a rule's
//! code, severity and text live in one place. Each entry of the document
//! has an address ([`Rule::help_uri`]) that SARIF gives as the rule's help.

use crate::{fields_markdown, Field, Finding, Severity};

/// Where celkit's sources and documentation live (the workspace's `repository`).
pub const REPOSITORY: &str = env!("CARGO_PKG_REPOSITORY");

/// The generated rule documentation, relative to the repository root.
pub const RULES_DOC: &str = "docs/RULES.md";

/// One rule of a checker.
///
/// `C` is the checker's check: a function (or an enum of functions, where a
/// checker runs rules at different scopes) that the checker's driver calls.
/// Everything else reads only the code and the text, so the functions here
/// accept a table of any `C`; a rule emitted by its producer directly (with
/// no check of its own) uses the default `()`.
///
/// ```
/// use cel_report::{rule, Field, Rule, Severity, Shape};
/// type Check = fn(&[f32]) -> Option<cel_report::Finding>;
/// const RULES: &[Rule<Check>] = &[Rule {
///     code: "NEGATIVE",
///     default_severity: Severity::Error,
///     summary: "a value below zero",
///     explanation: "Values are shares; none is below zero.",
///     values: &[Field::new("count", Shape::Count, "values below zero")],
///     check: |values| {
///         let rule = rule(RULES, "NEGATIVE")?;
///         let count = values.iter().filter(|v| **v < 0.0).count();
///         (count > 0).then(|| {
///             rule.finding("a value is below zero")
///                 .with_values(serde_json::json!({ "count": count }))
///         })
///     },
/// }];
/// let findings: Vec<_> = RULES.iter().filter_map(|r| (r.check)(&[1.0, -2.0])).collect();
/// assert_eq!(findings[0].severity, Severity::Error);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Rule<C = ()> {
    /// The stable code.
    pub code: &'static str,
    /// Severity before user overrides.
    pub default_severity: Severity,
    /// One line: what the rule finds.
    pub summary: &'static str,
    /// A paragraph: why it matters and how to fix it.
    pub explanation: &'static str,
    /// Every key of its findings' `values` object (empty: its findings
    /// carry no `values`), for `docs/RULES.md` and the output's schema.
    pub values: &'static [Field],
    /// What looks for it.
    pub check: C,
}

impl<C> Rule<C> {
    /// A finding of this rule at its default severity.
    pub fn finding(&self, message: impl Into<String>) -> Finding {
        Finding::new(self.code, self.default_severity, message)
    }

    /// The rule's code and text without its check, for renderers that
    /// explain rules of several checkers side by side.
    pub fn doc(&self) -> Rule {
        Rule {
            code: self.code,
            default_severity: self.default_severity,
            summary: self.summary,
            explanation: self.explanation,
            values: self.values,
            check: (),
        }
    }

    /// The rule's entry as Markdown, for `--explain` and generated rule
    /// tables: heading, summary, explanation and the keys of its `values`.
    pub fn to_markdown(&self) -> String {
        let values = if self.values.is_empty() {
            "Its findings carry no `values`.\n".to_string()
        } else {
            format!("`values`:\n\n{}", fields_markdown(self.values))
        };
        format!(
            "### {}\n\n{}\n\n{}\n\n{values}",
            self.heading(),
            self.summary,
            self.explanation
        )
    }

    /// The heading of the rule's entry: `` `CODE` (severity) ``.
    fn heading(&self) -> String {
        format!("`{}` ({})", self.code, self.default_severity.name())
    }

    /// The fragment that a Markdown renderer (GitHub's, and most others)
    /// gives the entry's heading: lower case, punctuation other than `-`
    /// and `_` dropped, spaces as `-` (`color_missing-error`). Codes are
    /// unique across the checkers, so no heading repeats in [`RULES_DOC`].
    pub fn anchor(&self) -> String {
        self.heading()
            .to_lowercase()
            .chars()
            .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
            .map(|c| if c == ' ' { '-' } else { c })
            .collect()
    }

    /// The absolute URI of the rule's entry in the repository's [`RULES_DOC`].
    pub fn help_uri(&self) -> String {
        format!("{REPOSITORY}/blob/main/{RULES_DOC}#{}", self.anchor())
    }
}

/// The rule of `rules` with `code` (any case).
pub fn rule<'a, C>(rules: &'a [Rule<C>], code: &str) -> Option<&'a Rule<C>> {
    rules.iter().find(|r| r.code.eq_ignore_ascii_case(code))
}

/// A finding of the rule `code` of `rules`, at the rule's default severity.
/// A code missing from the table is a mistake in the checker (debug builds
/// panic); release builds report it as an error.
pub fn finding<C>(rules: &[Rule<C>], code: &str, message: impl Into<String>) -> Finding {
    let known = rule(rules, code);
    debug_assert!(
        known.is_some(),
        "`{code}` is not in the checker's rule table"
    );
    let severity = known.map_or(Severity::Error, |r| r.default_severity);
    Finding::new(code, severity, message)
}

/// A generated Markdown reference of the rules of several checkers
/// (`docs/RULES.md`): per checker a section with a summary table, then
/// every rule's entry as `--explain` prints it.
///
/// ```
/// use cel_report::{Rule, RulesDoc, Severity};
/// let rules = [Rule { code: "A", default_severity: Severity::Info, summary: "s", explanation: "e", values: &[], check: () }];
/// let doc = RulesDoc::new("# Rules\n").checker("tool check", "What it checks.", &rules, &[]).finish();
/// assert!(doc.contains("## `tool check`") && doc.contains("| `A` | info | s |") && doc.contains("### `A` (info)"));
/// ```
#[derive(Debug, Clone, Default)]
pub struct RulesDoc {
    text: String,
}

impl RulesDoc {
    /// A document that opens with `preamble` (Markdown).
    pub fn new(preamble: &str) -> Self {
        RulesDoc {
            text: preamble.to_string(),
        }
    }

    /// Adds the section of the checker run as `command`; `about` opens it,
    /// then the summary table, the keys of its reports' `info` and every
    /// rule's entry.
    pub fn checker<C>(
        mut self,
        command: &str,
        about: &str,
        rules: &[Rule<C>],
        info: &[Field],
    ) -> Self {
        self.text.push_str(&format!(
            "\n## `{command}`\n\n{about}\n\n| code | default severity | what it finds |\n|---|---|---|\n"
        ));
        for r in rules {
            self.text.push_str(&format!(
                "| `{}` | {} | {} |\n",
                r.code,
                r.default_severity.name(),
                r.summary
            ));
        }
        if !info.is_empty() {
            self.text.push_str(&format!(
                "\nEach report's `info` (an unreadable input's is empty):\n\n{}",
                fields_markdown(info)
            ));
        }
        for r in rules {
            self.text.push('\n');
            self.text.push_str(&r.to_markdown());
        }
        self
    }

    /// The Markdown.
    pub fn finish(self) -> String {
        self.text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RULES: &[Rule] = &[Rule {
        code: "A_RULE",
        default_severity: Severity::Warning,
        summary: "s",
        explanation: "e",
        values: &[Field::new("edges", crate::Shape::Count, "edges found")],
        check: (),
    }];

    #[test]
    fn findings_take_the_tables_severity_and_lookups_ignore_case() {
        assert_eq!(rule(RULES, "a_rule").map(|r| r.code), Some("A_RULE"));
        assert!(rule(RULES, "B_RULE").is_none());
        let f = finding(RULES, "A_RULE", "m");
        assert_eq!((f.code.as_str(), f.severity), ("A_RULE", Severity::Warning));
    }

    #[test]
    fn the_anchor_is_the_slug_of_the_entry_heading() {
        let rule = &RULES[0];
        assert!(rule.to_markdown().starts_with("### `A_RULE` (warning)\n"));
        assert!(rule
            .to_markdown()
            .ends_with("| `edges` | integer ≥ 0 |  | edges found |\n"));
        assert_eq!(rule.anchor(), "a_rule-warning");
        assert!(rule.help_uri().starts_with("https://"));
        assert!(rule
            .help_uri()
            .ends_with("/blob/main/docs/RULES.md#a_rule-warning"));
    }

    #[test]
    fn the_doc_lists_each_checker_with_its_table_and_entries() {
        let doc = RulesDoc::new("# R\n")
            .checker("x", "About x.", RULES, &[])
            .checker("y", "About y.", RULES, RULES[0].values)
            .finish();
        assert_eq!(doc.matches("### `A_RULE` (warning)").count(), 2);
        let x = doc.find("## `x`").unwrap();
        let y = doc.find("## `y`").unwrap();
        assert!(x < y && doc[x..y].contains("About x.\n\n| code |"));
        assert!(!doc[x..y].contains("`info`") && doc[y..].contains("`info`"));
    }
}
