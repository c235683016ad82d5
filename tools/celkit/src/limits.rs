//! `--max-memory`, taken by every command that reads assets: the memory
//! budget of each input file (`cel_limits`), handed to the glTF loader
//! (through [`crate::models::ModelLoader::with_memory`]) and the image
//! readers as their load options.

use cel_scene::MemoryBudget;
use cel_texpack::ReadLimits;

/// The `--max-memory` flag.
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct MemoryArg {
    /// Memory budget per input file: what its decoding may allocate
    /// (accessors, meshopt output, images, and the geometry, textures and
    /// ink analysis derived from them), in bytes or with K, M, G (1024-based).
    /// A file that needs more is refused with exit 2.
    #[arg(long = "max-memory", value_name = "SIZE", default_value = "2G")]
    pub max_memory: MemoryBudget,
}

impl MemoryArg {
    /// The image reader's limits.
    pub fn read_limits(&self) -> ReadLimits {
        ReadLimits {
            memory: self.max_memory,
            ..ReadLimits::default()
        }
    }
}
