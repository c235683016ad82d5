//! The `bake` stage: bake outline normals and repair sRGB on the mistakes
//! sample, lint again, and print which findings went away.

use std::collections::BTreeSet;
use std::path::PathBuf;

use anyhow::Result;
use cel_profile::Profile;
use cel_report::{FilterOptions, Report};

use super::lint::{lint_and_write, summary_line};
use super::DemoPaths;
use crate::commands::bake::{fix_srgb, outline_normals};
use crate::commands::lint::lint_file;

/// The stage.
pub fn stage(paths: &DemoPaths) -> Result<Vec<PathBuf>> {
    let input = paths.mistakes_sample();
    let profile = Profile::ggxrd();
    let before = lint_file(&paths.loader, &input, &profile, &FilterOptions::default())?;
    let outlined = paths.output("character_mistakes_outline.gltf");
    outline_normals(&paths.loader, &input, &outlined, &profile)?;
    let baked = paths.output("character_mistakes_baked.gltf");
    for line in fix_srgb(&paths.loader, &outlined, &baked, None)?.lines() {
        info!("bake fix-srgb: converted {line}");
    }
    let (after, mut written) = lint_and_write(paths, &baked)?;
    info!("before bake: {}", summary_line(&before));
    info!("after bake:  {}", summary_line(&after));
    let codes =
        |r: &Report| -> BTreeSet<String> { r.findings.iter().map(|f| f.code.clone()).collect() };
    let gone: Vec<String> = codes(&before).difference(&codes(&after)).cloned().collect();
    info!("gone after bake: {}", gone.join(", "));
    written.insert(0, outlined);
    written.insert(1, baked);
    Ok(written)
}
