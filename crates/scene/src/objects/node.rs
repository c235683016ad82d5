//! A scene-graph node (glTF 2.0 spec, "Nodes and Hierarchy") with its
//! world matrix resolved.

/// A scene-graph node, with its world transform resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// Index in `nodes`.
    pub index: usize,
    /// Name, if any.
    pub name: Option<String>,
    /// Mesh instanced here.
    pub mesh: Option<usize>,
    /// Skin, if skinned.
    pub skin: Option<usize>,
    /// Column-major world matrix (parents applied).
    pub world: glam::Mat4,
    /// The world matrix has a negative determinant: winding is flipped.
    pub mirrored: bool,
}
