//! Reading `.gltf` / `.glb` into a [`Scene`]: the container, the JSON
//! document (kept whole), the required-extension check, then buffers,
//! meshes, materials, nodes and the stored light, each in its own module.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use cel_limits::{MemoryBudget, Meter};
use serde_json::Value;

use crate::asset_root::{open_regular, real_path};
use crate::buffers::{read_buffers, read_views, Bin};
use crate::json::Fields;
use crate::light::read_light;
use crate::materials::{read_images, read_materials, read_textures};
use crate::meshes::read_meshes;
use crate::nodes::read_nodes;
use crate::skins::read_skins;
use crate::uri::{is_data, resolve, Resolved};
use crate::{glb, AssetRoot, CelTexture, EncodedImage, ImageSource, Material, Scene, SceneError};

/// Required extensions the loader reads.
pub const SUPPORTED_EXTENSIONS: &[&str] = &[
    "KHR_mesh_quantization",
    "EXT_meshopt_compression",
    "EXT_texture_webp",
    "KHR_materials_unlit",
    "KHR_texture_transform",
];

fn parse_json(path: &Path, bytes: &[u8]) -> Result<Value, SceneError> {
    if bytes.starts_with(&[0xEF, 0xBB, 0xBF]) {
        return Err(SceneError::Json {
            path: path.to_path_buf(),
            line: 1,
            column: 1,
            reason: "the JSON starts with a byte-order mark, which glTF forbids".into(),
        });
    }
    let doc: Value = serde_json::from_slice(bytes).map_err(|e| SceneError::Json {
        path: path.to_path_buf(),
        line: e.line(),
        column: e.column(),
        reason: e.to_string(),
    })?;
    if !doc.is_object() {
        return Err(SceneError::Json {
            path: path.to_path_buf(),
            line: 1,
            column: 1,
            reason: "the glTF JSON must be an object".into(),
        });
    }
    Ok(doc)
}

fn names(f: Fields<'_>, doc: &Value, key: &str) -> Result<Vec<String>, SceneError> {
    f.list(doc, key, "")?
        .iter()
        .enumerate()
        .map(|(i, v)| {
            v.as_str()
                .map(str::to_string)
                .ok_or_else(|| f.invalid(format!("/{key}/{i}"), "must be a string"))
        })
        .collect()
}

/// The image files and sidecar textures of `images` and `materials`.
fn image_files<'a>(
    images: &'a [EncodedImage],
    materials: &'a [Material],
) -> impl Iterator<Item = PathBuf> + 'a {
    let images = images.iter().filter_map(|i| match &i.source {
        ImageSource::File(path) => Some(path.clone()),
        _ => None,
    });
    let sidecars = materials
        .iter()
        .flat_map(|m| [&m.ilm_texture, &m.sss_texture, &m.line_texture])
        .filter_map(|t| match t {
            Some(CelTexture::Sidecar(path)) => Some(path.clone()),
            _ => None,
        });
    images.chain(sidecars)
}

/// How [`Scene::load_with`] reads an asset.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// The folder every file the document refers to must resolve inside;
    /// `None`: [`AssetRoot::for_input`] of the input, without a walked folder.
    pub root: Option<AssetRoot>,
    /// The memory budget of the load: every allocation whose size comes
    /// from the file (decoded accessors, zero-filled and sparse ones
    /// included, meshopt output, buffers held in memory, and the images
    /// decoded later through the scene) is charged to it first.
    pub memory: MemoryBudget,
}

impl LoadOptions {
    fn root_for(&self, path: &Path) -> AssetRoot {
        self.root
            .clone()
            .unwrap_or_else(|| AssetRoot::for_input(path, None))
    }
}

/// The error of an empty file.
fn empty_file(path: &Path) -> SceneError {
    SceneError::Json {
        path: path.to_path_buf(),
        line: 1,
        column: 1,
        reason: "the file is empty".into(),
    }
}

/// True when the file `path` starting with `head` is a GLB: its header, or
/// its extension.
fn is_binary(path: &Path, head: &[u8]) -> bool {
    glb::is_glb(head)
        || path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("glb"))
}

/// Charges the JSON text of `path` and its parsed tree (a few times the
/// text: every number and string becomes a node).
fn charge_document(path: &Path, meter: &Meter, text: u64) -> Result<(), SceneError> {
    const TREE_PER_TEXT_BYTE: u64 = 4;
    meter
        .charge_items(text, 1 + TREE_PER_TEXT_BYTE, || "the JSON document".into())
        .map_err(|source| SceneError::OverBudget {
            path: path.to_path_buf(),
            pointer: String::new(),
            source,
        })
}

/// The container of `path` split: the JSON document, where the GLB BIN
/// chunk is, and whether it is a GLB; the document charged to `meter`.
fn read_container(path: &Path, meter: &Meter) -> Result<(Value, Bin, bool), SceneError> {
    let io = |source| SceneError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut file = open_regular(path).map_err(io)?;
    let total = file.metadata().map_err(io)?.len();
    let mut magic = [0u8; 4];
    let sniffed = std::io::Read::read(&mut file, &mut magic).map_err(io)?;
    let binary = is_binary(path, &magic[..sniffed]);
    if binary {
        let split = glb::split(path, glb::FileSource(&file, total))?;
        charge_document(path, meter, split.json.len() as u64)?;
        let bin = match split.bin {
            Some((offset, length)) => Bin::File(file, offset, length),
            None => Bin::None,
        };
        return Ok((parse_json(path, &split.json)?, bin, true));
    }
    let mut bytes = magic[..sniffed].to_vec();
    charge_document(path, meter, total)?;
    std::io::Read::read_to_end(&mut file, &mut bytes).map_err(io)?;
    if bytes.is_empty() {
        return Err(empty_file(path));
    }
    Ok((parse_json(path, &bytes)?, Bin::None, false))
}

impl Scene {
    /// Reads a `.gltf` (external or `data:` buffers) or `.glb` file, with
    /// the default asset root (see [`LoadOptions`]).
    ///
    /// ```
    /// # let dir = tempfile::tempdir().unwrap();
    /// # let path = dir.path().join("tri.glb");
    /// use cel_scene::{write_new_asset, NewAsset, NewMesh, Scene};
    /// let mesh = NewMesh {
    ///     positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    ///     indices: vec![0, 1, 2],
    ///     ..Default::default()
    /// };
    /// write_new_asset(&NewAsset { meshes: vec![mesh], ..Default::default() }, &path).unwrap();
    /// let scene = Scene::load(&path).unwrap();
    /// assert_eq!(scene.triangle_count(), 1);
    /// ```
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        Scene::load_with(path, &LoadOptions::default())
    }

    /// Reads a `.gltf` or `.glb` file; every buffer, image and sidecar
    /// texture it refers to must resolve inside the asset root of `options`.
    ///
    /// ```
    /// # let dir = tempfile::tempdir().unwrap();
    /// use cel_scene::{write_new_asset, AssetRoot, LoadOptions, NewAsset, NewMesh, Scene, SceneError};
    /// let mesh = NewMesh {
    ///     positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    ///     indices: vec![0, 1, 2],
    ///     ..Default::default()
    /// };
    /// let path = dir.path().join("models/tri.gltf");
    /// std::fs::create_dir(dir.path().join("models")).unwrap();
    /// write_new_asset(&NewAsset { meshes: vec![mesh], ..Default::default() }, &path).unwrap();
    /// // Its tri.bin is inside models/, but not inside an unrelated root.
    /// std::fs::create_dir(dir.path().join("other")).unwrap();
    /// let other = LoadOptions { root: Some(AssetRoot::new(&dir.path().join("other")).unwrap()), ..Default::default() };
    /// let e = Scene::load_with(&path, &other).unwrap_err();
    /// assert!(matches!(e, SceneError::OutsideRoot { .. }), "{e}");
    /// let models = LoadOptions { root: Some(AssetRoot::new(&dir.path().join("models")).unwrap()), ..Default::default() };
    /// assert_eq!(Scene::load_with(&path, &models).unwrap().triangle_count(), 1);
    /// ```
    pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Scene, SceneError> {
        let meter = options.memory.meter();
        let (doc, bin, binary) = read_container(path, &meter)?;
        Scene::from_parts(path, binary, doc, bin, &options.root_for(path), meter)
    }

    /// Reads a `.gltf` or `.glb` held in memory under `options`: `path`
    /// names it in errors (and its extension picks GLB when the bytes have
    /// no GLB header), external URIs resolve against its folder.
    ///
    /// ```
    /// use std::path::Path;
    /// use cel_scene::{LoadOptions, Scene};
    /// let text = br#"{"asset": {"version": "2.0"}, "meshes": []}"#;
    /// let scene = Scene::from_bytes(Path::new("m.gltf"), text, &LoadOptions::default()).unwrap();
    /// assert_eq!(scene.meshes.len(), 0);
    /// assert!(Scene::from_bytes(Path::new("m.glb"), text, &LoadOptions::default()).is_err());
    /// ```
    pub fn from_bytes(
        path: &Path,
        bytes: &[u8],
        options: &LoadOptions,
    ) -> Result<Scene, SceneError> {
        let meter = options.memory.meter();
        let binary = is_binary(path, bytes);
        let (doc, bin) = if binary {
            let split = glb::split(path, bytes)?;
            charge_document(path, &meter, split.json.len() as u64)?;
            let bin = match split.bin {
                Some((offset, length)) => {
                    Bin::Memory(bytes[offset as usize..(offset + length) as usize].to_vec())
                }
                None => Bin::None,
            };
            (parse_json(path, &split.json)?, bin)
        } else {
            if bytes.is_empty() {
                return Err(empty_file(path));
            }
            charge_document(path, &meter, bytes.len() as u64)?;
            (parse_json(path, bytes)?, Bin::None)
        };
        Scene::from_parts(path, binary, doc, bin, &options.root_for(path), meter)
    }

    /// The files a load of `path` reads, by their real paths: the file
    /// itself, external buffers, image files, sidecar textures — found
    /// the way [`Scene::load_with`] finds them, under the same root checks,
    /// without reading a buffer or decoding a mesh. Equal to
    /// [`Scene::files`] of the loaded scene.
    pub fn referenced_files(
        path: &Path,
        options: &LoadOptions,
    ) -> Result<Vec<PathBuf>, SceneError> {
        let meter = options.memory.meter();
        let (doc, _, _) = read_container(path, &meter)?;
        let root = options.root_for(path);
        let f = Fields {
            path,
            meter: &meter,
        };
        let mut files = vec![real_path(path)];
        for (i, buffer) in f.list(&doc, "buffers", "")?.iter().enumerate() {
            let at = format!("/buffers/{i}");
            match f.opt_str(buffer, "uri", &at)? {
                Some(uri) if !is_data(uri) => {
                    if let Resolved::File(file) = resolve(f, &format!("{at}/uri"), uri, &root)? {
                        files.push(file);
                    }
                }
                _ => {}
            }
        }
        let textures = read_textures(f, &doc)?;
        let images = read_images(f, &doc, &root)?;
        let materials = read_materials(f, &doc, &textures, &images, &root, &mut Vec::new())?;
        files.extend(image_files(&images, &materials));
        Ok(files)
    }

    /// Every file this scene was read from, by their real paths: the file
    /// itself, external buffers, image files and sidecar textures.
    pub fn files(&self) -> Vec<PathBuf> {
        let input = real_path(&self.path);
        let buffers = self.buffer_sources.iter().flatten();
        let external: Vec<PathBuf> = buffers
            .map(|s| real_path(&s.path))
            .filter(|p| *p != input)
            .collect();
        let mut files = vec![input];
        files.extend(external);
        files.extend(image_files(&self.images, &self.materials));
        files
    }

    /// Builds a scene from a parsed document and the GLB BIN chunk (if any);
    /// external buffers and images resolve against `path`'s folder, inside
    /// the default asset root of `path`.
    pub fn from_document(
        path: &Path,
        binary: bool,
        document: Value,
        bin: Option<Vec<u8>>,
    ) -> Result<Scene, SceneError> {
        let bin = bin.map_or(Bin::None, Bin::Memory);
        let options = LoadOptions::default();
        let root = options.root_for(path);
        Scene::from_parts(path, binary, document, bin, &root, options.memory.meter())
    }

    fn from_parts(
        path: &Path,
        binary: bool,
        document: Value,
        bin: Bin,
        root: &AssetRoot,
        meter: Arc<Meter>,
    ) -> Result<Scene, SceneError> {
        let f = Fields {
            path,
            meter: &meter,
        };
        let doc = &document;
        let extensions_used = names(f, doc, "extensionsUsed")?;
        let extensions_required = names(f, doc, "extensionsRequired")?;
        if let Some(ext) = extensions_required
            .iter()
            .find(|e| !SUPPORTED_EXTENSIONS.contains(&e.as_str()))
        {
            return Err(SceneError::UnsupportedExtension {
                path: path.to_path_buf(),
                extension: ext.clone(),
            });
        }
        let mut notes = Vec::new();
        let data = read_buffers(f, doc, bin, root)?;
        let bufs = read_views(f, doc, data)?;
        let meshes = read_meshes(f, doc, &bufs, &mut notes)?;
        let textures = read_textures(f, doc)?;
        let images = read_images(f, doc, root)?;
        let materials = read_materials(f, doc, &textures, &images, root, &mut notes)?;
        let nodes = read_nodes(f, doc)?;
        let skins = read_skins(f, doc, &bufs, nodes.len())?;
        let animations = f.list(doc, "animations", "")?.len();
        let light = read_light(f, doc, &mut notes)?;
        // Buffers read from a file are not kept: their sources say where
        // they are (a compressed one read whole for decoding is dropped too).
        let buffer_sources: Vec<_> = bufs
            .files
            .into_iter()
            .map(|b| b.map(|b| b.source))
            .collect();
        let mut buffers = bufs.data;
        for (data, source) in buffers.iter_mut().zip(&buffer_sources) {
            if source.is_some() {
                *data = Vec::new();
            }
        }
        Ok(Scene {
            path: path.to_path_buf(),
            binary,
            buffers,
            buffer_sources,
            meshes,
            nodes,
            materials,
            textures,
            images,
            skins,
            animations,
            light,
            extensions_used,
            extensions_required,
            notes,
            document,
            memory: meter,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    #[cfg(unix)]
    fn directories_and_devices_are_not_read() {
        let e = Scene::load(Path::new("/dev/zero")).unwrap_err().to_string();
        assert!(e.contains("/dev/zero: not a regular file"), "{e}");
        let dir = tempfile::tempdir().unwrap();
        assert!(Scene::load(dir.path()).is_err());
    }

    #[test]
    fn file_backed_buffers_decode_to_what_was_written() {
        // GLB BIN chunk and external .bin: packed floats and u32 indices are
        // read straight from the file, u8 colours through the scratch view;
        // the larger grid's views are read in several pieces side by side.
        for vertices in [100, 600_000] {
            file_backed_grid_round_trips(vertices);
        }
    }

    fn file_backed_grid_round_trips(vertices: usize) {
        let asset = crate::synthetic_grid(vertices);
        let mesh = &asset.meshes[0];
        let dir = tempfile::tempdir().unwrap();
        for name in ["g.glb", "g.gltf"] {
            let path = dir.path().join(name);
            crate::write_new_asset(&asset, &path).unwrap();
            let scene = Scene::load(&path).unwrap();
            assert!(scene.buffers[0].is_empty(), "{name}");
            assert!(scene.buffer_len(0) > 0, "{name}");
            let p = &scene.meshes[0].primitives[0];
            assert_eq!(p.positions, mesh.positions, "{name}");
            assert_eq!(p.normals, mesh.normals, "{name}");
            assert_eq!(p.texcoord(1).unwrap(), &mesh.texcoords[1][..], "{name}");
            assert_eq!(p.indices.as_deref(), Some(&mesh.indices[..]), "{name}");
            let Some(crate::NewColor::U8(c)) = &mesh.color else {
                panic!("the grid has u8 colours")
            };
            let got = p.color0().unwrap().values[57];
            assert_eq!(got, c[57].map(|v| f32::from(v) / 255.0), "{name}");
        }
    }

    #[test]
    fn an_unsupported_required_extension_is_named() {
        let doc = json!({"asset": {"version": "2.0"}, "extensionsRequired": ["KHR_draco_mesh_compression"]});
        let e = Scene::from_document(Path::new("d.gltf"), false, doc, None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("d.gltf: /extensionsRequired: extension `KHR_draco_mesh_compression`"),
            "{e}"
        );
    }

    #[test]
    fn texture_transform_is_read_with_its_texcoord_override_and_checked() {
        let doc = |transform: Value| {
            json!({
                "asset": {"version": "2.0"},
                "extensionsUsed": ["KHR_texture_transform"],
                "extensionsRequired": ["KHR_texture_transform"],
                "textures": [{}],
                "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {
                    "index": 0, "texCoord": 0,
                    "extensions": {"KHR_texture_transform": transform}}}}]
            })
        };
        let scene = Scene::from_document(
            Path::new("t.gltf"),
            false,
            doc(json!({"offset": [0.5, 0.25], "rotation": 1.5707964, "scale": [2.0, 3.0], "texCoord": 1})),
            None,
        )
        .unwrap();
        let r = scene.materials[0].base_color_texture.as_ref().unwrap();
        assert_eq!(r.texcoord, 1);
        let t = r.transform.unwrap();
        // The extension's own example order: scale, then rotate, then offset.
        let [u, v] = t.apply([1.0, 0.0]);
        assert!(
            (u - 0.5).abs() < 1e-6 && (v - (0.25 - 2.0)).abs() < 1e-6,
            "{u} {v}"
        );
        let e = Scene::from_document(
            Path::new("t.gltf"),
            false,
            doc(json!({"rotation": "a quarter turn"})),
            None,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("/materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform/rotation"),
            "{e}"
        );
    }

    #[test]
    fn mipmaps_follow_the_samplers_min_filter() {
        let doc = json!({
            "asset": {"version": "2.0"},
            "samplers": [{"minFilter": 9729}, {"minFilter": 9987}, {}],
            "textures": [{"sampler": 0}, {"sampler": 1}, {"sampler": 2}, {}]
        });
        let scene = Scene::from_document(Path::new("m.gltf"), false, doc, None).unwrap();
        let mipmaps: Vec<bool> = scene.textures.iter().map(|t| t.mipmaps).collect();
        assert_eq!(mipmaps, vec![false, true, true, true]);
    }

    #[test]
    fn zero_filled_sparse_positions_load_with_a_note() {
        let mut bin = 1u32.to_le_bytes().to_vec();
        for v in [1.0f32, 2.0, 3.0] {
            bin.extend_from_slice(&v.to_le_bytes());
        }
        let doc = json!({
            "asset": {"version": "2.0"},
            "buffers": [{"byteLength": 16}],
            "bufferViews": [{"buffer": 0, "byteLength": 4}, {"buffer": 0, "byteOffset": 4, "byteLength": 12}],
            "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3",
                "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5125}, "values": {"bufferView": 1}}}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]
        });
        let scene = Scene::from_document(Path::new("z.glb"), true, doc, Some(bin)).unwrap();
        assert_eq!(
            scene.meshes[0].primitives[0].positions,
            vec![[0.0; 3], [1.0, 2.0, 3.0], [0.0; 3]]
        );
        assert!(
            scene.notes[0].contains("no buffer view; read as zeros with its sparse values"),
            "{:?}",
            scene.notes
        );
        assert_eq!(scene.triangle_count(), 1);
    }

    #[test]
    fn skins_give_joint_world_times_inverse_bind_and_bad_joints_are_named() {
        // One inverse bind matrix: a translation by (0, -1, 0), column-major.
        let mut ibm = glam::Mat4::from_translation(glam::Vec3::new(0.0, -1.0, 0.0)).to_cols_array();
        let bin: Vec<u8> = ibm.iter_mut().flat_map(|v| v.to_le_bytes()).collect();
        let doc = |joint: u64| {
            json!({
                "asset": {"version": "2.0"},
                "buffers": [{"byteLength": 64}],
                "bufferViews": [{"buffer": 0, "byteLength": 64}],
                "accessors": [{"bufferView": 0, "componentType": 5126, "count": 1, "type": "MAT4"}],
                "nodes": [{"translation": [0.0, 2.0, 0.0]}, {"skin": 0, "scale": [100.0, 100.0, 100.0]}],
                "skins": [{"joints": [joint], "inverseBindMatrices": 0}]
            })
        };
        let scene =
            Scene::from_document(Path::new("s.glb"), true, doc(0), Some(bin.clone())).unwrap();
        assert_eq!(scene.skins.len(), 1);
        let m = scene.skins[0].joint_matrices(&scene.nodes);
        let p = m[0].transform_point3(glam::Vec3::ZERO);
        assert!((p - glam::Vec3::new(0.0, 1.0, 0.0)).length() < 1e-6, "{p}");
        let e = Scene::from_document(Path::new("s.glb"), true, doc(7), Some(bin))
            .unwrap_err()
            .to_string();
        assert!(e.contains("/skins/0/joints/0"), "{e}");
    }

    #[test]
    fn regression_float_fields_round_trip_exactly() {
        // serde_json without `float_roundtrip` re-read 0.009999999091912123 as …124,
        // so a saved document differed from its input in node scales.
        let text = r#"{"asset":{"version":"2.0"},"nodes":[{"scale":[0.009999999091912123,1,1]}]}"#;
        let doc = parse_json(Path::new("f.gltf"), text.as_bytes()).unwrap();
        let again = parse_json(
            Path::new("f.gltf"),
            serde_json::to_string(&doc).unwrap().as_bytes(),
        )
        .unwrap();
        assert_eq!(doc, again);
    }
}
