//! Which images each triangle primitive samples, and how: the base colour
//! texture and the ilm, SSS and line textures of its material (CONVENTIONS
//! §8), each with its UV set, `KHR_texture_transform` and sampler (wrap
//! modes, magnification filter, whether the minification filter uses
//! mipmaps). A sidecar file is sampled as the preview samples it: REPEAT,
//! linear, mipmapped. Uses are grouped by image, since the texels are what
//! islands share.

use std::collections::BTreeMap;
use std::path::PathBuf;

use cel_profile::Profile;
use cel_sampling::Wrap;
use cel_scene::{CelTexture, Filter, Primitive, Scene, SceneError, TextureRef, UvTransform};

/// The image a texture shows.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub enum ImageKey {
    /// glTF image `index`, named by the first texture that shows it.
    Image {
        /// Index in `images`.
        index: usize,
        /// The first texture (by index) showing it.
        texture: usize,
    },
    /// A sidecar file next to the base-colour image.
    File(PathBuf),
}

impl ImageKey {
    /// How findings name it: `/textures/N` or the file's path.
    pub fn name(&self) -> String {
        match self {
            ImageKey::Image { texture, .. } => format!("/textures/{texture}"),
            ImageKey::File(path) => path.display().to_string(),
        }
    }

    /// The image's width and height, from its header.
    pub fn size(&self, scene: &Scene) -> Result<(u32, u32), SceneError> {
        match self {
            ImageKey::Image { index, .. } => scene.image_size(*index),
            ImageKey::File(path) => scene.sidecar_size(path),
        }
    }
}

/// How a texture is sampled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// Wrap along u and along v.
    pub wrap: [Wrap; 2],
    /// Nearest magnification (the footprint is the texel under the sample).
    pub nearest: bool,
    /// The minification filter uses mipmaps.
    pub mipmaps: bool,
}

impl Default for Sampling {
    /// glTF's defaults: REPEAT, linear, and the implementation's choice of
    /// minification, which engines make with mipmaps.
    fn default() -> Self {
        Sampling {
            wrap: [Wrap::Repeat; 2],
            nearest: false,
            mipmaps: true,
        }
    }
}

/// One primitive sampling one image.
#[derive(Debug, Clone)]
pub struct TextureUse<'s> {
    /// The primitive.
    pub primitive: &'s Primitive,
    /// `n` of the `TEXCOORD_n` it samples with.
    pub texcoord: u32,
    /// The reference's `KHR_texture_transform`.
    pub transform: Option<UvTransform>,
    /// The sampler.
    pub sampling: Sampling,
}

impl TextureUse<'_> {
    fn same_as(&self, other: &TextureUse) -> bool {
        self.primitive.pointer == other.primitive.pointer
            && self.texcoord == other.texcoord
            && self.transform == other.transform
            && self.sampling == other.sampling
    }
}

/// True when two images' use lists sample the same way: their islands are the same.
pub fn same_uses(a: &[TextureUse], b: &[TextureUse]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.same_as(y))
}

/// The image of a glTF texture reference, with its sampler.
fn gltf_image(scene: &Scene, r: &TextureRef) -> Option<(ImageKey, Sampling)> {
    let texture = scene.textures.get(r.texture)?;
    let index = texture.source?;
    // Name the image by the first texture that shows it, whichever reference found it.
    let first = scene
        .textures
        .iter()
        .position(|t| t.source == Some(index))
        .unwrap_or(r.texture);
    let sampling = Sampling {
        wrap: [texture.wrap_s, texture.wrap_t],
        nearest: texture.mag_filter == Filter::Nearest,
        mipmaps: texture.mipmaps,
    };
    Some((
        ImageKey::Image {
            index,
            texture: first,
        },
        sampling,
    ))
}

/// Every image sampled by a triangle primitive of `scene`, with its uses in
/// document order (each distinct use once).
pub fn image_uses<'s>(
    scene: &'s Scene,
    profile: &Profile,
) -> BTreeMap<ImageKey, Vec<TextureUse<'s>>> {
    let mut by_image: BTreeMap<ImageKey, Vec<TextureUse<'s>>> = BTreeMap::new();
    for primitive in scene.primitives().filter(|p| p.mode.is_triangles()) {
        let Some(material) = primitive.material.and_then(|m| scene.materials.get(m)) else {
            continue;
        };
        let cel = [
            (&material.ilm_texture, 0),
            (&material.sss_texture, 0),
            (&material.line_texture, profile.lines.texcoord),
        ];
        let found = material
            .base_color_texture
            .iter()
            .filter_map(|r| Some((gltf_image(scene, r)?, r.texcoord, r.transform)))
            .chain(
                cel.into_iter()
                    .filter_map(|(t, sidecar_uv)| match t.as_ref()? {
                        CelTexture::Extras(r) => {
                            Some((gltf_image(scene, r)?, r.texcoord, r.transform))
                        }
                        CelTexture::Sidecar(path) => Some((
                            (ImageKey::File(path.clone()), Sampling::default()),
                            sidecar_uv,
                            None,
                        )),
                    }),
            );
        for ((key, sampling), texcoord, transform) in found {
            let usage = TextureUse {
                primitive,
                texcoord,
                transform,
                sampling,
            };
            let list = by_image.entry(key).or_default();
            if !list.iter().any(|u| u.same_as(&usage)) {
                list.push(usage);
            }
        }
    }
    by_image
}
