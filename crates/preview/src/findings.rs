//! Findings painted on the model: the lint's reports (read back from its
//! JSON by `cel_report`, or straight from the lint; of a file's reports, one
//! per linted input, the model's own, picked by its `uri`), marking, for each
//! finding, the primitive its `pointer` names (`/meshes/M/primitives/P/…`,
//! or every primitive of a mesh or material) and the vertices its location
//! samples list (triangle locations mark the triangle's corners). The renderer paints marked vertices in the finding's severity
//! colour and tints the rest of a marked primitive.

use std::path::Path;

use cel_report::{LocationKind, Report, Severity};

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

/// A severity as a mark level.
pub fn severity_level(severity: Severity) -> Level {
    4 - severity.as_number()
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

/// Grey of a lit surface in the `findings` view (linear).
pub const GREY_LIT: f32 = 0.55;
/// Grey of a surface in shadow in the `findings` view (linear).
pub const GREY_SHADOW: f32 = 0.3;
/// How far the rest of a marked primitive is tinted towards its level's colour.
pub const TINT: f32 = 0.3;

/// Linear RGB of the `findings` view: grey by the lit test, a listed place
/// (`listed`) in its level's colour, the rest of a marked primitive tinted.
pub fn finding_colour(lit: bool, level: Level, listed: bool) -> [f32; 3] {
    let grey = if lit { GREY_LIT } else { GREY_SHADOW };
    if level == 0 {
        return [grey; 3];
    }
    let colour = level_colour(level);
    let amount = if listed { 1.0 } else { TINT };
    [0, 1, 2].map(|c| grey + (colour[c] - grey) * amount)
}

/// True when `pointer` is `prefix` or lies under it.
fn under(pointer: &str, prefix: &str) -> bool {
    pointer == prefix || (pointer.starts_with(prefix) && pointer[prefix.len()..].starts_with('/'))
}

/// True when a report's `uri` names the file `model`: the same text, or the
/// same file reached from the working directory or from the report's folder.
fn names_model(uri: &str, model: &Path, report_dir: &Path) -> bool {
    if Path::new(uri) == model {
        return true;
    }
    let Ok(model) = model.canonicalize() else {
        return false;
    };
    [Path::new(uri).to_path_buf(), report_dir.join(uri)]
        .iter()
        .any(|candidate| candidate.canonicalize().is_ok_and(|c| c == model))
}

/// The index of the report for `model` among a file's `reports`: the only
/// one (a single-input file, or an older file's lone report object, is
/// taken as given), else the one whose `uri` names the model, else the one
/// whose `uri` has the model's file name. `None` when no single one fits.
fn report_for(reports: &[Report], model: &Path, report_dir: &Path) -> Option<usize> {
    if reports.len() == 1 {
        return Some(0);
    }
    let only = |fits: &dyn Fn(&str) -> bool| -> Option<usize> {
        let mut matching = (0..reports.len()).filter(|&i| fits(&reports[i].uri));
        matching.next().filter(|_| matching.next().is_none())
    };
    only(&|uri| names_model(uri, model, report_dir))
        .or_else(|| only(&|uri| Path::new(uri).file_name() == model.file_name()))
}

impl FindingMarks {
    /// Reads the JSON report file at `path`, picks the report of the model
    /// file `model` among its reports, and places its findings on `geometry`.
    pub fn from_file(
        path: &Path,
        model: &Path,
        geometry: &Geometry,
        materials: &[Option<usize>],
    ) -> Result<FindingMarks, PreviewError> {
        let error = |pointer: &str, reason: String| PreviewError::Findings {
            path: path.to_path_buf(),
            pointer: pointer.to_string(),
            reason,
        };
        let text = std::fs::read_to_string(path).map_err(|e| error("", e.to_string()))?;
        let reports =
            cel_report::reports_from_json(&text).map_err(|e| error(e.pointer(), e.reason()))?;
        let report_dir = path.parent().unwrap_or(Path::new(""));
        let Some(index) = report_for(&reports, model, report_dir) else {
            let uris: Vec<&str> = reports.iter().map(|r| r.uri.as_str()).collect();
            return Err(error(
                "",
                format!(
                    "no single report for {} among its {} (uris: {})",
                    model.display(),
                    reports.len(),
                    uris.join(", ")
                ),
            ));
        };
        Ok(FindingMarks::from_reports(
            &reports[index..=index],
            geometry,
            materials,
        ))
    }

    /// Places the findings of `reports`; `materials[i]` is item i's material.
    pub fn from_reports(
        reports: &[Report],
        geometry: &Geometry,
        materials: &[Option<usize>],
    ) -> FindingMarks {
        let mut marks = FindingMarks {
            vertex: vec![0; geometry.positions.len()],
            item: vec![0; geometry.items.len()],
            ..FindingMarks::default()
        };
        for finding in reports.iter().flat_map(|r| &r.findings) {
            marks.place(geometry, materials, finding);
        }
        marks
    }

    fn place(
        &mut self,
        geometry: &Geometry,
        materials: &[Option<usize>],
        finding: &cel_report::Finding,
    ) {
        self.messages += 1;
        let Some(places) = FindingPlaces::of(geometry, materials, finding) else {
            self.unplaced += 1;
            return;
        };
        let level = severity_level(finding.severity);
        for &i in &places.items {
            self.item[i] = self.item[i].max(level);
        }
        for &v in &places.vertices {
            self.vertex[v as usize] = self.vertex[v as usize].max(level);
        }
    }
}

/// Where one finding is on a [`Geometry`]: the draw items its pointer names
/// and the geometry vertices its location lists (every copy, where a mesh
/// is drawn more than once).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct FindingPlaces {
    /// Draw items the pointer names, in order.
    pub items: Vec<usize>,
    /// Geometry vertices of the listed places, in order, without repeats.
    pub vertices: Vec<u32>,
}

impl FindingPlaces {
    /// The places of `finding` (`materials[i]` is item i's material), or
    /// `None` when its pointer names no drawn primitive (a texture finding).
    pub fn of(
        geometry: &Geometry,
        materials: &[Option<usize>],
        finding: &cel_report::Finding,
    ) -> Option<FindingPlaces> {
        let pointer = finding.pointer.as_str();
        let (kind, mut indices): (LocationKind, Vec<u64>) = match &finding.location {
            Some(location) => (
                location.kind,
                location.first.iter().filter_map(|s| s.index).collect(),
            ),
            None => (LocationKind::Vertex, Vec::new()),
        };
        let values = finding.values.as_ref();
        let listed = |key: &str| {
            values
                .and_then(|v| v.get(key))
                .and_then(|v| v.as_array())
                .cloned()
                .unwrap_or_default()
        };
        // Every edge a finding lists (an open border), not only the sampled ones.
        if kind != LocationKind::Triangle {
            for edge in listed("edges") {
                indices.extend(
                    edge.as_array()
                        .into_iter()
                        .flatten()
                        .filter_map(|v| v.as_u64()),
                );
            }
        }
        // The primitives sharing the finding's accessor.
        let shared: Vec<String> = listed("sharedBy")
            .iter()
            .filter_map(|p| p.as_str().map(str::to_string))
            .collect();
        let sources: std::collections::HashSet<u64> = indices.iter().copied().collect();
        let mut places = FindingPlaces::default();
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
            let hit = under(pointer, &item.pointer)
                || pointer == mesh_pointer
                || material_hit
                || shared.contains(&item.pointer);
            if !hit {
                continue;
            }
            places.items.push(i);
            let range =
                item.first_vertex as usize..(item.first_vertex + item.vertex_count) as usize;
            match kind {
                LocationKind::Triangle => {
                    let item_tris: Vec<&[u32; 3]> = geometry
                        .triangles
                        .iter()
                        .filter(|t| range.contains(&(t[0] as usize)))
                        .collect();
                    for &t in &indices {
                        if let Some(tri) = item_tris.get(t as usize) {
                            places.vertices.extend(tri.iter());
                        }
                    }
                }
                LocationKind::Texel => {}
                // One pass over the item, however many vertices the finding lists.
                LocationKind::Vertex | LocationKind::Edge => {
                    for v in range {
                        if sources.contains(&u64::from(geometry.source_vertex[v])) {
                            places.vertices.push(v as u32);
                        }
                    }
                }
            }
        }
        let mut seen = std::collections::BTreeSet::new();
        places.vertices.retain(|v| seen.insert(*v));
        (!places.items.is_empty()).then_some(places)
    }

    /// Every vertex of the items (for a finding about a whole primitive).
    pub fn item_vertices(&self, geometry: &Geometry) -> Vec<u32> {
        self.items
            .iter()
            .flat_map(|&i| {
                let item = &geometry.items[i];
                item.first_vertex..item.first_vertex + item.vertex_count
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cel_profile::Profile;
    use cel_report::reports_from_value;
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
        let reports = reports_from_value(&report).unwrap();
        let marks = FindingMarks::from_reports(&reports, &g, &[None]);
        assert_eq!(marks.vertex, vec![0, 0, 3]);
        assert_eq!(marks.item, vec![3]);
        assert_eq!((marks.messages, marks.unplaced), (2, 1));
    }

    #[test]
    fn border_edges_and_primitives_sharing_an_accessor_are_marked() {
        let mut p = Primitive::from_positions(vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        p.normals = Some(vec![[0.0, 0.0, 1.0]; 3]);
        let mut q = p.clone();
        q.pointer = "/meshes/0/primitives/1".into();
        let g = Geometry::from_primitives(&[p, q], &Profile::ggxrd());
        let report = json!({"issues": {"messages": [
            {"code": "OUTLINE_OPEN_BORDER", "severity": 1,
             "pointer": "/meshes/0/primitives/0/attributes/COLOR_0",
             "location": {"kind": "edge", "count": 2, "total": 3, "first": [{"index": 0}]},
             "values": {"edges": [[0, 1], [1, 2]],
                        "sharedBy": ["/meshes/0/primitives/0", "/meshes/0/primitives/1"]}}
        ]}});
        let reports = reports_from_value(&report).unwrap();
        let marks = FindingMarks::from_reports(&reports, &g, &[None, None]);
        assert_eq!(marks.vertex, vec![3; 6]);
        assert_eq!(marks.item, vec![3, 3]);
    }

    #[test]
    fn the_models_report_is_picked_by_its_uri() {
        let reports: Vec<Report> = ["a/m.gltf", "b/m.gltf", "c/n.glb"]
            .into_iter()
            .map(Report::new)
            .collect();
        let here = Path::new("");
        let pick = |model: &str| report_for(&reports, Path::new(model), here);
        assert_eq!(pick("b/m.gltf"), Some(1));
        // Another spelling of the path: the file name decides when it is unique.
        assert_eq!(pick("elsewhere/n.glb"), Some(2));
        assert_eq!(pick("elsewhere/m.gltf"), None);
        assert_eq!(pick("x.gltf"), None);
        // The one report of a single-input file is the model's, however it was named.
        assert_eq!(
            report_for(&reports[..1], Path::new("x.gltf"), here),
            Some(0)
        );
    }

    #[test]
    fn a_file_that_is_not_a_report_names_the_place() {
        let path = std::env::temp_dir().join(format!(
            "cel-preview-not-a-report-{}.json",
            std::process::id()
        ));
        std::fs::write(&path, r#"{"uri": "x"}"#).unwrap();
        let err = FindingMarks::from_file(&path, Path::new("x.gltf"), &Geometry::default(), &[])
            .unwrap_err();
        std::fs::remove_file(&path).unwrap();
        let PreviewError::Findings { pointer, .. } = err else {
            panic!("{err}");
        };
        assert_eq!(pointer, "/issues/messages");
    }
}
