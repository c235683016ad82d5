//! JSON in the shape of the Khronos glTF-Validator report
//! (`uri`, `issues{numErrors, numWarnings, numInfos, numHints, messages, truncated}`, `info`),
//! each message carrying celkit's `location`, `values` and `hint` as added fields.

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

/// One report as an object; several as an array.
pub fn json(reports: &[Report], tool: &str) -> Value {
    match reports {
        [one] => report_json(one, tool),
        many => Value::Array(many.iter().map(|r| report_json(r, tool)).collect()),
    }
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
        assert_eq!(v["uri"], "a.gltf");
        assert_eq!(v["issues"]["numWarnings"], 1);
        assert_eq!(v["issues"]["numErrors"], 0);
        assert_eq!(v["issues"]["messages"][0]["severity"], 1);
        assert_eq!(v["issues"]["messages"][0]["pointer"], "/p");
        assert_eq!(v["issues"]["messages"][0]["hint"], "h");
        assert!(json(&[r.clone(), r], "celkit").is_array());
    }
}
