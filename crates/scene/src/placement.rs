//! Where each drawn mesh instance is in the world (glTF 2.0 spec §3.7.4
//! "Instantiation" and §3.7.3 "Skins"): a node with a mesh draws it; a
//! primitive skinned by the node's skin is posed by its joints (joint world
//! × inverse bind, blended by the vertex weights) and the skinned node's
//! own matrix does not apply; any other primitive is moved by the node's
//! world matrix, mirrored when that matrix's determinant is negative.
//! Every tool that places geometry in the world (the renderer, the line
//! check) asks here, so they agree on where a vertex is.

use glam::Mat4;

use crate::{Mesh, Node, Primitive, Scene};

/// One drawn instance of a mesh: the mesh, the node that places it, and
/// the skinning matrices of that node's skin.
#[derive(Debug, Clone)]
pub struct MeshInstance<'a> {
    /// The mesh drawn.
    pub mesh: &'a Mesh,
    /// The node that instances it; `None` for a mesh drawn where it is
    /// stored, because no node instances any mesh (a bare mesh library).
    pub node: Option<&'a Node>,
    /// The node's skin as skinning matrices (`joint world × inverse bind`,
    /// one per joint); `None` without a skin.
    joint_matrices: Option<Vec<Mat4>>,
}

/// How one primitive of a [`MeshInstance`] reaches world space.
#[derive(Debug, Clone, PartialEq)]
pub enum Placement {
    /// Posed by the instance's skin: the primitive with its vertices (and
    /// normals) already in world space, its winding flipped where the blend
    /// mirrors. The node's own matrix does not apply.
    Posed(Box<Primitive>),
    /// Stored vertices moved rigidly by `world`: the node's world matrix, or
    /// the identity for a mesh no node places.
    Rigid {
        /// Column-major world matrix.
        world: Mat4,
        /// `world` has a negative determinant: winding is flipped.
        mirrored: bool,
    },
}

impl<'a> MeshInstance<'a> {
    /// The instance `node` makes of its mesh; `None` when it has no mesh.
    fn of_node(scene: &'a Scene, node: &'a Node) -> Option<Self> {
        let mesh = scene.meshes.get(node.mesh?)?;
        let skin = node.skin.and_then(|s| scene.skins.get(s));
        Some(MeshInstance {
            mesh,
            node: Some(node),
            joint_matrices: skin.map(|s| s.joint_matrices(&scene.nodes)),
        })
    }

    /// The world matrix of a rigid placement (identity without a node).
    pub fn world(&self) -> Mat4 {
        self.node.map_or(Mat4::IDENTITY, |n| n.world)
    }

    /// Where `primitive`, one of the mesh's, is drawn: posed by the skin
    /// when the node has one and the primitive has `JOINTS_0` and
    /// `WEIGHTS_0`, otherwise moved by the node's world matrix.
    pub fn place(&self, primitive: &Primitive) -> Placement {
        let posed = self
            .joint_matrices
            .as_ref()
            .and_then(|joints| crate::skins::pose(primitive, joints));
        match posed {
            Some(posed) => Placement::Posed(Box::new(posed)),
            None => Placement::Rigid {
                world: self.world(),
                mirrored: self.node.is_some_and(|n| n.mirrored),
            },
        }
    }
}

impl Scene {
    /// Every drawn mesh instance, in node order: each node that instances a
    /// mesh draws it. When no node instances any mesh (a bare mesh
    /// library), each mesh is drawn once where it is stored.
    ///
    /// ```
    /// let document = serde_json::json!({
    ///     "asset": {"version": "2.0"},
    ///     "meshes": [{"primitives": []}],
    ///     "nodes": [{"mesh": 0, "translation": [1.0, 0.0, 0.0]}, {"mesh": 0}, {}]
    /// });
    /// let path = std::path::Path::new("m.gltf");
    /// let scene = cel_scene::Scene::from_document(path, false, document, None).unwrap();
    /// let worlds: Vec<_> = scene.mesh_instances().map(|i| i.world().w_axis.x).collect();
    /// assert_eq!(worlds, [1.0, 0.0]);
    /// ```
    pub fn mesh_instances(&self) -> impl Iterator<Item = MeshInstance<'_>> {
        let placed = self.nodes.iter().any(|n| n.mesh.is_some());
        let by_node = self
            .nodes
            .iter()
            .filter_map(|node| MeshInstance::of_node(self, node));
        let stored = self.meshes.iter().map(|mesh| MeshInstance {
            mesh,
            node: None,
            joint_matrices: None,
        });
        by_node.chain(stored.filter(move |_| !placed))
    }

    /// The instance placed by the first node (in node order) that
    /// instances mesh `mesh`; `None` when no node does.
    pub fn first_instance_of(&self, mesh: usize) -> Option<MeshInstance<'_>> {
        self.instances_of(mesh)
            .find_map(|node| MeshInstance::of_node(self, node))
    }

    /// `primitive` (one of `mesh`'s) in world space as the first instance of
    /// its mesh draws it: posed by the skin, or its positions moved by the
    /// node's world matrix (normals and the rest as stored); unchanged when
    /// no node instances the mesh. For checks that measure on the model in
    /// world units (the line check, texture footprints).
    pub fn placed_primitive(&self, primitive: &Primitive) -> Primitive {
        match self
            .first_instance_of(primitive.mesh)
            .map(|instance| instance.place(primitive))
        {
            Some(Placement::Posed(posed)) => *posed,
            Some(Placement::Rigid { world, .. }) => {
                let mut moved = primitive.clone();
                for p in &mut moved.positions {
                    *p = world.transform_point3(glam::Vec3::from(*p)).to_array();
                }
                moved
            }
            None => primitive.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    fn node(index: usize, mesh: Option<usize>, skin: Option<usize>, world: Mat4) -> Node {
        Node {
            index,
            name: None,
            mesh,
            skin,
            world,
            mirrored: world.determinant() < 0.0,
        }
    }

    fn scene(nodes: Vec<Node>, skins: Vec<crate::Skin>) -> Scene {
        let mut triangle =
            Primitive::from_positions(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        triangle.joints = Some(vec![[0; 4]; 3]);
        triangle.weights = Some(vec![[1.0, 0.0, 0.0, 0.0]; 3]);
        let mesh = |index| Mesh {
            index,
            name: None,
            pointer: format!("/meshes/{index}"),
            primitives: vec![triangle.clone()],
        };
        Scene {
            path: "t.gltf".into(),
            binary: false,
            document: serde_json::Value::Null,
            buffers: Vec::new(),
            buffer_sources: Vec::new(),
            meshes: vec![mesh(0), mesh(1)],
            nodes,
            materials: Vec::new(),
            textures: Vec::new(),
            images: Vec::new(),
            skins,
            animations: 0,
            extensions_used: Vec::new(),
            extensions_required: Vec::new(),
            notes: Vec::new(),
            memory: cel_limits::MemoryBudget::default().meter(),
            light: None,
        }
    }

    #[test]
    fn a_skinned_node_poses_by_its_joints_and_ignores_its_own_matrix() {
        let joint = Mat4::from_translation(Vec3::new(0.0, 0.0, 5.0));
        let skin = crate::Skin {
            joints: vec![1],
            inverse_bind: vec![Mat4::IDENTITY],
        };
        let far = Mat4::from_translation(Vec3::new(100.0, 0.0, 0.0));
        let s = scene(
            vec![node(0, Some(0), Some(0), far), node(1, None, None, joint)],
            vec![skin],
        );
        let instances: Vec<_> = s.mesh_instances().collect();
        assert_eq!(instances.len(), 1);
        let Placement::Posed(posed) = instances[0].place(&s.meshes[0].primitives[0]) else {
            panic!("a skinned primitive is posed");
        };
        assert_eq!(posed.positions[1], [1.0, 0.0, 5.0]);
        // Without joints and weights the same node places it rigidly.
        let bare = Primitive::from_positions(vec![[1.0, 0.0, 0.0]]);
        assert_eq!(
            instances[0].place(&bare),
            Placement::Rigid {
                world: far,
                mirrored: false
            }
        );
    }

    #[test]
    fn rigid_instances_carry_the_node_matrix_and_its_mirroring() {
        let mirror = Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0));
        let s = scene(
            vec![
                node(0, Some(1), None, mirror),
                node(1, None, None, Mat4::IDENTITY),
            ],
            Vec::new(),
        );
        let instances: Vec<_> = s.mesh_instances().collect();
        // Only the instanced mesh is drawn once a node instances any mesh.
        assert_eq!(instances.len(), 1);
        assert_eq!(instances[0].mesh.index, 1);
        assert_eq!(
            instances[0].place(&s.meshes[1].primitives[0]),
            Placement::Rigid {
                world: mirror,
                mirrored: true
            }
        );
        assert!(s.first_instance_of(1).is_some());
        assert!(s.first_instance_of(0).is_none());
    }

    #[test]
    fn a_mesh_library_draws_every_mesh_where_it_is_stored() {
        let s = scene(vec![node(0, None, None, Mat4::IDENTITY)], Vec::new());
        let instances: Vec<_> = s.mesh_instances().collect();
        assert_eq!(
            instances.iter().map(|i| i.mesh.index).collect::<Vec<_>>(),
            [0, 1]
        );
        assert!(instances.iter().all(|i| i.node.is_none()));
        assert_eq!(
            instances[0].place(&s.meshes[0].primitives[0]),
            Placement::Rigid {
                world: Mat4::IDENTITY,
                mirrored: false
            }
        );
    }
}
