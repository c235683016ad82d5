//! `celkit completions SHELL` and `celkit man`: the shell completion
//! scripts (`clap_complete`) and man pages (`clap_mangen`) of the command
//! line as it is, to stdout or into a folder.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::CommandFactory;
use clap_complete::{Generator, Shell};

use crate::common;

/// `celkit completions` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit completions bash > ~/.local/share/bash-completion/completions/celkit
  celkit completions zsh --out-dir ~/.zfunc        # writes ~/.zfunc/_celkit
  celkit completions fish > ~/.config/fish/completions/celkit.fish")]
pub struct CompletionsArgs {
    /// The shell: bash, zsh, fish, powershell or elvish.
    #[arg(value_enum)]
    shell: Shell,
    /// Write the script into this folder, under the shell's file name, instead of stdout.
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
}

/// `celkit man` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit man | man -l -
  celkit man --out-dir ~/.local/share/man/man1     # celkit.1, celkit-lint.1, …")]
pub struct ManArgs {
    /// Write one page per command (celkit.1, celkit-lint.1, …) into this folder.
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
}

/// Prints (or writes) the completion script of `C` for the chosen shell.
pub fn completions<C: CommandFactory>(args: CompletionsArgs) -> Result<ExitCode> {
    let mut cmd = C::command();
    let mut script = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "celkit", &mut script);
    match &args.out_dir {
        Some(dir) => write(&dir.join(args.shell.file_name("celkit")), &script)?,
        None => common::emit(None, &String::from_utf8_lossy(&script))?,
    }
    Ok(ExitCode::SUCCESS)
}

/// Prints the man page of `C`, or writes a page per command into a folder.
pub fn man<C: CommandFactory>(args: ManArgs) -> Result<ExitCode> {
    let mut cmd = C::command().disable_help_subcommand(true);
    cmd.build();
    let Some(dir) = &args.out_dir else {
        common::emit(None, &String::from_utf8_lossy(&page(&cmd)?))?;
        return Ok(ExitCode::SUCCESS);
    };
    let mut pending = vec![cmd];
    while let Some(cmd) = pending.pop() {
        pending.extend(cmd.get_subcommands().filter(|s| !s.is_hide_set()).cloned());
        let name = clap_mangen::Man::new(cmd.clone()).get_filename();
        write(&dir.join(name), &page(&cmd)?)?;
    }
    Ok(ExitCode::SUCCESS)
}

fn page(cmd: &clap::Command) -> Result<Vec<u8>> {
    let mut roff = Vec::new();
    clap_mangen::Man::new(cmd.clone())
        .render(&mut roff)
        .context("cannot render the man page")?;
    Ok(roff)
}

fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    common::write_atomic(path, bytes)?;
    info!("celkit: wrote {}", path.display());
    Ok(())
}
