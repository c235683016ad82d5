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
    /// For each check of the page, the overlay of its texture (texcheck
    /// checks only) and how many overlay pixels a texel spans.
    pub overlays: Vec<Option<(Image, f32)>>,
    /// A checker could not run (an unreadable texture): exit code 2.
    pub incomplete: bool,
}

impl CheckedModel {
    fn add(&mut self, checker: &str, report: Report, rules: Vec<Rule>) {
        self.page.checks.push(Checked::owning(
            checker,
            Cow::Owned(report),
            Cow::Owned(rules),
        ));
        self.overlays.push(None);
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
        overlays: Vec::new(),
        incomplete: false,
        scene,
    };
    let scene = &checked.scene;
    let mut lint = cel_lint::lint_scene(scene, profile, &uri);
    filter.apply(&mut lint);
    let mut lines = match check_scene(scene, profile, &MaskOptions::default(), &uri) {
        Ok(check) => Some(check.report),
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
    checked.add("lint", lint, docs(cel_lint::RULES));
    if let Some(lines) = lines.take() {
        checked.add("lines check", lines, docs(cel_lines::RULES));
    }
    for (report, overlay, preset) in textures {
        checked.add(
            &format!("texcheck (preset {preset})"),
            report,
            docs(cel_texpack::RULES),
        );
        *checked.overlays.last_mut().expect("just added") = Some(overlay);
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
) -> Result<(Report, (Image, f32), &'static str)> {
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
    let scale = pixels.width as f32 / decoded.raster.width().max(1) as f32;
    let rgba = pixels
        .bytes
        .chunks_exact(3)
        .flat_map(|c| [c[0], c[1], c[2], 255])
        .collect();
    let overlay = Image {
        width: pixels.width,
        height: pixels.height,
        rgba,
    };
    Ok((report, (overlay, scale), preset_name))
}
