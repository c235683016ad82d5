//! What a render costs in memory per vertex, per triangle and per texel,
//! charged to the scene's memory budget ([`cel_scene::Scene::memory`])
//! before the geometry is flattened and before each texture is converted:
//! a small file can instance a large mesh from many nodes, or name an
//! image of 8192² texels, and the renderer's copies of those are many
//! times the file.

use std::mem::size_of;

use cel_scene::{Mode, Primitive, Scene};
use glam::{Vec3, Vec4};

use crate::geometry::Geometry;
use crate::raster::ScreenTriangle;
use crate::PreviewError;

/// Bytes kept per flattened vertex: the [`Geometry`] arrays, and a frame's
/// clip-space positions of the model and of the hull.
pub(crate) const BYTES_PER_VERTEX: u64 = (3 * size_of::<Vec3>()
    + size_of::<[f32; 4]>()
    + size_of::<[[f32; 2]; 2]>()
    + 2 * size_of::<u32>()
    + 2 * size_of::<Vec4>()) as u64;

/// Bytes kept per triangle: its corner indices, and a frame's set-up
/// triangles of the model and the hull pass with their band entries.
pub(crate) const BYTES_PER_TRIANGLE: u64 =
    (size_of::<[u32; 3]>() + 2 * (size_of::<ScreenTriangle>() + size_of::<u32>())) as u64;

/// Triangles a primitive draws (0 for points and lines).
pub(crate) fn triangle_count(primitive: &Primitive) -> u64 {
    let n = primitive
        .indices
        .as_ref()
        .map_or(primitive.vertex_count(), Vec::len) as u64;
    match primitive.mode {
        Mode::Triangles => n / 3,
        Mode::TriangleStrip | Mode::TriangleFan => n.saturating_sub(2),
        _ => 0,
    }
}

/// Flattened vertices of a primitive: its own, or three per triangle when
/// it has no normals (flat normals unshare the corners).
pub(crate) fn vertex_count(primitive: &Primitive) -> u64 {
    if !primitive.mode.is_triangles() {
        0
    } else if primitive.normals.is_none() {
        3 * triangle_count(primitive)
    } else {
        primitive.vertex_count() as u64
    }
}

/// The vertices and triangles [`Geometry::from_scene`] will flatten.
pub(crate) fn scene_counts(scene: &Scene) -> (u64, u64) {
    let (mut vertices, mut triangles) = (0u64, 0u64);
    for instance in scene.mesh_instances() {
        for p in &instance.mesh.primitives {
            vertices = vertices.saturating_add(vertex_count(p));
            triangles = triangles.saturating_add(triangle_count(p));
        }
    }
    (vertices, triangles)
}

/// Charges the flattened geometry of `scene` to its budget.
pub(crate) fn charge_geometry(
    scene: &Scene,
    vertices: u64,
    triangles: u64,
) -> Result<(), PreviewError> {
    let bytes = vertices
        .saturating_mul(BYTES_PER_VERTEX)
        .saturating_add(triangles.saturating_mul(BYTES_PER_TRIANGLE));
    scene
        .memory
        .charge(bytes, || {
            format!("the render's geometry ({vertices} vertices, {triangles} triangles)")
        })
        .map_err(|e| PreviewError::Budget {
            path: scene.path.clone(),
            reason: e,
        })
}

impl Geometry {
    /// Reserves room for `vertices` and `triangles` more, exactly.
    pub(crate) fn reserve_exact(&mut self, vertices: u64, triangles: u64) {
        let v = vertices as usize;
        self.positions.reserve_exact(v);
        self.normals.reserve_exact(v);
        self.outline_normals.reserve_exact(v);
        self.controls.reserve_exact(v);
        self.uvs.reserve_exact(v);
        self.source_vertex.reserve_exact(v);
        self.vertex_item.reserve_exact(v);
        self.triangles.reserve_exact(triangles as usize);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_follow_the_mode_and_flat_normals() {
        let mut p = Primitive::from_positions(vec![[0.0; 3]; 6]);
        assert_eq!((triangle_count(&p), vertex_count(&p)), (2, 6));
        p.indices = Some(vec![0, 1, 2, 2, 1, 3, 3, 1, 4]);
        assert_eq!((triangle_count(&p), vertex_count(&p)), (3, 9));
        p.normals = Some(vec![[0.0, 0.0, 1.0]; 6]);
        assert_eq!(vertex_count(&p), 6);
        p.mode = Mode::TriangleStrip;
        assert_eq!(triangle_count(&p), 7);
        p.mode = Mode::Lines;
        assert_eq!((triangle_count(&p), vertex_count(&p)), (0, 0));
    }
}
