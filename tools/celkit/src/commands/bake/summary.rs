//! What a bake did, for people (one line per changed primitive, on stderr)
//! and as the `--format json` document (`schemas/bake.schema.json`).

use std::path::{Path, PathBuf};

use cel_profile::Channel;
use serde_json::{json, Value};

/// One attribute a bake wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct Edited {
    /// The primitive's JSON pointer.
    pub primitive: String,
    /// The attribute written (`_OUTLINE_NORMAL`, `COLOR_0`).
    pub attribute: String,
    /// The channels converted (fix-srgb); empty for a whole new attribute.
    pub channels: Vec<Channel>,
}

/// What a bake did: the files it wrote and the attributes it changed.
#[derive(Debug, Clone, PartialEq)]
pub struct Baked {
    /// The files written, in the order they were written (the document last).
    pub written: Vec<PathBuf>,
    /// One entry per changed primitive, in document order.
    pub edited: Vec<Edited>,
}

impl Baked {
    /// One line per changed primitive, for people.
    pub fn lines(&self) -> Vec<String> {
        self.edited
            .iter()
            .map(|e| {
                let letters: String = e.channels.iter().map(|c| c.letter()).collect();
                if letters.is_empty() {
                    format!("{}: {}", e.primitive, e.attribute)
                } else {
                    format!("{}: {} channels {letters}", e.primitive, e.attribute)
                }
            })
            .collect()
    }

    /// The `--format json` summary of bake `kind` of `input`.
    pub fn json(&self, kind: &str, input: &Path) -> Value {
        let path = |p: &Path| p.display().to_string();
        json!({
            "schemaVersion": cel_report::SCHEMA_VERSION,
            "bake": kind,
            "input": path(input),
            "output": self.written.last().map(|p| path(p)),
            "written": self.written.iter().map(|p| path(p)).collect::<Vec<_>>(),
            "edited": self.edited.iter().map(|e| {
                let mut entry = json!({ "primitive": e.primitive, "attribute": e.attribute });
                if !e.channels.is_empty() {
                    entry["channels"] = json!(e.channels.iter().map(|c| c.letter().to_string()).collect::<Vec<_>>());
                }
                entry
            }).collect::<Vec<_>>(),
        })
    }
}
