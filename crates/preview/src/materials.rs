//! Materials as the shader reads them: each celkit texture bound to its
//! image, decoded once per scene ([`crate::texture_cache`]) and read as
//! linear values (base colour and SSS through the sRGB curve, ilm and line
//! masks as data), with the glTF sampler's wrap modes, and the documented
//! defaults where a material has no such texture:
//!
//! | input | default |
//! |-------|---------|
//! | base colour | `baseColorFactor` (glTF default white) |
//! | ilm | (0, 0.5, 0, 1): no specular, neutral threshold, no lines |
//! | SSS | 0.7 grey: shadows are the base colour × 0.7 × ambient |
//! | line texture | none (paper everywhere) |
//! | outline colour | `extras.celkit.outlineColor`, else (0.03, 0.02, 0.02) |

use std::path::Path;
use std::sync::Arc;

use cel_sampling::{MipChain, Texture, Wrap};
use cel_scene::{CelTexture, Material, Scene, TextureRef, UvTransform};

use crate::line_fields::LineFields;
use crate::texture_cache::{sidecar_key, ImageKey, TextureCache};
use crate::PreviewError;

/// ilm value of a material without an ilm texture.
pub const DEFAULT_ILM: [f32; 4] = [0.0, 0.5, 0.0, 1.0];
/// SSS value of a material without an SSS texture.
pub const DEFAULT_SSS: [f32; 4] = [0.7, 0.7, 0.7, 1.0];
/// Outline colour of a material without `extras.celkit.outlineColor`, linear.
pub const DEFAULT_OUTLINE: [f32; 4] = [0.03, 0.02, 0.02, 1.0];

/// A decoded texture and how to address it.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundTexture {
    /// The texels as decoded, read as linear values.
    pub texture: Arc<Texture>,
    /// `TEXCOORD_n` set (0 or 1 are interpolated).
    pub texcoord: u32,
    /// Horizontal wrap.
    pub wrap_s: Wrap,
    /// Vertical wrap.
    pub wrap_t: Wrap,
    /// The glTF sampler asks for nearest filtering (`magFilter` 9728); colour
    /// and ilm lookups follow it, the line mask follows `--line-filter`.
    pub nearest: bool,
    /// The reference's `KHR_texture_transform`, applied to the UV before lookup.
    pub transform: Option<UvTransform>,
    /// Box-filtered mipmaps for minified colour and ilm lookups, where the
    /// sampler's `minFilter` asks for them (`None`: level 0, bilinear).
    pub mips: Option<Arc<MipChain>>,
    /// The texture's distance-field lines, derived on first use.
    pub line_fields: Arc<LineFields>,
}

impl BoundTexture {
    /// `texture` on UV set 0 with these wraps, bilinear, no mipmaps, no transform.
    pub fn new(texture: Texture, wrap_s: Wrap, wrap_t: Wrap) -> BoundTexture {
        BoundTexture {
            texture: Arc::new(texture),
            texcoord: 0,
            wrap_s,
            wrap_t,
            nearest: false,
            transform: None,
            mips: None,
            line_fields: Arc::default(),
        }
    }

    /// The texture's coordinate at a sample: its UV set, transformed.
    pub fn uv(&self, uvs: &[[f32; 2]; 2]) -> [f32; 2] {
        self.uv_in_set(uvs, self.texcoord)
    }

    /// The texture's coordinate in UV set `set` (the line mask may name
    /// another set than the texture's own), transformed.
    pub fn uv_in_set(&self, uvs: &[[f32; 2]; 2], set: u32) -> [f32; 2] {
        let uv = uvs[(set as usize).min(1)];
        match &self.transform {
            Some(t) => t.apply(uv),
            None => uv,
        }
    }

    /// Screen derivatives of a UV set `[∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]` in the
    /// texture's own coordinates (through its transform's linear part).
    pub fn derivatives(&self, d: [f32; 4]) -> [f32; 4] {
        match &self.transform {
            None => d,
            Some(t) => {
                let [[a, b], [c, e]] = t.matrix();
                [
                    a * d[0] + b * d[2],
                    a * d[1] + b * d[3],
                    c * d[0] + e * d[2],
                    c * d[1] + e * d[3],
                ]
            }
        }
    }
}

/// A material ready for the shader.
#[derive(Debug, Clone, PartialEq)]
pub struct ShadingMaterial {
    /// `baseColorFactor`, linear RGBA.
    pub base_factor: [f32; 4],
    /// Base colour texture.
    pub base: Option<BoundTexture>,
    /// ilm texture.
    pub ilm: Option<BoundTexture>,
    /// SSS texture.
    pub sss: Option<BoundTexture>,
    /// Separate line texture.
    pub line: Option<BoundTexture>,
    /// Hull colour, linear RGBA.
    pub outline_color: [f32; 4],
    /// Draw both faces.
    pub double_sided: bool,
}

impl Default for ShadingMaterial {
    fn default() -> Self {
        ShadingMaterial {
            base_factor: [1.0; 4],
            base: None,
            ilm: None,
            sss: None,
            line: None,
            outline_color: DEFAULT_OUTLINE,
            double_sided: false,
        }
    }
}

/// A scene error about the model's own image, without the model's path
/// (the texture error that carries it names it once).
fn within_model(model: &Path, error: cel_scene::SceneError) -> String {
    let text = error.to_string();
    let prefix = format!("{}: ", model.display());
    match text.strip_prefix(&prefix) {
        Some(rest) => rest.to_string(),
        None => text,
    }
}

fn texture_error(path: &Path, pointer: &str, reason: impl ToString) -> PreviewError {
    PreviewError::Texture {
        path: path.to_path_buf(),
        pointer: pointer.to_string(),
        reason: reason.to_string(),
    }
}

fn bind_ref(
    scene: &Scene,
    cache: &mut TextureCache,
    r: &TextureRef,
    srgb: bool,
) -> Result<BoundTexture, PreviewError> {
    let sampler = scene.textures.get(r.texture);
    let key = ImageKey::Image(sampler.and_then(|s| s.source).unwrap_or(usize::MAX));
    let texture = cache
        .view(&scene.memory, &key, srgb, || {
            scene
                .decode_texture(r.texture)
                .map_err(|e| within_model(&scene.path, e))
        })
        .map_err(|e| texture_error(&scene.path, &r.pointer, e))?;
    let mipmaps = sampler.is_none_or(|s| s.mipmaps);
    Ok(BoundTexture {
        mips: match mipmaps {
            true => Some(
                cache
                    .mips(&scene.memory, &key, srgb, &texture)
                    .map_err(|e| texture_error(&scene.path, &r.pointer, e))?,
            ),
            false => None,
        },
        texture,
        texcoord: r.texcoord,
        wrap_s: sampler.map(|s| s.wrap_s).unwrap_or_default(),
        wrap_t: sampler.map(|s| s.wrap_t).unwrap_or_default(),
        nearest: sampler.is_some_and(|s| s.mag_filter == cel_scene::Filter::Nearest),
        transform: r.transform,
        line_fields: Arc::default(),
    })
}

fn bind_cel(
    scene: &Scene,
    cache: &mut TextureCache,
    cel: &CelTexture,
    (srgb, texcoord): (bool, u32),
    pointer: &str,
) -> Result<BoundTexture, PreviewError> {
    match cel {
        CelTexture::Extras(r) => bind_ref(scene, cache, r, srgb),
        CelTexture::Sidecar(path) => {
            let key = sidecar_key(path);
            let texture = cache
                .view(&scene.memory, &key, srgb, || scene.decode_sidecar(path))
                .map_err(|e| texture_error(&scene.path, pointer, e))?;
            let mips = cache
                .mips(&scene.memory, &key, srgb, &texture)
                .map_err(|e| texture_error(&scene.path, pointer, e))?;
            Ok(BoundTexture {
                mips: Some(mips),
                texture,
                texcoord,
                wrap_s: Wrap::Repeat,
                wrap_t: Wrap::Repeat,
                nearest: false,
                transform: None,
                line_fields: Arc::default(),
            })
        }
    }
}

impl ShadingMaterial {
    /// A colour or ilm texture of the material has mipmaps (its lookups
    /// need the sample's UV derivatives).
    pub fn has_mipmaps(&self) -> bool {
        [&self.base, &self.ilm, &self.sss]
            .iter()
            .any(|b| b.as_ref().is_some_and(|b| b.mips.is_some()))
    }

    /// Binds the textures of `material`, decoding each image the first time
    /// `cache` sees it. `line_texcoord` is the UV set the profile names for
    /// the line mask (used for sidecar files, which carry none).
    pub(crate) fn from_scene(
        scene: &Scene,
        cache: &mut TextureCache,
        material: &Material,
        line_texcoord: u32,
    ) -> Result<ShadingMaterial, PreviewError> {
        let pointer = &material.pointer;
        let base = material
            .base_color_texture
            .as_ref()
            .map(|r| bind_ref(scene, cache, r, true))
            .transpose()?;
        let mut cel = |t: &Option<CelTexture>, srgb: bool, uv: u32| {
            t.as_ref()
                .map(|c| bind_cel(scene, cache, c, (srgb, uv), pointer))
                .transpose()
        };
        Ok(ShadingMaterial {
            base_factor: material.base_color_factor,
            base,
            ilm: cel(&material.ilm_texture, false, 0)?,
            sss: cel(&material.sss_texture, true, 0)?,
            line: cel(&material.line_texture, false, line_texcoord)?,
            outline_color: material.outline_color.unwrap_or(DEFAULT_OUTLINE),
            double_sided: material.double_sided,
        })
    }
}
