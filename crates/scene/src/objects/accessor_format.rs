//! An accessor's declared storage format (glTF 2.0 spec §3.6.2
//! "Accessors"): component type, element type and `normalized`, with the
//! names and codes the spec uses and the formats `COLOR_n` may take.

/// glTF accessor component types, with `normalized` kept beside them in [`AccessorFormat`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub enum ComponentType {
    /// 5120
    I8,
    /// 5121
    U8,
    /// 5122
    I16,
    /// 5123
    U16,
    /// 5125
    U32,
    /// 5126
    F32,
}

impl ComponentType {
    /// From the glTF `componentType` code.
    pub fn from_code(code: u64) -> Option<Self> {
        Some(match code {
            5120 => ComponentType::I8,
            5121 => ComponentType::U8,
            5122 => ComponentType::I16,
            5123 => ComponentType::U16,
            5125 => ComponentType::U32,
            5126 => ComponentType::F32,
            _ => return None,
        })
    }

    /// The glTF `componentType` code.
    pub fn code(self) -> u32 {
        match self {
            ComponentType::I8 => 5120,
            ComponentType::U8 => 5121,
            ComponentType::I16 => 5122,
            ComponentType::U16 => 5123,
            ComponentType::U32 => 5125,
            ComponentType::F32 => 5126,
        }
    }

    /// Bytes per component.
    pub fn size(self) -> usize {
        match self {
            ComponentType::I8 | ComponentType::U8 => 1,
            ComponentType::I16 | ComponentType::U16 => 2,
            ComponentType::U32 | ComponentType::F32 => 4,
        }
    }

    /// The name glTF's spec uses (`UNSIGNED_BYTE`, `FLOAT`, …).
    pub fn gltf_name(self) -> &'static str {
        match self {
            ComponentType::I8 => "BYTE",
            ComponentType::U8 => "UNSIGNED_BYTE",
            ComponentType::I16 => "SHORT",
            ComponentType::U16 => "UNSIGNED_SHORT",
            ComponentType::U32 => "UNSIGNED_INT",
            ComponentType::F32 => "FLOAT",
        }
    }
}

/// glTF accessor `type`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub enum Dimensions {
    /// `SCALAR`
    Scalar,
    /// `VEC2`
    Vec2,
    /// `VEC3`
    Vec3,
    /// `VEC4`
    Vec4,
    /// `MAT2`
    Mat2,
    /// `MAT3`
    Mat3,
    /// `MAT4`
    Mat4,
}

impl Dimensions {
    /// From the glTF `type` string.
    pub fn from_name(name: &str) -> Option<Self> {
        Some(match name {
            "SCALAR" => Dimensions::Scalar,
            "VEC2" => Dimensions::Vec2,
            "VEC3" => Dimensions::Vec3,
            "VEC4" => Dimensions::Vec4,
            "MAT2" => Dimensions::Mat2,
            "MAT3" => Dimensions::Mat3,
            "MAT4" => Dimensions::Mat4,
            _ => return None,
        })
    }

    /// The glTF `type` string.
    pub fn name(self) -> &'static str {
        match self {
            Dimensions::Scalar => "SCALAR",
            Dimensions::Vec2 => "VEC2",
            Dimensions::Vec3 => "VEC3",
            Dimensions::Vec4 => "VEC4",
            Dimensions::Mat2 => "MAT2",
            Dimensions::Mat3 => "MAT3",
            Dimensions::Mat4 => "MAT4",
        }
    }

    /// Components per element (matrices without padding).
    pub fn components(self) -> usize {
        match self {
            Dimensions::Scalar => 1,
            Dimensions::Vec2 => 2,
            Dimensions::Vec3 => 3,
            Dimensions::Vec4 | Dimensions::Mat2 => 4,
            Dimensions::Mat3 => 9,
            Dimensions::Mat4 => 16,
        }
    }
}

/// An accessor's storage format as the file declares it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub struct AccessorFormat {
    /// Component type.
    pub component: ComponentType,
    /// Integer components map to [0, 1] or [−1, 1].
    pub normalized: bool,
    /// Element type.
    pub dimensions: Dimensions,
}

impl AccessorFormat {
    /// `VEC4 UNSIGNED_BYTE normalized`, as `info` and messages print it.
    pub fn describe(&self) -> String {
        format!(
            "{} {}{}",
            self.dimensions.name(),
            self.component.gltf_name(),
            if self.normalized { " normalized" } else { "" }
        )
    }

    /// True for the formats glTF 2.0 allows for `COLOR_n`: VEC3/VEC4 of float,
    /// or of normalized unsigned byte / short.
    pub fn is_valid_color(&self) -> bool {
        matches!(self.dimensions, Dimensions::Vec3 | Dimensions::Vec4)
            && match self.component {
                ComponentType::F32 => !self.normalized,
                ComponentType::U8 | ComponentType::U16 => self.normalized,
                _ => false,
            }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_formats_gltf_allows() {
        let f = |c, n, d| AccessorFormat {
            component: c,
            normalized: n,
            dimensions: d,
        };
        assert!(f(ComponentType::F32, false, Dimensions::Vec3).is_valid_color());
        assert!(f(ComponentType::U8, true, Dimensions::Vec4).is_valid_color());
        assert!(f(ComponentType::U16, true, Dimensions::Vec3).is_valid_color());
        assert!(!f(ComponentType::U8, false, Dimensions::Vec4).is_valid_color());
        assert!(!f(ComponentType::F32, false, Dimensions::Vec2).is_valid_color());
        assert!(!f(ComponentType::I16, true, Dimensions::Vec4).is_valid_color());
    }
}
