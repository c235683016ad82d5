//! Writing a loaded [`Scene`] back with some attributes replaced or added.
//! The JSON document is kept as it was, except: each edit appends one
//! accessor and one buffer view and points the primitive's attribute at it;
//! the new bytes are appended to the GLB BIN chunk (`.glb` out) or written
//! to a new `.bin` beside the output (`.gltf` out, never over a file the
//! document already uses); relative URIs are rewritten when the output is
//! in another folder. Same scene and edits, same bytes; written atomically.

use std::path::{Path, PathBuf};

use serde_json::{json, Value};

use crate::new_asset::float_accessor;
use crate::relative_uri::{normalise, path_to_uri, relative_path};
use crate::uri::percent_decode;
use crate::{glb_bytes, write_file_atomic, AttributeData, AttributeEdit, Scene, SceneError};

/// The bytes and accessor fields of one edit.
fn encode(data: &AttributeData, name: &str) -> (Vec<u8>, Value) {
    let position = name == "POSITION";
    match data {
        AttributeData::F32x2(v) => float_accessor(v, position),
        AttributeData::F32x3(v) => float_accessor(v, position),
        AttributeData::F32x4(v) => float_accessor(v, position),
        AttributeData::U8x4Norm(v) => (
            v.iter().flatten().copied().collect(),
            json!({ "componentType": 5121, "normalized": true, "count": v.len(), "type": "VEC4" }),
        ),
        AttributeData::U16x4Norm(v) => (
            v.iter().flatten().flat_map(|c| c.to_le_bytes()).collect(),
            json!({ "componentType": 5123, "normalized": true, "count": v.len(), "type": "VEC4" }),
        ),
    }
}

fn is_glb_path(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("glb"))
}

fn absolute(path: &Path) -> PathBuf {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    normalise(&abs)
}

fn push_array(doc: &mut Value, key: &str, item: Value) -> usize {
    if !doc.get(key).is_some_and(Value::is_array) {
        doc[key] = json!([]);
    }
    let list = doc[key].as_array_mut().expect("just made an array");
    list.push(item);
    list.len() - 1
}

/// Shifts every buffer index in buffer views up by one (a BIN buffer is inserted at 0).
fn shift_buffer_indices(doc: &mut Value) {
    let Some(views) = doc.get_mut("bufferViews").and_then(Value::as_array_mut) else {
        return;
    };
    for view in views {
        for pointer in ["/buffer", "/extensions/EXT_meshopt_compression/buffer"] {
            if let Some(b) = view.pointer_mut(pointer) {
                if let Some(i) = b.as_u64() {
                    *b = json!(i + 1);
                }
            }
        }
    }
}

impl Scene {
    fn write_error(&self, pointer: String, reason: String) -> SceneError {
        SceneError::Invalid {
            path: self.path.clone(),
            pointer,
            reason,
        }
    }

    /// The document with every relative file URI re-expressed from `out_dir`.
    fn rebase_uris(&self, doc: &mut Value, out_dir: &Path) {
        let in_dir = absolute(self.path.parent().unwrap_or(Path::new("")));
        if in_dir == out_dir {
            return;
        }
        for key in ["buffers", "images"] {
            let Some(list) = doc.get_mut(key).and_then(Value::as_array_mut) else {
                continue;
            };
            for item in list {
                let Some(uri) = item.get("uri").and_then(Value::as_str) else {
                    continue;
                };
                if uri.starts_with("data:") || uri.contains("://") {
                    continue;
                }
                let target = normalise(&in_dir.join(percent_decode(uri)));
                item["uri"] = json!(path_to_uri(&relative_path(&target, out_dir)));
            }
        }
    }

    /// Every file the input document references, as absolute paths.
    fn referenced_files(&self) -> Vec<PathBuf> {
        let in_dir = absolute(self.path.parent().unwrap_or(Path::new("")));
        let mut files = vec![absolute(&self.path)];
        for key in ["buffers", "images"] {
            for item in self
                .document
                .get(key)
                .and_then(Value::as_array)
                .into_iter()
                .flatten()
            {
                if let Some(uri) = item.get("uri").and_then(Value::as_str) {
                    if !uri.starts_with("data:") {
                        files.push(normalise(&in_dir.join(percent_decode(uri))));
                    }
                }
            }
        }
        files
    }

    /// A `.bin` name beside `out` that no file of the input document uses.
    fn new_bin_name(&self, out: &Path, out_dir: &Path) -> String {
        let stem = out.file_stem().and_then(|s| s.to_str()).unwrap_or("asset");
        let used = self.referenced_files();
        (0..)
            .map(|n| {
                if n == 0 {
                    format!("{stem}.bin")
                } else {
                    format!("{stem}_{n}.bin")
                }
            })
            .find(|name| !used.contains(&out_dir.join(name)))
            .expect("an unused name exists")
    }

    /// Writes the scene to `out` (`.gltf` or `.glb`, by its extension) with
    /// `edits` applied; everything else in the document is kept.
    ///
    /// ```
    /// # let dir = tempfile::tempdir().unwrap();
    /// # let path = dir.path().join("tri.gltf");
    /// use cel_scene::{write_new_asset, AttributeData, AttributeEdit, NewAsset, NewMesh, Scene};
    /// let mesh = NewMesh {
    ///     positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    ///     indices: vec![0, 1, 2],
    ///     ..Default::default()
    /// };
    /// write_new_asset(&NewAsset { meshes: vec![mesh], ..Default::default() }, &path).unwrap();
    /// let scene = Scene::load(&path).unwrap();
    /// let edit = AttributeEdit {
    ///     mesh: 0,
    ///     primitive: 0,
    ///     name: "COLOR_0".into(),
    ///     data: AttributeData::U8x4Norm(vec![[255, 128, 0, 255]; 3]),
    /// };
    /// let out = dir.path().join("baked.gltf");
    /// scene.save(&[edit], &out).unwrap();
    /// let baked = Scene::load(&out).unwrap();
    /// assert_eq!(baked.meshes[0].primitives[0].color0().unwrap().values[0], [1.0, 128.0 / 255.0, 0.0, 1.0]);
    /// ```
    pub fn save(&self, edits: &[AttributeEdit], out: &Path) -> Result<(), SceneError> {
        let mut doc = self.document.clone();
        let out_dir = absolute(
            out.parent()
                .filter(|p| !p.as_os_str().is_empty())
                .unwrap_or(Path::new(".")),
        );
        self.rebase_uris(&mut doc, &out_dir);
        let binary_out = is_glb_path(out);
        // The buffer the new bytes go to, and the bytes it already holds.
        let input_has_bin = self.binary
            && doc
                .pointer("/buffers/0")
                .is_some_and(|b| b.get("uri").is_none());
        let (main, mut bytes): (Option<usize>, Vec<u8>) = if input_has_bin {
            (Some(0), self.buffer(0)?.into_owned())
        } else {
            (None, Vec::new())
        };
        let mut pending: Vec<(usize, Value)> = Vec::new(); // (view index, accessor)
        for edit in edits {
            let at = format!("/meshes/{}/primitives/{}", edit.mesh, edit.primitive);
            let prim = self
                .meshes
                .get(edit.mesh)
                .and_then(|m| m.primitives.get(edit.primitive))
                .ok_or_else(|| self.write_error(at.clone(), "no such primitive to edit".into()))?;
            if edit.data.len() != prim.vertex_count() {
                return Err(self.write_error(
                    format!("{at}/attributes/{}", edit.name),
                    format!(
                        "edit has {} values for {} vertices",
                        edit.data.len(),
                        prim.vertex_count()
                    ),
                ));
            }
            let (data, accessor) = encode(&edit.data, &edit.name);
            while !bytes.len().is_multiple_of(4) {
                bytes.push(0);
            }
            let view = json!({ "buffer": 0, "byteOffset": bytes.len(), "byteLength": data.len(), "target": 34962 });
            bytes.extend_from_slice(&data);
            let view_index = push_array(&mut doc, "bufferViews", view);
            pending.push((view_index, accessor));
            let accessor_index = doc
                .get("accessors")
                .and_then(Value::as_array)
                .map_or(0, Vec::len)
                + pending.len()
                - 1;
            doc["meshes"][edit.mesh]["primitives"][edit.primitive]["attributes"][&edit.name] =
                json!(accessor_index);
        }
        for (view, mut accessor) in pending {
            accessor["bufferView"] = json!(view);
            push_array(&mut doc, "accessors", accessor);
        }
        let new_views = edits.len();
        let views_total = doc
            .get("bufferViews")
            .and_then(Value::as_array)
            .map_or(0, Vec::len);
        let first_new_view = views_total - new_views;
        // Pick the buffer index the new views use, creating the buffer if needed.
        let buffer_index = match main {
            Some(i) => Some(i),
            None if edits.is_empty() => None,
            None if binary_out => {
                shift_buffer_indices(&mut doc);
                let list = doc["buffers"].as_array_mut();
                match list {
                    Some(list) => list.insert(0, json!({ "byteLength": 0 })),
                    None => doc["buffers"] = json!([{ "byteLength": 0 }]),
                }
                Some(0)
            }
            None => Some(push_array(&mut doc, "buffers", json!({ "byteLength": 0 }))),
        };
        if let Some(b) = buffer_index {
            for v in first_new_view..views_total {
                doc["bufferViews"][v]["buffer"] = json!(b);
            }
            doc["buffers"][b]["byteLength"] = json!(bytes.len());
        }
        if binary_out {
            // An input BIN kept as the output BIN, or a new one.
            let bin = if buffer_index.is_some() {
                bytes
            } else {
                Vec::new()
            };
            return write_file_atomic(out, &glb_bytes(&doc, &bin));
        }
        if let Some(b) = buffer_index {
            let name = self.new_bin_name(out, &out_dir);
            doc["buffers"][b]["uri"] = json!(name);
            write_file_atomic(&out_dir.join(&name), &bytes)?;
        }
        let mut text = serde_json::to_string_pretty(&doc).expect("JSON values always serialise");
        text.push('\n');
        write_file_atomic(out, text.as_bytes())
    }
}
