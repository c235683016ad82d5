//! Job files: many packs in one JSON file for a pipeline step.
//!
//! ```json
//! { "packs": [
//!   { "preset": "ggxrd-ilm", "output": "ilm.png",
//!     "r": "spec.png", "g": "shadow.png", "b": "ease.png", "a": "lines.png:r",
//!     "depth": 8, "resize": "nearest" } ] }
//! ```
//!
//! A slot is a file (`FILE` or `FILE:CHANNEL`, channel `r g b a luma`) or a
//! number, a constant in [0, 1]. Relative paths are relative to the job file.
//! Every entry is checked here, with its JSON pointer, before anything runs.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::{Depth, PackOptions, Preset, ResizeFilter, SlotInput, Source, TexError};

/// One pack of a job file, resolved and checked.
#[derive(Debug, Clone)]
pub struct PackJob {
    /// The schema.
    pub preset: Preset,
    /// The preset's file, when the job names one rather than a built-in
    /// (an input the run reads, which no output may replace).
    pub preset_file: Option<PathBuf>,
    /// The inputs, by output channel.
    pub inputs: [Option<SlotInput>; 4],
    /// Options.
    pub options: PackOptions,
    /// Where the packed PNG goes.
    pub output: PathBuf,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JobFile {
    packs: Vec<JobEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JobEntry {
    preset: String,
    output: PathBuf,
    r: Option<SlotSpec>,
    g: Option<SlotSpec>,
    b: Option<SlotSpec>,
    a: Option<SlotSpec>,
    depth: Option<u8>,
    resize: Option<String>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum SlotSpec {
    Constant(f32),
    File(String),
}

/// Parses `FILE` or `FILE:CHANNEL` (the suffix only counts when it names a channel).
///
/// ```
/// use cel_texpack::{parse_slot_file, SlotInput, Source};
/// assert_eq!(parse_slot_file("m.png:luma"), SlotInput::File { path: "m.png".into(), source: Some(Source::Luma) });
/// assert_eq!(parse_slot_file("c:/x.png"), SlotInput::File { path: "c:/x.png".into(), source: None });
/// ```
pub fn parse_slot_file(text: &str) -> SlotInput {
    if let Some((path, channel)) = text.rsplit_once(':') {
        if let Some(source) = Source::parse(channel) {
            return SlotInput::File {
                path: path.into(),
                source: Some(source),
            };
        }
    }
    SlotInput::File {
        path: text.into(),
        source: None,
    }
}

/// Reads a job file; `origin` names it in errors, relative paths resolve against its folder.
pub fn read_job_file(path: &Path) -> Result<Vec<PackJob>, TexError> {
    let text = std::fs::read_to_string(path).map_err(|e| TexError::io(path, e))?;
    let base = path.parent().unwrap_or(Path::new(""));
    parse_job_file(&text, &path.display().to_string(), base)
}

/// Parses job-file text.
pub fn parse_job_file(text: &str, origin: &str, base: &Path) -> Result<Vec<PackJob>, TexError> {
    let bad = |pointer: String, reason: String| TexError::Job {
        origin: origin.to_string(),
        pointer,
        reason,
    };
    let file: JobFile =
        serde_json::from_str(text).map_err(|e| bad(String::new(), e.to_string()))?;
    let mut jobs = Vec::new();
    for (n, entry) in file.packs.into_iter().enumerate() {
        let at = |key: &str| format!("/packs/{n}/{key}");
        let preset =
            Preset::resolve(&entry.preset).map_err(|e| bad(at("preset"), e.to_string()))?;
        let mut inputs: [Option<SlotInput>; 4] = Default::default();
        for (i, (key, spec)) in [
            ("r", entry.r),
            ("g", entry.g),
            ("b", entry.b),
            ("a", entry.a),
        ]
        .into_iter()
        .enumerate()
        {
            inputs[i] = match spec {
                None => None,
                Some(SlotSpec::Constant(c)) if (0.0..=1.0).contains(&c) => {
                    Some(SlotInput::Constant(c))
                }
                Some(SlotSpec::Constant(c)) => {
                    return Err(bad(at(key), format!("constant {c} is not in [0, 1]")))
                }
                Some(SlotSpec::File(f)) => Some(match parse_slot_file(&f) {
                    SlotInput::File { path, source } => SlotInput::File {
                        path: base.join(path),
                        source,
                    },
                    other => other,
                }),
            };
        }
        let depth = match entry.depth {
            None => None,
            Some(8) => Some(Depth::Eight),
            Some(16) => Some(Depth::Sixteen),
            Some(d) => return Err(bad(at("depth"), format!("{d}: must be 8 or 16"))),
        };
        let resize = match entry.resize {
            None => None,
            Some(r) => Some(ResizeFilter::parse(&r).ok_or_else(|| {
                bad(
                    at("resize"),
                    format!("unknown filter `{r}` (nearest, triangle, catmull-rom, lanczos3)"),
                )
            })?),
        };
        let preset_file = Path::new(&entry.preset)
            .is_file()
            .then(|| PathBuf::from(&entry.preset));
        jobs.push(PackJob {
            preset,
            preset_file,
            inputs,
            options: PackOptions {
                resize,
                depth,
                ..PackOptions::default()
            },
            output: base.join(entry.output),
        });
    }
    Ok(jobs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_resolve_relative_to_the_job_file() {
        let text = r#"{"packs":[{"preset":"orm","output":"out/orm.png","r":"ao.png","g":"rough.png:luma","b":0.0,"depth":16}]}"#;
        let jobs = parse_job_file(text, "jobs.json", Path::new("/assets")).unwrap();
        assert_eq!(jobs[0].output, Path::new("/assets/out/orm.png"));
        assert_eq!(
            jobs[0].inputs[1],
            Some(SlotInput::File {
                path: "/assets/rough.png".into(),
                source: Some(Source::Luma)
            })
        );
        assert_eq!(jobs[0].inputs[2], Some(SlotInput::Constant(0.0)));
        assert_eq!(jobs[0].options.depth, Some(Depth::Sixteen));
    }

    #[test]
    fn errors_carry_the_json_pointer() {
        let text = r#"{"packs":[{"preset":"orm","output":"a.png"},{"preset":"orm","output":"b.png","a":3}]}"#;
        let e = parse_job_file(text, "jobs.json", Path::new("")).unwrap_err();
        assert!(e.to_string().contains("/packs/1/a"), "{e}");
        let text = r#"{"packs":[{"preset":"nope","output":"a.png"}]}"#;
        let e = parse_job_file(text, "jobs.json", Path::new("")).unwrap_err();
        assert!(e.to_string().contains("/packs/0/preset"), "{e}");
        let text = r#"{"packs":[{"preset":"orm","output":"a.png","depht":8}]}"#;
        let e = parse_job_file(text, "jobs.json", Path::new("")).unwrap_err();
        assert!(e.to_string().contains("depht"), "{e}");
    }
}
