//! `celkit.toml`, the project configuration: found by walking up from the
//! working directory ([`discover`]), parsed into a typed schema that
//! refuses unknown keys, naming the file, line and key ([`Config::load`]),
//! and resolved into the [`Settings`] one file gets, every value with the
//! [`Source`] it came from: a flag (applied by the caller with
//! [`Sourced::or_flag`]) over the `[[override]]`s whose globs match the file
//! (relative to the config's folder, later ones winning) over the top level
//! over the built-in default.
//!
//! ```
//! let text = "profile = \"ggxrd\"\n\n[[override]]\npaths = [\"props/**\"]\nprofile = \"ggxrd-scaled\"\n";
//! let config = cel_config::Config::from_text(std::path::Path::new("/p/celkit.toml"), text).unwrap();
//! let prop = config.settings_for(std::path::Path::new("/p/props/crate.gltf"));
//! assert_eq!(prop.profile.value, "ggxrd-scaled");
//! assert_eq!(prop.profile.source.to_string(), "/p/celkit.toml:5");
//! assert_eq!(config.settings_for(std::path::Path::new("/p/hero.gltf")).profile.value, "ggxrd");
//! ```

mod config;
mod discover;
mod error;
mod paths;
mod schema;
mod settings;
mod source;

pub use config::Config;
pub use discover::{discover, FILE_NAME};
pub use error::ConfigError;
pub use paths::lexical_absolute;
pub use settings::{
    Entry, PackSettings, RenderSettings, ReportSettings, RuleSettings, Settings, Value,
};
pub use source::{Source, Sourced};

#[cfg(test)]
mod tests;
