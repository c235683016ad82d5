//! The flags every command takes (`--config`, `--no-config`, `--color`,
//! `-q`, `-v`, and how folders are walked), kept once per process: a
//! celkit process runs one command.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::OnceLock;

/// `--color`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ColorWhen {
    /// On a terminal, unless `NO_COLOR` is set (or `CLICOLOR=0`);
    /// `CLICOLOR_FORCE` colours off a terminal too.
    #[default]
    Auto,
    /// Always colour the report on stdout.
    Always,
    /// Never colour.
    Never,
}

/// The flags of every command.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct GlobalArgs {
    /// Read this config file instead of looking for celkit.toml (also
    /// `CELKIT_CONFIG=FILE`).
    #[arg(long, global = true, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Read no config file, found or named by `CELKIT_CONFIG`.
    #[arg(long, global = true, conflicts_with = "config")]
    pub no_config: bool,
    /// Colour the human report: auto, always, never.
    #[arg(
        long,
        global = true,
        value_enum,
        value_name = "WHEN",
        default_value = "auto"
    )]
    pub color: ColorWhen,
    /// Only errors and warnings on stderr: no progress, no "wrote …", no summary.
    #[arg(short, long, global = true, conflicts_with = "verbose")]
    pub quiet: bool,
    /// More on stderr: the config in use, and the files its globs leave out.
    #[arg(short, long, global = true)]
    pub verbose: bool,
    /// Walk folders without reading .gitignore, .ignore or .git/info/exclude.
    #[arg(long, global = true)]
    pub no_ignore: bool,
    /// Walk hidden files and folders too (names starting with a dot).
    #[arg(long, global = true)]
    pub hidden: bool,
    /// Follow symlinks to folders when walking (a loop is reported and skipped).
    #[arg(short = 'L', long = "follow", global = true)]
    pub follow: bool,
}

/// Which config file a run reads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ConfigChoice {
    /// The nearest celkit.toml at or above the working directory.
    Discover,
    /// This file, named by `--config` or `CELKIT_CONFIG=`.
    File {
        /// The file.
        path: PathBuf,
        /// Who named it, for messages.
        named_by: &'static str,
    },
    /// None (`--no-config`, and `celkit demo`).
    None,
}

static GLOBAL: OnceLock<GlobalArgs> = OnceLock::new();

/// Keeps the run's global flags; the first call wins.
pub fn init(args: GlobalArgs) {
    let _ = GLOBAL.set(args);
}

fn get() -> &'static GlobalArgs {
    GLOBAL.get_or_init(GlobalArgs::default)
}

/// Which config file to read.
pub fn config_choice() -> ConfigChoice {
    let args = get();
    if args.no_config {
        return ConfigChoice::None;
    }
    if let Some(file) = &args.config {
        return ConfigChoice::File {
            path: file.clone(),
            named_by: "--config ",
        };
    }
    match std::env::var_os("CELKIT_CONFIG").filter(|v| !v.is_empty()) {
        Some(file) => ConfigChoice::File {
            path: PathBuf::from(file),
            named_by: "CELKIT_CONFIG=",
        },
        None => ConfigChoice::Discover,
    }
}

/// `-q`: only errors and warnings on stderr.
pub fn quiet() -> bool {
    get().quiet
}

/// `-v`: more on stderr.
pub fn verbose() -> bool {
    get().verbose
}

/// How folders are walked: `--no-ignore`, `--hidden`, `-L`.
pub fn walk_flags() -> (bool, bool, bool) {
    let a = get();
    (a.no_ignore, a.hidden, a.follow)
}

fn env_set(name: &str) -> Option<String> {
    std::env::var(name).ok().filter(|v| !v.is_empty())
}

/// Whether the human report on stdout is coloured: `--color always|never`,
/// else (auto) never with `NO_COLOR` or `CLICOLOR=0`, always with
/// `CLICOLOR_FORCE` (not `0`), else when stdout is a terminal, in the order
/// of the `anstream` crate that colours clap's help.
pub fn use_color_stdout() -> bool {
    match get().color {
        ColorWhen::Always => true,
        ColorWhen::Never => false,
        ColorWhen::Auto => {
            if env_set("NO_COLOR").is_some() {
                false
            } else if env_set("CLICOLOR_FORCE").is_some_and(|v| v != "0") {
                true
            } else if env_set("CLICOLOR").is_some_and(|v| v == "0") {
                false
            } else {
                std::io::stdout().is_terminal()
            }
        }
    }
}
