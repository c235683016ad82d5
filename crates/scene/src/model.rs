//! The plain owned scene: what the loader fills and every tool reads.

use std::path::PathBuf;

/// glTF accessor component types, with `normalized` kept beside them in [`AccessorFormat`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub enum ComponentType {
    /// 5120
    I8,
    /// 5121
    U8,
    /// 5122
    I16,
    /// 5123
    U16,
    /// 5125
    U32,
    /// 5126
    F32,
}

impl ComponentType {
    /// From the glTF `componentType` code.
    pub fn from_code(code: u64) -> Option<Self> {
        Some(match code {
            5120 => ComponentType::I8,
            5121 => ComponentType::U8,
            5122 => ComponentType::I16,
            5123 => ComponentType::U16,
            5125 => ComponentType::U32,
            5126 => ComponentType::F32,
            _ => return None,
        })
    }

    /// The glTF `componentType` code.
    pub fn code(self) -> u32 {
        match self {
            ComponentType::I8 => 5120,
            ComponentType::U8 => 5121,
            ComponentType::I16 => 5122,
            ComponentType::U16 => 5123,
            ComponentType::U32 => 5125,
            ComponentType::F32 => 5126,
        }
    }

    /// Bytes per component.
    pub fn size(self) -> usize {
        match self {
            ComponentType::I8 | ComponentType::U8 => 1,
            ComponentType::I16 | ComponentType::U16 => 2,
            ComponentType::U32 | ComponentType::F32 => 4,
        }
    }

    /// The name glTF's spec uses (`UNSIGNED_BYTE`, `FLOAT`, …).
    pub fn gltf_name(self) -> &'static str {
        match self {
            ComponentType::I8 => "BYTE",
            ComponentType::U8 => "UNSIGNED_BYTE",
            ComponentType::I16 => "SHORT",
            ComponentType::U16 => "UNSIGNED_SHORT",
            ComponentType::U32 => "UNSIGNED_INT",
            ComponentType::F32 => "FLOAT",
        }
    }
}

/// glTF accessor `type`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub enum Dimensions {
    /// `SCALAR`
    Scalar,
    /// `VEC2`
    Vec2,
    /// `VEC3`
    Vec3,
    /// `VEC4`
    Vec4,
    /// `MAT2`
    Mat2,
    /// `MAT3`
    Mat3,
    /// `MAT4`
    Mat4,
}

impl Dimensions {
    /// From the glTF `type` string.
    pub fn from_name(name: &str) -> Option<Self> {
        Some(match name {
            "SCALAR" => Dimensions::Scalar,
            "VEC2" => Dimensions::Vec2,
            "VEC3" => Dimensions::Vec3,
            "VEC4" => Dimensions::Vec4,
            "MAT2" => Dimensions::Mat2,
            "MAT3" => Dimensions::Mat3,
            "MAT4" => Dimensions::Mat4,
            _ => return None,
        })
    }

    /// The glTF `type` string.
    pub fn name(self) -> &'static str {
        match self {
            Dimensions::Scalar => "SCALAR",
            Dimensions::Vec2 => "VEC2",
            Dimensions::Vec3 => "VEC3",
            Dimensions::Vec4 => "VEC4",
            Dimensions::Mat2 => "MAT2",
            Dimensions::Mat3 => "MAT3",
            Dimensions::Mat4 => "MAT4",
        }
    }

    /// Components per element (matrices without padding).
    pub fn components(self) -> usize {
        match self {
            Dimensions::Scalar => 1,
            Dimensions::Vec2 => 2,
            Dimensions::Vec3 => 3,
            Dimensions::Vec4 | Dimensions::Mat2 => 4,
            Dimensions::Mat3 => 9,
            Dimensions::Mat4 => 16,
        }
    }
}

/// An accessor's storage format as the file declares it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub struct AccessorFormat {
    /// Component type.
    pub component: ComponentType,
    /// Integer components map to [0, 1] or [−1, 1].
    pub normalized: bool,
    /// Element type.
    pub dimensions: Dimensions,
}

impl AccessorFormat {
    /// `VEC4 UNSIGNED_BYTE normalized`, as `info` and messages print it.
    pub fn describe(&self) -> String {
        format!(
            "{} {}{}",
            self.dimensions.name(),
            self.component.gltf_name(),
            if self.normalized { " normalized" } else { "" }
        )
    }

    /// True for the formats glTF 2.0 allows for `COLOR_n`: VEC3/VEC4 of float,
    /// or of normalized unsigned byte / short.
    pub fn is_valid_color(&self) -> bool {
        matches!(self.dimensions, Dimensions::Vec3 | Dimensions::Vec4)
            && match self.component {
                ComponentType::F32 => !self.normalized,
                ComponentType::U8 | ComponentType::U16 => self.normalized,
                _ => false,
            }
    }
}

/// One attribute of a primitive as the file declares it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AttributeInfo {
    /// Semantic name (`POSITION`, `COLOR_0`, `_OUTLINE_NORMAL`).
    pub name: String,
    /// Accessor index.
    pub accessor: usize,
    /// Declared format.
    pub format: AccessorFormat,
    /// Element count.
    pub count: usize,
    /// JSON pointer of the attribute entry (`/meshes/0/primitives/1/attributes/COLOR_0`).
    pub pointer: String,
}

/// A `COLOR_n` attribute decoded to linear RGBA, keeping its source format.
#[derive(Debug, Clone, PartialEq)]
pub struct ColorSet {
    /// `n` of `COLOR_n`.
    pub set: u32,
    /// Decoded values. VEC3 sources get A = 1.0, as glTF readers do; an
    /// invalid format (VEC2, non-normalized integers) is decoded as far as it
    /// goes (missing channels 0, B and A… see the loader) so the lint can report it.
    pub values: Vec<[f32; 4]>,
    /// The declared format.
    pub format: AccessorFormat,
    /// JSON pointer of the attribute entry.
    pub pointer: String,
    /// Accessor index.
    pub accessor: usize,
}

impl ColorSet {
    /// True when the source had an alpha channel.
    pub fn has_alpha(&self) -> bool {
        self.format.dimensions == Dimensions::Vec4
    }
}

/// glTF primitive topology.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Mode {
    /// 0
    Points,
    /// 1
    Lines,
    /// 2
    LineLoop,
    /// 3
    LineStrip,
    /// 4 (the default)
    Triangles,
    /// 5
    TriangleStrip,
    /// 6
    TriangleFan,
}

impl Mode {
    /// From the glTF `mode` code.
    pub fn from_code(code: u64) -> Option<Self> {
        Some(match code {
            0 => Mode::Points,
            1 => Mode::Lines,
            2 => Mode::LineLoop,
            3 => Mode::LineStrip,
            4 => Mode::Triangles,
            5 => Mode::TriangleStrip,
            6 => Mode::TriangleFan,
            _ => return None,
        })
    }

    /// True for the three triangle modes.
    pub fn is_triangles(self) -> bool {
        matches!(
            self,
            Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
        )
    }
}

/// Width of the index buffer as stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum IndexFormat {
    /// u8 indices.
    U8,
    /// u16 indices.
    U16,
    /// u32 indices.
    U32,
}

/// One mesh primitive with every attribute decoded to `f32`.
#[derive(Debug, Clone, PartialEq)]
pub struct Primitive {
    /// Index of the mesh it belongs to.
    pub mesh: usize,
    /// Index within the mesh.
    pub index: usize,
    /// JSON pointer, `/meshes/M/primitives/P`.
    pub pointer: String,
    /// Topology.
    pub mode: Mode,
    /// Material index.
    pub material: Option<usize>,
    /// `POSITION`, dequantized (KHR_mesh_quantization), sparse applied.
    pub positions: Vec<[f32; 3]>,
    /// `NORMAL`, dequantized; as authored, never renormalised or recomputed.
    pub normals: Option<Vec<[f32; 3]>>,
    /// `TANGENT`.
    pub tangents: Option<Vec<[f32; 4]>>,
    /// `TEXCOORD_n` at index n (a gap in the numbering leaves an empty vector).
    pub texcoords: Vec<Vec<[f32; 2]>>,
    /// Every `COLOR_n`, ordered by n.
    pub colors: Vec<ColorSet>,
    /// `_OUTLINE_NORMAL`, the hull direction baked by `celkit bake outline-normals`.
    pub outline_normals: Option<Vec<[f32; 3]>>,
    /// `JOINTS_0`, kept as data (rendering is in bind pose).
    pub joints: Option<Vec<[u16; 4]>>,
    /// `WEIGHTS_0`.
    pub weights: Option<Vec<[f32; 4]>>,
    /// Number of morph targets (kept as data; rendering uses weight 0).
    pub morph_targets: usize,
    /// Indices, or `None` for non-indexed geometry.
    pub indices: Option<Vec<u32>>,
    /// How the indices were stored.
    pub index_format: Option<IndexFormat>,
    /// Every attribute as declared, including custom ones.
    pub attributes: Vec<AttributeInfo>,
}

impl Primitive {
    /// An empty triangle primitive with the given positions, for building meshes in code.
    pub fn from_positions(positions: Vec<[f32; 3]>) -> Self {
        Primitive {
            mesh: 0,
            index: 0,
            pointer: "/meshes/0/primitives/0".to_string(),
            mode: Mode::Triangles,
            material: None,
            positions,
            normals: None,
            tangents: None,
            texcoords: Vec::new(),
            colors: Vec::new(),
            outline_normals: None,
            joints: None,
            weights: None,
            morph_targets: 0,
            indices: None,
            index_format: None,
            attributes: Vec::new(),
        }
    }

    /// Vertex count.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// `COLOR_0`, if present.
    pub fn color0(&self) -> Option<&ColorSet> {
        self.colors.iter().find(|c| c.set == 0)
    }

    /// `TEXCOORD_n`, if present and non-empty.
    pub fn texcoord(&self, n: usize) -> Option<&[[f32; 2]]> {
        self.texcoords
            .get(n)
            .filter(|t| !t.is_empty())
            .map(|t| t.as_slice())
    }

    /// The JSON pointer of attribute `name` (`…/attributes/NAME`), whether or not it exists.
    pub fn attribute_pointer(&self, name: &str) -> String {
        format!("{}/attributes/{}", self.pointer, name)
    }

    /// Triangles as vertex-index triples, for any triangle mode, indexed or
    /// not. Strips alternate winding as the spec says; indices out of range
    /// are dropped (the loader has already reported them). Empty for points and lines.
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        let n = self.positions.len() as u32;
        let seq: Vec<u32> = match &self.indices {
            Some(i) => i.clone(),
            None => (0..n).collect(),
        };
        let mut tris = Vec::new();
        match self.mode {
            Mode::Triangles => tris.extend(seq.chunks_exact(3).map(|c| [c[0], c[1], c[2]])),
            Mode::TriangleStrip => {
                for i in 2..seq.len() {
                    tris.push(if i % 2 == 0 {
                        [seq[i - 2], seq[i - 1], seq[i]]
                    } else {
                        [seq[i - 1], seq[i - 2], seq[i]]
                    });
                }
            }
            Mode::TriangleFan => {
                for i in 2..seq.len() {
                    tris.push([seq[0], seq[i - 1], seq[i]]);
                }
            }
            _ => {}
        }
        tris.retain(|t| t.iter().all(|&v| v < n));
        tris
    }

    /// Axis-aligned bounds `(min, max)` of the positions, ignoring non-finite
    /// values; `None` when there are none.
    pub fn bounds(&self) -> Option<([f32; 3], [f32; 3])> {
        bounds_of(self.positions.iter())
    }
}

/// Bounds of finite points.
pub fn bounds_of<'a>(points: impl Iterator<Item = &'a [f32; 3]>) -> Option<([f32; 3], [f32; 3])> {
    let mut min = [f32::INFINITY; 3];
    let mut max = [f32::NEG_INFINITY; 3];
    let mut any = false;
    for p in points.filter(|p| p.iter().all(|c| c.is_finite())) {
        any = true;
        for k in 0..3 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    any.then_some((min, max))
}

/// A mesh: a list of primitives.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Index in `meshes`.
    pub index: usize,
    /// Name, if any.
    pub name: Option<String>,
    /// JSON pointer, `/meshes/M`.
    pub pointer: String,
    /// Primitives.
    pub primitives: Vec<Primitive>,
}

/// A scene-graph node, with its world transform resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// Index in `nodes`.
    pub index: usize,
    /// Name, if any.
    pub name: Option<String>,
    /// Mesh instanced here.
    pub mesh: Option<usize>,
    /// Skin, if skinned.
    pub skin: Option<usize>,
    /// Column-major world matrix (parents applied).
    pub world: glam::Mat4,
    /// The world matrix has a negative determinant: winding is flipped.
    pub mirrored: bool,
}

/// A skin: its joint nodes and each joint's inverse bind matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct Skin {
    /// Node indices of the joints, in `JOINTS_n` order.
    pub joints: Vec<usize>,
    /// One per joint (identity where the file gives none).
    pub inverse_bind: Vec<glam::Mat4>,
}

impl Skin {
    /// Each joint's skinning matrix at the skeleton's stored transforms:
    /// `joint world × inverse bind` (glTF 2.0 spec §3.7.3.3).
    pub fn joint_matrices(&self, nodes: &[Node]) -> Vec<glam::Mat4> {
        self.joints
            .iter()
            .zip(&self.inverse_bind)
            .map(|(&j, ibm)| nodes.get(j).map_or(glam::Mat4::IDENTITY, |n| n.world) * *ibm)
            .collect()
    }

    /// `primitive`, skinned by this skin, posed in world space at the
    /// skeleton's stored node transforms (linear blend of `JOINTS_0` /
    /// `WEIGHTS_0`; normals by the inverse transpose; winding flipped where
    /// the blend mirrors). The skinned node's own matrix does not apply.
    /// `None` when the primitive has no joints and weights.
    pub fn pose(&self, primitive: &Primitive, nodes: &[Node]) -> Option<Primitive> {
        crate::skins::pose(primitive, &self.joint_matrices(nodes))
    }
}

/// A reference from a material to a texture.
#[derive(Debug, Clone, PartialEq)]
pub struct TextureRef {
    /// glTF texture index.
    pub texture: usize,
    /// `TEXCOORD_n` set (the `KHR_texture_transform` override applied).
    pub texcoord: u32,
    /// JSON pointer of the textureInfo object.
    pub pointer: String,
    /// The reference's `KHR_texture_transform`, if it has one.
    pub transform: Option<UvTransform>,
}

/// A `KHR_texture_transform`: `uv' = offset + R(rotation) · (scale ∘ uv)`,
/// with the extension's rotation matrix `[[cos, sin], [−sin, cos]]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UvTransform {
    /// Translation, UV units.
    pub offset: [f32; 2],
    /// Rotation, radians (counter-clockwise in UV space).
    pub rotation: f32,
    /// Scale per axis.
    pub scale: [f32; 2],
}

impl UvTransform {
    /// The linear part `[[a, b], [c, d]]`: `u' = a·u + b·v + offset.u`,
    /// `v' = c·u + d·v + offset.v`.
    pub fn matrix(&self) -> [[f32; 2]; 2] {
        let (sin, cos) = self.rotation.sin_cos();
        let [sx, sy] = self.scale;
        [[cos * sx, sin * sy], [-sin * sx, cos * sy]]
    }

    /// The transformed coordinate.
    pub fn apply(&self, uv: [f32; 2]) -> [f32; 2] {
        let [[a, b], [c, d]] = self.matrix();
        [
            a * uv[0] + b * uv[1] + self.offset[0],
            c * uv[0] + d * uv[1] + self.offset[1],
        ]
    }
}

/// Where a material's celkit texture came from.
#[derive(Debug, Clone, PartialEq)]
pub enum CelTexture {
    /// Named in the material extras (`extras.celkit.ilmTexture`).
    Extras(TextureRef),
    /// Found as a sidecar file next to the base-colour image (`<name>_ilm.png`).
    Sidecar(PathBuf),
}

/// A material with the parts celkit uses.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Index in `materials`.
    pub index: usize,
    /// Name, if any.
    pub name: Option<String>,
    /// JSON pointer, `/materials/N`.
    pub pointer: String,
    /// `pbrMetallicRoughness.baseColorFactor`, linear RGBA.
    pub base_color_factor: [f32; 4],
    /// `pbrMetallicRoughness.baseColorTexture`.
    pub base_color_texture: Option<TextureRef>,
    /// The ilm texture (CONVENTIONS.md §8).
    pub ilm_texture: Option<CelTexture>,
    /// The SSS texture.
    pub sss_texture: Option<CelTexture>,
    /// A separate line texture (`extras.celkit.lineTexture`), for profiles that move the mask off ilm.A.
    pub line_texture: Option<CelTexture>,
    /// `extras.celkit.outlineColor`, linear RGBA.
    pub outline_color: Option<[f32; 4]>,
    /// `doubleSided`.
    pub double_sided: bool,
}

/// glTF sampler wrap mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Wrap {
    /// 10497 (the default)
    #[default]
    Repeat,
    /// 33071
    ClampToEdge,
    /// 33648
    MirroredRepeat,
}

/// glTF sampler magnification filter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Filter {
    /// 9728
    Nearest,
    /// 9729 (and the default when unset)
    #[default]
    Linear,
}

/// A texture: an image and how it is sampled.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Texture {
    /// Image index (`source`, or an extension's source such as `EXT_texture_webp`).
    pub source: Option<usize>,
    /// Horizontal wrap.
    pub wrap_s: Wrap,
    /// Vertical wrap.
    pub wrap_t: Wrap,
    /// Magnification filter.
    pub mag_filter: Filter,
    /// The minification filter uses mipmaps: `minFilter` absent (the
    /// implementation chooses; engines mip) or one of the four `*_MIPMAP_*`.
    pub mipmaps: bool,
}

/// Where an image's bytes are.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ImageSource {
    /// An external file, resolved against the glTF's folder.
    File(PathBuf),
    /// A `data:` URI, already decoded to bytes.
    Embedded(Vec<u8>),
    /// A buffer view.
    BufferView(usize),
}

/// An image (not decoded until a tool asks).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Index in `images`.
    pub index: usize,
    /// Name, if any.
    pub name: Option<String>,
    /// Declared MIME type.
    pub mime_type: Option<String>,
    /// The bytes' location.
    pub source: ImageSource,
}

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
    pub textures: Vec<Texture>,
    /// Images.
    pub images: Vec<Image>,
    /// Skins: joints and inverse bind matrices.
    pub skins: Vec<Skin>,
    /// Number of animations.
    pub animations: usize,
    /// `extensionsUsed`.
    pub extensions_used: Vec<String>,
    /// `extensionsRequired`.
    pub extensions_required: Vec<String>,
    /// Things the loader tolerated (unknown attribute formats, sidecar
    /// textures found, zero-filled accessors), for `info` and the lint.
    pub notes: Vec<String>,
}

impl Scene {
    /// Every primitive of every mesh, in mesh then primitive order.
    pub fn primitives(&self) -> impl Iterator<Item = &Primitive> {
        self.meshes.iter().flat_map(|m| m.primitives.iter())
    }

    /// Triangle count over all triangle primitives (each mesh counted once, not per instance).
    pub fn triangle_count(&self) -> usize {
        self.primitives().map(|p| p.triangles().len()).sum()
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_and_fans_become_triangles() {
        let mut p = Primitive::from_positions(vec![[0.0; 3]; 5]);
        p.mode = Mode::TriangleStrip;
        assert_eq!(p.triangles(), vec![[0, 1, 2], [2, 1, 3], [2, 3, 4]]);
        p.mode = Mode::TriangleFan;
        assert_eq!(p.triangles(), vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
        p.mode = Mode::Lines;
        assert!(p.triangles().is_empty());
    }

    #[test]
    fn out_of_range_indices_are_dropped() {
        let mut p = Primitive::from_positions(vec![[0.0; 3]; 3]);
        p.indices = Some(vec![0, 1, 2, 0, 1, 7]);
        assert_eq!(p.triangles(), vec![[0, 1, 2]]);
    }

    #[test]
    fn colour_formats_gltf_allows() {
        let f = |c, n, d| AccessorFormat {
            component: c,
            normalized: n,
            dimensions: d,
        };
        assert!(f(ComponentType::F32, false, Dimensions::Vec3).is_valid_color());
        assert!(f(ComponentType::U8, true, Dimensions::Vec4).is_valid_color());
        assert!(f(ComponentType::U16, true, Dimensions::Vec3).is_valid_color());
        assert!(!f(ComponentType::U8, false, Dimensions::Vec4).is_valid_color());
        assert!(!f(ComponentType::F32, false, Dimensions::Vec2).is_valid_color());
        assert!(!f(ComponentType::I16, true, Dimensions::Vec4).is_valid_color());
    }
}
