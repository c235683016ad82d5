//! `lines check` on a whole scene: which line texture each triangle
//! primitive samples (the one file given for all, or its material's ilm or
//! line texture as the profile says), each texture decoded and analysed
//! once, the primitive rules (`LINE_NO_TEXCOORD`), each checked primitive
//! placed in the world where the renderer draws it (`cel_scene`'s
//! placement of the first instance of its mesh: posed by its skin, else
//! moved by its node's world matrix, so widths and pixel sizes are in world
//! units) with its UVs taken through the texture's `KHR_texture_transform`
//! (so UVs and texels line up as the renderer samples them), the layout
//! rules per primitive and the texture rules per texture.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use cel_ink::Runs;
use cel_profile::{Channel, LineTexture, Profile};
use cel_report::{Field, Report, Shape};
use cel_scene::{CelTexture, Primitive, Scene, UvTransform};

use super::{check_layout, check_preconditions, check_texture, UvLayout};
use crate::overlay::Overlay;
use crate::{LineMask, LinesError};

/// Where the line mask of a check comes from. `None` takes the profile's
/// `lines` section (channel, UV set).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct MaskOptions {
    /// A line texture file to check every primitive against, instead of the
    /// textures its material names.
    pub texture: Option<PathBuf>,
    /// The channel of the line texture holding the mask.
    pub channel: Option<Channel>,
    /// `n` of the `TEXCOORD_n` that samples the line texture.
    pub texcoord: Option<u32>,
}

/// The keys of a `celkit lines check` report's `info`.
pub const INFO: &[Field] = &[
    Field::new(
        "primitivesChecked",
        Shape::Count,
        "primitives whose UV layout was checked",
    ),
    Field::new(
        "lineTextures",
        Shape::List(&Shape::Object(&[
            Field::new(
                "texture",
                Shape::Text,
                "the line texture (`/textures/N`, or the image file)",
            ),
            Field::new(
                "size",
                Shape::Tuple(2, &Shape::Count),
                "its width and height",
            )
            .unit("texels"),
            Field::new("lines", Shape::Count, "the lines its ink analysis finds"),
        ])),
        "every line texture checked",
    ),
];

/// What checking a scene gives.
#[derive(Debug, Clone)]
pub struct SceneCheck {
    /// The findings, sorted, with `info.primitivesChecked` and
    /// `info.lineTextures` (each texture's key, size and line count).
    pub report: Report,
    /// The first line texture the check used and the UV layout of every
    /// primitive checked against it, for an overlay picture.
    pub overlay: Option<(LineMask, Overlay)>,
    /// The sidecar line textures used (files found next to a base-colour
    /// image, not named in the glTF), in the order first used.
    pub sidecars: Vec<PathBuf>,
}

/// A decoded mask with its analysis and the pointer its texture findings use.
struct AnalysedMask {
    mask: LineMask,
    runs: Runs,
    pointer: String,
}

impl AnalysedMask {
    fn new(mask: LineMask, pointer: String) -> Self {
        let runs = mask.runs();
        AnalysedMask {
            mask,
            runs,
            pointer,
        }
    }

    /// The mask of `image`, decoded through `scene` (whose memory budget
    /// it and its ink analysis are charged to; the image's own charge is
    /// given back once the mask is taken).
    fn of_image(
        scene: &Scene,
        image: image::DynamicImage,
        channel: Channel,
        pointer: String,
        place: &str,
    ) -> Result<Self, LinesError> {
        let mask = LineMask::charged(&image, channel.index(), &scene.memory);
        scene.release_image(&image);
        let mask = mask.map_err(|source| cel_scene::SceneError::OverBudget {
            path: scene.path.clone(),
            pointer: place.to_string(),
            source,
        })?;
        Ok(Self::new(mask, pointer))
    }

    /// The mask of an image file that goes with `scene` (`--texture`, or a
    /// sidecar), read through the scene, under its checks.
    fn read(scene: &Scene, path: &Path, channel: Channel) -> Result<Self, LinesError> {
        let image = scene.decode_sidecar(path)?;
        let place = path.display().to_string();
        Self::of_image(scene, image, channel, String::new(), &place)
    }
}

/// The extras field that names a material's line texture under `profile`.
fn texture_field(profile: &Profile) -> &'static str {
    match profile.lines.texture {
        LineTexture::Ilm => "ilmTexture",
        LineTexture::Separate => "lineTexture",
    }
}

/// The line texture `primitive`'s material names under `profile`, if any.
fn line_texture<'s>(
    scene: &'s Scene,
    primitive: &Primitive,
    profile: &Profile,
) -> Option<&'s CelTexture> {
    let material = primitive.material.and_then(|m| scene.materials.get(m))?;
    match profile.lines.texture {
        LineTexture::Ilm => material.ilm_texture.as_ref(),
        LineTexture::Separate => material.line_texture.as_ref(),
    }
}

/// `primitive` as the layout check sees it: in the world as the first
/// instance of its mesh places it (unchanged when no node instances it),
/// and UV set `texcoord` through the line texture's transform.
fn as_checked(
    scene: &Scene,
    primitive: &Primitive,
    transform: Option<UvTransform>,
    texcoord: usize,
) -> Primitive {
    let mut placed = scene.placed_primitive(primitive);
    if let (Some(t), Some(uvs)) = (transform, placed.texcoords.get_mut(texcoord)) {
        for uv in uvs.iter_mut() {
            *uv = t.apply(*uv);
        }
    }
    placed
}

/// Checks every triangle primitive of `scene` against its line texture
/// into one report named `uri`. Errors when no primitive has a line
/// texture, or one cannot be read.
pub fn check_scene(
    scene: &Scene,
    profile: &Profile,
    options: &MaskOptions,
    uri: &str,
) -> Result<SceneCheck, LinesError> {
    let channel = options.channel.unwrap_or(profile.lines.channel);
    let texcoord = options.texcoord.unwrap_or(profile.lines.texcoord) as usize;
    let mut report = Report::new(uri);
    report.names =
        cel_report::Names::new(scene.object_names(), profile.vertex_color.control_letters());
    // By key: "" for the one file given, a texture's pointer, or a sidecar's path.
    let mut masks: BTreeMap<String, AnalysedMask> = BTreeMap::new();
    if let Some(file) = &options.texture {
        masks.insert(String::new(), AnalysedMask::read(scene, file, channel)?);
    }
    let mut sidecars = Vec::new();
    let mut overlay = Overlay::default();
    let mut first_mask: Option<String> = options.texture.as_ref().map(|_| String::new());
    let mut checked = 0;
    for primitive in scene.primitives().filter(|p| p.mode.is_triangles()) {
        let (key, transform) = if options.texture.is_some() {
            (String::new(), None)
        } else {
            let Some(source) = line_texture(scene, primitive, profile) else {
                continue;
            };
            let (key, transform) = match source {
                CelTexture::Extras(r) => (format!("/textures/{}", r.texture), r.transform),
                CelTexture::Sidecar(p) => (p.display().to_string(), None),
            };
            if !masks.contains_key(&key) {
                let analysed = match source {
                    CelTexture::Extras(r) => {
                        let image = scene.decode_texture(r.texture)?;
                        AnalysedMask::of_image(scene, image, channel, key.clone(), &key)?
                    }
                    CelTexture::Sidecar(p) => {
                        sidecars.push(p.clone());
                        AnalysedMask::read(scene, p, channel)?
                    }
                };
                masks.insert(key.clone(), analysed);
            }
            (key, transform)
        };
        let analysed = &masks[&key];
        first_mask.get_or_insert(key.clone());
        let blocked = check_preconditions(primitive, texcoord);
        if !blocked.is_empty() {
            report.findings.extend(blocked);
            continue;
        }
        checked += 1;
        let placed = as_checked(scene, primitive, transform, texcoord);
        let layout =
            UvLayout::new(&placed, texcoord, &analysed.runs, profile).map_err(|source| {
                LinesError::LayoutTooLarge {
                    path: scene.path.clone(),
                    pointer: placed.attribute_pointer(&format!("TEXCOORD_{texcoord}")),
                    source,
                }
            })?;
        report.findings.extend(check_layout(&layout));
        if first_mask.as_deref() == Some(key.as_str()) {
            overlay.add_primitive(
                &layout.pointer,
                layout.triangles.iter().map(|t| t.texel).collect(),
            );
        }
    }
    if masks.is_empty() {
        return Err(LinesError::NoLineTexture {
            path: scene.path.clone(),
            field: texture_field(profile),
        });
    }
    for analysed in masks.values() {
        report
            .findings
            .extend(check_texture(&analysed.runs, &analysed.pointer));
    }
    report
        .info
        .insert("primitivesChecked".into(), checked.into());
    report.info.insert(
        "lineTextures".into(),
        masks
            .iter()
            .map(|(k, m)| serde_json::json!({ "texture": k, "size": [m.mask.width, m.mask.height], "lines": m.runs.lines }))
            .collect::<Vec<_>>()
            .into(),
    );
    report.sort();
    let overlay = first_mask
        .and_then(|k| masks.remove(&k))
        .map(|m| (m.mask, overlay));
    Ok(SceneCheck {
        report,
        overlay,
        sidecars,
    })
}
