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
use crate::{common, guard, models};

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
        after_help = "Example:\n  celkit bake outline-normals character.gltf -o character_outline.gltf"
    )]
    OutlineNormals {
        /// Input and output.
        #[command(flatten)]
        io: InOut,
        /// Profile (its coincident-corner tolerance): a built-in name or a JSON file.
        #[arg(long, default_value = "ggxrd", value_name = "NAME|FILE")]
        profile: String,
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

/// Bakes outline normals from `input` into `out`; returns how many primitives got one.
pub fn outline_normals(
    loader: &models::ModelLoader,
    input: &Path,
    out: &Path,
    profile: &Profile,
) -> Result<usize> {
    let scene = loader.load(input)?;
    let edits = cel_lint::fix::bake_outline_normals(&scene, profile);
    save(&scene, &edits, out)?;
    Ok(edits.len())
}

/// Repairs sRGB-mangled channels from `input` into `out`; returns one line
/// per changed primitive.
pub fn fix_srgb(
    loader: &models::ModelLoader,
    input: &Path,
    out: &Path,
    channels: Option<&[Channel]>,
) -> Result<Vec<String>> {
    let scene = loader.load(input)?;
    let repairs = cel_lint::fix::fix_srgb(&scene, channels);
    let edits: Vec<AttributeEdit> = repairs.iter().map(|r| r.edit.clone()).collect();
    save(&scene, &edits, out)?;
    Ok(repairs
        .iter()
        .map(|r| {
            let letters: String = r.channels.iter().map(|c| c.letter()).collect();
            format!(
                "/meshes/{}/primitives/{}: {} channels {letters}",
                r.edit.mesh, r.edit.primitive, r.edit.name
            )
        })
        .collect())
}

fn save(scene: &Scene, edits: &[AttributeEdit], out: &Path) -> Result<()> {
    let plan = scene.save_plan(edits, out).map_err(|e| anyhow!(e))?;
    common::write_plan(&plan)
}

/// Runs the command: one unit of the cache, the whole bake.
pub fn run(cmd: Command) -> Result<ExitCode> {
    let (io, profile) = match &cmd {
        Command::OutlineNormals { io, profile } => (io, Some(profile.as_str())),
        Command::FixSrgb { io, .. } => (io, None),
    };
    let shared: Vec<&Path> = profile.and_then(common::named_file).into_iter().collect();
    whole_run(&[&io.input], &shared, || bake(&cmd))
}

/// Bakes, saying what it did in the lines of its replay.
fn bake(cmd: &Command) -> Result<Replay> {
    let mut said = Vec::new();
    match cmd {
        Command::OutlineNormals { io, profile: name } => {
            let profile = Profile::resolve(name).map_err(|e| anyhow!("--profile: {e}"))?;
            guard::reading_if_file(name);
            let out = io.output()?;
            let n = outline_normals(&io.loader()?, &io.input, &out, &profile)?;
            said.push(format!(
                "celkit: wrote _OUTLINE_NORMAL on {n} primitive(s) to {}",
                out.display()
            ));
        }
        Command::FixSrgb { io, channels } => {
            let out = io.output()?;
            let changed = fix_srgb(&io.loader()?, &io.input, &out, channels.as_deref())?;
            if changed.is_empty() {
                said.push(format!(
                    "celkit: nothing to convert; wrote {} unchanged",
                    out.display()
                ));
            }
            said.extend(
                changed
                    .iter()
                    .map(|line| format!("celkit: converted {line}")),
            );
        }
    }
    Ok(Replay {
        stderr: said,
        ..Replay::default()
    })
}
