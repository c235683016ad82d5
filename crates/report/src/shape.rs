//! What a finding's `values` and a report's `info` hold, declared as data
//! beside the rule or checker that writes them: each key's [`Shape`], unit
//! and meaning. The same declaration gives the key tables of
//! `docs/RULES.md` ([`fields_markdown`]) and the JSON Schema the output is
//! validated against ([`fields_schema`]), so the documentation, the schema
//! and the output cannot drift apart unnoticed: the schemas in `schemas/`
//! are generated from these tables, and the tests validate every output
//! against them.

use serde_json::{json, Map, Value};

/// The shape of one JSON value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// An integer ≥ 0: a count, an index, a size.
    Count,
    /// A number.
    Number,
    /// A number in [0, 1]: a share, a channel value in range.
    Share,
    /// `true` or `false`.
    Bool,
    /// Any text.
    Text,
    /// One of these strings.
    OneOf(&'static [&'static str]),
    /// A list of values of one shape.
    List(&'static Shape),
    /// A list of exactly this many values of one shape (a texel `[x, y]`, an RGBA).
    Tuple(usize, &'static Shape),
    /// An object with exactly these keys (the optional ones may be left out).
    Object(&'static [Field]),
    /// An object keyed by some of the channel letters `R`, `G`, `B`, `A`,
    /// each holding a value of this shape.
    Channels(&'static Shape),
    /// A value of any of these shapes.
    Either(&'static [Shape]),
    /// `null`, or a value of this shape.
    OrNull(&'static Shape),
}

/// One key of an object: its name, shape, unit and meaning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// The JSON key (camelCase).
    pub name: &'static str,
    /// What its value looks like.
    pub shape: Shape,
    /// The unit of the number (`px`, `texels`, `°`), or empty.
    pub unit: &'static str,
    /// What it means, one sentence.
    pub meaning: &'static str,
    /// True when the key is left out in some outputs.
    pub optional: bool,
}

impl Field {
    /// A key that is always there, without a unit.
    pub const fn new(name: &'static str, shape: Shape, meaning: &'static str) -> Field {
        Field {
            name,
            shape,
            unit: "",
            meaning,
            optional: false,
        }
    }

    /// The same key with a unit.
    pub const fn unit(self, unit: &'static str) -> Field {
        Field { unit, ..self }
    }

    /// The same key, left out in some outputs.
    pub const fn optional(self) -> Field {
        Field {
            optional: true,
            ..self
        }
    }
}

/// The keys a [`Shape::Channels`] object may use: the channel letters.
const CHANNEL_KEYS: &str = "^[RGBA]$";

impl Shape {
    /// The JSON Schema (draft 2020-12) of a value of this shape; every
    /// object closed (`additionalProperties: false`).
    pub fn schema(&self) -> Value {
        match self {
            Shape::Count => json!({"type": "integer", "minimum": 0}),
            Shape::Number => json!({"type": "number"}),
            Shape::Share => json!({"type": "number", "minimum": 0, "maximum": 1}),
            Shape::Bool => json!({"type": "boolean"}),
            Shape::Text => json!({"type": "string"}),
            Shape::OneOf(words) => json!({"enum": words}),
            Shape::List(item) => json!({"type": "array", "items": item.schema()}),
            Shape::Tuple(n, item) => json!({
                "type": "array", "items": item.schema(), "minItems": n, "maxItems": n
            }),
            Shape::Object(fields) => fields_schema(fields),
            Shape::Channels(item) => json!({
                "type": "object",
                "patternProperties": { CHANNEL_KEYS: item.schema() },
                "additionalProperties": false,
                "minProperties": 1
            }),
            Shape::Either(shapes) => {
                json!({"anyOf": shapes.iter().map(Shape::schema).collect::<Vec<_>>()})
            }
            Shape::OrNull(inner) => json!({"anyOf": [{"type": "null"}, inner.schema()]}),
        }
    }

    /// The shape in words, for the documentation (`list of integer ≥ 0`).
    pub fn words(&self) -> String {
        match self {
            Shape::Count => "integer ≥ 0".into(),
            Shape::Number => "number".into(),
            Shape::Share => "number in [0, 1]".into(),
            Shape::Bool => "boolean".into(),
            Shape::Text => "string".into(),
            Shape::OneOf(words) => words
                .iter()
                .map(|w| format!("`\"{w}\"`"))
                .collect::<Vec<_>>()
                .join(" or "),
            Shape::List(item) => format!("list of {}", item.words()),
            Shape::Tuple(n, item) => format!("{n} × {}", item.words()),
            Shape::Object(_) => "object".into(),
            Shape::Channels(item) => format!("object by channel letter, each {}", item.words()),
            Shape::Either(shapes) => shapes
                .iter()
                .map(Shape::words)
                .collect::<Vec<_>>()
                .join(" or "),
            Shape::OrNull(inner) => format!("{} or null", inner.words()),
        }
    }

    /// The fields of the objects this shape holds (an object, a list or
    /// channel map of objects), with how their keys are written below the
    /// parent key (`[]` for a list item, `.R` … for a channel).
    fn nested(&self) -> Option<(String, &'static [Field])> {
        match self {
            Shape::Object(fields) => Some((String::new(), fields)),
            Shape::List(item) | Shape::Tuple(_, item) => {
                item.nested().map(|(path, f)| (format!("[]{path}"), f))
            }
            Shape::Channels(item) => item
                .nested()
                .map(|(path, f)| (format!(".<R|G|B|A>{path}"), f)),
            Shape::OrNull(inner) => inner.nested(),
            _ => None,
        }
    }
}

/// The JSON Schema of an object with exactly `fields`: each key's schema
/// with its meaning as the description, the non-optional keys required,
/// no other key allowed.
pub fn fields_schema(fields: &[Field]) -> Value {
    let mut properties = Map::new();
    for field in fields {
        let mut schema = field.shape.schema();
        let description = if field.unit.is_empty() {
            field.meaning.to_string()
        } else {
            format!("{} ({})", field.meaning, field.unit)
        };
        schema["description"] = json!(description);
        properties.insert(field.name.to_string(), schema);
    }
    let required: Vec<&str> = fields
        .iter()
        .filter(|f| !f.optional)
        .map(|f| f.name)
        .collect();
    json!({
        "type": "object",
        "properties": properties,
        "required": required,
        "additionalProperties": false,
    })
}

/// One row per key, nested keys as paths (`pixels[].distance`,
/// `channels.<R|G|B|A>.min`): `(key, type, unit, meaning)`.
pub fn field_rows(fields: &[Field]) -> Vec<[String; 4]> {
    let mut rows = Vec::new();
    add_rows("", fields, &mut rows);
    rows
}

fn add_rows(prefix: &str, fields: &[Field], rows: &mut Vec<[String; 4]>) {
    for field in fields {
        let key = format!("{prefix}{}", field.name);
        let mut shape = field.shape.words();
        if field.optional {
            shape.push_str(", optional");
        }
        rows.push([
            key.clone(),
            shape,
            field.unit.to_string(),
            field.meaning.to_string(),
        ]);
        if let Some((path, nested)) = field.shape.nested() {
            add_rows(&format!("{key}{path}."), nested, rows);
        }
    }
}

/// The keys as a Markdown table (key, type, unit, meaning).
///
/// ```
/// use cel_report::{fields_markdown, Field, Shape};
/// const PIXELS: &[Field] = &[Field::new("distance", Shape::Number, "camera distance").unit("m")];
/// let fields = [
///     Field::new("triangles", Shape::Count, "triangles found"),
///     Field::new("pixels", Shape::List(&Shape::Object(PIXELS)), "one entry per distance"),
/// ];
/// let table = fields_markdown(&fields);
/// assert!(table.contains("| `triangles` | integer ≥ 0 |  | triangles found |"));
/// assert!(table.contains("| `pixels[].distance` | number | m | camera distance |"));
/// ```
pub fn fields_markdown(fields: &[Field]) -> String {
    let cell = |text: &str| text.replace('|', "\\|");
    let mut text = String::from("| key | type | unit | meaning |\n|---|---|---|---|\n");
    for [key, shape, unit, meaning] in field_rows(fields) {
        text.push_str(&format!(
            "| `{}` | {} | {} | {} |\n",
            cell(&key),
            cell(&shape),
            cell(&unit),
            cell(&meaning)
        ));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    const RANGE: &[Field] = &[
        Field::new("min", Shape::Number, "smallest"),
        Field::new("max", Shape::Number, "largest").optional(),
    ];
    const VALUES: &[Field] = &[
        Field::new(
            "channels",
            Shape::Channels(&Shape::Object(RANGE)),
            "per channel",
        ),
        Field::new("texel", Shape::Tuple(2, &Shape::Count), "where").unit("texels"),
        Field::new(
            "largest",
            Shape::Either(&[Shape::Number, Shape::OneOf(&["infinite"])]),
            "the worst",
        ),
    ];

    #[test]
    fn objects_are_closed_and_optional_keys_not_required() {
        let schema = fields_schema(VALUES);
        assert_eq!(schema["additionalProperties"], false);
        assert_eq!(schema["required"], json!(["channels", "texel", "largest"]));
        let range = &schema["properties"]["channels"]["patternProperties"]["^[RGBA]$"];
        assert_eq!(range["required"], json!(["min"]));
        assert_eq!(range["additionalProperties"], false);
        assert_eq!(schema["properties"]["texel"]["maxItems"], 2);
        assert_eq!(
            schema["properties"]["texel"]["description"],
            "where (texels)"
        );
        assert_eq!(
            schema["properties"]["largest"]["anyOf"][1]["enum"],
            json!(["infinite"])
        );
    }

    #[test]
    fn nested_keys_become_paths_in_the_table() {
        let rows = field_rows(VALUES);
        let keys: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
        assert_eq!(
            keys,
            [
                "channels",
                "channels.<R|G|B|A>.min",
                "channels.<R|G|B|A>.max",
                "texel",
                "largest"
            ]
        );
        assert_eq!(rows[2][1], "number, optional");
        assert_eq!(rows[3][1], "2 × integer ≥ 0");
        assert_eq!(rows[4][1], "number or `\"infinite\"`");
        assert!(fields_markdown(VALUES).contains("`channels.<R\\|G\\|B\\|A>.min`"));
    }
}
