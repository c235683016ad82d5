//! The `report` stage: one HTML page of both samples (`report.html`),
//! every checker's findings with their pictures, as `celkit report` writes it.

use std::path::PathBuf;

use anyhow::Result;
use cel_profile::Profile;
use cel_report::FilterOptions;

use super::DemoPaths;
use crate::commands::report::{render_page, report_model, PictureSizes};
use crate::common;

/// The stage.
pub fn stage(paths: &DemoPaths) -> Result<Vec<PathBuf>> {
    let profile = Profile::ggxrd();
    let sizes = PictureSizes::new(800, 4)?;
    let models = [paths.clean_sample(), paths.mistakes_sample()];
    let pages = models
        .iter()
        .map(|model| {
            report_model(
                &paths.loader,
                model,
                &profile,
                &FilterOptions::default(),
                &sizes,
            )
        })
        .collect();
    let out = paths.output("report.html");
    common::write_atomic(&out, render_page(&models, pages).as_bytes())?;
    info!("report: {} (both samples, with pictures)", out.display());
    Ok(vec![out])
}
