//! The scene flattened into one world-space vertex and triangle list: every
//! drawn mesh instance ([`Scene::mesh_instances`]) contributes its triangle
//! primitives, posed by the node's skin where they are skinned, else moved
//! by the node's world matrix (normals by its inverse transpose, winding
//! flipped under a mirroring matrix). Morph targets stay at weight 0. Authored
//! normals are used as they are; a primitive without normals gets flat
//! normals, as the glTF specification requires, and a note saying so.

use std::path::Path;

use cel_profile::{Profile, VertexColor};
use cel_scene::{Placement, Primitive, Scene};
use glam::{Mat3, Mat4, Vec3};

use crate::PreviewError;

/// One primitive instance in the flattened geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawItem {
    /// JSON pointer of the primitive (`/meshes/M/primitives/P`).
    pub pointer: String,
    /// Material index, `None` for glTF's default material.
    pub material: Option<usize>,
    /// Index of the item's first vertex in [`Geometry`].
    pub first_vertex: u32,
    /// The item's vertex count.
    pub vertex_count: u32,
}

/// World-space vertices and triangles, ready for the rasterizer.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Geometry {
    /// World positions.
    pub positions: Vec<Vec3>,
    /// World shading normals, unit length (zero where authored as zero).
    pub normals: Vec<Vec3>,
    /// World hull directions: `_OUTLINE_NORMAL` when present, else the shading normal.
    pub outline_normals: Vec<Vec3>,
    /// `COLOR_0` RGBA as the shader reads it ([`VertexColor::read_rgba`]).
    pub controls: Vec<[f32; 4]>,
    /// `TEXCOORD_0` and `TEXCOORD_1` (zero where absent).
    pub uvs: Vec<[[f32; 2]; 2]>,
    /// Vertex index in the source primitive (for findings).
    pub source_vertex: Vec<u32>,
    /// Which [`DrawItem`] each vertex belongs to.
    pub vertex_item: Vec<u32>,
    /// Triangles as indices into the vertex arrays, counter-clockwise when front-facing.
    pub triangles: Vec<[u32; 3]>,
    /// The primitive instances.
    pub items: Vec<DrawItem>,
    /// What was tolerated (flat normals made, primitives skipped).
    pub notes: Vec<String>,
}

impl Geometry {
    /// Flattens every mesh instance of `scene`. Meshes no node instances are
    /// drawn only when no node instances any mesh (a bare mesh library).
    /// What they take is charged to the scene's memory budget first. The
    /// profile is not consulted: what a vertex's `COLOR_0` reads is the
    /// same under every profile ([`VertexColor::read_rgba`]).
    pub fn from_scene(scene: &Scene, _profile: &Profile) -> Result<Geometry, PreviewError> {
        let (vertices, triangles) = crate::memory::scene_counts(scene);
        crate::memory::charge_geometry(scene, vertices, triangles)?;
        let mut geometry = Geometry::default();
        geometry.reserve_exact(vertices, triangles);
        for instance in scene.mesh_instances() {
            for primitive in &instance.mesh.primitives {
                match instance.place(primitive) {
                    Placement::Posed(posed) => {
                        geometry.push(&posed, Mat4::IDENTITY, &scene.path)?
                    }
                    Placement::Rigid { world, .. } => {
                        geometry.push(primitive, world, &scene.path)?
                    }
                }
            }
        }
        Ok(geometry)
    }

    /// Flattens primitives built in code, with an identity transform (the
    /// profile is not consulted, as in [`Geometry::from_scene`]).
    pub fn from_primitives(primitives: &[Primitive], _profile: &Profile) -> Geometry {
        let mut geometry = Geometry::default();
        for primitive in primitives {
            // Primitives made in code carry finite data; a NaN shows as a skipped triangle.
            let _ = geometry.push(primitive, Mat4::IDENTITY, Path::new("<memory>"));
        }
        geometry
    }

    /// World-space bounds of every vertex, `None` when there are none.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        let first = *self.positions.first()?;
        Some(
            self.positions
                .iter()
                .fold((first, first), |(lo, hi), p| (lo.min(*p), hi.max(*p))),
        )
    }

    /// Adds one primitive instance.
    fn push(
        &mut self,
        primitive: &Primitive,
        world: Mat4,
        path: &Path,
    ) -> Result<(), PreviewError> {
        if !primitive.mode.is_triangles() {
            self.notes.push(format!(
                "{}: {:?} primitive not drawn (points and lines have no surface)",
                primitive.pointer, primitive.mode
            ));
            return Ok(());
        }
        if let Some(bad) = primitive
            .positions
            .iter()
            .position(|p| p.iter().any(|c| !c.is_finite()))
        {
            return Err(PreviewError::Geometry {
                path: path.to_path_buf(),
                pointer: primitive.attribute_pointer("POSITION"),
                reason: format!(
                    "vertex {bad} has a non-finite position {:?}",
                    primitive.positions[bad]
                ),
            });
        }
        let mut triangles = primitive.triangles();
        // Without normals every corner gets its face normal, so vertices are unshared.
        let flat = primitive.normals.is_none();
        let corner_list: Vec<u32> = if flat {
            self.notes.push(format!(
                "{}: no NORMAL; flat normals used, as glTF specifies",
                primitive.pointer
            ));
            let list = triangles.iter().flatten().copied().collect();
            triangles = (0..triangles.len() as u32)
                .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
                .collect();
            list
        } else {
            (0..primitive.vertex_count() as u32).collect()
        };

        let first = self.positions.len() as u32;
        let item = self.items.len() as u32;
        let normal_matrix = Mat3::from_mat4(world).inverse().transpose();
        let mirrored = world.determinant() < 0.0;
        let color = primitive.color0();
        let has_alpha = color.is_some_and(|c| c.has_alpha());
        let uv = |set: usize, v: usize| {
            primitive
                .texcoord(set)
                .and_then(|t| t.get(v))
                .copied()
                .unwrap_or([0.0, 0.0])
        };
        let unit = |n: Vec3| n.normalize_or_zero();
        for (corner, &v) in corner_list.iter().enumerate() {
            let v = v as usize;
            let position = world.transform_point3(Vec3::from(primitive.positions[v]));
            self.positions.push(position);
            let normal = match &primitive.normals {
                Some(n) => unit(normal_matrix * Vec3::from(n.get(v).copied().unwrap_or([0.0; 3]))),
                None => {
                    let t = corner / 3;
                    let p =
                        |k: usize| Vec3::from(primitive.positions[corner_list[3 * t + k] as usize]);
                    let face = (p(1) - p(0)).cross(p(2) - p(0));
                    unit(normal_matrix * face)
                }
            };
            self.normals.push(normal);
            let outline = primitive
                .outline_normals
                .as_ref()
                .and_then(|o| o.get(v))
                .map(|o| unit(normal_matrix * Vec3::from(*o)))
                .unwrap_or(normal);
            self.outline_normals.push(outline);
            self.controls.push(VertexColor::read_rgba(
                color.and_then(|c| c.values.get(v).copied()),
                has_alpha,
            ));
            self.uvs.push([uv(0, v), uv(1, v)]);
            self.source_vertex.push(v as u32);
            self.vertex_item.push(item);
        }
        for t in triangles {
            let [a, b, c] = t.map(|i| first + i);
            self.triangles
                .push(if mirrored { [a, c, b] } else { [a, b, c] });
        }
        self.items.push(DrawItem {
            pointer: primitive.pointer.clone(),
            material: primitive.material,
            first_vertex: first,
            vertex_count: corner_list.len() as u32,
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirrored_instances_flip_winding() {
        let p = Primitive::from_positions(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        let mut g = Geometry::default();
        g.push(
            &p,
            Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0)),
            Path::new("m"),
        )
        .unwrap();
        assert_eq!(g.triangles, vec![[0, 2, 1]]);
        // No NORMAL: flat normals, mirrored with the mesh, and a note.
        assert!(
            (g.normals[0] - Vec3::Z).length() < 1e-6,
            "{:?}",
            g.normals[0]
        );
        assert_eq!(g.notes.len(), 1);
    }

    #[test]
    fn non_finite_position_names_the_vertex() {
        let p = Primitive::from_positions(vec![[0.0; 3], [f32::NAN, 0.0, 0.0], [0.0; 3]]);
        let mut g = Geometry::default();
        let err = g
            .push(&p, Mat4::IDENTITY, Path::new("m.gltf"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("vertex 1") && err.contains("POSITION"),
            "{err}"
        );
    }

    #[test]
    fn missing_colours_read_white_as_the_lint_says() {
        let p = Primitive::from_positions(vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        let g = Geometry::from_primitives(&[p], &Profile::ggxrd());
        assert_eq!(g.controls, vec![cel_profile::MISSING_COLOR; 3]);
        assert_eq!(cel_profile::MISSING_COLOR, [1.0; 4]);
    }
}
