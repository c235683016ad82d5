//! Findings painted on the model: reads the validator-shaped JSON report the
//! lint writes (one report object, or an array of them), and marks, for each
//! message, the primitive its `pointer` names (`/meshes/M/primitives/P/…`,
//! or every primitive of a mesh or material) and the vertices its
//! `location.first[].index` lists (triangle locations mark the triangle's
//! corners). The renderer paints marked vertices in the finding's severity
//! colour and tints the rest of a marked primitive.

use std::path::Path;

use serde_json::Value;

use crate::geometry::Geometry;
use crate::PreviewError;

/// Severity levels as marks: 0 none, then hint, info, warning, error.
pub type Level = u8;

/// Per-vertex and per-item marks, aligned with a [`Geometry`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FindingMarks {
    /// Highest level on each geometry vertex.
    pub vertex: Vec<Level>,
    /// Highest level on each draw item.
    pub item: Vec<Level>,
    /// Messages read.
    pub messages: usize,
    /// Messages whose pointer matched no drawn primitive.
    pub unplaced: usize,
}

/// The validator's numeric severity (0 error … 3 hint) as a mark level.
fn level(severity: u64) -> Level {
    4u8.saturating_sub(severity.min(3) as u8)
}

/// Linear RGB of a mark level.
pub fn level_colour(level: Level) -> [f32; 3] {
    match level {
        4 => [0.9, 0.02, 0.02],
        3 => [1.0, 0.45, 0.0],
        2 => [0.95, 0.9, 0.05],
        _ => [0.1, 0.5, 1.0],
    }
}

/// True when `pointer` is `prefix` or lies under it.
fn under(pointer: &str, prefix: &str) -> bool {
    pointer == prefix || (pointer.starts_with(prefix) && pointer[prefix.len()..].starts_with('/'))
}

impl FindingMarks {
    /// Reads the report at `path` and places its findings on `geometry`.
    pub fn from_file(
        path: &Path,
        geometry: &Geometry,
        materials: &[Option<usize>],
    ) -> Result<FindingMarks, PreviewError> {
        let text = std::fs::read_to_string(path).map_err(|e| PreviewError::Findings {
            path: path.to_path_buf(),
            pointer: String::new(),
            reason: e.to_string(),
        })?;
        let value: Value = serde_json::from_str(&text).map_err(|e| PreviewError::Findings {
            path: path.to_path_buf(),
            pointer: String::new(),
            reason: format!("line {}, column {}: {e}", e.line(), e.column()),
        })?;
        FindingMarks::from_report(&value, geometry, materials).map_err(|(pointer, reason)| {
            PreviewError::Findings {
                path: path.to_path_buf(),
                pointer,
                reason,
            }
        })
    }

    /// Places the findings of a parsed report; `materials[i]` is item i's material.
    /// Errors give the JSON pointer inside the report and the reason.
    pub fn from_report(
        report: &Value,
        geometry: &Geometry,
        materials: &[Option<usize>],
    ) -> Result<FindingMarks, (String, String)> {
        let mut marks = FindingMarks {
            vertex: vec![0; geometry.positions.len()],
            item: vec![0; geometry.items.len()],
            ..FindingMarks::default()
        };
        let reports: Vec<(String, &Value)> = match report {
            Value::Array(list) => list
                .iter()
                .enumerate()
                .map(|(i, r)| (format!("/{i}"), r))
                .collect(),
            one => vec![(String::new(), one)],
        };
        for (base, r) in reports {
            let messages = r
                .pointer("/issues/messages")
                .and_then(Value::as_array)
                .ok_or_else(|| {
                    (
                        format!("{base}/issues/messages"),
                        "missing: not a celkit lint report".to_string(),
                    )
                })?;
            for (m, message) in messages.iter().enumerate() {
                let at = format!("{base}/issues/messages/{m}");
                let pointer = message.get("pointer").and_then(Value::as_str).unwrap_or("");
                let severity =
                    message
                        .get("severity")
                        .and_then(Value::as_u64)
                        .ok_or_else(|| {
                            (
                                format!("{at}/severity"),
                                "missing or not a number".to_string(),
                            )
                        })?;
                marks.place(
                    geometry,
                    materials,
                    pointer,
                    level(severity),
                    message.get("location"),
                );
            }
        }
        Ok(marks)
    }

    fn place(
        &mut self,
        geometry: &Geometry,
        materials: &[Option<usize>],
        pointer: &str,
        level: Level,
        location: Option<&Value>,
    ) {
        self.messages += 1;
        let kind = location
            .and_then(|l| l.get("kind"))
            .and_then(Value::as_str)
            .unwrap_or("vertex");
        let indices: Vec<u64> = location
            .and_then(|l| l.get("first"))
            .and_then(Value::as_array)
            .map(|first| {
                first
                    .iter()
                    .filter_map(|s| s.get("index").and_then(Value::as_u64))
                    .collect()
            })
            .unwrap_or_default();
        let mut placed = false;
        for (i, item) in geometry.items.iter().enumerate() {
            let mesh_pointer = item
                .pointer
                .rsplit_once("/primitives/")
                .map(|(m, _)| m)
                .unwrap_or("");
            let material_hit = materials
                .get(i)
                .copied()
                .flatten()
                .is_some_and(|m| under(pointer, &format!("/materials/{m}")));
            let hit = under(pointer, &item.pointer) || pointer == mesh_pointer || material_hit;
            if !hit {
                continue;
            }
            placed = true;
            self.item[i] = self.item[i].max(level);
            let range =
                item.first_vertex as usize..(item.first_vertex + item.vertex_count) as usize;
            let mut mark = |source: u64| {
                for v in range.clone() {
                    if geometry.source_vertex[v] as u64 == source {
                        self.vertex[v] = self.vertex[v].max(level);
                    }
                }
            };
            match kind {
                "triangle" => {
                    let item_tris: Vec<&[u32; 3]> = geometry
                        .triangles
                        .iter()
                        .filter(|t| range.contains(&(t[0] as usize)))
                        .collect();
                    for &t in &indices {
                        if let Some(tri) = item_tris.get(t as usize) {
                            for &v in tri.iter() {
                                self.vertex[v as usize] = self.vertex[v as usize].max(level);
                            }
                        }
                    }
                }
                "texel" => {}
                _ => indices.iter().for_each(|&v| mark(v)),
            }
        }
        if !placed {
            self.unplaced += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cel_profile::Profile;
    use cel_scene::Primitive;
    use serde_json::json;

    #[test]
    fn vertex_indices_mark_vertices_and_pointer_marks_the_primitive() {
        let p = Primitive::from_positions(vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        let mut p = p;
        p.normals = Some(vec![[0.0, 0.0, 1.0]; 3]);
        let g = Geometry::from_primitives(&[p], &Profile::ggxrd());
        let report = json!({"issues": {"messages": [
            {"code": "X", "severity": 1, "pointer": "/meshes/0/primitives/0/attributes/COLOR_0",
             "location": {"kind": "vertex", "count": 1, "total": 3, "first": [{"index": 2}]}},
            {"code": "Y", "severity": 0, "pointer": "/meshes/5"}
        ]}});
        let marks = FindingMarks::from_report(&report, &g, &[None]).unwrap();
        assert_eq!(marks.vertex, vec![0, 0, 3]);
        assert_eq!(marks.item, vec![3]);
        assert_eq!((marks.messages, marks.unplaced), (2, 1));
    }

    #[test]
    fn a_file_that_is_not_a_report_names_the_place() {
        let err =
            FindingMarks::from_report(&json!({"uri": "x"}), &Geometry::default(), &[]).unwrap_err();
        assert_eq!(err.0, "/issues/messages");
    }
}
