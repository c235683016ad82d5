//! SARIF 2.1.0 (OASIS, errata 01): one run; the rule table as
//! `tool.driver.rules`, each rule with its help and a link to its entry in
//! the rule documentation; one result per finding, with the file as a
//! URI-reference artifact location and the JSON pointer as a logical
//! location; one invocation saying whether every input was read, with a
//! `toolExecutionNotification` per unreadable input.

use serde_json::{json, Value};

use super::uri::artifact_uri;
use crate::{Report, Rule, Severity, IO_ERROR, REPOSITORY};

/// The schema a log names: the OASIS SARIF 2.1.0 errata 01 schema, the
/// one the tests validate against (`schemas/sarif-schema-2.1.0.json`).
pub const SARIF_SCHEMA: &str =
    "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json";

fn level(severity: Severity) -> &'static str {
    match severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Info | Severity::Hint => "note",
    }
}

fn rule_descriptor<C>(rule: &Rule<C>) -> Value {
    json!({
        "id": rule.code,
        "shortDescription": { "text": rule.summary },
        "fullDescription": { "text": rule.explanation },
        "help": { "text": rule.explanation, "markdown": rule.to_markdown() },
        "helpUri": rule.help_uri(),
        "defaultConfiguration": { "level": level(rule.default_severity) },
    })
}

fn artifact_location(report: &Report) -> Value {
    json!({ "uri": artifact_uri(&report.uri) })
}

fn results<C>(report: &Report, rules: &[Rule<C>]) -> Vec<Value> {
    report
        .findings
        .iter()
        .map(|f| {
            let mut text = f.message.clone();
            if let Some(location) = &f.location {
                text.push_str(&format!(" ({})", crate::render::human::describe(location)));
            }
            if let Some(hint) = &f.hint {
                text.push_str(&format!(" Fix: {hint}"));
            }
            let mut result = json!({
                "ruleId": f.code,
                "level": level(f.severity),
                "message": { "text": text },
                "locations": [{
                    "physicalLocation": { "artifactLocation": artifact_location(report) },
                    "logicalLocations": [{ "fullyQualifiedName": f.pointer, "kind": "element" }],
                }],
            });
            if let Some(index) = rules.iter().position(|r| r.code == f.code) {
                result["ruleIndex"] = json!(index);
            }
            result
        })
        .collect()
}

/// The notification for an input that could not be read.
fn read_failure(report: &Report, error: &str) -> Value {
    json!({
        "level": "error",
        "message": { "text": error },
        "descriptor": { "id": IO_ERROR, "index": 0 },
        "locations": [{ "physicalLocation": { "artifactLocation": artifact_location(report) } }],
    })
}

/// All reports as one SARIF log. Unreadable inputs (see
/// [`Report::unreadable`]) give tool execution notifications, not results,
/// and make the invocation unsuccessful.
pub fn sarif<C>(reports: &[Report], rules: &[Rule<C>], tool: &str) -> Value {
    let mut results_list = Vec::new();
    let mut notifications = Vec::new();
    for report in reports {
        match report.read_error() {
            Some(error) => notifications.push(read_failure(report, error)),
            None => results_list.extend(results(report, rules)),
        }
    }
    json!({
        "$schema": SARIF_SCHEMA,
        "version": "2.1.0",
        "runs": [{
            "tool": { "driver": {
                "name": tool,
                "version": env!("CARGO_PKG_VERSION"),
                "informationUri": REPOSITORY,
                "rules": rules.iter().map(rule_descriptor).collect::<Vec<_>>(),
                "notifications": [{
                    "id": IO_ERROR,
                    "shortDescription": { "text": "An input could not be read." },
                    "defaultConfiguration": { "level": "error" },
                }],
            }},
            "invocations": [{
                "executionSuccessful": notifications.is_empty(),
                "toolExecutionNotifications": notifications,
            }],
            "results": results_list,
        }],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Finding;

    const RULES: [Rule; 1] = [Rule {
        code: "C",
        default_severity: Severity::Error,
        summary: "s",
        explanation: "e",
        values: &[],
        check: (),
    }];

    #[test]
    fn sarif_has_rules_results_and_levels() {
        let mut r = Report::new("f.gltf");
        r.push(Finding::new("C", Severity::Error, "m").at_pointer("/x"));
        let v = sarif(&[r], &RULES, "celkit");
        assert_eq!(v["version"], "2.1.0");
        let run = &v["runs"][0];
        let result = &run["results"][0];
        assert_eq!(result["ruleId"], "C");
        assert_eq!(result["level"], "error");
        assert_eq!(result["ruleIndex"], 0);
        assert_eq!(
            result["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "f.gltf"
        );
        let rule = &run["tool"]["driver"]["rules"][0];
        assert_eq!(rule["help"]["text"], "e");
        assert_eq!(rule["helpUri"], RULES[0].help_uri());
        assert_eq!(run["invocations"][0]["executionSuccessful"], true);
        assert_eq!(
            run["invocations"][0]["toolExecutionNotifications"]
                .as_array()
                .map(Vec::len),
            Some(0)
        );
    }

    #[test]
    fn an_unreadable_input_is_a_notification_and_an_unsuccessful_run() {
        let mut fine = Report::new("a.gltf");
        fine.push(Finding::new("C", Severity::Error, "m"));
        let gone = Report::unreadable("b c.gltf", "b c.gltf: cannot read: gone");
        let v = sarif(&[fine, gone], &RULES, "celkit");
        let run = &v["runs"][0];
        assert_eq!(run["results"].as_array().map(Vec::len), Some(1));
        let invocation = &run["invocations"][0];
        assert_eq!(invocation["executionSuccessful"], false);
        let note = &invocation["toolExecutionNotifications"][0];
        assert_eq!(note["level"], "error");
        assert_eq!(note["descriptor"]["id"], IO_ERROR);
        assert_eq!(note["message"]["text"], "b c.gltf: cannot read: gone");
        assert_eq!(
            note["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "b%20c.gltf"
        );
    }
}
