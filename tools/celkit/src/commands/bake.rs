//! `celkit bake`: write fixes back into a glTF (outline normals, sRGB repair),
//! leaving the rest of the document as it was.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Result};
use cel_profile::{Channel, Profile};
use cel_scene::{AttributeEdit, Scene};

use crate::cache::{whole_run, Replay};
use crate::invocation::BuildArgs;
use crate::limits::MemoryArg;
use crate::project::Profiles;
use crate::{common, models};

mod summary;

pub use summary::{Baked, Edited};

/// Input, output, overwrite and root flags every bake shares.
#[derive(clap::Args)]
pub struct InOut {
    /// The glTF / GLB to read.
    input: PathBuf,
    /// Where to write the result (`.gltf` or `.glb`; its folder is created).
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    output: Option<PathBuf>,
    /// Allow writing over the input (also the default output when -o is left out).
    #[arg(long)]
    overwrite: bool,
    /// Summary format: human (lines on stderr) or json (a document on stdout).
    #[arg(long, default_value = "human", value_parser = ["human", "json"])]
    format: String,
    #[command(flatten)]
    root: models::RootArg,
    #[command(flatten)]
    memory: MemoryArg,
    #[command(flatten)]
    build: BuildArgs,
}

impl InOut {
    /// The output path, checked against the input before any work.
    fn output(&self) -> Result<PathBuf> {
        let out = match (&self.output, self.overwrite) {
            (Some(out), _) => out.clone(),
            (None, true) => self.input.clone(),
            (None, false) => bail!("give -o OUT (or --overwrite to write over the input)"),
        };
        common::refuse_outputs_over(&[&self.input], &[&out], self.overwrite)?;
        Ok(out)
    }

    /// What the bake `kind` prints on stdout: under `--format json` its
    /// summary, else nothing.
    fn summary(&self, kind: &str, baked: &Baked) -> Result<String> {
        if self.format != "json" {
            return Ok(String::new());
        }
        let mut text = serde_json::to_string_pretty(&baked.json(kind, &self.input))?;
        text.push('\n');
        Ok(text)
    }

    fn loader(&self) -> Result<models::ModelLoader> {
        Ok(
            models::ModelLoader::new(&self.root, std::slice::from_ref(&self.input))?
                .with_memory(self.memory),
        )
    }
}

/// `celkit bake` subcommands.
#[derive(clap::Subcommand)]
pub enum Command {
    /// Write `_OUTLINE_NORMAL`: for each position, the angle-weighted average of the normals
    /// of its coincident corners, so the inverted hull stays closed at hard edges.
    #[command(
        after_help = "Examples:\n  celkit bake outline-normals character.gltf -o character_outline.gltf\n  celkit bake outline-normals character.gltf -o character_outline.gltf --format json"
    )]
    OutlineNormals {
        /// Input and output.
        #[command(flatten)]
        io: InOut,
        /// Profile (its coincident-corner tolerance): a built-in name or a JSON file
        /// (default: celkit.toml's `profile` for the input, else ggxrd).
        #[arg(long, value_name = "NAME|FILE")]
        profile: Option<String>,
    },
    /// Convert sRGB-mangled COLOR_0 control channels back to linear.
    #[command(
        after_help = "Examples:\n  celkit bake fix-srgb character.gltf -o fixed.gltf --channels G,A\n  celkit bake fix-srgb character.gltf -o fixed.gltf   (the channels the lint suspects)"
    )]
    FixSrgb {
        /// Input and output.
        #[command(flatten)]
        io: InOut,
        /// Channels to convert (comma-separated R,G,B,A); default: those
        /// COLOR_SRGB_SUSPECT flags on each primitive.
        #[arg(long, value_name = "R,G,B,A", value_delimiter = ',', value_parser = parse_channel)]
        channels: Option<Vec<Channel>>,
    },
}

fn parse_channel(text: &str) -> Result<Channel, String> {
    Channel::parse(text).ok_or_else(|| format!("`{text}` is not a channel (use R, G, B or A)"))
}

/// Bakes outline normals from `input` into `out`.
pub fn outline_normals(
    loader: &models::ModelLoader,
    input: &Path,
    out: &Path,
    profile: &Profile,
) -> Result<Baked> {
    let scene = loader.load(input)?;
    let edits = cel_lint::fix::bake_outline_normals(&scene, profile);
    let edited = edits.iter().map(|e| edited(e, Vec::new())).collect();
    save(&scene, &edits, out, edited)
}

/// Repairs sRGB-mangled channels from `input` into `out`.
pub fn fix_srgb(
    loader: &models::ModelLoader,
    input: &Path,
    out: &Path,
    channels: Option<&[Channel]>,
) -> Result<Baked> {
    let scene = loader.load(input)?;
    let repairs = cel_lint::fix::fix_srgb(&scene, channels);
    let edits: Vec<AttributeEdit> = repairs.iter().map(|r| r.edit.clone()).collect();
    let edited = repairs
        .iter()
        .map(|r| edited(&r.edit, r.channels.clone()))
        .collect();
    save(&scene, &edits, out, edited)
}

fn edited(edit: &AttributeEdit, channels: Vec<Channel>) -> Edited {
    Edited {
        primitive: format!("/meshes/{}/primitives/{}", edit.mesh, edit.primitive),
        attribute: edit.name.clone(),
        channels,
    }
}

fn save(scene: &Scene, edits: &[AttributeEdit], out: &Path, edited: Vec<Edited>) -> Result<Baked> {
    let plan = scene.save_plan(edits, out).map_err(|e| anyhow!(e))?;
    common::write_plan(&plan)?;
    Ok(Baked {
        written: plan.paths().map(Path::to_path_buf).collect(),
        edited,
    })
}

/// Runs the command: one unit of the cache, the whole bake.
pub fn run(cmd: Command) -> Result<ExitCode> {
    let (io, profile) = match &cmd {
        Command::OutlineNormals { io, profile } => (io, profile.as_deref()),
        Command::FixSrgb { io, .. } => (io, None),
    };
    let shared: Vec<&Path> = profile.and_then(common::named_file).into_iter().collect();
    whole_run(&[&io.input], &shared, || bake(&cmd))
}

/// Bakes, saying what it did in the lines of its replay.
fn bake(cmd: &Command) -> Result<Replay> {
    let mut said = Replay::default();
    match cmd {
        Command::OutlineNormals { io, profile: name } => {
            let profile = Profiles::new(name.as_deref())?.for_file(&io.input)?;
            let out = io.output()?;
            let baked = outline_normals(&io.loader()?, &io.input, &out, &profile)?;
            said.notes.push(format!(
                "celkit: wrote _OUTLINE_NORMAL on {} primitive(s) to {}",
                baked.edited.len(),
                out.display()
            ));
            said.stdout = io.summary("outline-normals", &baked)?;
        }
        Command::FixSrgb { io, channels } => {
            let out = io.output()?;
            let baked = fix_srgb(&io.loader()?, &io.input, &out, channels.as_deref())?;
            if baked.edited.is_empty() {
                said.notes.push(format!(
                    "celkit: nothing to convert; wrote {} unchanged",
                    out.display()
                ));
            }
            said.notes.extend(
                baked
                    .lines()
                    .into_iter()
                    .map(|line| format!("celkit: converted {line}")),
            );
            said.stdout = io.summary("fix-srgb", &baked)?;
        }
    }
    Ok(said)
}
