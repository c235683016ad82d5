//! Skins (glTF 2.0 spec §3.7.3): each one's joint nodes and inverse bind
//! matrices, so that a viewer can pose a skinned mesh at the skeleton's
//! stored transforms, where the skinned node's own transform does not apply
//! ([`Skin::pose`]).

use glam::{Mat3, Mat4, Vec3};
use serde_json::Value;

use crate::accessor::{decode_f32, parse};
use crate::buffers::Buffers;
use crate::json::Fields;
use crate::{ComponentType, Dimensions, Mode, Primitive, SceneError, Skin};

/// Reads `skins`; `nodes` is the node count the joints index into.
pub(crate) fn read_skins(
    f: Fields<'_>,
    doc: &Value,
    bufs: &Buffers,
    nodes: usize,
) -> Result<Vec<Skin>, SceneError> {
    let mut out = Vec::new();
    for (i, skin) in f.list(doc, "skins", "")?.iter().enumerate() {
        let at = format!("/skins/{i}");
        let joints = f
            .list(skin, "joints", &at)?
            .iter()
            .enumerate()
            .map(|(k, j)| {
                j.as_u64()
                    .map(|j| j as usize)
                    .filter(|&j| j < nodes)
                    .ok_or_else(|| {
                        f.invalid(
                            format!("{at}/joints/{k}"),
                            format!("must be the index of one of the {nodes} nodes"),
                        )
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let accessors = f.list(doc, "accessors", "")?.len();
        let inverse_bind =
            match f.opt_index(skin, "inverseBindMatrices", &at, accessors, "accessor")? {
                None => vec![Mat4::IDENTITY; joints.len()],
                Some(index) => {
                    let acc = parse(f, doc, index, bufs.views.len())?;
                    if acc.format.dimensions != Dimensions::Mat4
                        || acc.format.component != ComponentType::F32
                    {
                        return Err(f.invalid(
                            format!("{at}/inverseBindMatrices"),
                            format!(
                                "accessor {index} is {}, not MAT4 FLOAT",
                                acc.format.describe()
                            ),
                        ));
                    }
                    if acc.count < joints.len() {
                        return Err(f.invalid(
                            format!("{at}/inverseBindMatrices"),
                            format!(
                                "accessor {index} has {} matrices for {} joints",
                                acc.count,
                                joints.len()
                            ),
                        ));
                    }
                    decode_f32::<16>(f, bufs, &acc, [0.0; 16], false)?
                        .iter()
                        .map(Mat4::from_cols_array)
                        .collect()
                }
            };
        out.push(Skin {
            joints,
            inverse_bind,
        });
    }
    Ok(out)
}

/// A skinned primitive posed by blended joint matrices: each vertex by
/// `Σ weight · joint matrix`, normals and outline normals by that matrix's
/// inverse transpose; the winding is flipped where the blend mirrors the
/// first vertex. `None` without `JOINTS_0` and `WEIGHTS_0`.
pub(crate) fn pose(primitive: &Primitive, joint_matrices: &[Mat4]) -> Option<Primitive> {
    let (joints, weights) = (primitive.joints.as_ref()?, primitive.weights.as_ref()?);
    let blend = |v: usize| -> Mat4 {
        let mut m = Mat4::ZERO;
        let mut total = 0.0;
        if let (Some(j), Some(w)) = (joints.get(v), weights.get(v)) {
            for (&j, &w) in j.iter().zip(w) {
                if let Some(joint) = joint_matrices.get(j as usize).filter(|_| w != 0.0) {
                    m += *joint * w;
                    total += w;
                }
            }
        }
        // Weights should sum to 1; renormalize, and leave unweighted vertices in place.
        if total > 0.0 {
            m * (1.0 / total)
        } else {
            Mat4::IDENTITY
        }
    };
    let mut out = primitive.clone();
    let mut mirrored = false;
    for v in 0..out.positions.len() {
        let m = blend(v);
        if v == 0 {
            mirrored = m.determinant() < 0.0;
        }
        let normal_matrix = Mat3::from_mat4(m).inverse().transpose();
        out.positions[v] = m.transform_point3(Vec3::from(out.positions[v])).to_array();
        for normals in [out.normals.as_mut(), out.outline_normals.as_mut()]
            .into_iter()
            .flatten()
        {
            if let Some(n) = normals.get_mut(v) {
                *n = (normal_matrix * Vec3::from(*n)).to_array();
            }
        }
    }
    if mirrored {
        let flipped = primitive
            .triangles()
            .iter()
            .flat_map(|&[a, b, c]| [a, c, b])
            .collect();
        out.indices = Some(flipped);
        out.mode = Mode::Triangles;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skinned_vertices_blend_their_joints_and_a_mirroring_skin_flips_winding() {
        let mut p =
            Primitive::from_positions(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        p.normals = Some(vec![[0.0, 0.0, 1.0]; 3]);
        p.joints = Some(vec![[0, 1, 0, 0], [0, 0, 0, 0], [1, 0, 0, 0]]);
        p.weights = Some(vec![
            [0.5, 0.5, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
        ]);
        let joints = [
            Mat4::from_translation(Vec3::new(0.0, 0.0, 2.0)),
            Mat4::from_translation(Vec3::new(0.0, 0.0, 4.0)),
        ];
        let moved = pose(&p, &joints).unwrap();
        assert_eq!(moved.positions[0], [0.0, 0.0, 3.0]);
        assert_eq!(moved.positions[1], [1.0, 0.0, 2.0]);
        assert_eq!(moved.positions[2], [0.0, 1.0, 4.0]);
        assert_eq!(moved.indices, None);
        // Without joints and weights there is nothing to pose.
        let bare = Primitive::from_positions(vec![[0.0; 3]; 3]);
        assert!(pose(&bare, &[Mat4::IDENTITY]).is_none());
        let mirror = [Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0)); 2];
        let flipped = pose(&p, &mirror).unwrap();
        assert_eq!(flipped.indices, Some(vec![0, 2, 1]));
        assert_eq!(flipped.normals.unwrap()[0], [0.0, 0.0, 1.0]);
    }
}
