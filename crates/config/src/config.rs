//! A loaded `celkit.toml`: parsed, checked, its globs compiled, and the
//! settings each file gets, built in precedence order (built-in default,
//! then the file's top level, then each matching `[[override]]` in order;
//! command-line flags come last, applied by the caller with
//! [`crate::Sourced::or_flag`]).

use std::ops::Range;
use std::path::{Path, PathBuf};

use globset::{GlobBuilder, GlobSet, GlobSetBuilder};
use toml::Spanned;

use crate::error::ConfigError;
use crate::paths::lexical_absolute;
use crate::schema::{self, Strings};
use crate::settings::Settings;
use crate::source::{Source, Sourced};

/// A loaded, checked config file.
#[derive(Debug)]
pub struct Config {
    path: PathBuf,
    dir: PathBuf,
    /// `dir` with symlinks resolved, to place a file reached another way.
    real_dir: Option<PathBuf>,
    file: schema::File,
    /// Byte offset where each line starts.
    line_starts: Vec<usize>,
    include: Option<GlobSet>,
    exclude: GlobSet,
    overrides: Vec<GlobSet>,
}

impl Config {
    /// Reads and checks the config at `path`.
    pub fn load(path: &Path) -> Result<Config, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Config::from_text(path, &text)
    }

    /// Parses and checks `text` as the config at `path` (which need not exist).
    pub fn from_text(path: &Path, text: &str) -> Result<Config, ConfigError> {
        let path = lexical_absolute(path);
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        let mut config = Config {
            real_dir: std::fs::canonicalize(&dir).ok(),
            path,
            dir,
            file: schema::File::default(),
            line_starts,
            include: None,
            exclude: GlobSet::empty(),
            overrides: Vec::new(),
        };
        config.file = toml::from_str(text).map_err(|e| {
            let span = e.span().unwrap_or(0..0);
            config.error(&span, e.message().to_string())
        })?;
        config.check_values()?;
        let file = &config.file;
        let include = file.include.as_ref().map(|g| config.globs(g)).transpose()?;
        let exclude = match &file.exclude {
            Some(globs) => config.globs(globs)?,
            None => GlobSet::empty(),
        };
        let overrides = file
            .overrides
            .iter()
            .map(|o| config.globs(&o.paths))
            .collect::<Result<_, _>>()?;
        config.include = include;
        config.exclude = exclude;
        config.overrides = overrides;
        Ok(config)
    }

    /// The config file (absolute).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The folder globs and relative paths in the file are relative to.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// `cache = "DIR"`, relative to the config's folder.
    pub fn cache_dir(&self) -> Option<PathBuf> {
        self.file.cache.as_ref().map(|c| self.dir.join(c.get_ref()))
    }

    /// The settings of the project as a whole (no override applied).
    pub fn settings(&self) -> Settings {
        let mut settings = Settings::default();
        self.apply_top_level(&mut settings);
        settings
    }

    /// The settings `file` gets: the top level, then every override whose
    /// globs match its path relative to the config's folder, in order.
    pub fn settings_for(&self, file: &Path) -> Settings {
        let mut settings = self.settings();
        let Some(relative) = self.relative(file) else {
            return settings;
        };
        for (globs, over) in self.overrides.iter().zip(&self.file.overrides) {
            if globs.is_match(&relative) {
                self.apply_override(&mut settings, over);
            }
        }
        settings
    }

    /// Whether a file found by walking a folder is taken: it matches an
    /// `include` glob (when there are any) and no `exclude` glob. A file
    /// outside the config's folder is always taken.
    pub fn takes(&self, file: &Path) -> bool {
        let Some(relative) = self.relative(file) else {
            return true;
        };
        let included = self.include.as_ref().is_none_or(|g| g.is_match(&relative));
        included && !self.exclude.is_match(&relative)
    }

    /// Checks every rule code the file names against `known` (upper case).
    pub fn check_rule_codes(&self, known: &[&str]) -> Result<(), ConfigError> {
        let mut sections: Vec<(&str, &schema::Rules)> = Vec::new();
        sections.extend(self.file.rules.as_ref().map(|r| ("rules", r)));
        for over in &self.file.overrides {
            sections.extend(over.rules.as_ref().map(|r| ("override.rules", r)));
        }
        for (section, rules) in sections {
            let lists = [("ignore", &rules.ignore), ("only", &rules.only)];
            for (key, list) in lists {
                for code in list.iter().flat_map(|l| l.get_ref()) {
                    self.known_code(known, code.get_ref(), &code.span(), section, key)?;
                }
            }
            for (code, level) in rules.severity.iter().flatten() {
                self.known_code(known, code, &level.span(), section, "severity")?;
            }
        }
        Ok(())
    }

    /// Every profile the file names (top level and overrides), to check
    /// each before any file is read.
    pub fn profiles(&self) -> Vec<Sourced<String>> {
        let top = self.file.profile.iter();
        let overs = self.file.overrides.iter().flat_map(|o| &o.profile);
        top.chain(overs)
            .map(|p| self.sourced(p, String::clone))
            .collect()
    }

    /// Every preset the file names (`[pack]` and overrides).
    pub fn presets(&self) -> Vec<Sourced<String>> {
        let top = self.file.pack.iter().flat_map(|p| &p.preset);
        let overs = self.file.overrides.iter().flat_map(|o| &o.pack);
        let overs = overs.flat_map(|p| &p.preset);
        top.chain(overs)
            .map(|p| self.sourced(p, String::clone))
            .collect()
    }

    fn known_code(
        &self,
        known: &[&str],
        code: &str,
        span: &Range<usize>,
        section: &str,
        key: &str,
    ) -> Result<(), ConfigError> {
        if known.contains(&code.to_ascii_uppercase().as_str()) {
            return Ok(());
        }
        Err(self.error(
            span,
            format!(
                "{section}.{key}: unknown rule code `{code}` (`celkit lint --explain`, \
                 `celkit texcheck --explain` and `celkit lines check --explain` list them)"
            ),
        ))
    }

    /// `path` relative to the config's folder, if it lies inside it.
    fn relative(&self, path: &Path) -> Option<PathBuf> {
        if let Ok(r) = lexical_absolute(path).strip_prefix(&self.dir) {
            return Some(r.to_path_buf());
        }
        let real = std::fs::canonicalize(path).ok()?;
        let r = real.strip_prefix(self.real_dir.as_ref()?).ok()?;
        Some(r.to_path_buf())
    }

    fn source(&self, span: &Range<usize>) -> Source {
        Source::File {
            path: self.path.clone(),
            line: self.line_column(span.start).0,
        }
    }

    fn line_column(&self, offset: usize) -> (usize, usize) {
        let line = self.line_starts.partition_point(|&s| s <= offset);
        let start = self.line_starts[line.saturating_sub(1)];
        (line.max(1), offset - start + 1)
    }

    fn error(&self, span: &Range<usize>, message: String) -> ConfigError {
        let (line, column) = self.line_column(span.start);
        ConfigError::At {
            path: self.path.display().to_string(),
            line,
            column,
            message,
        }
    }

    fn sourced<T, U>(&self, given: &Spanned<T>, convert: impl FnOnce(&T) -> U) -> Sourced<U> {
        Sourced {
            value: convert(given.get_ref()),
            source: self.source(&given.span()),
        }
    }

    fn set<T, U>(
        &self,
        slot: &mut Sourced<U>,
        given: Option<&Spanned<T>>,
        convert: impl FnOnce(&T) -> U,
    ) {
        if let Some(given) = given {
            *slot = self.sourced(given, convert);
        }
    }

    fn globs(&self, list: &Strings) -> Result<GlobSet, ConfigError> {
        let mut set = GlobSetBuilder::new();
        for pattern in list.get_ref() {
            let text = pattern.get_ref();
            // `props/` means everything below `props`.
            let full = match text.strip_suffix('/') {
                Some(folder) => format!("{folder}/**"),
                None => text.clone(),
            };
            let glob = GlobBuilder::new(&full)
                .literal_separator(true)
                .build()
                .map_err(|e| self.error(&pattern.span(), format!("glob `{text}`: {e}")))?;
            set.add(glob);
        }
        set.build()
            .map_err(|e| self.error(&list.span(), format!("globs: {e}")))
    }

    /// Levels and `deny` are closed sets: checked when the file loads.
    fn check_values(&self) -> Result<(), ConfigError> {
        let top = self.file.rules.iter();
        for rules in top.chain(self.file.overrides.iter().flat_map(|o| &o.rules)) {
            for (code, level) in rules.severity.iter().flatten() {
                if cel_report::Severity::parse(level.get_ref()).is_none() {
                    let message = format!(
                        "rules.severity.{code}: unknown level `{}` (error, warning, info or hint)",
                        level.get_ref()
                    );
                    return Err(self.error(&level.span(), message));
                }
            }
            if let Some(deny) = rules.deny.as_ref().filter(|d| d.get_ref() != "warnings") {
                let message = format!(
                    "rules.deny: `{}` is not `warnings`, the one level that can be denied",
                    deny.get_ref()
                );
                return Err(self.error(&deny.span(), message));
            }
        }
        Ok(())
    }

    fn apply_top_level(&self, s: &mut Settings) {
        let f = &self.file;
        let folder = |v: &String| Some(self.dir.join(v));
        let texts = |v: &Vec<Spanned<String>>| -> Vec<String> {
            v.iter().map(|s| s.get_ref().clone()).collect()
        };
        self.set(&mut s.root, f.root.as_ref(), folder);
        self.set(&mut s.cache, f.cache.as_ref(), folder);
        self.set(&mut s.include, f.include.as_ref(), texts);
        self.set(&mut s.exclude, f.exclude.as_ref(), texts);
        if let Some(pack) = &f.pack {
            self.set(&mut s.pack.preset_dirs, pack.preset_dirs.as_ref(), |v| {
                v.iter().map(|d| self.dir.join(d.get_ref())).collect()
            });
        }
        let pack = f.pack.as_ref().and_then(|p| p.preset.as_ref());
        self.apply_layer(s, Layer::of_file(f, pack));
    }

    fn apply_override(&self, s: &mut Settings, over: &schema::Override) {
        let pack = over.pack.as_ref().and_then(|p| p.preset.as_ref());
        self.apply_layer(
            s,
            Layer {
                profile: over.profile.as_ref(),
                rules: over.rules.as_ref(),
                render: over.render.as_ref(),
                report: over.report.as_ref(),
                preset: pack,
            },
        );
    }

    fn apply_layer(&self, s: &mut Settings, layer: Layer) {
        self.set(&mut s.profile, layer.profile, String::clone);
        self.set(&mut s.pack.preset, layer.preset, |v| Some(v.clone()));
        if let Some(rules) = layer.rules {
            let upper = |v: &Vec<Spanned<String>>| -> Vec<String> {
                v.iter().map(|c| c.get_ref().to_ascii_uppercase()).collect()
            };
            self.set(&mut s.rules.ignore, rules.ignore.as_ref(), upper);
            self.set(&mut s.rules.only, rules.only.as_ref(), upper);
            for (code, level) in rules.severity.iter().flatten() {
                let level = self.sourced(level, |l| l.to_ascii_lowercase());
                s.rules.severity.insert(code.to_ascii_uppercase(), level);
            }
            self.set(&mut s.rules.deny_warnings, rules.deny.as_ref(), |_| true);
        }
        if let Some(render) = layer.render {
            let r = &mut s.render;
            self.set(&mut r.size, render.size.as_ref(), String::clone);
            self.set(&mut r.ssaa, render.ssaa.as_ref(), |v| *v);
            self.set(&mut r.outline, render.outline.as_ref(), String::clone);
            self.set(
                &mut r.line_filter,
                render.line_filter.as_ref(),
                String::clone,
            );
            self.set(&mut r.view, render.view.as_ref(), String::clone);
            self.set(&mut r.fov, render.fov.as_ref(), |v| *v);
            self.set(&mut r.yaw, render.yaw.as_ref(), |v| *v);
            self.set(&mut r.pitch, render.pitch.as_ref(), |v| *v);
            self.set(&mut r.ambient, render.ambient.as_ref(), String::clone);
            self.set(&mut r.background, render.background.as_ref(), String::clone);
        }
        if let Some(report) = layer.report {
            self.set(&mut s.report.size, report.size.as_ref(), |v| *v);
            self.set(&mut s.report.ssaa, report.ssaa.as_ref(), |v| *v);
        }
    }
}

/// The settings the top level and an override have in common.
struct Layer<'a> {
    profile: Option<&'a Spanned<String>>,
    rules: Option<&'a schema::Rules>,
    render: Option<&'a schema::Render>,
    report: Option<&'a schema::Report>,
    preset: Option<&'a Spanned<String>>,
}

impl<'a> Layer<'a> {
    fn of_file(f: &'a schema::File, preset: Option<&'a Spanned<String>>) -> Layer<'a> {
        Layer {
            profile: f.profile.as_ref(),
            rules: f.rules.as_ref(),
            render: f.render.as_ref(),
            report: f.report.as_ref(),
            preset,
        }
    }
}
