//! A finding's `values` (free-form JSON, as each rule reports them) as
//! labelled lines and small tables for people: keys in words
//! (`maxAngleDeg` → `max angle (°)`), numbers rounded, a per-channel object
//! (`{"R": {"min": …}}`) as one row per channel named with its control
//! (`R (shadow offset)`), a list of objects as a table.

use serde_json::{Map, Value};

use crate::{number, Names, Table};

/// One part of a finding's values, as people read it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ValueBlock {
    /// `label: value`.
    Pair {
        /// What the value is, in words.
        label: String,
        /// The value as text.
        value: String,
    },
    /// Several values in rows and columns.
    Table(Table),
}

/// A JSON key in words: camelCase and snake_case split, lower case,
/// abbreviations in capitals, a trailing unit in brackets.
///
/// ```
/// use cel_report::key_words;
/// assert_eq!(key_words("maxAngleDeg"), "max angle (°)");
/// assert_eq!(key_words("min_uv_area_texels"), "min UV area texels");
/// assert_eq!(key_words("nonFinite"), "non-finite");
/// assert_eq!(key_words("startsAtDistance"), "starts at distance");
/// ```
pub fn key_words(key: &str) -> String {
    let mut words: Vec<String> = Vec::new();
    let mut current = String::new();
    for c in key.chars() {
        if c == '_' || c == '-' || c == ' ' {
            words.push(std::mem::take(&mut current));
        } else if c.is_uppercase() && !current.is_empty() {
            words.push(std::mem::take(&mut current));
            current.extend(c.to_lowercase());
        } else {
            current.extend(c.to_lowercase());
        }
    }
    words.push(current);
    words.retain(|w| !w.is_empty());
    let mut text = String::new();
    for (i, word) in words.iter().enumerate() {
        let last = i + 1 == words.len();
        let spelled = match word.as_str() {
            "uv" => "UV".to_string(),
            "rgba" => "RGBA".to_string(),
            "rgb" => "RGB".to_string(),
            "sss" => "SSS".to_string(),
            "deg" if last && i > 0 => "(°)".to_string(),
            "px" if last && i > 0 => "(px)".to_string(),
            w => w.to_string(),
        };
        if i > 0 {
            text.push(if words[i - 1] == "non" { '-' } else { ' ' });
        }
        text.push_str(&spelled);
    }
    text
}

/// A scalar (or anything else, compactly) as text.
fn scalar(value: &Value) -> String {
    match value {
        Value::Number(n) => n.as_f64().map(number).unwrap_or_else(|| n.to_string()),
        Value::Bool(true) => "yes".into(),
        Value::Bool(false) => "no".into(),
        Value::String(s) => s.clone(),
        Value::Null => "none".into(),
        Value::Array(items) if items.iter().all(is_scalar) => {
            items.iter().map(scalar).collect::<Vec<_>>().join(", ")
        }
        Value::Array(items) => items
            .iter()
            .map(|item| match item {
                Value::Array(inner) if inner.iter().all(is_scalar) => {
                    inner.iter().map(scalar).collect::<Vec<_>>().join("–")
                }
                other => scalar(other),
            })
            .collect::<Vec<_>>()
            .join(", "),
        Value::Object(map) => map
            .iter()
            .map(|(k, v)| format!("{} {}", key_words(k), scalar(v)))
            .collect::<Vec<_>>()
            .join(", "),
    }
}

fn is_scalar(value: &Value) -> bool {
    !matches!(value, Value::Array(_) | Value::Object(_))
}

fn is_channel(key: &str) -> bool {
    matches!(key, "R" | "G" | "B" | "A")
}

/// Objects in rows: the union of their keys (in order of first use) as columns.
fn objects_table(first_column: &str, rows: &[(String, &Map<String, Value>)]) -> Table {
    let mut keys: Vec<&str> = Vec::new();
    for (_, map) in rows {
        for k in map.keys() {
            if !keys.contains(&k.as_str()) {
                keys.push(k);
            }
        }
    }
    let mut columns = vec![first_column.to_string()];
    columns.extend(keys.iter().map(|k| key_words(k)));
    let mut table = Table::new(columns);
    for (label, map) in rows {
        let mut row = vec![label.clone()];
        row.extend(
            keys.iter()
                .map(|k| map.get(*k).map(scalar).unwrap_or_default()),
        );
        table.push(row);
    }
    table
}

/// The blocks of one key's value.
fn blocks_of(key: &str, value: &Value, names: &Names, out: &mut Vec<ValueBlock>) {
    let label = key_words(key);
    match value {
        Value::Object(map) if !map.is_empty() && map.keys().all(|k| is_channel(k)) => {
            let rows: Vec<(String, Map<String, Value>)> = map
                .iter()
                .map(|(letter, v)| {
                    let inner = match v {
                        Value::Object(inner) => inner.clone(),
                        other => Map::from_iter([("value".to_string(), other.clone())]),
                    };
                    (names.channel(letter), inner)
                })
                .collect();
            let refs: Vec<(String, &Map<String, Value>)> =
                rows.iter().map(|(l, m)| (l.clone(), m)).collect();
            let mut table = objects_table("channel", &refs);
            if key != "channels" {
                table.title = Some(format!("{label}:"));
            }
            out.push(ValueBlock::Table(table));
        }
        Value::Object(map) => {
            for (inner, v) in map {
                blocks_of(&format!("{key}_{inner}"), v, names, out);
            }
        }
        Value::Array(items)
            if key.to_ascii_lowercase().ends_with("rgba")
                && (3..=4).contains(&items.len())
                && items.iter().all(Value::is_number) =>
        {
            let mut table = Table::new(["channel", "value"]);
            for (letter, v) in ["R", "G", "B", "A"].iter().zip(items) {
                table.push(vec![names.channel(letter), scalar(v)]);
            }
            table.title = Some(format!("{label}:"));
            out.push(ValueBlock::Table(table));
        }
        Value::Array(items) if !items.is_empty() && items.iter().all(Value::is_object) => {
            let rows: Vec<(String, &Map<String, Value>)> = items
                .iter()
                .enumerate()
                .filter_map(|(i, v)| v.as_object().map(|m| ((i + 1).to_string(), m)))
                .collect();
            let mut table = objects_table("#", &rows);
            table.title = Some(format!("{label}:"));
            out.push(ValueBlock::Table(table));
        }
        other => out.push(ValueBlock::Pair {
            label,
            value: scalar(other),
        }),
    }
}

/// A finding's values as blocks for people, in the order the rule wrote them.
///
/// ```
/// use cel_report::{value_blocks, Names, ValueBlock};
/// let names = Names::new(Default::default(), [('R', "shadow_offset")]);
/// let values = serde_json::json!({"channels": {"R": {"min": 0.55, "max": 1.2606}}, "nonFinite": 0});
/// let blocks = value_blocks(&values, &names);
/// let ValueBlock::Table(table) = &blocks[0] else { panic!() };
/// assert_eq!(table.columns, ["channel", "min", "max"]);
/// assert_eq!(table.rows[0], ["R (shadow offset)", "0.55", "1.261"]);
/// assert_eq!(blocks[1], ValueBlock::Pair { label: "non-finite".into(), value: "0".into() });
/// ```
pub fn value_blocks(values: &Value, names: &Names) -> Vec<ValueBlock> {
    let mut out = Vec::new();
    match values {
        Value::Object(map) => {
            for (key, value) in map {
                blocks_of(key, value, names, &mut out);
            }
        }
        other => blocks_of("value", other, names, &mut out),
    }
    out
}

/// The blocks as aligned text lines, each starting with `indent`.
pub fn blocks_text(blocks: &[ValueBlock], indent: &str) -> String {
    let mut out = String::new();
    for block in blocks {
        match block {
            ValueBlock::Pair { label, value } => {
                out.push_str(&format!("{indent}{label}: {value}\n"));
            }
            ValueBlock::Table(table) => out.push_str(&table.to_text(indent)),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn lists_of_objects_become_tables_and_edges_pairs() {
        let values = json!({
            "maxJump": 0.39999998,
            "firstEdges": [[238, 255], [238, 256]],
            "pixels": [{"distance": 1.0, "min": 21.6}, {"distance": 8.0, "min": 2.7}],
            "rgba": [1.0, 0.5019608, 0.0, 0.5019608]
        });
        let blocks = value_blocks(&values, &Names::default());
        assert_eq!(
            blocks[0],
            ValueBlock::Pair {
                label: "max jump".into(),
                value: "0.4".into()
            }
        );
        assert_eq!(
            blocks[1],
            ValueBlock::Pair {
                label: "first edges".into(),
                value: "238–255, 238–256".into()
            }
        );
        let ValueBlock::Table(pixels) = &blocks[2] else {
            panic!("{blocks:?}")
        };
        assert_eq!(pixels.columns, ["#", "distance", "min"]);
        assert_eq!(pixels.rows[1], ["2", "8", "2.7"]);
        let ValueBlock::Table(rgba) = &blocks[3] else {
            panic!("{blocks:?}")
        };
        assert_eq!(rgba.rows[3], ["A", "0.502"]);
    }

    #[test]
    fn nested_objects_flatten_into_labelled_pairs() {
        let blocks = value_blocks(&json!({"shares": {"alwaysLit": 0.25}}), &Names::default());
        assert_eq!(
            blocks,
            [ValueBlock::Pair {
                label: "shares always lit".into(),
                value: "0.25".into()
            }]
        );
        let text = blocks_text(&blocks, "  ");
        assert_eq!(text, "  shares always lit: 0.25\n");
    }
}
