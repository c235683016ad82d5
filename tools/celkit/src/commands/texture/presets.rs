//! The presets of a run, each read once: `--preset` when given, else the
//! one celkit.toml gives each texture (`pack.preset`, or an override's),
//! else the command's default. A name is a built-in, a file, or
//! `NAME.json` in one of the config's `pack.preset-dirs`, in that order.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use anyhow::{anyhow, bail, Result};
use cel_config::{Settings, Sourced};
use cel_texpack::Preset;

use crate::{guard, project};

/// The presets of one run.
pub struct Presets {
    flag: Option<String>,
    fallback: Option<&'static str>,
    dirs: Vec<PathBuf>,
    loaded: Mutex<HashMap<PathBuf, Arc<Preset>>>,
}

impl Presets {
    /// For a command given `--preset flag` (or not), whose own default is
    /// `fallback`; reads every preset the run may use now, so a bad one
    /// stops the run before any file.
    pub fn new(flag: Option<&str>, fallback: Option<&'static str>) -> Result<Presets> {
        let presets = Presets {
            flag: flag.map(str::to_string),
            fallback,
            dirs: project::settings()?.pack.preset_dirs.value,
            loaded: Mutex::new(HashMap::new()),
        };
        if flag.is_none() {
            for setting in project::config()?.into_iter().flat_map(|c| c.presets()) {
                presets.resolve(&setting)?;
            }
        }
        presets.top_level()?;
        Ok(presets)
    }

    /// The preset of the run as a whole (`None`: no flag, config or default names one).
    pub fn top_level(&self) -> Result<Option<Arc<Preset>>> {
        self.chosen(project::settings()?)
    }

    /// The preset of `file`; an error when nothing names one.
    pub fn for_file(&self, file: &Path) -> Result<Arc<Preset>> {
        self.chosen(project::settings_for(file)?)?.ok_or_else(|| {
            anyhow!("no preset: give --preset NAME|FILE, or `preset` under [pack] in celkit.toml")
        })
    }

    fn chosen(&self, settings: Settings) -> Result<Option<Arc<Preset>>> {
        let setting = settings.pack.preset.or_flag(self.flag.clone().map(Some));
        let name = setting.value.clone().or(self.fallback.map(str::to_string));
        let Some(name) = name else {
            return Ok(None);
        };
        let setting = Sourced {
            value: name,
            source: setting.source,
        };
        self.resolve(&setting).map(Some)
    }

    fn resolve(&self, setting: &Sourced<String>) -> Result<Arc<Preset>> {
        let name = &setting.value;
        let blame = || setting.blame("--preset", "pack.preset");
        let path = if Preset::builtin(name).is_some() {
            PathBuf::from(name)
        } else if setting.as_path().exists() {
            setting.as_path()
        } else {
            let file = format!("{name}.json");
            match self
                .dirs
                .iter()
                .map(|d| d.join(&file))
                .find(|p| p.is_file())
            {
                Some(path) => path,
                None if self.dirs.is_empty() => setting.as_path(),
                None => bail!(
                    "{}: no built-in preset, file or {file} in pack.preset-dirs ({}) for `{name}`",
                    blame(),
                    self.dirs
                        .iter()
                        .map(|d| d.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }
        };
        let mut loaded = self.loaded.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(preset) = loaded.get(&path) {
            return Ok(preset.clone());
        }
        let text = path.to_string_lossy();
        let preset = Preset::resolve(&text).map_err(|e| anyhow!("{}: {e}", blame()))?;
        guard::reading_if_file(&text);
        let preset = Arc::new(preset);
        loaded.insert(path, preset.clone());
        Ok(preset)
    }

    /// Every preset file the run has read (not the built-in ones), sorted:
    /// inputs of every unit of a cached run.
    pub fn files(&self) -> Vec<PathBuf> {
        let loaded = self.loaded.lock().unwrap_or_else(|e| e.into_inner());
        let mut files: Vec<PathBuf> = loaded.keys().filter(|p| p.is_file()).cloned().collect();
        files.sort();
        files
    }

    /// The file `--preset`'s preset was read from, if it was one (pack notes it as an input).
    pub fn file_of(&self, preset: &Arc<Preset>) -> Option<PathBuf> {
        let loaded = self.loaded.lock().unwrap_or_else(|e| e.into_inner());
        loaded
            .iter()
            .find(|(path, p)| Arc::ptr_eq(p, preset) && path.is_file())
            .map(|(path, _)| path.clone())
    }
}
