//! What a bake changes: attributes to replace or add, by primitive.

/// New data for one attribute.
#[derive(Debug, Clone, PartialEq)]
pub enum AttributeData {
    /// FLOAT VEC2.
    F32x2(Vec<[f32; 2]>),
    /// FLOAT VEC3.
    F32x3(Vec<[f32; 3]>),
    /// FLOAT VEC4.
    F32x4(Vec<[f32; 4]>),
    /// UNSIGNED_BYTE VEC4 normalized.
    U8x4Norm(Vec<[u8; 4]>),
    /// UNSIGNED_SHORT VEC4 normalized.
    U16x4Norm(Vec<[u16; 4]>),
}

impl AttributeData {
    /// Element count.
    pub fn len(&self) -> usize {
        match self {
            AttributeData::F32x2(v) => v.len(),
            AttributeData::F32x3(v) => v.len(),
            AttributeData::F32x4(v) => v.len(),
            AttributeData::U8x4Norm(v) => v.len(),
            AttributeData::U16x4Norm(v) => v.len(),
        }
    }

    /// True when there are no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Replace (or add) attribute `name` of primitive `primitive` of mesh `mesh`.
#[derive(Debug, Clone, PartialEq)]
pub struct AttributeEdit {
    /// Mesh index.
    pub mesh: usize,
    /// Primitive index within the mesh.
    pub primitive: usize,
    /// Attribute semantic (`_OUTLINE_NORMAL`, `COLOR_0`).
    pub name: String,
    /// The new values, one per vertex.
    pub data: AttributeData,
}
