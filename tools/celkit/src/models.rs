//! Reading models the way every command does: under the asset root
//! (`--root`, or the default for each input), with every file a load reads
//! noted by the [`guard`], so no output of the run can land on it.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context, Result};
use cel_scene::{AssetRoot, LoadOptions, MemoryBudget, Scene};

use crate::guard;
use crate::limits::MemoryArg;

/// `--root`, taken by every command that reads models.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct RootArg {
    /// The asset root: every file a model refers to (buffers, images,
    /// sidecar textures) must lie inside it. Default: celkit.toml's `root`,
    /// else the working directory when the model lies inside it, else the
    /// folder named on the command line that holds it, else the model's own
    /// folder.
    #[arg(long, value_name = "DIR")]
    pub root: Option<PathBuf>,
}

/// Loads the models of a run under the asset root, noting every file each
/// load reads with the [`guard`].
pub struct ModelLoader {
    explicit: Option<AssetRoot>,
    folders: Vec<PathBuf>,
    memory: MemoryBudget,
}

impl ModelLoader {
    /// For inputs named by `paths` (files or folders), under `--root`, else
    /// the config's `root`.
    pub fn new(root: &RootArg, paths: &[PathBuf]) -> Result<ModelLoader> {
        let setting = crate::project::settings()?
            .root
            .or_flag(root.root.clone().map(Some));
        let explicit = match &setting.value {
            Some(dir) => Some(AssetRoot::new(dir).with_context(|| {
                format!(
                    "{} {}: not a folder",
                    setting.blame("--root", "root"),
                    dir.display()
                )
            })?),
            None => None,
        };
        Ok(ModelLoader {
            explicit,
            folders: paths.iter().filter(|p| p.is_dir()).cloned().collect(),
            memory: MemoryBudget::default(),
        })
    }

    /// Loads each model under the memory budget of `--max-memory`.
    pub fn with_memory(self, memory: MemoryArg) -> ModelLoader {
        ModelLoader {
            memory: memory.max_memory,
            ..self
        }
    }

    /// The asset root of `input`: `--root`, or the default root, with the
    /// named folder `input` was found in.
    pub fn root_for(&self, input: &Path) -> AssetRoot {
        self.explicit.clone().unwrap_or_else(|| {
            let walked = self.folders.iter().find(|d| input.starts_with(d));
            AssetRoot::for_input(input, walked.map(PathBuf::as_path))
        })
    }

    fn options(&self, input: &Path) -> LoadOptions {
        LoadOptions {
            root: Some(self.root_for(input)),
            memory: self.memory,
        }
    }

    /// Loads `input`, noting the files it read.
    pub fn load(&self, input: &Path) -> Result<Scene> {
        guard::reading_input(input);
        let scene = Scene::load_with(input, &self.options(input)).map_err(|e| anyhow!(e))?;
        for file in scene.files() {
            guard::reading(&file);
        }
        Ok(scene)
    }

    /// The files loading `input` reads (itself, its buffers and images, the
    /// sidecar textures), listed without loading it; the input alone when
    /// it cannot be read.
    pub fn files_of(&self, input: &Path) -> Vec<PathBuf> {
        Scene::referenced_files(input, &self.options(input))
            .unwrap_or_else(|_| vec![input.to_path_buf()])
    }

    /// Notes the files each of `inputs` will read, before any output is
    /// written (a batch that writes as it goes must not write over a file a
    /// later model reads). Unreadable inputs are left to their load.
    pub fn note_files_of(&self, inputs: &[PathBuf]) {
        for input in inputs {
            guard::reading_input(input);
            if let Ok(files) = Scene::referenced_files(input, &self.options(input)) {
                files.iter().for_each(|f| guard::reading(f));
            }
        }
    }
}
