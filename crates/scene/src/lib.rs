//! glTF 2.0 (`.gltf` with external or `data:` buffers, and `.glb`) read into a
//! plain owned [`Scene`], and written back with only the changed attributes
//! replaced. This is the only celkit crate that knows glTF.
//!
//! Every mesh, primitive and accessor carries its RFC 6901 JSON pointer, and
//! every attribute keeps its source format (VEC3 or VEC4; float, normalized
//! u8 or u16, …), because the lint reports on both.

mod accessor;
mod asset_root;
mod atomic_file;
mod buffer_source;
mod buffers;
mod edit;
mod error;
mod facing;
mod glb;
mod images;
mod json;
mod light;
mod load;
mod materials;
mod meshes;
mod meshopt_decode;
mod meshopt_filters;
mod new_asset;
mod nodes;
mod objects;
mod placement;
mod relative_uri;
mod skins;
mod synthetic;
mod uri;
mod write;

pub use asset_root::AssetRoot;
pub use atomic_file::write_file_atomic;
pub use buffer_source::BufferSource;
pub use cel_limits::{ImageLimitError, MemoryBudget, Meter, OverBudget};
pub use edit::{AttributeData, AttributeEdit};
pub use error::SceneError;
pub use facing::Facing;
pub use images::{decode_image_bytes, MAX_IMAGE_SIDE};
pub use load::{LoadOptions, SUPPORTED_EXTENSIONS};
pub use new_asset::*;
pub use objects::*;
pub use placement::{MeshInstance, Placement};
pub use synthetic::synthetic_grid;
pub use write::SavePlan;
