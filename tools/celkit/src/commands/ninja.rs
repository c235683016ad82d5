//! `celkit ninja ASSETS/ -o build.ninja`: a ninja build file for a tree of
//! assets. Every model is linted (a JSON report), baked (outline normals)
//! and rendered (a preview of the baked model); every pack job file
//! (`*.pack.json`) is packed. Each step writes a depfile (`deps = gcc`), so
//! after the first build ninja knows every file a step read (buffers,
//! textures, profile, preset) and re-runs exactly the steps whose inputs
//! changed. Glue only: the file runs the other commands.

use std::fmt::Write as _;
use std::path::{Component, Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Context, Result};

use crate::batch_outputs::mirrored_outputs;
use crate::{common, guard, models};
use cel_config::lexical_absolute;

/// `celkit ninja` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:
  celkit ninja assets/ -o build.ninja && ninja
  celkit ninja assets/ -o build.ninja --build-dir out --size 256x256 --cache .celkit-cache
  celkit ninja assets/ -o build.ninja --lint-gate off   (findings reported, not fatal)

Outputs under the build folder: lint/<model>.json, baked/<model>, render/<model>.png; a pack
job file writes where it says. Paths in the file are relative to its folder: run ninja there.
Write the file again when models or job files are added or removed.")]
pub struct Args {
    /// Asset folders (or models) to build: .gltf/.glb models and *.pack.json job files.
    #[arg(required = true)]
    paths: Vec<PathBuf>,
    /// The build file to write.
    #[arg(
        short = 'o',
        long = "output",
        value_name = "FILE",
        default_value = "build.ninja"
    )]
    output: PathBuf,
    /// The folder the steps write into, relative to the build file's folder.
    #[arg(long, value_name = "DIR", default_value = "build")]
    build_dir: PathBuf,
    /// The celkit executable the steps run (default: this one).
    #[arg(long, value_name = "PATH")]
    celkit: Option<PathBuf>,
    /// Profile of every step: a built-in name or a JSON file (default: the
    /// steps read celkit.toml's `profile`, else ggxrd).
    #[arg(long, value_name = "NAME|FILE")]
    profile: Option<String>,
    /// Size of the previews, WIDTHxHEIGHT (default: celkit.toml's
    /// `render.size`, else render's default).
    #[arg(long)]
    size: Option<String>,
    /// `on`: a lint error fails the build; `off`: the report is written and the build goes on.
    #[arg(long, value_enum, default_value = "on")]
    lint_gate: Gate,
    /// A cache folder every step uses (`--cache`), relative to the build file's folder.
    #[arg(long, value_name = "DIR")]
    cache: Option<PathBuf>,
}

/// `--lint-gate`.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Gate {
    /// Lint errors fail the build.
    On,
    /// Lint errors are reported only.
    Off,
}

/// `to` relative to the folder `from`, both made absolute by their text.
fn relative(to: &Path, from: &Path) -> PathBuf {
    let (to, from) = (lexical_absolute(to), lexical_absolute(from));
    let common = to
        .components()
        .zip(from.components())
        .take_while(|(a, b)| a == b)
        .count();
    let mut out = PathBuf::new();
    for _ in from.components().skip(common) {
        out.push(Component::ParentDir);
    }
    for part in to.components().skip(common) {
        out.push(part);
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

/// A path as a ninja build line names it: `$`, `:` and spaces escaped.
fn ninja_path(path: &Path) -> String {
    let text = path.to_string_lossy();
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '$' | ':' | ' ' | '\n' => {
                out.push('$');
                out.push(c);
            }
            other => out.push(other),
        }
    }
    out
}

/// A word for `/bin/sh`, single-quoted when it holds anything but plain
/// characters, then escaped for a ninja variable.
fn shell_word(text: &str) -> String {
    let plain = text
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || "/._-+=,".contains(c));
    let word = if plain {
        text.to_string()
    } else {
        format!("'{}'", text.replace('\'', r"'\''"))
    };
    word.replace('$', "$$")
}

/// One model's three steps.
struct ModelSteps {
    source: PathBuf,
    lint: PathBuf,
    baked: PathBuf,
    render: PathBuf,
    /// Pack outputs the model reads: built before its steps run.
    packed: Vec<PathBuf>,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let celkit = match &args.celkit {
        Some(path) => std::path::absolute(path)?,
        None => std::env::current_exe().context("cannot find this celkit's executable")?,
    };
    let folder = args.output.parent().filter(|p| !p.as_os_str().is_empty());
    let here = lexical_absolute(folder.unwrap_or(Path::new(".")));
    let build = here.join(&args.build_dir);
    let is_model = |p: &Path| {
        p.extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| matches!(e.to_ascii_lowercase().as_str(), "gltf" | "glb"))
    };
    let is_job = |p: &Path| p.to_string_lossy().ends_with(".pack.json");
    let models = common::collect_matching(&args.paths, &is_model)?;
    let jobs = common::collect_matching(&args.paths, &is_job)?;
    if models.is_empty() && jobs.is_empty() {
        bail!("no models (.gltf, .glb) or pack job files (*.pack.json) found");
    }
    // Pack outputs, so models that read them are built after them.
    let mut packs = Vec::new();
    for job in &jobs {
        guard::reading_input(job);
        let outputs: Vec<PathBuf> = cel_texpack::read_job_file(job)
            .map_err(|e| anyhow!(e))?
            .into_iter()
            .map(|j| j.output)
            .collect();
        packs.push((job.clone(), outputs));
    }
    let loader = models::ModelLoader::new(&models::RootArg::default(), &args.paths)?;
    let mirrored = |dir: &str, suffix: &str| -> Result<Vec<PathBuf>> {
        mirrored_outputs(&models, &args.paths, &build.join(dir), |rel| {
            let mut name = rel.as_os_str().to_owned();
            name.push(suffix);
            PathBuf::from(name)
        })
    };
    let (lints, bakes, renders) = (
        mirrored("lint", ".json")?,
        mirrored("baked", "")?,
        mirrored("render", ".png")?,
    );
    let steps: Vec<ModelSteps> = models
        .iter()
        .enumerate()
        .map(|(i, model)| {
            let reads = loader.files_of(model);
            let packed = packs
                .iter()
                .flat_map(|(_, outputs)| outputs)
                .filter(|out| reads.iter().any(|r| guard::same_output(r, out)))
                .cloned()
                .collect();
            ModelSteps {
                source: model.clone(),
                lint: lints[i].clone(),
                baked: bakes[i].clone(),
                render: renders[i].clone(),
                packed,
            }
        })
        .collect();
    let text = build_file(&args, &celkit, &here, &steps, &packs);
    if let Some(profile) = &args.profile {
        guard::reading_if_file(profile);
    }
    common::refuse_outputs_over(&[], &[&args.output], false)?;
    common::write_atomic(&args.output, text.as_bytes())?;
    log!(
        "celkit: wrote {} ({} model(s), {} pack job file(s)); run ninja in {}",
        args.output.display(),
        steps.len(),
        packs.len(),
        here.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// The text of the build file; every path relative to `here`, its folder.
fn build_file(
    args: &Args,
    celkit: &Path,
    here: &Path,
    steps: &[ModelSteps],
    packs: &[(PathBuf, Vec<PathBuf>)],
) -> String {
    let rel = |p: &Path| ninja_path(&relative(p, here));
    let word = |p: &Path| shell_word(&relative(p, here).to_string_lossy());
    let profile = args
        .profile
        .as_deref()
        .map(|name| match common::named_file(name) {
            Some(file) => word(file),
            None => shell_word(name),
        });
    // The root every model's files lie in: the build file's folder, or a
    // folder above it that holds the assets too (a baked model refers to
    // its source's textures from under the build folder).
    let root = args.paths.iter().fold(lexical_absolute(here), |root, p| {
        root.components()
            .zip(lexical_absolute(p).components())
            .take_while(|(a, b)| a == b)
            .map(|(a, _)| a)
            .collect()
    });
    let root = match relative(&root, here) {
        dot if dot == Path::new(".") => String::new(),
        up => format!(" --root {}", shell_word(&up.to_string_lossy())),
    };
    let cache = args
        .cache
        .as_ref()
        .map(|dir| format!(" --cache {}", shell_word(&dir.to_string_lossy())))
        .unwrap_or_default();
    let gate = match args.lint_gate {
        Gate::On => "",
        // Exit 1 is findings, the report written; 2 is a run that failed.
        Gate::Off => "; test $$? -le 1",
    };
    let mut f = String::new();
    let mut line = |text: &str| {
        f.push_str(text);
        f.push('\n');
    };
    line(
        "# Written by `celkit ninja`: lint, bake and render every model, run every pack job file.",
    );
    line("# Run ninja in this folder; write the file again when models or job files come or go.");
    line("ninja_required_version = 1.10");
    line(&format!(
        "celkit = {}",
        shell_word(&celkit.to_string_lossy())
    ));
    let profile_flag = match profile {
        Some(profile) => {
            line(&format!("profile = {profile}"));
            " --profile $profile"
        }
        None => "",
    };
    line(&format!("flags ={profile_flag}{root}{cache}"));
    line("");
    let rule = |name: &str, command: &str| {
        format!(
            "rule {name}\n  command = {command}\n  description = {name} $in\n  depfile = $out.d\n  deps = gcc\n"
        )
    };
    line(&rule(
        "lint",
        &format!("$celkit lint $in $flags --format json -o $out --depfile $out.d{gate}"),
    ));
    line(&rule(
        "bake",
        "$celkit bake outline-normals $in $flags -o $out --depfile $out.d",
    ));
    line(&rule(
        "render",
        &format!(
            "$celkit render $in $flags{} -o $out --depfile $out.d",
            args.size
                .as_deref()
                .map(|size| format!(" --size {}", shell_word(size)))
                .unwrap_or_default()
        ),
    ));
    line(&rule(
        "pack",
        &format!("$celkit pack --job $in{cache} --depfile $out.d"),
    ));
    // Every step depends on celkit itself: a new build may write other bytes.
    let mut all: [(&str, Vec<String>); 4] = [
        ("lint", vec![]),
        ("bake", vec![]),
        ("render", vec![]),
        ("pack", vec![]),
    ];
    let exe = ninja_path(celkit);
    for (job, outputs) in packs {
        let outs: Vec<String> = outputs.iter().map(|o| rel(o)).collect();
        line(&format!(
            "build {}: pack {} | {exe}",
            outs.join(" "),
            rel(job)
        ));
        all[3].1.extend(outs);
    }
    for step in steps {
        let order: String = step.packed.iter().map(|p| format!(" {}", rel(p))).collect();
        let (source, baked) = (rel(&step.source), rel(&step.baked));
        let lint = rel(&step.lint);
        let render = rel(&step.render);
        line(&format!("build {lint}: lint {source} | {exe}{order}"));
        line(&format!("build {baked}: bake {source} | {exe}{order}"));
        line(&format!("build {render}: render {baked} | {exe}{order}"));
        all[0].1.push(lint);
        all[1].1.push(baked);
        all[2].1.push(render);
    }
    line("");
    let mut phony = String::new();
    let mut defaults = Vec::new();
    for (name, outputs) in all.iter().filter(|(_, o)| !o.is_empty()) {
        let _ = writeln!(phony, "build {name}: phony {}", outputs.join(" "));
        defaults.push(*name);
    }
    line(phony.trim_end());
    line(&format!("default {}", defaults.join(" ")));
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_relative_to_the_build_file() {
        assert_eq!(
            relative(Path::new("/a/b/c.gltf"), Path::new("/a")),
            Path::new("b/c.gltf")
        );
        assert_eq!(
            relative(Path::new("/x/c.gltf"), Path::new("/a/b")),
            Path::new("../../x/c.gltf")
        );
        assert_eq!(relative(Path::new("/a"), Path::new("/a")), Path::new("."));
    }

    #[test]
    fn escapes_for_ninja_and_the_shell() {
        assert_eq!(
            ninja_path(Path::new("my model:1.gltf")),
            "my$ model$:1.gltf"
        );
        assert_eq!(shell_word("/usr/bin/celkit"), "/usr/bin/celkit");
        assert_eq!(shell_word("/opt/my tools/celkit"), "'/opt/my tools/celkit'");
        assert_eq!(shell_word("it's$"), r"'it'\''s$$'");
    }
}
