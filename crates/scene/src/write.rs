//! Writing a loaded [`Scene`] back with some attributes replaced or added.
//! The JSON document is kept as it was, except: each edit appends one
//! accessor and one buffer view and points the primitive's attribute at it;
//! the new bytes are appended to the GLB BIN chunk (`.glb` out) or written
//! to a new `.bin` beside the output (`.gltf` out); relative URIs are
//! rewritten from the real paths of the files when the output is in
//! another folder. Same scene and edits, same bytes.
//!
//! A `.gltf` and its new `.bin` are one output. The `.bin` is named by a
//! hash of its bytes (`<stem>.<16 hex digits>.bin`), so it never replaces
//! a file the document or an earlier output uses, and it is written (and
//! synced) before the `.gltf` is renamed into place: after a crash at any
//! moment, or two saves racing to one path, the old pair or a new pair is
//! on disk, never an old `.gltf` with a new `.bin` (the scheme of git's
//! content-addressed objects and cargo's lock-then-rename writers).

use std::path::{Path, PathBuf};

use serde_json::{json, Value};
use sha2::{Digest, Sha256};

use crate::asset_root::{parent_or_dot, real_path};
use crate::atomic_file::write_atomic;
use crate::new_asset::float_accessor;
use crate::relative_uri::{path_to_uri, relative_path};
use crate::{
    glb_bytes, write_file_atomic, AttributeData, AttributeEdit, ImageSource, Scene, SceneError,
};

/// The files one save writes, in the order it writes them: a `.gltf`
/// output's new `.bin` first, the document last.
#[derive(Debug, Clone)]
pub struct SavePlan {
    files: Vec<(PathBuf, Vec<u8>)>,
}

impl SavePlan {
    /// A plan writing `files` in this order (the document last).
    pub(crate) fn new(files: Vec<(PathBuf, Vec<u8>)>) -> SavePlan {
        SavePlan { files }
    }

    /// Where the files go, in the order they are written (the document last).
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.iter().map(|(p, _)| p.as_path())
    }

    /// Writes every file through a temporary file and a rename, each
    /// `.bin` synced to disk before the document is renamed into place. If
    /// the document cannot be written, the `.bin` files this call created
    /// are removed again.
    pub fn write(&self) -> Result<(), SceneError> {
        let Some(((document, text), bins)) = self.files.split_last() else {
            return Ok(());
        };
        let mut created = Vec::new();
        for (path, bytes) in bins {
            let existed = std::fs::symlink_metadata(path).is_ok();
            write_atomic(path, bytes, true)?;
            if !existed {
                created.push(path);
            }
        }
        write_file_atomic(document, text).inspect_err(|_| {
            for path in created {
                std::fs::remove_file(path).ok();
            }
        })
    }
}

/// `<stem>.<the first 16 hex digits of the SHA-256 of bytes>.bin`.
fn content_name(stem: &str, bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    let hex: String = digest[..8].iter().map(|b| format!("{b:02x}")).collect();
    format!("{stem}.{hex}.bin")
}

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

    /// The document with every file URI re-expressed relative to
    /// `out_dir` (a real path), from the real paths the loader resolved.
    fn rebase_uris(&self, doc: &mut Value, out_dir: &Path) {
        if real_path(parent_or_dot(&self.path)) == out_dir {
            return;
        }
        let targets = [
            (
                "buffers",
                self.buffer_sources
                    .iter()
                    .map(|s| s.as_ref().map(|s| s.path.clone()))
                    .collect::<Vec<_>>(),
            ),
            (
                "images",
                self.images
                    .iter()
                    .map(|i| match &i.source {
                        ImageSource::File(path) => Some(path.clone()),
                        _ => None,
                    })
                    .collect(),
            ),
        ];
        for (key, paths) in targets {
            let Some(list) = doc.get_mut(key).and_then(Value::as_array_mut) else {
                continue;
            };
            for (item, target) in list.iter_mut().zip(paths) {
                let has_file_uri = item
                    .get("uri")
                    .and_then(Value::as_str)
                    .is_some_and(|u| !u.starts_with("data:"));
                if let (true, Some(target)) = (has_file_uri, target) {
                    item["uri"] = json!(path_to_uri(&relative_path(&target, out_dir)));
                }
            }
        }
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
        self.save_plan(edits, out)?.write()
    }

    /// What [`Scene::save`] would write, without writing it: the output and
    /// (for a `.gltf` with new bytes) its content-named `.bin` beside it,
    /// so a caller can check every path before [`SavePlan::write`].
    pub fn save_plan(&self, edits: &[AttributeEdit], out: &Path) -> Result<SavePlan, SceneError> {
        let mut doc = self.document.clone();
        let out_dir = real_path(parent_or_dot(out));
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
            return Ok(SavePlan {
                files: vec![(out.to_path_buf(), glb_bytes(&doc, &bin))],
            });
        }
        let mut files = Vec::new();
        if let Some(b) = buffer_index {
            let stem = out.file_stem().and_then(|s| s.to_str()).unwrap_or("asset");
            let name = content_name(stem, &bytes);
            doc["buffers"][b]["uri"] = json!(path_to_uri(Path::new(&name)));
            files.push((parent_or_dot(out).join(&name), bytes));
        }
        let mut text = serde_json::to_string_pretty(&doc).expect("JSON values always serialise");
        text.push('\n');
        files.push((out.to_path_buf(), text.into_bytes()));
        Ok(SavePlan { files })
    }
}
