//! `celkit demo`: every stage on the bundled samples, outputs in
//! `./celkit-demo/`. Each stage is a file here that calls the libraries, or
//! a command's public entry point, on the samples; the commands know
//! nothing of the demo.

mod bake;
mod info;
mod lines;
mod lint;
mod pack;
mod render;
mod report;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};

use crate::common::collect_inputs;
use crate::guard;
use crate::models::{ModelLoader, RootArg};

/// `celkit demo` arguments.
#[derive(clap::Args)]
#[command(after_help = "Example:\n  celkit demo\n  celkit demo --out /tmp/celkit-demo")]
pub struct Args {
    /// Folder for the outputs.
    #[arg(long, default_value = "celkit-demo")]
    out: PathBuf,
    /// Folder holding the bundled samples.
    #[arg(long)]
    samples: Option<PathBuf>,
}

/// The arguments of a hidden `demo-stage` command that runs one stage alone.
#[derive(clap::Args)]
pub struct StageArgs {
    /// Folder holding the samples.
    #[arg(long)]
    samples: PathBuf,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
}

/// Where a demo stage reads and writes.
pub struct DemoPaths {
    /// The bundled samples folder.
    pub samples: PathBuf,
    /// The output folder (exists).
    pub out: PathBuf,
    /// Loads the samples and the stages' outputs, which refer back to the
    /// samples: the asset root is the folder holding both.
    pub loader: ModelLoader,
}

impl DemoPaths {
    /// Creates the output folder; notes every sample as read, so that no
    /// stage writes over one (`--out samples/textures`).
    fn new(samples: PathBuf, out: PathBuf) -> Result<DemoPaths> {
        std::fs::create_dir_all(&out)
            .with_context(|| format!("{}: cannot create", out.display()))?;
        let real = |p: &Path| {
            std::fs::canonicalize(p).with_context(|| format!("{}: cannot read", p.display()))
        };
        let (a, b) = (real(&samples)?, real(&out)?);
        let both: PathBuf = a
            .components()
            .zip(b.components())
            .take_while(|(x, y)| x == y)
            .map(|(x, _)| x)
            .collect();
        let kinds = ["gltf", "bin", "png", "json"];
        for file in collect_inputs(std::slice::from_ref(&samples), &kinds).unwrap_or_default() {
            guard::reading_input(&file);
        }
        let root = RootArg { root: Some(both) };
        Ok(DemoPaths {
            loader: ModelLoader::new(&root, &[])?,
            samples,
            out,
        })
    }

    /// The clean sample character.
    pub fn clean_sample(&self) -> PathBuf {
        self.samples.join("character.gltf")
    }

    /// The sample with seeded convention mistakes.
    pub fn mistakes_sample(&self) -> PathBuf {
        self.samples.join("character_mistakes.gltf")
    }

    /// A path in the output folder.
    pub fn output(&self, name: &str) -> PathBuf {
        self.out.join(name)
    }
}

fn default_samples() -> PathBuf {
    let here = Path::new("samples");
    if here.join("character.gltf").exists() {
        return here.to_path_buf();
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("samples")
}

type Stage = fn(&DemoPaths) -> Result<Vec<PathBuf>>;

/// The stages in pipeline order; each returns the files it wrote.
const STAGES: &[(&str, Stage)] = &[
    ("info", info::stage),
    ("lint", lint::stage),
    ("bake", bake::stage),
    ("pack", pack::stage),
    ("lines", lines::stage),
    ("render", render::stage),
    ("report", report::stage),
];

/// Runs the demo.
pub fn run(args: Args) -> Result<ExitCode> {
    let paths = DemoPaths::new(args.samples.unwrap_or_else(default_samples), args.out)?;
    let mut written = Vec::new();
    for (name, stage) in STAGES {
        info!("== {name}");
        let files = stage(&paths).with_context(|| format!("demo stage `{name}`"))?;
        written.extend(files);
    }
    let mut listing = format!("celkit demo wrote {} file(s):\n", written.len());
    for file in &written {
        listing.push_str(&format!("  {}\n", file.display()));
    }
    crate::common::emit(None, &listing)?;
    Ok(ExitCode::SUCCESS)
}

/// Runs the `lines` stage alone, listing the files it wrote.
pub fn run_lines_stage(args: StageArgs) -> Result<ExitCode> {
    let paths = DemoPaths::new(args.samples, args.out)?;
    let listing: String = lines::stage(&paths)?
        .iter()
        .map(|file| format!("{}\n", file.display()))
        .collect();
    crate::common::emit(None, &listing)?;
    Ok(ExitCode::SUCCESS)
}
