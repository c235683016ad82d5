//! The whole asset: every object read, the JSON document and buffers the
//! writer needs, and what the loader tolerated.

use std::path::PathBuf;

use crate::{EncodedImage, Material, Mesh, Node, Primitive, Skin, StoredLight, TextureSource};

/// A whole glTF asset.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The file it was read from.
    pub path: PathBuf,
    /// True for `.glb`.
    pub binary: bool,
    /// The JSON document as parsed, kept whole so the writer can leave every
    /// part it does not change as it was.
    pub document: serde_json::Value,
    /// Every buffer's bytes held in memory (after meshopt decompression, if
    /// any, the original bytes are what is kept here; see the writer).
    /// Buffers read from a file (a GLB's BIN chunk, an external `.bin`) are
    /// empty here and described by [`Scene::buffer_sources`]; read them
    /// with [`Scene::buffer`].
    pub buffers: Vec<Vec<u8>>,
    /// For each buffer, the file range it was read from, or `None` when its
    /// bytes are in [`Scene::buffers`] (`data:` URIs, a BIN chunk given in
    /// memory) or it has none.
    pub buffer_sources: Vec<Option<crate::BufferSource>>,
    /// Meshes.
    pub meshes: Vec<Mesh>,
    /// Nodes with world transforms.
    pub nodes: Vec<Node>,
    /// Materials.
    pub materials: Vec<Material>,
    /// Textures.
    pub textures: Vec<TextureSource>,
    /// Images.
    pub images: Vec<EncodedImage>,
    /// Skins: joints and inverse bind matrices.
    pub skins: Vec<Skin>,
    /// Number of animations.
    pub animations: usize,
    /// The light the model stores for itself (`extras.celkit.light` on the
    /// default scene or a root node), if any.
    pub light: Option<StoredLight>,
    /// `extensionsUsed`.
    pub extensions_used: Vec<String>,
    /// `extensionsRequired`.
    pub extensions_required: Vec<String>,
    /// Things the loader tolerated (unknown attribute formats, sidecar
    /// textures found, zero-filled accessors), for `info` and the lint.
    pub notes: Vec<String>,
    /// The memory tally of this asset ([`crate::LoadOptions::memory`]):
    /// what the load decoded is charged to it, and so is every image
    /// decoded through the scene later and what callers derive from the
    /// scene per vertex or per texel.
    pub memory: std::sync::Arc<cel_limits::Meter>,
}

impl Scene {
    /// Every primitive of every mesh, in mesh then primitive order.
    pub fn primitives(&self) -> impl Iterator<Item = &Primitive> {
        self.meshes.iter().flat_map(|m| m.primitives.iter())
    }

    /// Triangle count over all triangle primitives (each mesh counted once, not per instance).
    pub fn triangle_count(&self) -> usize {
        self.primitives().map(Primitive::triangle_count).sum()
    }

    /// What the named objects are called, by JSON pointer: meshes,
    /// materials, nodes and images by their `name`, textures by their
    /// image's name or file name (`/textures/1` → `ilm.png`). Unnamed
    /// objects are left out.
    pub fn object_names(&self) -> std::collections::BTreeMap<String, String> {
        let mut names = std::collections::BTreeMap::new();
        let mut add = |pointer: String, name: &Option<String>| {
            if let Some(name) = name.as_ref().filter(|n| !n.is_empty()) {
                names.insert(pointer, name.clone());
            }
        };
        for m in &self.meshes {
            add(m.pointer.clone(), &m.name);
        }
        for m in &self.materials {
            add(m.pointer.clone(), &m.name);
        }
        for n in &self.nodes {
            add(format!("/nodes/{}", n.index), &n.name);
        }
        for i in &self.images {
            add(format!("/images/{}", i.index), &self.image_label(i.index));
        }
        for (t, texture) in self.textures.iter().enumerate() {
            let label = texture.source.and_then(|i| self.image_label(i));
            add(format!("/textures/{t}"), &label);
        }
        names
    }

    /// An image's name, else its file name.
    fn image_label(&self, index: usize) -> Option<String> {
        let image = self.images.get(index)?;
        image
            .name
            .clone()
            .filter(|n| !n.is_empty())
            .or_else(|| match &image.source {
                crate::ImageSource::File(path) => {
                    path.file_name().map(|n| n.to_string_lossy().into_owned())
                }
                _ => None,
            })
    }

    /// The nodes that instance `mesh`.
    pub fn instances_of(&self, mesh: usize) -> impl Iterator<Item = &Node> {
        self.nodes.iter().filter(move |n| n.mesh == Some(mesh))
    }

    /// Length in bytes of buffer `index` (in memory or in its file); 0 for
    /// a buffer without data or an index out of range.
    pub fn buffer_len(&self, index: usize) -> u64 {
        match self.buffer_sources.get(index) {
            Some(Some(source)) => source.length,
            _ => self.buffers.get(index).map_or(0, |b| b.len() as u64),
        }
    }

    /// The bytes of buffer `index`: borrowed when held in memory, read again
    /// from its file otherwise (an error if that file changed since the
    /// load). Empty for a buffer without data or an index out of range.
    pub fn buffer(&self, index: usize) -> Result<std::borrow::Cow<'_, [u8]>, crate::SceneError> {
        match self.buffer_sources.get(index) {
            Some(Some(source)) => Ok(std::borrow::Cow::Owned(source.read()?)),
            _ => Ok(std::borrow::Cow::Borrowed(
                self.buffers.get(index).map_or(&[][..], Vec::as_slice),
            )),
        }
    }
}
