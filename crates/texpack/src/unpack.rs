//! Unpacking: each channel of a packed texture written as its own
//! greyscale map, named by the preset's slot, with the slot's invert undone,
//! so that unpacking a pack gives the packed samples back bit for bit.

use crate::preset::{Preset, Source};
use crate::{ChannelLayout, Depth, Pixels, Raster, TexError};

/// One unpacked map.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnpackedMap {
    /// The output channel (`r`, `g`, `b`, `a`).
    pub channel: char,
    /// The slot name: the map's file stem.
    pub name: String,
    /// The greyscale samples.
    pub pixels: Pixels,
}

/// Splits `raster` by `preset`. `depth` converts the samples (see
/// [`crate::convert_sample`]); `None` keeps the packed depth. A channel the
/// image does not have (A of an RGB file) is skipped when the preset gives
/// that slot a constant, and is an error otherwise.
///
/// ```
/// use cel_texpack::{unpack, Preset, Raster};
/// let rgba = image::RgbaImage::from_pixel(1, 1, image::Rgba([1, 2, 3, 4]));
/// let maps = unpack(&Raster::new(rgba.into()), &Preset::builtin("ggxrd-ilm").unwrap(), None, "ilm.png").unwrap();
/// assert_eq!(maps[3].name, "lines");
/// assert_eq!(maps[3].pixels.bytes, vec![4]);
/// ```
pub fn unpack(
    raster: &Raster,
    preset: &Preset,
    depth: Option<Depth>,
    path: impl AsRef<std::path::Path>,
) -> Result<Vec<UnpackedMap>, TexError> {
    let sources = [Source::R, Source::G, Source::B, Source::A];
    let mut maps = Vec::new();
    for ((channel, slot), source) in preset.slots().into_iter().zip(sources) {
        let has = match source {
            Source::A => raster.has_alpha(),
            _ => true,
        };
        if !has {
            if slot.constant.is_some() {
                continue;
            }
            return Err(TexError::MissingChannel {
                path: path.as_ref().to_path_buf(),
                slot: channel,
                channel: channel.to_string(),
            });
        }
        let plane = raster.plane(source).expect("channel presence checked");
        let plane = if slot.invert { plane.invert() } else { plane };
        let plane = plane.to_depth(depth.unwrap_or(raster.depth()));
        maps.push(UnpackedMap {
            channel,
            name: slot.name.clone(),
            pixels: Pixels::interleave(&[&plane], ChannelLayout::Grey),
        });
    }
    Ok(maps)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{pack_rasters, PackOptions, SlotValue};
    use image::{DynamicImage, ImageBuffer, Luma};
    use std::path::Path;

    fn grey(seed: u32, sixteen: bool) -> Raster {
        let f = move |x: u32, y: u32| (x * 31 + y * 17 + seed * 101).wrapping_mul(2654435761) >> 16;
        if sixteen {
            Raster::new(DynamicImage::ImageLuma16(ImageBuffer::from_fn(
                5,
                3,
                |x, y| Luma([f(x, y) as u16]),
            )))
        } else {
            Raster::new(DynamicImage::ImageLuma8(ImageBuffer::from_fn(
                5,
                3,
                |x, y| Luma([f(x, y) as u8]),
            )))
        }
    }

    #[test]
    fn pack_then_unpack_is_exact_for_every_preset_and_depth() {
        for name in Preset::builtin_names() {
            let preset = Preset::builtin(name).unwrap();
            for sixteen in [false, true] {
                let inputs: Vec<Raster> = (0..4).map(|s| grey(s, sixteen)).collect();
                let values: [Option<SlotValue>; 4] = std::array::from_fn(|i| {
                    Some(SlotValue::Image {
                        raster: &inputs[i],
                        path: Path::new("in.png"),
                        source: Source::R,
                    })
                });
                let packed = pack_rasters(&preset, &values, &PackOptions::default()).unwrap();
                let raster = Raster::new(to_image(&packed));
                let maps = unpack(&raster, &preset, None, "p.png").unwrap();
                assert_eq!(maps.len(), 4);
                for (map, input) in maps.iter().zip(&inputs) {
                    let expected = input.plane(Source::R).unwrap();
                    let got: Vec<u16> = match map.pixels.depth {
                        Depth::Eight => map.pixels.bytes.iter().map(|&b| u16::from(b)).collect(),
                        Depth::Sixteen => map
                            .pixels
                            .bytes
                            .chunks_exact(2)
                            .map(|c| u16::from_be_bytes([c[0], c[1]]))
                            .collect(),
                    };
                    assert_eq!(got, expected.values, "{name} {} 16={sixteen}", map.name);
                }
            }
        }
    }

    fn to_image(px: &Pixels) -> DynamicImage {
        match px.depth {
            Depth::Eight => DynamicImage::ImageRgba8(
                ImageBuffer::from_raw(px.width, px.height, px.bytes.clone()).unwrap(),
            ),
            Depth::Sixteen => {
                let v: Vec<u16> = px
                    .bytes
                    .chunks_exact(2)
                    .map(|c| u16::from_be_bytes([c[0], c[1]]))
                    .collect();
                DynamicImage::ImageRgba16(ImageBuffer::from_raw(px.width, px.height, v).unwrap())
            }
        }
    }

    #[test]
    fn rgb_file_skips_a_constant_alpha_slot_but_not_a_data_one() {
        let rgb = Raster::new(DynamicImage::ImageRgb8(ImageBuffer::from_pixel(
            1,
            1,
            image::Rgb([1, 2, 3]),
        )));
        let maps = unpack(&rgb, &Preset::builtin("orm").unwrap(), None, "orm.png").unwrap();
        assert_eq!(maps.len(), 3);
        let e = unpack(
            &rgb,
            &Preset::builtin("ggxrd-ilm").unwrap(),
            None,
            "ilm.png",
        )
        .unwrap_err();
        assert!(
            matches!(e, TexError::MissingChannel { slot: 'a', .. }),
            "{e}"
        );
    }
}
