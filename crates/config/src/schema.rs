//! The shape of `celkit.toml`, exactly as written: every key optional,
//! unknown keys refused (`deny_unknown_fields`), every value kept with its
//! place in the text (`Spanned`) so that a setting can say which line it
//! came from and an error can name the line.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

/// A list of strings, each with its place.
pub type Strings = Spanned<Vec<Spanned<String>>>;

/// The whole file.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct File {
    /// The profile: a built-in name or a JSON file relative to this file.
    pub profile: Option<Spanned<String>>,
    /// The asset root, relative to this file.
    pub root: Option<Spanned<String>>,
    /// The cache folder, relative to this file.
    pub cache: Option<Spanned<String>>,
    /// Globs a walked file must match one of.
    pub include: Option<Strings>,
    /// Globs a walked file must match none of.
    pub exclude: Option<Strings>,
    /// Which findings count, and how much.
    pub rules: Option<Rules>,
    /// `celkit render` defaults.
    pub render: Option<Render>,
    /// `celkit report` defaults.
    pub report: Option<Report>,
    /// `celkit pack`, `unpack` and `texcheck` defaults.
    pub pack: Option<Pack>,
    /// Per-folder overrides, in order: a later match wins.
    #[serde(default, rename = "override")]
    pub overrides: Vec<Override>,
}

/// `[rules]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rules {
    /// Codes to drop.
    pub ignore: Option<Strings>,
    /// Codes to keep, dropping the others.
    pub only: Option<Strings>,
    /// `CODE = "level"`.
    pub severity: Option<BTreeMap<String, Spanned<String>>>,
    /// `"warnings"`: warnings fail the run.
    pub deny: Option<Spanned<String>>,
}

/// `[render]`: the defaults of `celkit render`'s flags of the same names.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct Render {
    /// `WIDTHxHEIGHT`.
    pub size: Option<Spanned<String>>,
    /// Samples per pixel.
    pub ssaa: Option<Spanned<u32>>,
    /// `hull`, `post` or `none`.
    pub outline: Option<Spanned<String>>,
    /// The line-mask filter.
    pub line_filter: Option<Spanned<String>>,
    /// The camera direction.
    pub view: Option<Spanned<String>>,
    /// Vertical field of view, degrees.
    pub fov: Option<Spanned<f32>>,
    /// Extra yaw, degrees.
    pub yaw: Option<Spanned<f32>>,
    /// Elevation, degrees.
    pub pitch: Option<Spanned<f32>>,
    /// `R,G,B`.
    pub ambient: Option<Spanned<String>>,
    /// `R,G,B,A`.
    pub background: Option<Spanned<String>>,
}

/// `[report]`: the defaults of `celkit report`'s picture flags.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Report {
    /// Side of the four views, pixels.
    pub size: Option<Spanned<u32>>,
    /// Samples per pixel.
    pub ssaa: Option<Spanned<u32>>,
}

/// `[pack]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct Pack {
    /// The preset when `--preset` is not given.
    pub preset: Option<Spanned<String>>,
    /// Folders whose `NAME.json` files are presets by `NAME`.
    pub preset_dirs: Option<Strings>,
}

/// `[pack]` inside an override: only the preset.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OverridePack {
    /// The preset of the matching files.
    pub preset: Option<Spanned<String>>,
}

/// `[[override]]`: settings for the files its globs match.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Override {
    /// Globs relative to the config's folder.
    pub paths: Strings,
    /// The profile of the matching files.
    pub profile: Option<Spanned<String>>,
    /// Their rules.
    pub rules: Option<Rules>,
    /// Their render defaults.
    pub render: Option<Render>,
    /// Their report picture defaults.
    pub report: Option<Report>,
    /// Their preset.
    pub pack: Option<OverridePack>,
}
