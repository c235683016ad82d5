//! Where a setting's value came from: a command-line flag, a line of a
//! config file, or the built-in default.

use std::fmt;
use std::path::{Path, PathBuf};

/// The origin of one effective setting.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source {
    /// Given on the command line.
    Flag,
    /// Written in a config file, at a 1-based line.
    File {
        /// The config file (absolute).
        path: PathBuf,
        /// The line of the value.
        line: usize,
    },
    /// Nobody set it.
    Default,
}

impl Source {
    /// The folder a relative path written here is relative to: the config
    /// file's folder, or `None` (the working directory) for a flag or default.
    pub fn base_dir(&self) -> Option<&Path> {
        match self {
            Source::File { path, .. } => path.parent(),
            _ => None,
        }
    }
}

impl fmt::Display for Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Source::Flag => f.write_str("flag"),
            Source::File { path, line } => write!(f, "{}:{line}", path.display()),
            Source::Default => f.write_str("default"),
        }
    }
}

/// A value and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Sourced<T> {
    /// The value.
    pub value: T,
    /// Its origin.
    pub source: Source,
}

impl<T> Sourced<T> {
    /// A built-in default.
    pub fn default_value(value: T) -> Sourced<T> {
        Sourced {
            value,
            source: Source::Default,
        }
    }

    /// This value, or the flag's when the flag was given.
    pub fn or_flag(self, flag: Option<T>) -> Sourced<T> {
        match flag {
            Some(value) => Sourced {
                value,
                source: Source::Flag,
            },
            None => self,
        }
    }

    /// Who to blame in an error about the value: `flag` (`--size`) for a
    /// flag or a default, `FILE:LINE: key` for a config file.
    pub fn blame(&self, flag: &str, key: &str) -> String {
        match &self.source {
            Source::File { .. } => format!("{}: {key}", self.source),
            _ => flag.to_string(),
        }
    }
}

impl Sourced<String> {
    /// The value read as a path: relative to the config file's folder when
    /// it came from one, else as written (relative to the working directory).
    pub fn as_path(&self) -> PathBuf {
        match self.source.base_dir() {
            Some(dir) => dir.join(&self.value),
            None => PathBuf::from(&self.value),
        }
    }
}
