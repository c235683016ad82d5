//! A skin (glTF 2.0 spec §3.7.3 "Skins"): its joints and their inverse bind
//! matrices, and the skinning matrices and pose they give.

use crate::{Node, Primitive};

/// A skin: its joint nodes and each joint's inverse bind matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct Skin {
    /// Node indices of the joints, in `JOINTS_n` order.
    pub joints: Vec<usize>,
    /// One per joint (identity where the file gives none).
    pub inverse_bind: Vec<glam::Mat4>,
}

impl Skin {
    /// Each joint's skinning matrix at the skeleton's stored transforms:
    /// `joint world × inverse bind` (glTF 2.0 spec §3.7.3.3).
    pub fn joint_matrices(&self, nodes: &[Node]) -> Vec<glam::Mat4> {
        self.joints
            .iter()
            .zip(&self.inverse_bind)
            .map(|(&j, ibm)| nodes.get(j).map_or(glam::Mat4::IDENTITY, |n| n.world) * *ibm)
            .collect()
    }

    /// `primitive`, skinned by this skin, posed in world space at the
    /// skeleton's stored node transforms (linear blend of `JOINTS_0` /
    /// `WEIGHTS_0`; normals by the inverse transpose; winding flipped where
    /// the blend mirrors). The skinned node's own matrix does not apply.
    /// `None` when the primitive has no joints and weights.
    pub fn pose(&self, primitive: &Primitive, nodes: &[Node]) -> Option<Primitive> {
        crate::skins::pose(primitive, &self.joint_matrices(nodes))
    }
}
