//! Writing a fresh glTF asset from plain meshes: the sample generator, the
//! Motomura strip builder and tests that need a file use this. One buffer,
//! one buffer view per attribute, accessors with min/max where glTF needs
//! them; `.glb` gives one file, `.gltf` a JSON file plus `<stem>.bin`.

use std::path::Path;

use serde_json::{json, Map, Value};

use crate::{SavePlan, SceneError};

/// Vertex colours to write, in any format glTF allows (and the ones it does
/// not, so tests can build broken files).
#[derive(Debug, Clone, PartialEq)]
pub enum NewColor {
    /// FLOAT VEC4.
    F32(Vec<[f32; 4]>),
    /// FLOAT VEC3 (no alpha).
    F32Vec3(Vec<[f32; 3]>),
    /// UNSIGNED_BYTE VEC4 normalized.
    U8(Vec<[u8; 4]>),
    /// UNSIGNED_SHORT VEC4 normalized.
    U16(Vec<[u16; 4]>),
}

/// One mesh (one primitive, triangles) to write.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NewMesh {
    /// Mesh and node name.
    pub name: String,
    /// Index into [`NewAsset::materials`].
    pub material: Option<usize>,
    /// `POSITION`.
    pub positions: Vec<[f32; 3]>,
    /// `NORMAL`.
    pub normals: Option<Vec<[f32; 3]>>,
    /// `TEXCOORD_0`, `TEXCOORD_1`, … .
    pub texcoords: Vec<Vec<[f32; 2]>>,
    /// `COLOR_0`.
    pub color: Option<NewColor>,
    /// `_OUTLINE_NORMAL`.
    pub outline_normals: Option<Vec<[f32; 3]>>,
    /// Triangle indices (u16 when every index fits, else u32).
    pub indices: Vec<u32>,
}

/// A texture to reference from a material: an image file (relative URI) and its UV set.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NewTexture {
    /// Image URI, relative to the glTF file.
    pub uri: String,
    /// `TEXCOORD_n` set.
    pub texcoord: u32,
    /// Sample with nearest filtering instead of linear.
    pub nearest: bool,
}

/// A material to write.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NewMaterial {
    /// Name.
    pub name: String,
    /// Linear RGBA base colour factor.
    pub base_color_factor: [f32; 4],
    /// Base colour texture (sRGB).
    pub base_color: Option<NewTexture>,
    /// ilm texture, named in `extras.celkit.ilmTexture` (linear data).
    pub ilm: Option<NewTexture>,
    /// SSS texture, named in `extras.celkit.sssTexture` (sRGB).
    pub sss: Option<NewTexture>,
    /// Separate line texture, `extras.celkit.lineTexture`.
    pub lines: Option<NewTexture>,
    /// `extras.celkit.outlineColor`.
    pub outline_color: Option<[f32; 4]>,
    /// `doubleSided`.
    pub double_sided: bool,
}

/// A whole asset to write: one scene, one node per mesh.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NewAsset {
    /// `asset.generator`.
    pub generator: String,
    /// Meshes, each instanced by one root node.
    pub meshes: Vec<NewMesh>,
    /// Materials.
    pub materials: Vec<NewMaterial>,
}

struct BufferBuilder {
    bytes: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl BufferBuilder {
    fn push(&mut self, data: &[u8], target: Option<u32>, accessor: Value) -> usize {
        while !self.bytes.len().is_multiple_of(4) {
            self.bytes.push(0);
        }
        let mut view =
            json!({ "buffer": 0, "byteOffset": self.bytes.len(), "byteLength": data.len() });
        if let Some(target) = target {
            view["target"] = json!(target);
        }
        self.bytes.extend_from_slice(data);
        self.views.push(view);
        let mut accessor = accessor;
        accessor["bufferView"] = json!(self.views.len() - 1);
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    fn floats<const N: usize>(&mut self, values: &[[f32; N]], with_bounds: bool) -> usize {
        let (data, accessor) = float_accessor(values, with_bounds);
        self.push(&data, Some(34962), accessor)
    }
}

/// Little-endian FLOAT bytes of `values` and their accessor (no `bufferView`
/// yet), with `min`/`max` when `with_bounds` (glTF requires them on POSITION).
pub(crate) fn float_accessor<const N: usize>(
    values: &[[f32; N]],
    with_bounds: bool,
) -> (Vec<u8>, Value) {
    let data: Vec<u8> = values
        .iter()
        .flatten()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let kind = ["", "SCALAR", "VEC2", "VEC3", "VEC4"][N];
    let mut accessor = json!({ "componentType": 5126, "count": values.len(), "type": kind });
    if with_bounds && !values.is_empty() {
        let mut min = [f32::INFINITY; N];
        let mut max = [f32::NEG_INFINITY; N];
        for v in values {
            for k in 0..N {
                min[k] = min[k].min(v[k]);
                max[k] = max[k].max(v[k]);
            }
        }
        accessor["min"] = json!(min.to_vec());
        accessor["max"] = json!(max.to_vec());
    }
    (data, accessor)
}

fn texture_info(
    texture: &NewTexture,
    textures: &mut Vec<Value>,
    images: &mut Vec<Value>,
    samplers: &mut Vec<Value>,
) -> Value {
    let image = images
        .iter()
        .position(|i| i["uri"] == texture.uri)
        .unwrap_or_else(|| {
            images.push(json!({ "uri": texture.uri }));
            images.len() - 1
        });
    let filter = if texture.nearest { 9728 } else { 9729 };
    let sampler = samplers
        .iter()
        .position(|s| s["magFilter"] == filter)
        .unwrap_or_else(|| {
            samplers.push(
                json!({ "magFilter": filter, "minFilter": filter, "wrapS": 10497, "wrapT": 10497 }),
            );
            samplers.len() - 1
        });
    let index = textures
        .iter()
        .position(|t| t["source"] == image && t["sampler"] == sampler)
        .unwrap_or_else(|| {
            textures.push(json!({ "source": image, "sampler": sampler }));
            textures.len() - 1
        });
    let mut info = json!({ "index": index });
    if texture.texcoord != 0 {
        info["texCoord"] = json!(texture.texcoord);
    }
    info
}

/// Builds the JSON document and the binary buffer for `asset`. The buffer's
/// `uri` is left unset; [`write_new_asset`] sets it for `.gltf` output.
pub fn new_asset_document(asset: &NewAsset) -> (Value, Vec<u8>) {
    let mut buf = BufferBuilder {
        bytes: Vec::new(),
        views: Vec::new(),
        accessors: Vec::new(),
    };
    let mut meshes = Vec::new();
    for mesh in &asset.meshes {
        let mut attributes = Map::new();
        attributes.insert("POSITION".into(), json!(buf.floats(&mesh.positions, true)));
        if let Some(normals) = &mesh.normals {
            attributes.insert("NORMAL".into(), json!(buf.floats(normals, false)));
        }
        for (n, uv) in mesh.texcoords.iter().enumerate() {
            attributes.insert(format!("TEXCOORD_{n}"), json!(buf.floats(uv, false)));
        }
        if let Some(color) = &mesh.color {
            let index = match color {
                NewColor::F32(v) => buf.floats(v, false),
                NewColor::F32Vec3(v) => buf.floats(v, false),
                NewColor::U8(v) => {
                    let data: Vec<u8> = v.iter().flatten().copied().collect();
                    let acc = json!({ "componentType": 5121, "normalized": true, "count": v.len(), "type": "VEC4" });
                    buf.push(&data, Some(34962), acc)
                }
                NewColor::U16(v) => {
                    let data: Vec<u8> = v.iter().flatten().flat_map(|c| c.to_le_bytes()).collect();
                    let acc = json!({ "componentType": 5123, "normalized": true, "count": v.len(), "type": "VEC4" });
                    buf.push(&data, Some(34962), acc)
                }
            };
            attributes.insert("COLOR_0".into(), json!(index));
        }
        if let Some(outline) = &mesh.outline_normals {
            attributes.insert("_OUTLINE_NORMAL".into(), json!(buf.floats(outline, false)));
        }
        let wide = mesh.indices.iter().any(|&i| i > u16::MAX as u32);
        let (data, component): (Vec<u8>, u32) = if wide {
            (
                mesh.indices.iter().flat_map(|i| i.to_le_bytes()).collect(),
                5125,
            )
        } else {
            (
                mesh.indices
                    .iter()
                    .flat_map(|&i| (i as u16).to_le_bytes())
                    .collect(),
                5123,
            )
        };
        let indices = buf.push(
            &data,
            Some(34963),
            json!({ "componentType": component, "count": mesh.indices.len(), "type": "SCALAR" }),
        );
        let mut primitive = json!({ "attributes": attributes, "indices": indices, "mode": 4 });
        if let Some(material) = mesh.material {
            primitive["material"] = json!(material);
        }
        meshes.push(json!({ "name": mesh.name, "primitives": [primitive] }));
    }
    let (mut textures, mut images, mut samplers) = (Vec::new(), Vec::new(), Vec::new());
    let mut materials = Vec::new();
    for m in &asset.materials {
        let mut pbr = json!({ "baseColorFactor": m.base_color_factor, "metallicFactor": 0.0, "roughnessFactor": 1.0 });
        if let Some(t) = &m.base_color {
            pbr["baseColorTexture"] = texture_info(t, &mut textures, &mut images, &mut samplers);
        }
        let mut cel = Map::new();
        for (key, tex) in [
            ("ilmTexture", &m.ilm),
            ("sssTexture", &m.sss),
            ("lineTexture", &m.lines),
        ] {
            if let Some(t) = tex {
                cel.insert(
                    key.into(),
                    texture_info(t, &mut textures, &mut images, &mut samplers),
                );
            }
        }
        if let Some(c) = m.outline_color {
            cel.insert("outlineColor".into(), json!(c));
        }
        let mut material = json!({ "name": m.name, "pbrMetallicRoughness": pbr });
        if m.double_sided {
            material["doubleSided"] = json!(true);
        }
        if !cel.is_empty() {
            material["extras"] = json!({ "celkit": cel });
        }
        materials.push(material);
    }
    let nodes: Vec<Value> = asset
        .meshes
        .iter()
        .enumerate()
        .map(|(i, m)| json!({ "name": m.name, "mesh": i }))
        .collect();
    let mut doc = json!({
        "asset": { "version": "2.0", "generator": asset.generator },
        "scene": 0,
        "scenes": [{ "nodes": (0..nodes.len()).collect::<Vec<_>>() }],
        "nodes": nodes,
        "meshes": meshes,
        "accessors": buf.accessors,
        "bufferViews": buf.views,
        "buffers": [{ "byteLength": buf.bytes.len() }],
    });
    for (key, list) in [
        ("materials", materials),
        ("textures", textures),
        ("images", images),
        ("samplers", samplers),
    ] {
        if !list.is_empty() {
            doc[key] = Value::Array(list);
        }
    }
    (doc, buf.bytes)
}

/// Packs a document and its binary chunk into GLB bytes.
pub fn glb_bytes(document: &Value, bin: &[u8]) -> Vec<u8> {
    let mut json_bytes = serde_json::to_vec(document).expect("JSON values always serialise");
    while !json_bytes.len().is_multiple_of(4) {
        json_bytes.push(b' ');
    }
    let mut bin = bin.to_vec();
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + json_bytes.len() + if bin.is_empty() { 0 } else { 8 + bin.len() };
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json_bytes);
    if !bin.is_empty() {
        out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(&bin);
    }
    out
}

/// Writes `asset` to `path`: `.glb` as one file, anything else as glTF JSON
/// with the buffer in `<stem>.bin` beside it, written first. Same input,
/// same bytes.
pub fn write_new_asset(asset: &NewAsset, path: &Path) -> Result<(), SceneError> {
    new_asset_plan(asset, path).write()
}

/// What [`write_new_asset`] would write, without writing it, so a caller
/// can check every path first.
pub fn new_asset_plan(asset: &NewAsset, path: &Path) -> SavePlan {
    let (mut doc, bin) = new_asset_document(asset);
    let is_glb = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("glb"));
    if is_glb {
        return SavePlan::new(vec![(path.to_path_buf(), glb_bytes(&doc, &bin))]);
    }
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("asset");
    let bin_name = format!("{stem}.bin");
    doc["buffers"][0]["uri"] = json!(bin_name);
    let mut text = serde_json::to_string_pretty(&doc).expect("JSON values always serialise");
    text.push('\n');
    SavePlan::new(vec![
        (path.with_file_name(&bin_name), bin),
        (path.to_path_buf(), text.into_bytes()),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle() -> NewAsset {
        NewAsset {
            generator: "test".into(),
            meshes: vec![NewMesh {
                name: "tri".into(),
                positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
                color: Some(NewColor::U8(vec![[255, 128, 0, 128]; 3])),
                indices: vec![0, 1, 2],
                material: Some(0),
                ..Default::default()
            }],
            materials: vec![NewMaterial {
                name: "m".into(),
                base_color_factor: [1.0; 4],
                ilm: Some(NewTexture {
                    uri: "ilm.png".into(),
                    texcoord: 0,
                    nearest: false,
                }),
                ..Default::default()
            }],
        }
    }

    #[test]
    fn document_has_bounds_formats_and_extras() {
        let (doc, bin) = new_asset_document(&triangle());
        assert_eq!(doc["accessors"][0]["max"], json!([1.0, 1.0, 0.0]));
        assert_eq!(doc["accessors"][1]["componentType"], 5121);
        assert_eq!(doc["accessors"][1]["normalized"], true);
        assert_eq!(
            doc["materials"][0]["extras"]["celkit"]["ilmTexture"]["index"],
            0
        );
        assert_eq!(doc["buffers"][0]["byteLength"], bin.len());
        assert_eq!(bin.len() % 4, 2); // 36 + 12 + 6 bytes, views 4-aligned
    }

    #[test]
    fn glb_is_four_byte_aligned_and_self_consistent() {
        let (doc, bin) = new_asset_document(&triangle());
        let glb = glb_bytes(&doc, &bin);
        assert_eq!(&glb[0..4], b"glTF");
        assert_eq!(
            u32::from_le_bytes(glb[8..12].try_into().unwrap()) as usize,
            glb.len()
        );
        assert_eq!(glb.len() % 4, 0);
    }
}
