//! Skins (glTF 2.0 spec §3.7.3): each one's joint nodes and inverse bind
//! matrices, so that a viewer can pose a skinned mesh at the skeleton's
//! stored transforms, where the skinned node's own transform does not apply.

use glam::Mat4;
use serde_json::Value;

use crate::accessor::{decode_f32, parse};
use crate::buffers::Buffers;
use crate::json::Fields;
use crate::{ComponentType, Dimensions, SceneError, Skin};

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
