//! `celkit lines`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};

use super::demo::DemoContext;

/// `celkit lines` subcommands.
#[derive(clap::Subcommand)]
pub enum Command {
    /// Placeholder.
    Todo,
}

/// Runs the command.
pub fn run(_cmd: Command) -> Result<ExitCode> {
    bail!("`celkit lines` is not available yet")
}

/// The demo stage.
pub fn demo(_ctx: &DemoContext) -> Result<Vec<PathBuf>> {
    Ok(Vec::new())
}
