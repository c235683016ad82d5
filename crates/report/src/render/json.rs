//! JSON in the shape of the Khronos glTF-Validator report
//! (`uri`, `issues{numErrors, numWarnings, numInfos, numHints, messages, truncated}`, `info`),
//! each message carrying celkit's `location`, `values` and `hint` as added fields,
//! and each report celkit's [`crate::SCHEMA_VERSION`] as `schemaVersion`.
//! A run prints an array of these, one per input in input order, whatever
//! the number of inputs, so a pipeline parses one shape.

use serde_json::{json as j, Map, Value};

use crate::Report;

/// One report as a validator-shaped JSON object.
pub fn report_json(report: &Report, tool: &str) -> Value {
    let counts = report.counts();
    let messages: Vec<Value> = report
        .findings
        .iter()
        .map(|f| {
            let mut m = Map::new();
            m.insert("code".into(), j!(f.code));
            m.insert("message".into(), j!(f.message));
            m.insert("severity".into(), j!(f.severity.as_number()));
            m.insert("pointer".into(), j!(f.pointer));
            if let Some(location) = &f.location {
                m.insert(
                    "location".into(),
                    serde_json::to_value(location).expect("plain data"),
                );
            }
            if let Some(values) = &f.values {
                m.insert("values".into(), values.clone());
            }
            if let Some(hint) = &f.hint {
                m.insert("hint".into(), j!(hint));
            }
            Value::Object(m)
        })
        .collect();
    j!({
        "schemaVersion": crate::SCHEMA_VERSION,
        "uri": report.uri,
        "validatorVersion": format!("{tool} {}", env!("CARGO_PKG_VERSION")),
        "issues": {
            "numErrors": counts.errors,
            "numWarnings": counts.warnings,
            "numInfos": counts.infos,
            "numHints": counts.hints,
            "messages": messages,
            "truncated": false,
        },
        "info": Value::Object(report.info.clone()),
    })
}

/// Every report, in the order given, as an array of validator-shaped objects
/// (an array for one report too).
pub fn json(reports: &[Report], tool: &str) -> Value {
    Value::Array(reports.iter().map(|r| report_json(r, tool)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Finding, Severity};

    #[test]
    fn validator_shape() {
        let mut r = Report::new("a.gltf");
        r.push(
            Finding::new("C", Severity::Warning, "m")
                .at_pointer("/p")
                .with_hint("h"),
        );
        let v = report_json(&r, "celkit");
        assert_eq!(v["schemaVersion"], crate::SCHEMA_VERSION);
        assert_eq!(
            v.as_object().unwrap().keys().next().unwrap(),
            "schemaVersion"
        );
        assert_eq!(v["uri"], "a.gltf");
        assert_eq!(v["issues"]["numWarnings"], 1);
        assert_eq!(v["issues"]["numErrors"], 0);
        assert_eq!(v["issues"]["messages"][0]["severity"], 1);
        assert_eq!(v["issues"]["messages"][0]["pointer"], "/p");
        assert_eq!(v["issues"]["messages"][0]["hint"], "h");
    }

    #[test]
    fn one_report_or_many_is_an_array_in_the_order_given() {
        let one = json(&[Report::new("a.gltf")], "celkit");
        assert_eq!(one.as_array().map(Vec::len), Some(1));
        let many = json(
            &[
                Report::new("b.gltf"),
                Report::unreadable("a.gltf", "a.gltf: cannot read"),
            ],
            "celkit",
        );
        assert_eq!(many[0]["uri"], "b.gltf");
        assert_eq!(many[1]["uri"], "a.gltf");
        let message = &many[1]["issues"]["messages"][0];
        assert_eq!(message["code"], "IO_ERROR");
        assert_eq!(message["severity"], 0);
        assert_eq!(message["message"], "a.gltf: cannot read");
        assert_eq!(many[1]["issues"]["numErrors"], 1);
    }
}
