//! `celkit render`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};

use super::demo::DemoContext;

/// `celkit render` arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Input files.
    paths: Vec<PathBuf>,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let _ = args.paths;
    bail!("`celkit render` is not available yet")
}

/// The demo stage.
pub fn demo(_ctx: &DemoContext) -> Result<Vec<PathBuf>> {
    Ok(Vec::new())
}
