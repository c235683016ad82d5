//! A primitive's attributes as the file declares them, and its `COLOR_n`
//! sets decoded to linear RGBA beside their source format.

use crate::{AccessorFormat, ComponentType, Dimensions, Primitive};

/// One attribute of a primitive as the file declares it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AttributeInfo {
    /// Semantic name (`POSITION`, `COLOR_0`, `_OUTLINE_NORMAL`).
    pub name: String,
    /// Accessor index.
    pub accessor: usize,
    /// Declared format.
    pub format: AccessorFormat,
    /// Element count.
    pub count: usize,
    /// JSON pointer of the attribute entry (`/meshes/0/primitives/1/attributes/COLOR_0`).
    pub pointer: String,
}

/// A `COLOR_n` attribute decoded to linear RGBA, keeping its source format.
#[derive(Debug, Clone, PartialEq)]
pub struct ColorSet {
    /// `n` of `COLOR_n`.
    pub set: u32,
    /// Decoded values. VEC3 sources get A = 1.0, as glTF readers do; an
    /// invalid format (VEC2, non-normalized integers) is decoded as far as it
    /// goes (missing channels 0, B and A… see the loader) so the lint can report it.
    pub values: Vec<[f32; 4]>,
    /// The declared format.
    pub format: AccessorFormat,
    /// JSON pointer of the attribute entry.
    pub pointer: String,
    /// Accessor index.
    pub accessor: usize,
}

impl ColorSet {
    /// `COLOR_0` of `primitive` as float VEC4 `values` (for meshes built in code).
    pub fn float_rgba(primitive: &Primitive, values: Vec<[f32; 4]>) -> ColorSet {
        ColorSet {
            set: 0,
            values,
            format: AccessorFormat {
                component: ComponentType::F32,
                normalized: false,
                dimensions: Dimensions::Vec4,
            },
            pointer: primitive.attribute_pointer("COLOR_0"),
            accessor: 0,
        }
    }

    /// True when the source had an alpha channel.
    pub fn has_alpha(&self) -> bool {
        self.format.dimensions == Dimensions::Vec4
    }
}
