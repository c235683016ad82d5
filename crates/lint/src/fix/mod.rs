//! The bakes: data written back into a glTF to fix what the lint finds.
//! Each returns [`cel_scene::AttributeEdit`]s for the scene writer, which
//! leaves the rest of the document as it was.

pub mod outline_normals;
pub mod srgb_repair;

pub use outline_normals::{bake_outline_normals, outline_normals};
pub use srgb_repair::{fix_srgb, repair_channels, SrgbRepair};
