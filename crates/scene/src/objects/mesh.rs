//! Meshes and their primitives (glTF 2.0 spec §3.7.2 "Meshes"): each
//! primitive's topology, decoded attributes and indices, and the triangles
//! and bounds every tool reads from them.

use crate::{AttributeInfo, ColorSet};

/// glTF primitive topology.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Mode {
    /// 0
    Points,
    /// 1
    Lines,
    /// 2
    LineLoop,
    /// 3
    LineStrip,
    /// 4 (the default)
    Triangles,
    /// 5
    TriangleStrip,
    /// 6
    TriangleFan,
}

impl Mode {
    /// From the glTF `mode` code.
    pub fn from_code(code: u64) -> Option<Self> {
        Some(match code {
            0 => Mode::Points,
            1 => Mode::Lines,
            2 => Mode::LineLoop,
            3 => Mode::LineStrip,
            4 => Mode::Triangles,
            5 => Mode::TriangleStrip,
            6 => Mode::TriangleFan,
            _ => return None,
        })
    }

    /// True for the three triangle modes.
    pub fn is_triangles(self) -> bool {
        matches!(
            self,
            Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
        )
    }
}

/// Width of the index buffer as stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum IndexFormat {
    /// u8 indices.
    U8,
    /// u16 indices.
    U16,
    /// u32 indices.
    U32,
}

/// One mesh primitive with every attribute decoded to `f32`.
#[derive(Debug, Clone, PartialEq)]
pub struct Primitive {
    /// Index of the mesh it belongs to.
    pub mesh: usize,
    /// Index within the mesh.
    pub index: usize,
    /// JSON pointer, `/meshes/M/primitives/P`.
    pub pointer: String,
    /// Topology.
    pub mode: Mode,
    /// Material index.
    pub material: Option<usize>,
    /// `POSITION`, dequantized (KHR_mesh_quantization), sparse applied.
    pub positions: Vec<[f32; 3]>,
    /// `NORMAL`, dequantized; as authored, never renormalised or recomputed.
    pub normals: Option<Vec<[f32; 3]>>,
    /// `TANGENT`.
    pub tangents: Option<Vec<[f32; 4]>>,
    /// `TEXCOORD_n` at index n (a gap in the numbering leaves an empty vector).
    pub texcoords: Vec<Vec<[f32; 2]>>,
    /// Every `COLOR_n`, ordered by n.
    pub colors: Vec<ColorSet>,
    /// `_OUTLINE_NORMAL`, the hull direction baked by `celkit bake outline-normals`.
    pub outline_normals: Option<Vec<[f32; 3]>>,
    /// `JOINTS_0`, kept as data (rendering is in bind pose).
    pub joints: Option<Vec<[u16; 4]>>,
    /// `WEIGHTS_0`.
    pub weights: Option<Vec<[f32; 4]>>,
    /// Number of morph targets (kept as data; rendering uses weight 0).
    pub morph_targets: usize,
    /// Indices, or `None` for non-indexed geometry.
    pub indices: Option<Vec<u32>>,
    /// How the indices were stored.
    pub index_format: Option<IndexFormat>,
    /// Every attribute as declared, including custom ones.
    pub attributes: Vec<AttributeInfo>,
}

impl Primitive {
    /// An empty triangle primitive with the given positions, for building meshes in code.
    pub fn from_positions(positions: Vec<[f32; 3]>) -> Self {
        Primitive {
            mesh: 0,
            index: 0,
            pointer: "/meshes/0/primitives/0".to_string(),
            mode: Mode::Triangles,
            material: None,
            positions,
            normals: None,
            tangents: None,
            texcoords: Vec::new(),
            colors: Vec::new(),
            outline_normals: None,
            joints: None,
            weights: None,
            morph_targets: 0,
            indices: None,
            index_format: None,
            attributes: Vec::new(),
        }
    }

    /// Vertex count.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// `COLOR_0`, if present.
    pub fn color0(&self) -> Option<&ColorSet> {
        self.colors.iter().find(|c| c.set == 0)
    }

    /// `TEXCOORD_n`, if present and non-empty.
    pub fn texcoord(&self, n: usize) -> Option<&[[f32; 2]]> {
        self.texcoords
            .get(n)
            .filter(|t| !t.is_empty())
            .map(|t| t.as_slice())
    }

    /// The JSON pointer of attribute `name` (`…/attributes/NAME`), whether or not it exists.
    pub fn attribute_pointer(&self, name: &str) -> String {
        format!("{}/attributes/{}", self.pointer, name)
    }

    /// Triangles as vertex-index triples, for any triangle mode, indexed or
    /// not. Strips alternate winding as the spec says; indices out of range
    /// are dropped (the loader has already reported them). Empty for points and lines.
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        let n = self.positions.len() as u32;
        let seq: Vec<u32> = match &self.indices {
            Some(i) => i.clone(),
            None => (0..n).collect(),
        };
        let mut tris = Vec::new();
        match self.mode {
            Mode::Triangles => tris.extend(seq.chunks_exact(3).map(|c| [c[0], c[1], c[2]])),
            Mode::TriangleStrip => {
                for i in 2..seq.len() {
                    tris.push(if i % 2 == 0 {
                        [seq[i - 2], seq[i - 1], seq[i]]
                    } else {
                        [seq[i - 1], seq[i - 2], seq[i]]
                    });
                }
            }
            Mode::TriangleFan => {
                for i in 2..seq.len() {
                    tris.push([seq[0], seq[i - 1], seq[i]]);
                }
            }
            _ => {}
        }
        tris.retain(|t| t.iter().all(|&v| v < n));
        tris
    }

    /// How many triangles [`Primitive::triangles`] gives, without building
    /// them (a triangle list is counted in place).
    pub fn triangle_count(&self) -> usize {
        let n = self.positions.len() as u32;
        match (self.mode, &self.indices) {
            (Mode::Triangles, Some(indices)) => indices
                .as_chunks::<3>()
                .0
                .iter()
                .filter(|t| t.iter().all(|&v| v < n))
                .count(),
            (Mode::Triangles, None) => self.positions.len() / 3,
            _ => self.triangles().len(),
        }
    }

    /// Axis-aligned bounds `(min, max)` of the positions, ignoring non-finite
    /// values; `None` when there are none.
    pub fn bounds(&self) -> Option<([f32; 3], [f32; 3])> {
        bounds_of(self.positions.iter())
    }
}

/// Bounds of finite points.
pub fn bounds_of<'a>(points: impl Iterator<Item = &'a [f32; 3]>) -> Option<([f32; 3], [f32; 3])> {
    let mut min = [f32::INFINITY; 3];
    let mut max = [f32::NEG_INFINITY; 3];
    let mut any = false;
    for p in points.filter(|p| p.iter().all(|c| c.is_finite())) {
        any = true;
        for k in 0..3 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    any.then_some((min, max))
}

/// A mesh: a list of primitives.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Index in `meshes`.
    pub index: usize,
    /// Name, if any.
    pub name: Option<String>,
    /// JSON pointer, `/meshes/M`.
    pub pointer: String,
    /// Primitives.
    pub primitives: Vec<Primitive>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_and_fans_become_triangles() {
        let mut p = Primitive::from_positions(vec![[0.0; 3]; 5]);
        p.mode = Mode::TriangleStrip;
        assert_eq!(p.triangles(), vec![[0, 1, 2], [2, 1, 3], [2, 3, 4]]);
        p.mode = Mode::TriangleFan;
        assert_eq!(p.triangles(), vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
        p.mode = Mode::Lines;
        assert!(p.triangles().is_empty());
    }

    #[test]
    fn out_of_range_indices_are_dropped() {
        let mut p = Primitive::from_positions(vec![[0.0; 3]; 3]);
        p.indices = Some(vec![0, 1, 2, 0, 1, 7]);
        assert_eq!(p.triangles(), vec![[0, 1, 2]]);
    }

    #[test]
    fn the_triangle_count_is_the_length_of_the_triangles() {
        let mut p = Primitive::from_positions(vec![[0.0; 3]; 7]);
        for mode in [
            Mode::Triangles,
            Mode::TriangleStrip,
            Mode::TriangleFan,
            Mode::Points,
        ] {
            p.mode = mode;
            for indices in [None, Some(vec![0, 1, 2, 0, 1, 7, 3, 4, 5, 6])] {
                p.indices = indices;
                assert_eq!(p.triangle_count(), p.triangles().len(), "{mode:?}");
            }
        }
        p.mode = Mode::Triangles;
        assert_eq!(
            p.triangle_count(),
            2,
            "the triangle over vertex 7 is dropped"
        );
    }
}
