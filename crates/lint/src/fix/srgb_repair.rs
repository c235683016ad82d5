//! The sRGB repair bake: control channels that an exporter decoded from sRGB
//! (0.5 → 0.214) are encoded back with the sRGB transfer function
//! (IEC 61966-2-1, [`crate::linear_to_srgb`]), which is the exact inverse.
//! Channels are the ones named, or, when none are named, the ones
//! `COLOR_SRGB_SUSPECT` flags on each primitive. The accessor keeps its
//! component type where the writer offers it (VEC4 float, u8, u16); VEC3
//! colours are written as VEC3 float.

use cel_profile::Channel;
use cel_scene::{AttributeData, AttributeEdit, ComponentType, Dimensions, Scene};

use crate::rules::color_srgb_suspect::suspect_channels;
use cel_sampling::linear_to_srgb;

/// `values` with `channels` sRGB-encoded (clamped to [0, 1]); other channels untouched.
pub fn repair_channels(values: &[[f32; 4]], channels: &[Channel]) -> Vec<[f32; 4]> {
    values
        .iter()
        .map(|v| {
            let mut out = *v;
            for c in channels {
                let k = c.index();
                if out[k].is_finite() {
                    out[k] = linear_to_srgb(out[k].clamp(0.0, 1.0));
                }
            }
            out
        })
        .collect()
}

/// One repaired primitive: the edit, and which channels it changed.
#[derive(Debug, Clone, PartialEq)]
pub struct SrgbRepair {
    /// The new `COLOR_0`.
    pub edit: AttributeEdit,
    /// The channels converted.
    pub channels: Vec<Channel>,
}

/// `COLOR_0` edits for every primitive with colours: `channels` converted,
/// or (when `None`) the channels the lint finds sRGB-suspect there.
/// Primitives with nothing to convert get no edit.
pub fn fix_srgb(scene: &Scene, channels: Option<&[Channel]>) -> Vec<SrgbRepair> {
    let mut out = Vec::new();
    for prim in scene.primitives() {
        let Some(color) = prim.color0() else {
            continue;
        };
        let picked: Vec<Channel> = match channels {
            Some(list) => list
                .iter()
                .copied()
                .filter(|c| color.has_alpha() || *c != Channel::A)
                .collect(),
            None => suspect_channels(&color.values, color.has_alpha())
                .into_iter()
                .map(|(c, _)| c)
                .collect(),
        };
        if picked.is_empty() {
            continue;
        }
        let values = repair_channels(&color.values, &picked);
        let data = match (color.format.dimensions, color.format.component) {
            (Dimensions::Vec4, ComponentType::U8) => AttributeData::U8x4Norm(
                values
                    .iter()
                    .map(|v| v.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8))
                    .collect(),
            ),
            (Dimensions::Vec4, ComponentType::U16) => AttributeData::U16x4Norm(
                values
                    .iter()
                    .map(|v| v.map(|c| (c.clamp(0.0, 1.0) * 65535.0).round() as u16))
                    .collect(),
            ),
            (Dimensions::Vec4, _) => AttributeData::F32x4(values),
            _ => AttributeData::F32x3(values.iter().map(|v| [v[0], v[1], v[2]]).collect()),
        };
        out.push(SrgbRepair {
            edit: AttributeEdit {
                mesh: prim.mesh,
                primitive: prim.index,
                name: format!("COLOR_{}", color.set),
                data,
            },
            channels: picked,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use cel_sampling::srgb_to_linear;

    #[test]
    fn decoded_values_come_back_and_other_channels_stay() {
        let mangled = vec![[1.0, srgb_to_linear(0.5), 0.0, srgb_to_linear(0.25)]];
        let fixed = repair_channels(&mangled, &[Channel::G, Channel::A]);
        assert!((fixed[0][1] - 0.5).abs() < 1e-5);
        assert!((fixed[0][3] - 0.25).abs() < 1e-5);
        assert_eq!(fixed[0][0], 1.0);
        assert_eq!(fixed[0][2], 0.0);
    }

    #[test]
    fn repaired_channels_are_no_longer_suspect() {
        let clean: Vec<[f32; 4]> = (0..64)
            .map(|i| [1.0, 0.5, 0.0, [0.25, 0.5, 0.75][i % 3]])
            .collect();
        let mangled: Vec<[f32; 4]> = clean
            .iter()
            .map(|v| [v[0], srgb_to_linear(v[1]), v[2], srgb_to_linear(v[3])])
            .collect();
        let suspects: Vec<Channel> = suspect_channels(&mangled, true)
            .into_iter()
            .map(|(c, _)| c)
            .collect();
        assert_eq!(suspects, vec![Channel::G, Channel::A]);
        let fixed = repair_channels(&mangled, &suspects);
        assert!(suspect_channels(&fixed, true).is_empty());
    }
}
