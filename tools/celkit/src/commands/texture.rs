//! `celkit pack`, `unpack`, `texcheck` and `sss`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};

use super::demo::DemoContext;

/// `celkit pack` arguments.
#[derive(clap::Args)]
pub struct PackArgs {}
/// `celkit unpack` arguments.
#[derive(clap::Args)]
pub struct UnpackArgs {}
/// `celkit texcheck` arguments.
#[derive(clap::Args)]
pub struct TexcheckArgs {}
/// `celkit sss` subcommands.
#[derive(clap::Subcommand)]
pub enum SssCommand {
    /// Placeholder.
    Todo,
}

/// `celkit pack`.
pub fn pack(_args: PackArgs) -> Result<ExitCode> {
    bail!("not available yet")
}
/// `celkit unpack`.
pub fn unpack(_args: UnpackArgs) -> Result<ExitCode> {
    bail!("not available yet")
}
/// `celkit texcheck`.
pub fn texcheck(_args: TexcheckArgs) -> Result<ExitCode> {
    bail!("not available yet")
}
/// `celkit sss`.
pub fn sss(_cmd: SssCommand) -> Result<ExitCode> {
    bail!("not available yet")
}

/// The demo stage.
pub fn demo(_ctx: &DemoContext) -> Result<Vec<PathBuf>> {
    Ok(Vec::new())
}
