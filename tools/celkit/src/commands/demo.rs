//! `celkit demo`: every stage on the bundled samples, outputs in `./celkit-demo/`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};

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

/// Where a demo stage reads and writes.
pub struct DemoContext {
    /// The bundled samples folder.
    pub samples: PathBuf,
    /// The output folder (exists).
    pub out: PathBuf,
}

impl DemoContext {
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

type Stage = fn(&DemoContext) -> Result<Vec<PathBuf>>;

/// The stages in pipeline order; each returns the files it wrote.
const STAGES: &[(&str, Stage)] = &[
    ("info", super::info::demo),
    ("lint", super::lint::demo),
    ("bake", super::bake::demo),
    ("pack", super::texture::demo),
    ("lines", super::lines::demo),
    ("render", super::render::demo),
];

/// Runs the demo.
pub fn run(args: Args) -> Result<ExitCode> {
    let samples = args.samples.unwrap_or_else(default_samples);
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("{}: cannot create", args.out.display()))?;
    let ctx = DemoContext {
        samples,
        out: args.out,
    };
    let mut written = Vec::new();
    for (name, stage) in STAGES {
        eprintln!("== {name}");
        let files = stage(&ctx).with_context(|| format!("demo stage `{name}`"))?;
        written.extend(files);
    }
    println!("celkit demo wrote {} file(s):", written.len());
    for file in &written {
        println!("  {}", file.display());
    }
    Ok(ExitCode::SUCCESS)
}
