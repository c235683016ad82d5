//! `celkit config [PATH]`: the effective settings (for a file at PATH, or
//! for the project as a whole) with where each came from: a flag given
//! here, a line of celkit.toml, or the built-in default; every value is
//! checked as the commands check it, so a bad one exits 2 here too.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use cel_config::{Entry, Settings, Source, Value};
use serde_json::json;

use crate::commands::render;
use crate::commands::report::PictureSizes;
use crate::commands::texture::Presets;
use crate::common;
use crate::project::{self, Profiles, RuleArgs};

/// `celkit config` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit config                          # the project's settings and where each came from
  celkit config props/crate.gltf         # what that file gets, overrides applied
  celkit config --profile ggxrd-scaled --format json
  celkit --config ci.toml config

The config is the nearest celkit.toml at or above the working directory (the search stops
at the folder holding .git, or at the filesystem root), or --config FILE / CELKIT_CONFIG=FILE;
--no-config reads none. Precedence: a flag, then the last matching [[override]], then the
top level of celkit.toml, then the built-in default.
Exit codes: 0 the settings are usable, 2 celkit.toml or a value in it is not.")]
pub struct Args {
    /// A file (which need not exist): show the settings it gets, overrides applied.
    path: Option<PathBuf>,
    /// human or json.
    #[arg(long, default_value = "human", value_parser = ["human", "json"])]
    format: String,
    /// As for the checkers: shown as a flag over celkit.toml.
    #[arg(long, value_name = "NAME|FILE")]
    profile: Option<String>,
    /// As for the commands that read models.
    #[arg(long, value_name = "DIR")]
    root: Option<PathBuf>,
    /// As for the checkers.
    #[command(flatten)]
    rules: RuleArgs,
    /// As for pack, unpack and texcheck.
    #[arg(long, value_name = "NAME|FILE")]
    preset: Option<String>,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let config = project::config()?;
    let mut settings = match &args.path {
        Some(path) => project::settings_for(path)?,
        None => project::settings()?,
    };
    apply_flags(&args, &mut settings)?;
    check(&args, &settings)?;
    let entries = settings.entries();
    let config_path = config.map(|c| c.path().display().to_string());
    let text = if args.format == "json" {
        let settings: Vec<_> = entries.iter().map(entry_json).collect();
        let doc = json!({
            "schemaVersion": cel_report::SCHEMA_VERSION,
            "config": config_path,
            "file": args.path.as_ref().map(|p| p.display().to_string()),
            "settings": settings,
        });
        let mut t = serde_json::to_string_pretty(&doc)?;
        t.push('\n');
        t
    } else {
        human(config_path.as_deref(), &args, &entries)
    };
    common::emit(None, &text)?;
    Ok(ExitCode::SUCCESS)
}

fn apply_flags(args: &Args, settings: &mut Settings) -> Result<()> {
    let flags = args.rules.flags();
    flags.check(&crate::commands::report::all_rules())?;
    flags.apply(&mut settings.rules);
    let profile = settings.profile.clone();
    settings.profile = profile.or_flag(args.profile.clone());
    let root = settings.root.clone();
    settings.root = root.or_flag(args.root.as_ref().map(|r| Some(r.clone())));
    let preset = settings.pack.preset.clone();
    settings.pack.preset = preset.or_flag(args.preset.clone().map(Some));
    Ok(())
}

/// Reads every profile and preset named and checks the render and report
/// values, as the commands would.
fn check(args: &Args, settings: &Settings) -> Result<()> {
    let profiles = Profiles::new(args.profile.as_deref())?;
    match &args.path {
        Some(path) => profiles.for_file(path).map(drop)?,
        None => profiles.top_level().map(drop)?,
    }
    let presets = Presets::new(args.preset.as_deref(), None)?;
    if let Some(path) = &args.path {
        if settings.pack.preset.value.is_some() {
            presets.for_file(path)?;
        }
    }
    render::options(&settings.render, None, None)?;
    PictureSizes::of(&settings.report)?;
    if let Some(root) = &settings.root.value {
        if !root.is_dir() {
            anyhow::bail!(
                "{} {}: not a folder",
                settings.root.blame("--root", "root"),
                root.display()
            );
        }
    }
    Ok(())
}

fn value_text(value: &Value) -> String {
    match value {
        Value::Unset => "(not set)".into(),
        Value::Text(t) => t.clone(),
        Value::Integer(i) => i.to_string(),
        Value::Number(n) => n.to_string(),
        Value::Bool(b) => b.to_string(),
        Value::List(items) => format!("[{}]", items.join(", ")),
    }
}

fn human(config: Option<&str>, args: &Args, entries: &[Entry]) -> String {
    let mut out = match config {
        Some(path) => format!("config: {path}\n"),
        None => "config: none\n".to_string(),
    };
    if let Some(path) = &args.path {
        out.push_str(&format!("for: {}\n", path.display()));
    }
    let values: Vec<String> = entries.iter().map(|e| value_text(&e.value)).collect();
    let key_width = entries.iter().map(|e| e.key.len()).max().unwrap_or(0);
    let value_width = values.iter().map(|v| v.chars().count()).max().unwrap_or(0);
    for (entry, value) in entries.iter().zip(&values) {
        let pad = value_width - value.chars().count();
        out.push_str(&format!(
            "{:key_width$}  {value}{}  {}\n",
            entry.key,
            " ".repeat(pad),
            entry.source
        ));
    }
    out
}

fn entry_json(entry: &Entry) -> serde_json::Value {
    let value = match &entry.value {
        Value::Unset => serde_json::Value::Null,
        Value::Text(t) => json!(t),
        Value::Integer(i) => json!(i),
        Value::Number(n) => json!(n),
        Value::Bool(b) => json!(b),
        Value::List(items) => json!(items),
    };
    let mut out = json!({ "key": entry.key, "value": value });
    match &entry.source {
        Source::Flag => out["source"] = json!("flag"),
        Source::Default => out["source"] = json!("default"),
        Source::File { path, line } => {
            out["source"] = json!("file");
            out["file"] = json!(path.display().to_string());
            out["line"] = json!(line);
        }
    }
    out
}
