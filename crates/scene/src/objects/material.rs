//! A material with the parts celkit uses, and its references to textures:
//! `textureInfo` with its `KHR_texture_transform`, and where each celkit
//! texture (ilm, SSS, lines) came from.

use std::path::PathBuf;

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
