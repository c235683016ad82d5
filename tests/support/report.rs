//! Reading the JSON that every checker prints: an array with one
//! validator-shaped report per input, in input order.

use serde_json::Value;
use std::path::Path;
use std::process::Output;

/// The reports in `text`; fails the test unless it is a JSON array of
/// validator-shaped report objects.
pub fn parse_reports(text: &str) -> Vec<Value> {
    let value: Value =
        serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"));
    let Value::Array(reports) = value else {
        panic!("--format json gives an array of reports, got: {text}");
    };
    for report in &reports {
        assert!(
            report["uri"].is_string() && report["issues"]["messages"].is_array(),
            "not a validator-shaped report: {report}"
        );
    }
    reports
}

/// The reports a checker run printed with `--format json`.
pub fn json_reports(output: &Output) -> Vec<Value> {
    let text = String::from_utf8_lossy(&output.stdout);
    if serde_json::from_str::<Value>(&text).is_err() {
        panic!(
            "not JSON: {text}\nstderr: {}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
    parse_reports(&text)
}

fn the_one(mut reports: Vec<Value>) -> Value {
    assert_eq!(reports.len(), 1, "one input gives one report: {reports:?}");
    reports.remove(0)
}

/// The one report of a single-input run.
pub fn only_report(output: &Output) -> Value {
    the_one(json_reports(output))
}

/// The one report in a JSON report file written for a single input.
pub fn only_report_in(file: &Path) -> Value {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    the_one(parse_reports(&text))
}

/// The `uri` of every report, in order.
pub fn uris(reports: &[Value]) -> Vec<String> {
    reports
        .iter()
        .map(|r| r["uri"].as_str().expect("uri").to_string())
        .collect()
}
