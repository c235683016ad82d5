//! One sample on a model triangle: its corners and perspective-correct
//! weights, with each attribute interpolated only when a shader asks for it.

use glam::{Vec2, Vec3, Vec4};

use crate::findings::FindingMarks;
use crate::geometry::Geometry;

/// One sample on a model triangle: its corners and perspective-correct
/// weights; attributes are interpolated on demand, only those a shader needs.
pub(crate) struct Surface<'g> {
    pub geometry: &'g Geometry,
    pub corners: [usize; 3],
    pub weights: [f32; 3],
    pub front: bool,
}

impl Surface<'_> {
    fn mix3(&self, v: &[Vec3]) -> Vec3 {
        let [i0, i1, i2] = self.corners;
        let [b0, b1, b2] = self.weights;
        v[i0] * b0 + v[i1] * b1 + v[i2] * b2
    }

    pub(crate) fn item(&self) -> usize {
        self.geometry.vertex_item[self.corners[0]] as usize
    }

    pub(crate) fn position(&self) -> Vec3 {
        self.mix3(&self.geometry.positions)
    }

    pub(crate) fn normal(&self) -> Vec3 {
        let n = self.mix3(&self.geometry.normals).normalize_or_zero();
        if self.front {
            n
        } else {
            -n
        }
    }

    pub(crate) fn outline_normal(&self) -> Vec3 {
        self.mix3(&self.geometry.outline_normals)
            .normalize_or_zero()
    }

    pub(crate) fn controls(&self) -> [f32; 4] {
        let [i0, i1, i2] = self.corners;
        let [b0, b1, b2] = self.weights;
        let c = |i: usize| Vec4::from_array(self.geometry.controls[i]);
        (c(i0) * b0 + c(i1) * b1 + c(i2) * b2).to_array()
    }

    pub(crate) fn uvs(&self) -> [[f32; 2]; 2] {
        let [i0, i1, i2] = self.corners;
        let [b0, b1, b2] = self.weights;
        let uv = |i: usize, k: usize| Vec2::from_array(self.geometry.uvs[i][k]);
        let mix = |k: usize| (uv(i0, k) * b0 + uv(i1, k) * b1 + uv(i2, k) * b2).to_array();
        [mix(0), mix(1)]
    }

    /// Interpolated "marked" weight, the highest level of the marked
    /// corners, and the level of the sample's primitive.
    pub(crate) fn mark(&self, marks: &FindingMarks) -> (f32, u8, u8) {
        let lv = self.corners.map(|i| marks.vertex[i]);
        let mut weight = 0.0;
        for (l, b) in lv.iter().zip(self.weights) {
            if *l > 0 {
                weight += b;
            }
        }
        (weight, lv[0].max(lv[1]).max(lv[2]), marks.item[self.item()])
    }
}
