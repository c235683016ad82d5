//! The `lines` stage: the sample's line texture from `lines.json` (compared
//! with the committed `textures/ilm_lines.png`), strips from `curves.json`,
//! and the check of the clean sample's layout with an overlay.

use std::path::PathBuf;

use anyhow::{anyhow, bail, Result};
use cel_lines::{LineMask, MaskOptions, RULES};
use cel_profile::Profile;
use cel_report::render::{render, Format};
use cel_report::FilterOptions;

use super::DemoPaths;
use crate::commands::lines::{build_strips, check_file, generate_file, write_overlay};
use crate::common;

fn need(path: PathBuf) -> Result<PathBuf> {
    if path.exists() {
        Ok(path)
    } else {
        bail!(
            "{}: missing from the bundled samples (run the sample generator first)",
            path.display()
        )
    }
}

/// The stage.
pub fn stage(paths: &DemoPaths) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let spec = need(paths.samples.join("lines.json"))?;
    let mask = generate_file(&spec)?;
    let out = paths.output("ilm_lines.png");
    common::write_atomic(&out, &mask.png_bytes())?;
    written.push(out);
    let committed = need(paths.samples.join("textures/ilm_lines.png"))?;
    let meter = cel_scene::MemoryBudget::default().meter();
    let reference = LineMask::read(&committed, 0, &meter).map_err(|e| anyhow!(e))?;
    let differing = mask.texels_differing_in_8_bits(&reference);
    if differing == 0 {
        info!(
            "lines texture: {} matches {}",
            spec.display(),
            committed.display()
        );
    } else {
        info!(
            "lines texture: {differing} texel(s) of {} differ from {}",
            spec.display(),
            committed.display()
        );
    }
    let profile = Profile::ggxrd();
    let strips = paths.output("strips.gltf");
    // A refused curve file is reported and the stage goes on to the layout check.
    let curves = need(paths.samples.join("curves.json"))?;
    let root = paths.loader.root_for(&curves);
    match build_strips(&curves, &strips, &profile, &root) {
        Ok(built) => {
            info!(
                "lines strip: {} mesh(es), {} segment(s) in all",
                built.summary.len(),
                built.summary.iter().map(|s| s.segments).sum::<usize>()
            );
            written.push(strips.clone());
            written.push(strips.with_extension("bin"));
        }
        Err(error) => log!("lines strip: refused: {error:#}"),
    }
    let sample = need(paths.clean_sample())?;
    let checked = check_file(
        &paths.loader,
        &sample,
        &profile,
        &MaskOptions::default(),
        &FilterOptions::default(),
    )?;
    let reports = std::slice::from_ref(&checked.report);
    for (format, ext) in [(Format::Json, "json"), (Format::Human, "txt")] {
        let out = paths.output(&format!("character.lines.{ext}"));
        common::write_atomic(
            &out,
            render(format, reports, RULES, "celkit lines check", false).as_bytes(),
        )?;
        written.push(out);
    }
    let out = paths.output("character.lines-overlay.png");
    if write_overlay(&out, &checked)? {
        written.push(out);
    }
    let c = checked.report.counts();
    info!(
        "lines check {}: {} error(s), {} warning(s), {} info(s)",
        sample.display(),
        c.errors,
        c.warnings,
        c.infos
    );
    Ok(written)
}
