//! The checks `celkit report` runs on one model, with the user's filter:
//! the lint, the lines check (where a material names a line texture), and
//! texcheck of each distinct ilm texture the materials name (preset
//! `ggxrd-ilm`; under a profile that keeps the lines in a separate texture,
//! that texture too, preset `line-mask`), each texture's overlay kept for
//! the pictures of its findings.

use std::borrow::Cow;
use std::path::Path;

use anyhow::{anyhow, Result};
use cel_lines::{check_scene, LinesError, MaskOptions};
use cel_preview::Image;
use cel_profile::{LineTexture, Profile};
use cel_report::html::{Checked, ModelPage};
use cel_report::{FilterOptions, Report, Rule};
use cel_scene::{CelTexture, Scene};
use cel_texpack::check::texture_overlay;
use cel_texpack::{check_texture, decode_image, CheckInput, Preset, ReadLimits};

use crate::models::ModelLoader;

/// A model checked, before its pictures.
pub struct CheckedModel {
    /// The model as loaded.
    pub scene: Scene,
    /// Its page with the checkers' reports (no pictures yet) and notes.
    pub page: ModelPage<'static>,
    /// For each check of the page, where its findings are pictured.
    pub pictured: Vec<Pictured>,
    /// A checker could not run (an unreadable texture): exit code 2.
    pub incomplete: bool,
}

/// A texture's overlay picture, and how many of its pixels a texel spans.
pub struct TextureOverlay {
    /// The overlay.
    pub image: Image,
    /// Overlay pixels per texel.
    pub scale: f32,
}

impl TextureOverlay {
    /// An RGB8 overlay of a `texels_wide` texture.
    fn from_rgb(width: u32, height: u32, rgb: &[u8], texels_wide: u32) -> TextureOverlay {
        let rgba = rgb
            .chunks_exact(3)
            .flat_map(|c| [c[0], c[1], c[2], 255])
            .collect();
        TextureOverlay {
            image: Image {
                width,
                height,
                rgba,
            },
            scale: width as f32 / texels_wide.max(1) as f32,
        }
    }
}

/// Where a check's findings are pictured.
pub struct Pictured {
    /// On the model (lint, lines check), where their pointers place them.
    pub on_model: bool,
    /// On this texture's overlay: every finding of a texture check, and the
    /// findings with texels that the model does not place.
    pub overlay: Option<TextureOverlay>,
}

impl CheckedModel {
    fn add(&mut self, checker: &str, report: Report, rules: Vec<Rule>, pictured: Pictured) {
        self.page.checks.push(Checked::owning(
            checker,
            Cow::Owned(report),
            Cow::Owned(rules),
        ));
        self.pictured.push(pictured);
    }
}

/// The rules of a checker's table as the page explains them.
fn docs<C>(rules: &[Rule<C>]) -> Vec<Rule> {
    rules.iter().map(Rule::doc).collect()
}

/// Which texture a reference reaches: the glTF texture, or the sidecar file.
fn texture_key(texture: &CelTexture) -> String {
    match texture {
        CelTexture::Extras(r) => format!("/textures/{}", r.texture),
        CelTexture::Sidecar(path) => path.display().to_string(),
    }
}

/// The textures to texcheck, each once: (texture, preset name).
fn textures_to_check<'s>(
    scene: &'s Scene,
    profile: &Profile,
) -> Vec<(&'s CelTexture, &'static str)> {
    let mut found: Vec<(&CelTexture, &str)> = Vec::new();
    for material in &scene.materials {
        let mut candidates = vec![(material.ilm_texture.as_ref(), "ggxrd-ilm")];
        if profile.lines.texture == LineTexture::Separate {
            candidates.push((material.line_texture.as_ref(), "line-mask"));
        }
        for (texture, preset) in candidates {
            if let Some(texture) = texture {
                let key = texture_key(texture);
                if !found
                    .iter()
                    .any(|(t, p)| texture_key(t) == key && *p == preset)
                {
                    found.push((texture, preset));
                }
            }
        }
    }
    found
}

/// Runs every checker on the model at `path`.
pub fn check_model(
    loader: &ModelLoader,
    path: &Path,
    profile: &Profile,
    filter: &FilterOptions,
) -> Result<CheckedModel> {
    let scene = loader.load(path)?;
    let uri = path.display().to_string();
    let mut checked = CheckedModel {
        page: ModelPage::new(uri.clone()),
        pictured: Vec::new(),
        incomplete: false,
        scene,
    };
    let scene = &checked.scene;
    let mut lint = cel_lint::lint_scene(scene, profile, &uri);
    filter.apply(&mut lint);
    // The lines check's own overlay (the mask, the UV layout, its findings,
    // scaled up) pictures its findings on the texture.
    let mut lines = match check_scene(scene, profile, &MaskOptions::default(), &uri) {
        Ok(mut check) => {
            filter.apply(&mut check.report);
            let overlay = check.overlay.as_ref().map(|(mask, overlay)| {
                let painted = overlay.paint(mask, &check.report.findings);
                let image = image::DynamicImage::ImageRgb8(painted);
                // Whole overlay pixels per texel, so a texel stays a square.
                let scale = (512 / mask.width.max(mask.height).max(1)).clamp(1, 8);
                let big = image.resize_exact(
                    mask.width * scale,
                    mask.height * scale,
                    image::imageops::FilterType::Nearest,
                );
                TextureOverlay::from_rgb(
                    big.width(),
                    big.height(),
                    big.to_rgb8().as_raw(),
                    mask.width,
                )
            });
            Some((check.report, overlay))
        }
        Err(LinesError::NoLineTexture { .. }) => {
            checked.page.notes.push(
                "lines check: no material names a line texture, so there is nothing to check."
                    .into(),
            );
            None
        }
        Err(error) => {
            checked
                .page
                .notes
                .push(format!("lines check could not run: {error}"));
            checked.incomplete = true;
            None
        }
    };
    let mut textures = Vec::new();
    for (texture, preset_name) in textures_to_check(scene, profile) {
        match check_one_texture(scene, texture, preset_name, profile, filter) {
            Ok(done) => textures.push(done),
            Err(error) => {
                checked
                    .page
                    .notes
                    .push(format!("texcheck could not run: {error:#}"));
                checked.incomplete = true;
            }
        }
    }
    let on_model = |overlay| Pictured {
        on_model: true,
        overlay,
    };
    checked.add("lint", lint, docs(cel_lint::RULES), on_model(None));
    if let Some((lines, overlay)) = lines.take() {
        checked.add(
            "lines check",
            lines,
            docs(cel_lines::RULES),
            on_model(overlay),
        );
    }
    for (report, overlay, preset) in textures {
        let pictured = Pictured {
            on_model: false,
            overlay: Some(overlay),
        };
        checked.add(
            &format!("texcheck (preset {preset})"),
            report,
            docs(cel_texpack::RULES),
            pictured,
        );
    }
    Ok(checked)
}

/// Texchecks one texture of the model: its report (named by where the
/// texture is) and its overlay.
fn check_one_texture(
    scene: &Scene,
    texture: &CelTexture,
    preset_name: &'static str,
    profile: &Profile,
    filter: &FilterOptions,
) -> Result<(Report, TextureOverlay, &'static str)> {
    let preset = Preset::resolve(preset_name).map_err(|e| anyhow!(e))?;
    let (label, bytes) = scene.cel_texture_bytes(texture).map_err(|e| anyhow!(e))?;
    let decoded =
        decode_image(&bytes, Path::new(&label), ReadLimits::default()).map_err(|e| anyhow!(e))?;
    let (mut report, marks) = check_texture(CheckInput {
        decoded: &decoded,
        preset: &preset,
        profile,
        uri: &label,
    });
    filter.apply(&mut report);
    let pixels = texture_overlay(&decoded.raster, &preset, &marks);
    let overlay = TextureOverlay::from_rgb(
        pixels.width,
        pixels.height,
        &pixels.bytes,
        decoded.raster.width(),
    );
    Ok((report, overlay, preset_name))
}
