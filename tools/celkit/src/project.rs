//! The project's `celkit.toml` (`cel-config`) as the commands use it:
//! loaded once per run on first use (found by walking up from the working
//! directory, or `--config`/`CELKIT_CONFIG`, or none under `--no-config`),
//! its rule codes checked against every checker's table, and the settings
//! each input gets, with the command's flags applied over them.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use anyhow::{anyhow, bail, Result};
use cel_config::{Config, RuleSettings, Settings, Source, Sourced};
use cel_profile::Profile;
use cel_report::{FilterOptions, Rule, Severity};

use crate::global::{self, ConfigChoice};
use crate::guard;

static LOADED: OnceLock<Result<Option<Config>, String>> = OnceLock::new();

/// The run's config, if it has one; an error (exit 2) when the file named
/// or found cannot be used.
pub fn config() -> Result<Option<&'static Config>> {
    match LOADED.get_or_init(|| load().map_err(|e| format!("{e:#}"))) {
        Ok(config) => Ok(config.as_ref()),
        Err(message) => Err(anyhow!("{message}")),
    }
}

fn load() -> Result<Option<Config>> {
    let path = match global::config_choice() {
        ConfigChoice::None => return Ok(None),
        ConfigChoice::File { path, named_by } => {
            if !path.is_file() {
                bail!("{named_by}{}: no such file", path.display());
            }
            path
        }
        ConfigChoice::Discover => {
            let here = std::env::current_dir()?;
            match cel_config::discover(&here) {
                Some(path) => path,
                None => {
                    verbose!(
                        "celkit: no {} at or above {} (up to the repository's root)",
                        cel_config::FILE_NAME,
                        here.display()
                    );
                    return Ok(None);
                }
            }
        }
    };
    let config = Config::load(&path)?;
    let rules = crate::commands::report::all_rules();
    let codes: Vec<&str> = rules.iter().map(|r| r.code).collect();
    config.check_rule_codes(&codes)?;
    // No output of the run may replace the config it reads.
    guard::reading(config.path());
    verbose!("celkit: config: {}", config.path().display());
    Ok(Some(config))
}

/// The settings `file` gets from the config (the defaults without one).
pub fn settings_for(file: &Path) -> Result<Settings> {
    Ok(config()?.map_or_else(Settings::default, |c| c.settings_for(file)))
}

/// The settings of the project as a whole (no override applied).
pub fn settings() -> Result<Settings> {
    Ok(config()?.map_or_else(Settings::default, Config::settings))
}

/// `--ignore`, `--only`, `--severity` and `--deny`: the rule flags of the
/// checkers, `celkit report` and `celkit config`.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct RuleArgs {
    /// Rule codes to drop (comma-separated; default: celkit.toml's `rules.ignore`).
    #[arg(long, value_name = "CODES")]
    pub ignore: Vec<String>,
    /// Keep only these rule codes (comma-separated; default: `rules.only`).
    #[arg(long, value_name = "CODES")]
    pub only: Vec<String>,
    /// Change a rule's severity: CODE=error|warning|info|hint (repeatable, comma-separated).
    #[arg(long, value_name = "CODE=LEVEL")]
    pub severity: Vec<String>,
    /// `--deny warnings`: warnings fail the run (exit 1) too.
    #[arg(long, value_name = "warnings", value_parser = ["warnings"])]
    pub deny: Option<String>,
}

impl RuleArgs {
    /// The flags as given.
    pub fn flags(&self) -> RuleFlags<'_> {
        RuleFlags {
            ignore: &self.ignore,
            only: &self.only,
            severity: &self.severity,
            deny: self.deny.is_some(),
        }
    }
}

/// The rule flags of a checker, as given.
#[derive(Debug, Clone, Copy)]
pub struct RuleFlags<'a> {
    /// `--ignore`.
    pub ignore: &'a [String],
    /// `--only`.
    pub only: &'a [String],
    /// `--severity CODE=LEVEL`.
    pub severity: &'a [String],
    /// `--deny warnings`.
    pub deny: bool,
}

impl RuleFlags<'_> {
    /// Checks the flags' codes against `table` (unknown codes are errors).
    pub fn check<C>(&self, table: &[Rule<C>]) -> Result<FilterOptions> {
        FilterOptions::parse(self.ignore, self.only, self.severity, table).map_err(|e| anyhow!(e))
    }

    /// `rules` with the given flags over them; the flags' codes must have
    /// passed [`RuleFlags::check`].
    pub fn apply(&self, rules: &mut RuleSettings) {
        let flagged = |list: &[String]| {
            let codes: Vec<String> = list
                .iter()
                .flat_map(|s| s.split(','))
                .map(|s| s.trim().to_ascii_uppercase())
                .filter(|s| !s.is_empty())
                .collect();
            (!codes.is_empty()).then_some(codes)
        };
        rules.ignore = rules.ignore.clone().or_flag(flagged(self.ignore));
        rules.only = rules.only.clone().or_flag(flagged(self.only));
        for pair in self.severity.iter().flat_map(|s| s.split(',')) {
            if let Some((code, level)) = pair.split_once('=') {
                let level = Sourced {
                    value: level.trim().to_ascii_lowercase(),
                    source: Source::Flag,
                };
                rules
                    .severity
                    .insert(code.trim().to_ascii_uppercase(), level);
            }
        }
        let deny = rules.deny_warnings.clone();
        rules.deny_warnings = deny.or_flag(self.deny.then_some(true));
    }

    /// The filter and `--deny warnings` for `file`: the flags over the
    /// config's rules for it.
    pub fn for_file(&self, file: &Path) -> Result<(FilterOptions, bool)> {
        let mut rules = settings_for(file)?.rules;
        self.apply(&mut rules);
        Ok((filter_of(&rules), rules.deny_warnings.value))
    }
}

/// The findings filter of effective rule settings. Codes of other
/// checkers stay in the sets: they match nothing here, so `only` naming
/// only another checker's codes keeps none of this one's.
pub fn filter_of(rules: &RuleSettings) -> FilterOptions {
    FilterOptions {
        ignore: rules.ignore.value.iter().cloned().collect(),
        only: rules.only.value.iter().cloned().collect(),
        severity: rules
            .severity
            .iter()
            .filter_map(|(code, level)| Some((code.clone(), Severity::parse(&level.value)?)))
            .collect(),
    }
}

/// The profiles of a run, each read once: `--profile` when given, else the
/// one the config gives each file, else `ggxrd`.
pub struct Profiles {
    flag: Option<String>,
    loaded: Mutex<HashMap<PathBuf, Arc<Profile>>>,
}

impl Profiles {
    /// For a command given `--profile flag` (or not); reads every profile
    /// the run may use now, so a bad one stops the run before any file.
    pub fn new(flag: Option<&str>) -> Result<Profiles> {
        let profiles = Profiles {
            flag: flag.map(str::to_string),
            loaded: Mutex::new(HashMap::new()),
        };
        let mut named = vec![settings()?.profile];
        if flag.is_none() {
            named.extend(config()?.into_iter().flat_map(Config::profiles));
        }
        for setting in named {
            profiles.resolve(setting.or_flag(profiles.flag.clone()))?;
        }
        Ok(profiles)
    }

    /// The profile of `file`.
    pub fn for_file(&self, file: &Path) -> Result<Arc<Profile>> {
        self.resolve(settings_for(file)?.profile.or_flag(self.flag.clone()))
    }

    /// The profile of the run as a whole (no override applied).
    pub fn top_level(&self) -> Result<Arc<Profile>> {
        self.resolve(settings()?.profile.or_flag(self.flag.clone()))
    }

    /// Every profile file the run has read (not the built-in ones),
    /// sorted: inputs of every unit of a cached run.
    pub fn files(&self) -> Vec<PathBuf> {
        let loaded = self.loaded.lock().unwrap_or_else(|e| e.into_inner());
        let mut files: Vec<PathBuf> = loaded.keys().filter(|p| p.is_file()).cloned().collect();
        files.sort();
        files
    }

    fn resolve(&self, setting: Sourced<String>) -> Result<Arc<Profile>> {
        let path = match Profile::builtin(&setting.value) {
            Some(_) => PathBuf::from(&setting.value),
            None => setting.as_path(),
        };
        let mut loaded = self.loaded.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(profile) = loaded.get(&path) {
            return Ok(profile.clone());
        }
        let text = path.to_string_lossy();
        let profile = Profile::resolve(&text)
            .map_err(|e| anyhow!("{}: {e}", setting.blame("--profile", "profile")))?;
        guard::reading_if_file(&text);
        let profile = Arc::new(profile);
        loaded.insert(path, profile.clone());
        Ok(profile)
    }
}
