//! The plain owned scene that the loader fills and every tool reads, one
//! file per glTF object: accessor formats, attributes, meshes and
//! primitives, nodes, skins, materials with their texture references,
//! textures with their samplers, images, the light a model stores, and the
//! [`Scene`] that holds them.

mod accessor_format;
mod attribute;
mod image;
mod light;
mod material;
mod mesh;
mod node;
mod scene;
mod skin;
mod texture;

pub use accessor_format::{AccessorFormat, ComponentType, Dimensions};
pub use attribute::{AttributeInfo, ColorSet};
pub use image::{EncodedImage, ImageSource};
pub use light::StoredLight;
pub use material::{CelTexture, Material, TextureRef, UvTransform};
pub use mesh::{bounds_of, IndexFormat, Mesh, Mode, Primitive};
pub use node::Node;
pub use scene::Scene;
pub use skin::Skin;
pub use texture::{Filter, TextureSource};
