//! `celkit`: the command-line interface. Glue only: it parses flags, expands
//! inputs, runs the library crates in parallel, prints, and picks exit codes
//! (0 clean, 1 findings at error level, 2 could not run).
//!
//! Output goes through `common::emit` (stdout) and `log!` (stderr), never
//! `println!`/`eprintln!`, which panic when the reader has gone away
//! (`celkit lint … 2>&1 | head`): a closed stream ends a run quietly.
#![warn(clippy::print_stdout, clippy::print_stderr)]

/// A line on stderr, like `eprintln!`, but dropped without a panic when
/// stderr is closed.
macro_rules! log {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

mod batch_outputs;
mod cache;
mod checker;
mod commands;
mod common;
mod demo;
mod depfile;
mod guard;
mod invocation;
mod limits;
mod models;
mod progress;

use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

/// Tools for cel-shaded (anime-style, Guilty Gear Xrd) 3D game assets.
#[derive(Parser)]
#[command(name = "celkit", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run every stage on the bundled sample, writing into ./celkit-demo/.
    Demo(demo::Args),
    /// Describe glTF assets: meshes, attributes and formats, materials, extensions.
    Info(commands::info::Args),
    /// Check vertex-colour conventions and outline geometry.
    Lint(commands::lint::Args),
    /// Write fixes and derived data back into a glTF.
    #[command(subcommand)]
    Bake(commands::bake::Command),
    /// Pack separate maps into a channel-packed texture (ilm, ORM, …).
    Pack(commands::texture::PackArgs),
    /// Split a channel-packed texture into one greyscale PNG per channel.
    Unpack(commands::texture::UnpackArgs),
    /// Check a channel-packed texture against its preset.
    Texcheck(commands::texture::TexcheckArgs),
    /// SSS shadow-tint textures.
    #[command(subcommand)]
    Sss(commands::texture::SssCommand),
    /// Motomura line textures, UV strips, and UV-layout checks.
    #[command(subcommand)]
    Lines(LinesCommand),
    /// Render a preview on the CPU: toon shading, outlines, inner lines, debug views.
    Render(Box<commands::render::Args>),
    /// One self-contained HTML page of every check's findings, with pictures of where.
    Report(Box<commands::report::Args>),
    /// Write a ninja build file that lints, bakes, renders and packs a tree of assets.
    Ninja(commands::ninja::Args),
}

/// `celkit lines`: the line commands, and the demo's `lines` stage alone.
#[derive(Subcommand)]
enum LinesCommand {
    #[command(flatten)]
    Lines(Box<commands::lines::Command>),
    /// Run only the `celkit demo` stage of `lines` on a samples folder.
    #[command(hide = true)]
    DemoStage(demo::StageArgs),
}

fn main() -> ExitCode {
    let command = Cli::command();
    let matches = command.clone().get_matches();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    invocation::set(invocation::Invocation::from_matches(&command, &matches));
    let code = match run(cli.command) {
        Ok(code) => code,
        Err(error) => {
            log!("celkit: error: {error:#}");
            ExitCode::from(common::EXIT_CANNOT_RUN)
        }
    };
    finish(code)
}

/// Writes the depfile of a run that finished (exit 0 or 1), removes a
/// stale one otherwise, and gives the exit code.
fn finish(code: ExitCode) -> ExitCode {
    let Some(path) = &invocation::current().depfile else {
        return code;
    };
    if code == ExitCode::from(common::EXIT_CANNOT_RUN) {
        depfile::remove_stale(path);
        return code;
    }
    match depfile::write(path) {
        Ok(()) => code,
        Err(error) => {
            log!("celkit: error: {error:#}");
            depfile::remove_stale(path);
            ExitCode::from(common::EXIT_CANNOT_RUN)
        }
    }
}

fn run(command: Command) -> anyhow::Result<ExitCode> {
    match command {
        Command::Demo(args) => demo::run(args),
        Command::Info(args) => commands::info::run(args),
        Command::Lint(args) => commands::lint::run(args),
        Command::Bake(cmd) => commands::bake::run(cmd),
        Command::Pack(args) => commands::texture::pack(args),
        Command::Unpack(args) => commands::texture::unpack(args),
        Command::Texcheck(args) => commands::texture::texcheck(args),
        Command::Sss(cmd) => commands::texture::sss(cmd),
        Command::Lines(LinesCommand::Lines(cmd)) => commands::lines::run(*cmd),
        Command::Lines(LinesCommand::DemoStage(args)) => demo::run_lines_stage(args),
        Command::Render(args) => commands::render::run(*args),
        Command::Report(args) => commands::report::run(*args),
        Command::Ninja(args) => commands::ninja::run(args),
    }
}
