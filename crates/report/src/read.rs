//! Reading reports back from the JSON that [`crate::render::json`] writes:
//! one validator-shaped report object, or an array of them. The Khronos
//! glTF-Validator's own reports read too (their messages carry `code`,
//! `message`, `severity` and `pointer`; they have no `schemaVersion`). A
//! report of a newer `schemaVersion` than [`crate::SCHEMA_VERSION`] is
//! refused: its keys may mean something else. Each message becomes a
//! [`Finding`] through serde; an error names the JSON pointer of the report
//! or message that is not one.

use serde::{Deserialize, Deserializer};
use serde_json::{Map, Value};

use crate::{Finding, Location, Report, Severity};

/// Why a JSON text is not a celkit report.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The text is not JSON.
    #[error("line {line}, column {column}: {message}")]
    Syntax {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The parser's message.
        message: String,
    },
    /// The JSON is not a report where `pointer` points.
    #[error("{pointer}: {reason}")]
    Shape {
        /// RFC 6901 pointer into the JSON text.
        pointer: String,
        /// What is wrong there.
        reason: String,
    },
}

impl ReadError {
    /// The JSON pointer of the place (empty for a syntax error).
    pub fn pointer(&self) -> &str {
        match self {
            ReadError::Syntax { .. } => "",
            ReadError::Shape { pointer, .. } => pointer,
        }
    }

    /// What is wrong, without the pointer.
    pub fn reason(&self) -> String {
        match self {
            ReadError::Syntax { .. } => self.to_string(),
            ReadError::Shape { reason, .. } => reason.clone(),
        }
    }
}

/// One message of the `issues.messages` array, as [`crate::render::json`]
/// writes it.
#[derive(Deserialize)]
struct Message {
    code: String,
    #[serde(default)]
    message: String,
    severity: u8,
    #[serde(default)]
    pointer: String,
    #[serde(default)]
    location: Option<Location>,
    #[serde(default, deserialize_with = "present")]
    values: Option<Value>,
    #[serde(default)]
    hint: Option<String>,
}

/// A field that is there is `Some`, even when it holds `null`.
fn present<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<Value>, D::Error> {
    Value::deserialize(deserializer).map(Some)
}

/// Reads the reports of a JSON text: one report object, or an array of them.
///
/// ```
/// use cel_report::{reports_from_json, render::json, Finding, Report, Severity};
/// let mut report = Report::new("model.gltf");
/// report.push(Finding::new("COLOR_NO_ALPHA", Severity::Error, "COLOR_0 is VEC3").at_pointer("/meshes/0"));
/// let text = json(std::slice::from_ref(&report), "celkit").to_string();
/// assert_eq!(reports_from_json(&text).unwrap(), vec![report]);
/// ```
pub fn reports_from_json(text: &str) -> Result<Vec<Report>, ReadError> {
    let value: Value = serde_json::from_str(text).map_err(|e| ReadError::Syntax {
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    })?;
    reports_from_value(&value)
}

/// Reads the reports of parsed JSON: one report object, or an array of them.
pub fn reports_from_value(value: &Value) -> Result<Vec<Report>, ReadError> {
    match value {
        Value::Array(list) => list
            .iter()
            .enumerate()
            .map(|(i, one)| report(one, &format!("/{i}")))
            .collect(),
        one => Ok(vec![report(one, "")?]),
    }
}

fn shape(pointer: String, reason: impl Into<String>) -> ReadError {
    ReadError::Shape {
        pointer,
        reason: reason.into(),
    }
}

/// One report object; `at` is its pointer.
fn report(value: &Value, at: &str) -> Result<Report, ReadError> {
    if let Some(version) = value.get("schemaVersion") {
        match version.as_u64() {
            Some(v) if v <= u64::from(crate::SCHEMA_VERSION) => {}
            _ => {
                return Err(shape(
                    format!("{at}/schemaVersion"),
                    format!(
                        "{version} is not a schema version this celkit reads (1 to {})",
                        crate::SCHEMA_VERSION
                    ),
                ))
            }
        }
    }
    let messages = value
        .pointer("/issues/messages")
        .and_then(Value::as_array)
        .ok_or_else(|| {
            shape(
                format!("{at}/issues/messages"),
                "missing: not a celkit lint report",
            )
        })?;
    let uri = match value.get("uri") {
        None => String::new(),
        Some(uri) => {
            String::deserialize(uri).map_err(|e| shape(format!("{at}/uri"), e.to_string()))?
        }
    };
    let info = match value.get("info") {
        None => Map::new(),
        Some(info) => {
            Map::deserialize(info).map_err(|e| shape(format!("{at}/info"), e.to_string()))?
        }
    };
    let findings = messages
        .iter()
        .enumerate()
        .map(|(m, message)| finding(message, &format!("{at}/issues/messages/{m}")))
        .collect::<Result<_, _>>()?;
    Ok(Report {
        uri,
        findings,
        info,
        names: Default::default(),
    })
}

/// One message; `at` is its pointer.
fn finding(value: &Value, at: &str) -> Result<Finding, ReadError> {
    let m = Message::deserialize(value).map_err(|e| shape(at.to_string(), e.to_string()))?;
    let severity = Severity::from_number(m.severity).ok_or_else(|| {
        shape(
            format!("{at}/severity"),
            format!(
                "{} is not 0 (error), 1 (warning), 2 (info) or 3 (hint)",
                m.severity
            ),
        )
    })?;
    Ok(Finding {
        code: m.code,
        severity,
        message: m.message,
        pointer: m.pointer,
        location: m.location,
        values: m.values,
        hint: m.hint,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::json;
    use crate::LocationKind;
    use serde_json::json as j;

    #[test]
    fn every_field_round_trips_through_the_json_renderer() {
        let mut first = Report::new("a.gltf");
        let mut location = Location::new(LocationKind::Vertex, 10);
        location.add_vertex(3, [0.1, -2.5, 1e-7]);
        first.push(
            Finding::new("A", Severity::Error, "a")
                .at_pointer("/meshes/0/primitives/0/attributes/COLOR_0")
                .with_location(location)
                .with_values(j!({"min": 0.25, "list": [1, 2]}))
                .with_hint("fix it"),
        );
        let mut texels = Location::new(LocationKind::Texel, 64);
        texels.add_texel(7, 9);
        first.push(Finding::new("B", Severity::Hint, "b").with_location(texels));
        first.push(Finding::new("C", Severity::Info, "c").with_values(Value::Null));
        first.info.insert("vertices".into(), j!(10));
        let second = Report::new("b.gltf");
        let reports = vec![first, second];
        let text = json(&reports, "celkit").to_string();
        assert_eq!(reports_from_json(&text).unwrap(), reports);
        let one = json(&reports[..1], "celkit").to_string();
        assert_eq!(reports_from_json(&one).unwrap(), reports[..1]);
    }

    #[test]
    fn a_file_that_is_not_a_report_names_the_place() {
        let err = reports_from_value(&j!({"uri": "x"})).unwrap_err();
        assert_eq!(err.pointer(), "/issues/messages");
        let err = reports_from_value(&j!([{"issues": {"messages": []}},
            {"issues": {"messages": [{"code": "X", "severity": "high"}]}}]))
        .unwrap_err();
        assert_eq!(err.pointer(), "/1/issues/messages/0");
        assert!(err.reason().contains("invalid type"), "{err}");
        let err = reports_from_value(&j!({"issues": {"messages": [{"code": "X", "severity": 7}]}}))
            .unwrap_err();
        assert_eq!(err.pointer(), "/issues/messages/0/severity");
        let err = reports_from_value(&j!([{"schemaVersion": 1, "issues": {"messages": []}},
            {"schemaVersion": 99, "issues": {"messages": []}}]))
        .unwrap_err();
        assert_eq!(err.pointer(), "/1/schemaVersion");
        assert!(
            err.reason().starts_with("99 is not a schema version"),
            "{err}"
        );
        let err = reports_from_json("{ not json").unwrap_err();
        assert!(err.to_string().starts_with("line 1, column 3"), "{err}");
    }
}
