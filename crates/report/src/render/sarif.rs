//! SARIF 2.1.0: one run, the rule table as `tool.driver.rules`, one result per
//! finding with the file as artifact location and the JSON pointer as a
//! logical location.

use serde_json::{json, Value};

use crate::{Report, Rule, Severity};

fn level(severity: Severity) -> &'static str {
    match severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Info | Severity::Hint => "note",
    }
}

/// All reports as one SARIF log.
pub fn sarif<C>(reports: &[Report], rules: &[Rule<C>], tool: &str) -> Value {
    let rule_list: Vec<Value> = rules
        .iter()
        .map(|r| {
            json!({
                "id": r.code,
                "shortDescription": { "text": r.summary },
                "fullDescription": { "text": r.explanation },
                "defaultConfiguration": { "level": level(r.default_severity) },
            })
        })
        .collect();
    let mut results = Vec::new();
    for report in reports {
        for f in &report.findings {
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
                    "physicalLocation": { "artifactLocation": { "uri": report.uri } },
                    "logicalLocations": [{ "fullyQualifiedName": f.pointer, "kind": "element" }],
                }],
            });
            if let Some(index) = rules.iter().position(|r| r.code == f.code) {
                result["ruleIndex"] = json!(index);
            }
            results.push(result);
        }
    }
    json!({
        "$schema": "https://json.schemastore.org/sarif-2.1.0.json",
        "version": "2.1.0",
        "runs": [{
            "tool": { "driver": {
                "name": tool,
                "version": env!("CARGO_PKG_VERSION"),
                "rules": rule_list,
            }},
            "results": results,
        }],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Finding;

    #[test]
    fn sarif_has_rules_results_and_levels() {
        let rules = [Rule {
            code: "C",
            default_severity: Severity::Error,
            summary: "s",
            explanation: "e",
            check: (),
        }];
        let mut r = Report::new("f.gltf");
        r.push(Finding::new("C", Severity::Error, "m").at_pointer("/x"));
        let v = sarif(&[r], &rules, "celkit");
        assert_eq!(v["version"], "2.1.0");
        let result = &v["runs"][0]["results"][0];
        assert_eq!(result["ruleId"], "C");
        assert_eq!(result["level"], "error");
        assert_eq!(result["ruleIndex"], 0);
        assert_eq!(
            result["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "f.gltf"
        );
    }
}
