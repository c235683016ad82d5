//! `celkit`: the command-line interface. Glue only: it parses flags, expands
//! inputs, runs the library crates in parallel, prints, and picks exit codes
//! (0 clean, 1 findings at error level, 2 could not run).
//!
//! Output goes through `common::emit` (stdout) and `log!` (stderr), never
//! `println!`/`eprintln!`, which panic when the reader has gone away
//! (`celkit lint … 2>&1 | head`): a closed stream ends a run quietly.
#![warn(clippy::print_stdout, clippy::print_stderr)]

/// A line on stderr, like `eprintln!`, but dropped without a panic when
/// stderr is closed, and printed above a progress bar. For errors and
/// warnings: shown even under `-q`.
macro_rules! log {
    ($($arg:tt)*) => {
        $crate::progress::line(format_args!($($arg)*))
    };
}

/// A line of information on stderr ("wrote …", notes, the summary):
/// silent under `-q`.
macro_rules! info {
    ($($arg:tt)*) => {
        if !$crate::global::quiet() {
            $crate::progress::line(format_args!($($arg)*))
        }
    };
}

/// A detail on stderr shown only under `-v`.
macro_rules! verbose {
    ($($arg:tt)*) => {
        if $crate::global::verbose() {
            $crate::progress::line(format_args!($($arg)*))
        }
    };
}

mod batch_outputs;
mod cache;
mod checker;
mod commands;
mod common;
mod demo;
mod depfile;
mod global;
mod guard;
mod invocation;
mod limits;
mod models;
mod progress;
mod project;
mod version;
mod walk;

use std::process::ExitCode;

use clap::{ArgAction, CommandFactory, FromArgMatches, Parser, Subcommand};

/// Tools for cel-shaded (anime-style, Guilty Gear Xrd) 3D game assets.
// The version flag is declared here rather than by clap, so that
// `--version --format json` can describe the build.
#[derive(Parser)]
#[command(
    name = "celkit",
    version,
    about,
    long_about = None,
    disable_version_flag = true,
    arg_required_else_help = true
)]
pub struct Cli {
    /// Print the version (`--format json`: version, git commit, build
    /// profile and the hash of every built-in profile and preset).
    #[arg(short = 'V', long, action = ArgAction::SetTrue)]
    version: bool,
    /// The format of `--version`.
    #[arg(long, value_enum, requires = "version", default_value = "human")]
    format: version::VersionFormat,
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    global: global::GlobalArgs,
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
    /// Print the effective settings (celkit.toml, flags, defaults) and where each came from.
    Config(commands::config::Args),
    /// Print a shell completion script: bash, zsh, fish, powershell or elvish.
    Completions(commands::shell::CompletionsArgs),
    /// Print the man page (roff), or write one page per command with --out-dir.
    Man(commands::shell::ManArgs),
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
    let definition = Cli::command();
    let matches = definition.clone().get_matches();
    let mut cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    let command = match cli.command {
        _ if cli.version => return exit_code(version::run(cli.format)),
        Some(command) => command,
        None => Cli::command()
            .error(
                clap::error::ErrorKind::MissingSubcommand,
                "a command is required (see `celkit --help`)",
            )
            .exit(),
    };
    // The demo shows the bundled samples as they are, whatever project it runs in.
    if matches!(
        command,
        Command::Demo(_) | Command::Lines(LinesCommand::DemoStage(_))
    ) {
        cli.global.no_config = true;
    }
    global::init(cli.global);
    invocation::set(invocation::Invocation::from_matches(&definition, &matches));
    finish(exit_code(run(command)))
}

/// The exit code of a run: its own, or 2 with the error on stderr.
fn exit_code(result: anyhow::Result<ExitCode>) -> ExitCode {
    match result {
        Ok(code) => code,
        Err(error) => {
            log!("celkit: error: {error:#}");
            ExitCode::from(common::EXIT_CANNOT_RUN)
        }
    }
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
        Command::Config(args) => commands::config::run(args),
        Command::Completions(args) => commands::shell::completions::<Cli>(args),
        Command::Man(args) => commands::shell::man::<Cli>(args),
        Command::Ninja(args) => commands::ninja::run(args),
    }
}
