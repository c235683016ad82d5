//! The `info` stage: the clean sample's description as `info.json` (the
//! document `celkit info --format json` prints) and `info.txt`.

use std::path::PathBuf;

use anyhow::Result;

use super::DemoPaths;
use crate::commands::info::{describe, document, human};
use crate::common::write_atomic;

/// The stage.
pub fn stage(paths: &DemoPaths) -> Result<Vec<PathBuf>> {
    let scene = paths.loader.load(&paths.clean_sample())?;
    let d = describe(&scene);
    let json_path = paths.output("info.json");
    let text_path = paths.output("info.txt");
    write_atomic(
        &json_path,
        format!(
            "{}\n",
            serde_json::to_string_pretty(&document(vec![d.clone()]))?
        )
        .as_bytes(),
    )?;
    write_atomic(&text_path, human(&d).as_bytes())?;
    Ok(vec![json_path, text_path])
}
