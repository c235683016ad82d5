//! Materials, textures and images: base colour factor and texture, the
//! celkit textures from `extras.celkit` (CONVENTIONS.md §8) or, failing
//! that, `<base-image-stem>_ilm.png` / `_sss.png` sidecar files next to the
//! base-colour image (said in `notes`), each texture reference's
//! `KHR_texture_transform`, textures' sources including `EXT_texture_webp`
//! and their samplers, and where each image's bytes are.

use std::path::PathBuf;

use serde_json::Value;

use crate::json::Fields;
use crate::uri::{resolve, Resolved};
use cel_sampling::Wrap;

use crate::{
    AssetRoot, CelTexture, EncodedImage, Filter, ImageSource, Material, SceneError, TextureRef,
    TextureSource, UvTransform,
};

fn texture_ref(
    f: Fields<'_>,
    obj: &Value,
    at: &str,
    textures: usize,
) -> Result<TextureRef, SceneError> {
    let set = |v: u64| v.min(u64::from(u32::MAX)) as u32;
    let mut texcoord = set(f.opt_u64(obj, "texCoord", at)?.unwrap_or(0));
    let mut transform = None;
    if let Some(ext) = obj.pointer("/extensions/KHR_texture_transform") {
        let tat = format!("{at}/extensions/KHR_texture_transform");
        let rotation = match ext.get("rotation") {
            None => 0.0,
            Some(v) => v
                .as_f64()
                .ok_or_else(|| f.invalid(format!("{tat}/rotation"), "must be a number"))?
                as f32,
        };
        let t = UvTransform {
            offset: f
                .opt_floats::<2>(ext, "offset", &tat)?
                .unwrap_or([0.0, 0.0]),
            rotation,
            scale: f.opt_floats::<2>(ext, "scale", &tat)?.unwrap_or([1.0, 1.0]),
        };
        let finite = t.offset.iter().chain(&t.scale).all(|v| v.is_finite());
        if !finite || !rotation.is_finite() {
            return Err(f.invalid(tat, "offset, rotation and scale must be finite"));
        }
        if let Some(v) = f.opt_u64(ext, "texCoord", &tat)? {
            texcoord = set(v);
        }
        transform = Some(t);
    }
    Ok(TextureRef {
        texture: f.index(obj, "index", at, textures, "texture")?,
        texcoord,
        pointer: at.to_string(),
        transform,
    })
}

fn wrap(code: Option<u64>) -> Wrap {
    match code {
        Some(33071) => Wrap::Clamp,
        Some(33648) => Wrap::Mirror,
        _ => Wrap::Repeat,
    }
}

/// Reads `textures` (with their samplers).
pub(crate) fn read_textures(f: Fields<'_>, doc: &Value) -> Result<Vec<TextureSource>, SceneError> {
    let images = f.list(doc, "images", "")?.len();
    let samplers = f.list(doc, "samplers", "")?;
    let mut out = Vec::new();
    for (i, t) in f.list(doc, "textures", "")?.iter().enumerate() {
        let at = format!("/textures/{i}");
        let mut source = f.opt_index(t, "source", &at, images, "image")?;
        if let Some(webp) = t.pointer("/extensions/EXT_texture_webp") {
            let wat = format!("{at}/extensions/EXT_texture_webp");
            source = f
                .opt_index(webp, "source", &wat, images, "image")?
                .or(source);
        }
        let sampler = f
            .opt_index(t, "sampler", &at, samplers.len(), "sampler")?
            .map(|s| &samplers[s]);
        let field = |key: &str| sampler.and_then(|s| s.get(key)).and_then(Value::as_u64);
        out.push(TextureSource {
            source,
            wrap_s: wrap(field("wrapS")),
            wrap_t: wrap(field("wrapT")),
            mag_filter: if field("magFilter") == Some(9728) {
                Filter::Nearest
            } else {
                Filter::Linear
            },
            // 9728 NEAREST and 9729 LINEAR sample level 0 only.
            mipmaps: !matches!(field("minFilter"), Some(9728 | 9729)),
        });
    }
    Ok(out)
}

/// The reason a file that exists is not read as an image or texture.
const NOT_REGULAR: &str = "is not a regular file (FIFOs, devices and folders are not read)";

/// Reads `images`: where each one's bytes are (not decoded). Image files
/// must lie inside `root`; one that exists must be a regular file.
pub(crate) fn read_images(
    f: Fields<'_>,
    doc: &Value,
    root: &AssetRoot,
) -> Result<Vec<EncodedImage>, SceneError> {
    let views = f.list(doc, "bufferViews", "")?.len();
    let mut out = Vec::new();
    for (i, img) in f.list(doc, "images", "")?.iter().enumerate() {
        let at = format!("/images/{i}");
        let source = match (
            f.opt_str(img, "uri", &at)?,
            f.opt_index(img, "bufferView", &at, views, "buffer view")?,
        ) {
            (Some(uri), _) => match resolve(f, &format!("{at}/uri"), uri, root)? {
                Resolved::Data(bytes) => ImageSource::Embedded(bytes),
                Resolved::File(path) => {
                    if std::fs::metadata(&path).is_ok_and(|m| !m.is_file()) {
                        return Err(
                            f.invalid(format!("{at}/uri"), format!("`{uri}` {NOT_REGULAR}"))
                        );
                    }
                    ImageSource::File(path)
                }
            },
            (None, Some(view)) => ImageSource::BufferView(view),
            (None, None) => return Err(f.invalid(at, "image has neither `uri` nor `bufferView`")),
        };
        out.push(EncodedImage {
            index: i,
            name: f.opt_str(img, "name", &at)?.map(str::to_string),
            mime_type: f.opt_str(img, "mimeType", &at)?.map(str::to_string),
            source,
        });
    }
    Ok(out)
}

/// The sidecar `<stem><suffix>.png` beside the base-colour image `base`
/// (material `at`), if one exists. It must lie inside `root` (a symlink out
/// of it is refused, not skipped) and be a regular file.
fn sidecar(
    f: Fields<'_>,
    at: &str,
    base: Option<&TextureRef>,
    (textures, images): (&[TextureSource], &[EncodedImage]),
    suffix: &str,
    root: &AssetRoot,
) -> Result<Option<PathBuf>, SceneError> {
    let image = base
        .and_then(|b| textures.get(b.texture))
        .and_then(|t| t.source)
        .and_then(|i| images.get(i));
    let Some(ImageSource::File(path)) = image.map(|i| &i.source) else {
        return Ok(None);
    };
    let Some(stem) = path.file_stem().and_then(|s| s.to_str()) else {
        return Ok(None);
    };
    let name = format!("{stem}{suffix}.png");
    let candidate = path.with_file_name(&name);
    if std::fs::symlink_metadata(&candidate).is_err() {
        return Ok(None);
    }
    let real = root
        .resolve(&candidate)
        .ok_or_else(|| f.outside_root(at, &name, root))?;
    match std::fs::metadata(&real) {
        Err(_) => Ok(None),
        Ok(m) if !m.is_file() => Err(f.invalid(at, format!("sidecar `{name}` {NOT_REGULAR}"))),
        Ok(_) => Ok(Some(real)),
    }
}

/// Reads `materials`.
pub(crate) fn read_materials(
    f: Fields<'_>,
    doc: &Value,
    textures: &[TextureSource],
    images: &[EncodedImage],
    root: &AssetRoot,
    notes: &mut Vec<String>,
) -> Result<Vec<Material>, SceneError> {
    let mut out = Vec::new();
    for (i, m) in f.list(doc, "materials", "")?.iter().enumerate() {
        let at = format!("/materials/{i}");
        let pbr_at = format!("{at}/pbrMetallicRoughness");
        let pbr = m.get("pbrMetallicRoughness").unwrap_or(&Value::Null);
        let base_color_texture = match pbr.get("baseColorTexture") {
            Some(t) => Some(texture_ref(
                f,
                t,
                &format!("{pbr_at}/baseColorTexture"),
                textures.len(),
            )?),
            None => None,
        };
        let cel_at = format!("{at}/extras/celkit");
        let cel = m.pointer("/extras/celkit").unwrap_or(&Value::Null);
        let mut cel_texture = |key: &str, suffix: &str| -> Result<Option<CelTexture>, SceneError> {
            if let Some(t) = cel.get(key) {
                return Ok(Some(CelTexture::Extras(texture_ref(
                    f,
                    t,
                    &format!("{cel_at}/{key}"),
                    textures.len(),
                )?)));
            }
            let found = sidecar(
                f,
                &at,
                base_color_texture.as_ref(),
                (textures, images),
                suffix,
                root,
            )?;
            Ok(found.map(|path| {
                notes.push(format!(
                    "{at}: no extras.celkit.{key}; using the sidecar file {}",
                    path.display()
                ));
                CelTexture::Sidecar(path)
            }))
        };
        let ilm_texture = cel_texture("ilmTexture", "_ilm")?;
        let sss_texture = cel_texture("sssTexture", "_sss")?;
        let line_texture = match cel.get("lineTexture") {
            Some(t) => Some(CelTexture::Extras(texture_ref(
                f,
                t,
                &format!("{cel_at}/lineTexture"),
                textures.len(),
            )?)),
            None => None,
        };
        out.push(Material {
            index: i,
            name: f.opt_str(m, "name", &at)?.map(str::to_string),
            base_color_factor: f
                .opt_floats::<4>(pbr, "baseColorFactor", &pbr_at)?
                .unwrap_or([1.0; 4]),
            base_color_texture,
            ilm_texture,
            sss_texture,
            line_texture,
            outline_color: f.opt_floats::<4>(cel, "outlineColor", &cel_at)?,
            double_sided: m
                .get("doubleSided")
                .and_then(Value::as_bool)
                .unwrap_or(false),
            pointer: at,
        });
    }
    Ok(out)
}
