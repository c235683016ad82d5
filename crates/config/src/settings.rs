//! The effective settings of one file: every key of `celkit.toml` with its
//! value and where that value came from, starting from the built-in
//! defaults (the defaults of the commands' flags).

use std::collections::BTreeMap;
use std::path::PathBuf;

use crate::source::{Source, Sourced};

/// Every setting, as it applies to one file.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// `profile`: a built-in name or a profile file ([`Sourced::as_path`]).
    pub profile: Sourced<String>,
    /// `root`: the asset root (absolute), or the default rule.
    pub root: Sourced<Option<PathBuf>>,
    /// `cache`: the cache folder (absolute).
    pub cache: Sourced<Option<PathBuf>>,
    /// `include`: globs a walked file must match one of (none: every file).
    pub include: Sourced<Vec<String>>,
    /// `exclude`: globs a walked file must match none of.
    pub exclude: Sourced<Vec<String>>,
    /// `[rules]`.
    pub rules: RuleSettings,
    /// `[render]`.
    pub render: RenderSettings,
    /// `[report]`.
    pub report: ReportSettings,
    /// `[pack]`.
    pub pack: PackSettings,
}

/// `[rules]`: which findings count and at which level.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleSettings {
    /// Codes to drop (upper case).
    pub ignore: Sourced<Vec<String>>,
    /// Codes to keep; empty keeps every code.
    pub only: Sourced<Vec<String>>,
    /// A level per code (`error`, `warning`, `info`, `hint`), each its own setting.
    pub severity: BTreeMap<String, Sourced<String>>,
    /// Warnings fail the run.
    pub deny_warnings: Sourced<bool>,
}

/// `[render]`: `celkit render`'s defaults, spelled as its flags take them.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderSettings {
    /// `--size`.
    pub size: Sourced<String>,
    /// `--ssaa`.
    pub ssaa: Sourced<u32>,
    /// `--outline`.
    pub outline: Sourced<String>,
    /// `--line-filter`.
    pub line_filter: Sourced<String>,
    /// `--view`.
    pub view: Sourced<String>,
    /// `--fov`.
    pub fov: Sourced<f32>,
    /// `--yaw`.
    pub yaw: Sourced<f32>,
    /// `--pitch`.
    pub pitch: Sourced<f32>,
    /// `--ambient`.
    pub ambient: Sourced<String>,
    /// `--background`.
    pub background: Sourced<String>,
}

/// `[report]`: `celkit report`'s picture defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportSettings {
    /// `--size`.
    pub size: Sourced<u32>,
    /// `--ssaa`.
    pub ssaa: Sourced<u32>,
}

/// `[pack]`: presets.
#[derive(Debug, Clone, PartialEq)]
pub struct PackSettings {
    /// The preset when `--preset` is not given (`None`: the command's own default).
    pub preset: Sourced<Option<String>>,
    /// Folders (absolute) whose `NAME.json` files are presets by `NAME`.
    pub preset_dirs: Sourced<Vec<PathBuf>>,
}

impl Default for Settings {
    /// The built-in defaults, as every command has them without a config.
    fn default() -> Settings {
        Settings {
            profile: Sourced::default_value("ggxrd".into()),
            root: Sourced::default_value(None),
            cache: Sourced::default_value(None),
            include: Sourced::default_value(Vec::new()),
            exclude: Sourced::default_value(Vec::new()),
            rules: RuleSettings {
                ignore: Sourced::default_value(Vec::new()),
                only: Sourced::default_value(Vec::new()),
                severity: BTreeMap::new(),
                deny_warnings: Sourced::default_value(false),
            },
            render: RenderSettings {
                size: Sourced::default_value("1024x1024".into()),
                ssaa: Sourced::default_value(4),
                outline: Sourced::default_value("hull".into()),
                line_filter: Sourced::default_value("bilinear".into()),
                view: Sourced::default_value("front".into()),
                fov: Sourced::default_value(30.0),
                yaw: Sourced::default_value(0.0),
                pitch: Sourced::default_value(0.0),
                ambient: Sourced::default_value("1,1,1".into()),
                background: Sourced::default_value("0.6,0.6,0.62,1".into()),
            },
            report: ReportSettings {
                size: Sourced::default_value(800),
                ssaa: Sourced::default_value(4),
            },
            pack: PackSettings {
                preset: Sourced::default_value(None),
                preset_dirs: Sourced::default_value(Vec::new()),
            },
        }
    }
}

/// A setting's value, for printing.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Not set (the command's own rule applies).
    Unset,
    /// Text, a name or a path.
    Text(String),
    /// A whole number.
    Integer(u64),
    /// A number.
    Number(f64),
    /// Yes or no.
    Bool(bool),
    /// A list of texts.
    List(Vec<String>),
}

/// One line of `celkit config`: a key, its value, its origin.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// The key as `celkit.toml` spells it (`render.line-filter`).
    pub key: String,
    /// The value.
    pub value: Value,
    /// Where it came from.
    pub source: Source,
}

fn entry<T>(key: &str, s: &Sourced<T>, value: impl Fn(&T) -> Value) -> Entry {
    Entry {
        key: key.to_string(),
        value: value(&s.value),
        source: s.source.clone(),
    }
}

fn path(v: &Option<PathBuf>) -> Value {
    v.as_ref()
        .map_or(Value::Unset, |p| Value::Text(p.display().to_string()))
}

impl Settings {
    /// Every setting in the file's order of sections, severity per code.
    pub fn entries(&self) -> Vec<Entry> {
        let text = |v: &String| Value::Text(v.clone());
        let list = |v: &Vec<String>| Value::List(v.clone());
        let int = |v: &u32| Value::Integer(u64::from(*v));
        let num = |v: &f32| Value::Number(f64::from(*v));
        let r = &self.render;
        let mut out = vec![
            entry("profile", &self.profile, text),
            entry("root", &self.root, path),
            entry("cache", &self.cache, path),
            entry("include", &self.include, list),
            entry("exclude", &self.exclude, list),
            entry("rules.ignore", &self.rules.ignore, list),
            entry("rules.only", &self.rules.only, list),
        ];
        for (code, level) in &self.rules.severity {
            out.push(entry(&format!("rules.severity.{code}"), level, text));
        }
        out.extend([
            entry("rules.deny", &self.rules.deny_warnings, |v| match v {
                true => Value::Text("warnings".into()),
                false => Value::Unset,
            }),
            entry("render.size", &r.size, text),
            entry("render.ssaa", &r.ssaa, int),
            entry("render.outline", &r.outline, text),
            entry("render.line-filter", &r.line_filter, text),
            entry("render.view", &r.view, text),
            entry("render.fov", &r.fov, num),
            entry("render.yaw", &r.yaw, num),
            entry("render.pitch", &r.pitch, num),
            entry("render.ambient", &r.ambient, text),
            entry("render.background", &r.background, text),
            entry("report.size", &self.report.size, int),
            entry("report.ssaa", &self.report.ssaa, int),
            entry("pack.preset", &self.pack.preset, |v| {
                v.clone().map_or(Value::Unset, Value::Text)
            }),
            entry("pack.preset-dirs", &self.pack.preset_dirs, |v| {
                Value::List(v.iter().map(|p| p.display().to_string()).collect())
            }),
        ]);
        out
    }
}
