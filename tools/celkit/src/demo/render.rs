//! The `render` stage: the clean sample shaded and as an 8-view sheet (4
//! samples a pixel), and every debug view of the mistakes sample with the
//! lint's findings (from the report the lint stage wrote, else from linting
//! it here), at one sample a pixel.

use std::path::PathBuf;

use anyhow::Result;
use cel_preview::{DebugView, RenderOptions};
use cel_profile::Profile;

use super::DemoPaths;
use crate::commands::render::{render_one, Findings, Frames};

/// The lint's JSON report for the mistakes sample, if the lint stage wrote one.
fn lint_report(paths: &DemoPaths) -> Option<PathBuf> {
    let exact = paths.output("character_mistakes.lint.json");
    if exact.is_file() {
        return Some(exact);
    }
    let mut candidates: Vec<PathBuf> = std::fs::read_dir(&paths.out)
        .ok()?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            name.ends_with(".json") && name.contains("mistakes") && !name.contains("sarif")
        })
        .collect();
    candidates.sort();
    candidates.into_iter().next()
}

/// The stage.
pub fn stage(paths: &DemoPaths) -> Result<Vec<PathBuf>> {
    let profile = Profile::ggxrd();
    let options = RenderOptions {
        width: 512,
        height: 512,
        ..RenderOptions::default()
    };
    let frames = |options, views, sheet| Frames {
        options,
        views,
        sheet,
        light_given: false,
        rows_done: &|_| {},
    };
    let mut written = render_one(
        &paths.loader.load(&paths.clean_sample())?,
        &paths.output("render_character.png"),
        &profile,
        &frames(&options, &[None], None),
        Findings::None,
    )?;
    let small = RenderOptions {
        width: 256,
        height: 256,
        ..options.clone()
    };
    written.extend(render_one(
        &paths.loader.load(&paths.clean_sample())?,
        &paths.output("render_character_sheet.png"),
        &profile,
        &frames(&small, &[None], Some(8)),
        Findings::None,
    )?);
    let report = lint_report(paths);
    let findings = match &report {
        Some(r) => {
            info!("render: painting the findings of {}", r.display());
            Findings::Report(r)
        }
        None => {
            info!(
                "render: no lint report in {}; linting the sample here",
                paths.out.display()
            );
            Findings::Lint
        }
    };
    let views: Vec<_> = DebugView::ALL.into_iter().map(Some).collect();
    // The thirteen debug views are data pictures: one sample a pixel keeps
    // the demo under a second (they are three quarters of its samples).
    let debug = RenderOptions {
        ssaa: 1,
        ..options.clone()
    };
    written.extend(render_one(
        &paths.loader.load(&paths.mistakes_sample())?,
        &paths.output("render_mistakes.png"),
        &profile,
        &frames(&debug, &views, None),
        findings,
    )?);
    Ok(written)
}
