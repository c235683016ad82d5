//! Rule descriptions, so every checker can print its table (`--explain`).

/// The documentation of one rule code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RuleInfo {
    /// The stable code.
    pub code: &'static str,
    /// Severity before user overrides.
    pub default_severity: crate::Severity,
    /// One line: what the rule finds.
    pub summary: &'static str,
    /// A paragraph: why it matters and how to fix it.
    pub explanation: &'static str,
}

impl RuleInfo {
    /// The rule's entry as Markdown, for generated rule tables.
    pub fn to_markdown(&self) -> String {
        format!(
            "### `{}` ({})\n\n{}\n\n{}\n",
            self.code,
            self.default_severity.name(),
            self.summary,
            self.explanation
        )
    }
}
