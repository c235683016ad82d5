//! Validating celkit's JSON outputs against the JSON Schemas in `schemas/`
//! with the `jsonschema` crate, format assertions on (so `uri`,
//! `uri-reference` and `date-time` strings are checked, not only types).

use jsonschema::Draft;
use serde_json::Value;
use std::path::Path;

/// The schema `schemas/<name>`, parsed.
pub fn schema(name: &str) -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("schemas")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Every way `instance` breaks the schema `schemas/<name>`, one
/// `pointer: reason` line each; empty when it conforms.
pub fn schema_errors(name: &str, instance: &Value) -> Vec<String> {
    errors_against(&schema(name), name, instance)
}

/// Every way `instance` breaks `schema` (named `name` in messages), one
/// `pointer: reason` line each; empty when it conforms.
pub fn errors_against(schema: &Value, name: &str, instance: &Value) -> Vec<String> {
    let mut options = jsonschema::options().should_validate_formats(true);
    // Draft 4 defines no `uri-reference` format, yet the SARIF 2.1.0 schema
    // (a draft-04 schema) uses it for every artifact URI. Draft 7 reads
    // every keyword of a draft-04 schema the same way except the boolean
    // `exclusiveMinimum`/`exclusiveMaximum`, and knows the format.
    if schema["$schema"]
        .as_str()
        .is_some_and(|s| s.contains("draft-04"))
    {
        let text = schema.to_string();
        assert!(
            !text.contains("exclusiveM"),
            "{name}: draft-04 exclusive bounds read differently in draft 7"
        );
        options = options.with_draft(Draft::Draft7);
    }
    let validator = options
        .build(schema)
        .unwrap_or_else(|e| panic!("schemas/{name} does not compile: {e}"));
    validator
        .iter_errors(instance)
        .map(|e| format!("{}: {e}", e.instance_path()))
        .collect()
}

/// Fails the test, naming `what` and every error, unless `instance`
/// conforms to `schemas/<name>`.
pub fn assert_conforms(name: &str, instance: &Value, what: &str) {
    let errors = schema_errors(name, instance);
    assert!(
        errors.is_empty(),
        "{what} does not conform to schemas/{name}:\n{}",
        errors.join("\n")
    );
}
