//! The user's say over findings: `--ignore`, `--only`, `--severity CODE=LEVEL`.
//! Checked once against the checker's rule table, then applied to each report.

use std::collections::{BTreeMap, BTreeSet};

use crate::{Report, Rule, Severity};

/// A code or level the user named that does not exist.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum FilterError {
    /// A code that no rule of this checker has.
    #[error("unknown rule code `{code}` in {field} (run with --explain to list the codes)")]
    UnknownCode {
        /// The code as given.
        code: String,
        /// The option field it came from (`ignore`, `only`, `severity`).
        field: &'static str,
    },
    /// A `CODE=LEVEL` pair whose level is not error, warning, info or hint.
    #[error("unknown severity `{level}` for `{code}` (use error, warning, info or hint)")]
    UnknownLevel {
        /// The code.
        code: String,
        /// The level as given.
        level: String,
    },
    /// A `CODE=LEVEL` pair without `=`.
    #[error("`{0}` is not CODE=LEVEL")]
    Malformed(String),
}

/// Which findings to keep and at which severity.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct FilterOptions {
    /// Codes to drop.
    pub ignore: BTreeSet<String>,
    /// If not empty, keep only these codes.
    pub only: BTreeSet<String>,
    /// Severity overrides per code.
    pub severity: BTreeMap<String, Severity>,
}

impl FilterOptions {
    /// Builds the options from the CLI's raw lists (comma-separated codes, `CODE=LEVEL` pairs),
    /// checking every code against `rules`.
    pub fn parse<C>(
        ignore: &[String],
        only: &[String],
        severity: &[String],
        rules: &[Rule<C>],
    ) -> Result<Self, FilterError> {
        let known = |code: &str, field: &'static str| {
            if rules.iter().any(|r| r.code == code) {
                Ok(code.to_string())
            } else {
                Err(FilterError::UnknownCode {
                    code: code.to_string(),
                    field,
                })
            }
        };
        let split = |items: &[String]| -> Vec<String> {
            items
                .iter()
                .flat_map(|s| s.split(','))
                .map(|s| s.trim().to_ascii_uppercase())
                .filter(|s| !s.is_empty())
                .collect()
        };
        let mut options = FilterOptions::default();
        for code in split(ignore) {
            options.ignore.insert(known(&code, "ignore")?);
        }
        for code in split(only) {
            options.only.insert(known(&code, "only")?);
        }
        for pair in severity
            .iter()
            .flat_map(|s| s.split(','))
            .filter(|s| !s.trim().is_empty())
        {
            let (code, level) = pair
                .split_once('=')
                .ok_or_else(|| FilterError::Malformed(pair.to_string()))?;
            let code = known(&code.trim().to_ascii_uppercase(), "severity")?;
            let level = Severity::parse(level.trim()).ok_or_else(|| FilterError::UnknownLevel {
                code: code.clone(),
                level: level.to_string(),
            })?;
            options.severity.insert(code, level);
        }
        Ok(options)
    }

    /// Drops and re-levels the findings of `report` in place.
    pub fn apply(&self, report: &mut Report) {
        report.findings.retain(|f| {
            !self.ignore.contains(&f.code) && (self.only.is_empty() || self.only.contains(&f.code))
        });
        for finding in &mut report.findings {
            if let Some(level) = self.severity.get(&finding.code) {
                finding.severity = *level;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Finding;

    const RULES: &[Rule] = &[
        Rule {
            code: "A_RULE",
            default_severity: Severity::Error,
            summary: "",
            explanation: "",
            values: &[],
            check: (),
        },
        Rule {
            code: "B_RULE",
            default_severity: Severity::Warning,
            summary: "",
            explanation: "",
            values: &[],
            check: (),
        },
    ];

    fn report() -> Report {
        let mut r = Report::new("x");
        r.push(Finding::new("A_RULE", Severity::Error, "a"));
        r.push(Finding::new("B_RULE", Severity::Warning, "b"));
        r
    }

    #[test]
    fn ignore_only_and_override() {
        let opts = FilterOptions::parse(&["a_rule".into()], &[], &[], RULES).unwrap();
        let mut r = report();
        opts.apply(&mut r);
        assert_eq!(r.findings.len(), 1);
        assert_eq!(r.findings[0].code, "B_RULE");

        let opts =
            FilterOptions::parse(&[], &["B_RULE".into()], &["B_RULE=error".into()], RULES).unwrap();
        let mut r = report();
        opts.apply(&mut r);
        assert_eq!(r.findings.len(), 1);
        assert_eq!(r.findings[0].severity, Severity::Error);
    }

    #[test]
    fn unknown_codes_and_levels_are_errors() {
        assert!(matches!(
            FilterOptions::parse(&["NOPE".into()], &[], &[], RULES),
            Err(FilterError::UnknownCode {
                field: "ignore",
                ..
            })
        ));
        assert!(matches!(
            FilterOptions::parse(&[], &[], &["A_RULE=loud".into()], RULES),
            Err(FilterError::UnknownLevel { .. })
        ));
        assert!(matches!(
            FilterOptions::parse(&[], &[], &["A_RULE".into()], RULES),
            Err(FilterError::Malformed(_))
        ));
    }
}
