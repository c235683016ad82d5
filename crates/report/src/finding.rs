//! Findings and reports: plain data, collected in full, aggregated per
//! accessor so that a broken million-vertex mesh gives one finding.

use serde::{Deserialize, Serialize};

/// How serious a finding is. The numeric values are the glTF-Validator's
/// (`0` error … `3` hint), so the JSON report merges with the validator's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Breaks the asset; exit code 1.
    Error = 0,
    /// Probably wrong; exit code 1 only under `--deny warnings`.
    Warning = 1,
    /// Worth knowing (statistics, shares of surface).
    Info = 2,
    /// A suggestion.
    Hint = 3,
}

impl Severity {
    /// The validator's numeric severity.
    pub fn as_number(self) -> u8 {
        self as u8
    }

    /// The severity of a validator number (`0` error … `3` hint).
    pub fn from_number(number: u8) -> Option<Severity> {
        [
            Severity::Error,
            Severity::Warning,
            Severity::Info,
            Severity::Hint,
        ]
        .into_iter()
        .find(|s| s.as_number() == number)
    }

    /// Lower-case name: `error`, `warning`, `info`, `hint`.
    pub fn name(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Info => "info",
            Severity::Hint => "hint",
        }
    }

    /// Parses a level name as the CLI accepts it (`error`, `warn`, `warning`, `info`, `hint`).
    pub fn parse(text: &str) -> Option<Severity> {
        match text.to_ascii_lowercase().as_str() {
            "error" | "err" => Some(Severity::Error),
            "warning" | "warn" => Some(Severity::Warning),
            "info" => Some(Severity::Info),
            "hint" => Some(Severity::Hint),
            _ => None,
        }
    }
}

/// What the indices of a [`Location`] count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LocationKind {
    /// Vertex indices of a primitive.
    Vertex,
    /// Triangle indices of a primitive.
    Triangle,
    /// Texel coordinates of a texture.
    Texel,
    /// Edges, each given by its first vertex index.
    Edge,
}

/// One concrete place in an aggregated [`Location`].
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Sample {
    /// Vertex or triangle index.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub index: Option<u64>,
    /// Model-space position, where the place is on a mesh.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub position: Option<[f32; 3]>,
    /// Texel coordinates `[x, y]`, where the place is on a texture.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub texel: Option<[u32; 2]>,
}

/// Where a finding is: how many places are concerned, out of how many, and
/// the first few of them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Location {
    /// What the places are.
    pub kind: LocationKind,
    /// How many places show the fault.
    pub count: u64,
    /// How many places were checked (vertices of the primitive, texels of the texture).
    pub total: u64,
    /// The first places, in index order, at most [`Location::MAX_SAMPLES`].
    pub first: Vec<Sample>,
}

impl Location {
    /// How many samples a location keeps.
    pub const MAX_SAMPLES: usize = 8;

    /// An empty location of `kind` over `total` places; add places with [`Location::add`].
    pub fn new(kind: LocationKind, total: u64) -> Self {
        Location {
            kind,
            count: 0,
            total,
            first: Vec::new(),
        }
    }

    /// Counts one more place, keeping it as a sample while there is room.
    pub fn add(&mut self, sample: Sample) {
        self.count += 1;
        if self.first.len() < Self::MAX_SAMPLES {
            self.first.push(sample);
        }
    }

    /// Shorthand for a vertex place.
    pub fn add_vertex(&mut self, index: usize, position: [f32; 3]) {
        self.add(Sample {
            index: Some(index as u64),
            position: Some(position),
            texel: None,
        });
    }

    /// Shorthand for a texel place.
    pub fn add_texel(&mut self, x: u32, y: u32) {
        self.add(Sample {
            index: None,
            position: None,
            texel: Some([x, y]),
        });
    }
}

/// One problem (or statistic) found by a checker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Finding {
    /// Stable rule code, `UPPER_SNAKE_CASE` (`COLOR_NO_ALPHA`).
    pub code: String,
    /// Severity after the user's overrides.
    pub severity: Severity,
    /// One sentence on what is wrong, for a person.
    pub message: String,
    /// RFC 6901 JSON pointer into the glTF document (or empty for a texture).
    #[serde(default)]
    pub pointer: String,
    /// The places concerned, aggregated.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub location: Option<Location>,
    /// The values seen, as the checker chooses to report them.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub values: Option<serde_json::Value>,
    /// How to fix it.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub hint: Option<String>,
}

impl Finding {
    /// A finding with a code, severity and message; add the rest with the builder methods.
    pub fn new(code: impl Into<String>, severity: Severity, message: impl Into<String>) -> Self {
        Finding {
            code: code.into(),
            severity,
            message: message.into(),
            pointer: String::new(),
            location: None,
            values: None,
            hint: None,
        }
    }

    /// Sets the JSON pointer.
    pub fn at_pointer(mut self, pointer: impl Into<String>) -> Self {
        self.pointer = pointer.into();
        self
    }

    /// Sets the location.
    pub fn with_location(mut self, location: Location) -> Self {
        self.location = Some(location);
        self
    }

    /// Sets the values seen.
    pub fn with_values(mut self, values: serde_json::Value) -> Self {
        self.values = Some(values);
        self
    }

    /// Sets the fix hint.
    pub fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }
}

/// Finding counts by severity.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counts {
    /// Errors.
    pub errors: usize,
    /// Warnings.
    pub warnings: usize,
    /// Infos.
    pub infos: usize,
    /// Hints.
    pub hints: usize,
}

/// The code of the one finding in the report of an input that could not be
/// read (the Khronos glTF-Validator's code for the same case).
pub const IO_ERROR: &str = "IO_ERROR";

/// Everything one checker found in one file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// The file checked, as the user named it.
    pub uri: String,
    /// Every finding, in the order the checker found them.
    pub findings: Vec<Finding>,
    /// Checker-specific statistics (channel histograms, sizes); merged into the JSON `info`.
    pub info: serde_json::Map<String, serde_json::Value>,
    /// What the pointers and channels are called, for the human and HTML
    /// renderers; not part of the JSON.
    #[serde(skip)]
    pub names: crate::Names,
}

impl Report {
    /// An empty report for `uri`.
    pub fn new(uri: impl Into<String>) -> Self {
        Report {
            uri: uri.into(),
            findings: Vec::new(),
            info: serde_json::Map::new(),
            names: crate::Names::default(),
        }
    }

    /// The report of an input that could not be read: one [`IO_ERROR`]
    /// finding at error level whose message is the read error, which names
    /// the file and the place.
    pub fn unreadable(uri: impl Into<String>, error: impl Into<String>) -> Self {
        let mut report = Report::new(uri);
        report.push(Finding::new(IO_ERROR, Severity::Error, error));
        report
    }

    /// The read error, when this is the report of an unreadable input
    /// (see [`Report::unreadable`]).
    pub fn read_error(&self) -> Option<&str> {
        match self.findings.as_slice() {
            [only] if only.code == IO_ERROR => Some(&only.message),
            _ => None,
        }
    }

    /// Adds a finding.
    pub fn push(&mut self, finding: Finding) {
        self.findings.push(finding);
    }

    /// Counts findings by severity.
    pub fn counts(&self) -> Counts {
        let mut counts = Counts::default();
        for finding in &self.findings {
            match finding.severity {
                Severity::Error => counts.errors += 1,
                Severity::Warning => counts.warnings += 1,
                Severity::Info => counts.infos += 1,
                Severity::Hint => counts.hints += 1,
            }
        }
        counts
    }

    /// True when the report fails the gate: any error, or any warning when
    /// `deny_warnings` is set.
    pub fn fails(&self, deny_warnings: bool) -> bool {
        let counts = self.counts();
        counts.errors > 0 || (deny_warnings && counts.warnings > 0)
    }

    /// Sorts findings into a stable order: by pointer, then code, then first place.
    /// Checkers that run in parallel call this so output does not depend on scheduling.
    pub fn sort(&mut self) {
        self.findings.sort_by(|a, b| {
            a.pointer
                .cmp(&b.pointer)
                .then_with(|| a.code.cmp(&b.code))
                .then_with(|| first_index(a).cmp(&first_index(b)))
        });
    }
}

fn first_index(finding: &Finding) -> (u64, [u32; 2]) {
    let sample = finding.location.as_ref().and_then(|l| l.first.first());
    (
        sample.and_then(|s| s.index).unwrap_or(0),
        sample.and_then(|s| s.texel).unwrap_or([0, 0]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn location_keeps_count_but_caps_samples() {
        let mut location = Location::new(LocationKind::Vertex, 100);
        for i in 0..20 {
            location.add_vertex(i, [i as f32, 0.0, 0.0]);
        }
        assert_eq!(location.count, 20);
        assert_eq!(location.first.len(), Location::MAX_SAMPLES);
        assert_eq!(location.first[7].index, Some(7));
    }

    #[test]
    fn an_unreadable_input_is_one_error_naming_the_read_error() {
        let report = Report::unreadable("gone.gltf", "gone.gltf: cannot read: no such file");
        assert_eq!(
            report.read_error(),
            Some("gone.gltf: cannot read: no such file")
        );
        assert_eq!(report.counts().errors, 1);
        assert!(report.fails(false));
        let mut checked = Report::new("fine.gltf");
        assert_eq!(checked.read_error(), None);
        checked.push(Finding::new("COLOR_MISSING", Severity::Error, "no COLOR_0"));
        assert_eq!(checked.read_error(), None);
    }

    #[test]
    fn deny_warnings_turns_warnings_into_failure() {
        let mut report = Report::new("a.gltf");
        report.push(Finding::new("W", Severity::Warning, "w"));
        assert!(!report.fails(false));
        assert!(report.fails(true));
    }
}
