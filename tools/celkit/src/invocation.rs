//! What this process was asked to do, as build systems and the cache need
//! it: the command's name (`render`, `bake outline-normals`), the options
//! that decide its outputs (for cache keys), and the `--depfile` and
//! `--cache` flags every command that writes an output takes. Read once
//! from clap's matches in `main`; a celkit process runs one command.

use std::path::PathBuf;
use std::sync::OnceLock;

use clap::{ArgMatches, Command};

/// `--depfile` and `--cache`, taken by every command that writes an output.
#[derive(clap::Args, Clone, Debug, Default)]
#[allow(dead_code)] // read through clap's matches, by `Invocation::from_matches`
pub struct BuildArgs {
    /// Write a Makefile-style depfile here when the run finishes (exit 0 or
    /// 1): the outputs written, then every file read (models, their
    /// buffers and textures, profile, preset), for make and ninja. Removed
    /// when the run cannot finish (exit 2).
    #[arg(long, value_name = "FILE")]
    pub depfile: Option<PathBuf>,
    /// A content-addressed cache folder: a run (each model of a batch)
    /// whose inputs, options and celkit build are unchanged restores its
    /// outputs from here instead of running again.
    #[arg(long, value_name = "DIR")]
    pub cache: Option<PathBuf>,
}

/// Flags that never change what a run writes: they are left out of cache
/// keys. (Which config a run reads is keyed by the config's bytes, not by
/// how it was named; `-q` and `-v` only change what a hit replays on stderr.)
const NOT_OUTPUT: &[&str] = &[
    "jobs",
    "cache",
    "depfile",
    "config",
    "no_config",
    "quiet",
    "verbose",
];

/// The command of this process and its options.
#[derive(Debug, Clone, Default)]
pub struct Invocation {
    /// The subcommand path, `render` or `bake outline-normals`.
    pub command: String,
    /// Every argument that may change the output, by clap id, sorted, with
    /// its values as given (defaults included, so a default spelled out
    /// keys as the default left out).
    pub options: Vec<(String, Vec<String>)>,
    /// `--depfile`, when given.
    pub depfile: Option<PathBuf>,
    /// `--cache`, when given.
    pub cache: Option<PathBuf>,
}

impl Invocation {
    /// Reads the invocation from the command line `command` parsed into `matches`.
    pub fn from_matches(command: &Command, matches: &ArgMatches) -> Invocation {
        let mut names = Vec::new();
        let (mut m, mut c) = (matches, command);
        while let Some((name, sub)) = m.subcommand() {
            names.push(name.to_string());
            m = sub;
            c = c.find_subcommand(name).unwrap_or(c);
        }
        // Arguments only: the ids of groups (one per flattened struct) hold
        // the names of the arguments given, not values.
        let is_argument = |id: &str| c.get_arguments().any(|a| a.get_id() == id);
        let mut options: Vec<(String, Vec<String>)> = m
            .ids()
            .map(|id| id.as_str())
            .filter(|id| is_argument(id) && !NOT_OUTPUT.contains(id))
            .filter_map(|id| {
                let raw = m.try_get_raw(id).ok()??;
                let values = raw.map(|v| v.to_string_lossy().into_owned()).collect();
                Some((id.to_string(), values))
            })
            .collect();
        options.sort();
        let path = |id: &str| m.try_get_one::<PathBuf>(id).ok().flatten().cloned();
        Invocation {
            command: names.join(" "),
            options,
            depfile: path("depfile"),
            cache: path("cache"),
        }
    }

    /// The options without those named in `skip` (the inputs of a batch,
    /// whose units are keyed one by one).
    pub fn options_without<'a>(
        &'a self,
        skip: &'a [&str],
    ) -> impl Iterator<Item = &'a (String, Vec<String>)> + 'a {
        self.options
            .iter()
            .filter(move |(id, _)| !skip.contains(&id.as_str()))
    }
}

static CURRENT: OnceLock<Invocation> = OnceLock::new();

/// Records the invocation of this process (once, in `main`).
pub fn set(invocation: Invocation) {
    let _ = CURRENT.set(invocation);
}

/// This process's invocation (empty when `main` did not set one, as in
/// unit tests).
pub fn current() -> &'static Invocation {
    CURRENT.get_or_init(Invocation::default)
}

/// The cache folder of this run: `--cache`, else celkit.toml's `cache`
/// (relative to the config's folder).
pub fn cache_dir() -> Option<PathBuf> {
    current().cache.clone().or_else(|| {
        crate::project::config()
            .ok()
            .flatten()
            .and_then(cel_config::Config::cache_dir)
    })
}
