//! Packing: each output channel of a preset filled from one channel of an
//! input image (or a constant), converted to the output depth, optionally
//! inverted, and interleaved into one RGBA image. Integer samples all the
//! way: no gamma conversion, no premultiplication or alpha weighting, no
//! reduction to grey. Based on the schema in [`crate::Preset`].

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::preset::{Preset, Slot, Source};
use crate::read::{read_image, ReadLimits};
use crate::resize::{resize_plane, ResizeFilter};
use crate::{ChannelLayout, Depth, Pixels, Plane, Raster, TexError};

/// What fills one output channel.
#[derive(Debug, Clone, PartialEq)]
pub enum SlotInput {
    /// A channel of an image file; `source` overrides the preset's source channel.
    File {
        /// The image.
        path: PathBuf,
        /// The channel to read, if not the preset's.
        source: Option<Source>,
    },
    /// A constant value in [0, 1], stored as given (not inverted).
    Constant(f32),
}

/// How to pack.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PackOptions {
    /// Resample inputs of another size to the first input's size; `None`
    /// makes a size mismatch an error.
    pub resize: Option<ResizeFilter>,
    /// Output depth; `None` gives 16 bits when any input is 16-bit, else 8.
    pub depth: Option<Depth>,
    /// Header limits for the inputs.
    pub limits: ReadLimits,
}

/// An already-decoded input for [`pack_rasters`].
#[derive(Debug, Clone, Copy)]
pub enum SlotValue<'a> {
    /// A channel of a decoded image; `path` names it in errors.
    Image {
        /// The samples.
        raster: &'a Raster,
        /// The file it came from.
        path: &'a Path,
        /// The channel to read.
        source: Source,
    },
    /// A constant value in [0, 1].
    Constant(f32),
}

/// Reads the inputs (each file once, in parallel) and packs them by `preset`.
/// A slot given `None` takes the preset's constant, or is an error.
pub fn pack_files(
    preset: &Preset,
    inputs: &[Option<SlotInput>; 4],
    options: &PackOptions,
) -> Result<Pixels, TexError> {
    let mut paths: Vec<&Path> = inputs
        .iter()
        .filter_map(|i| match i {
            Some(SlotInput::File { path, .. }) => Some(path.as_path()),
            _ => None,
        })
        .collect();
    paths.sort();
    paths.dedup();
    let decoded: Vec<Result<Raster, TexError>> = std::thread::scope(|scope| {
        let handles: Vec<_> = paths
            .iter()
            .map(|path| scope.spawn(move || read_image(path, options.limits).map(|d| d.raster)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("image decoding does not panic"))
            .collect()
    });
    let mut rasters = BTreeMap::new();
    for (path, result) in paths.iter().zip(decoded) {
        rasters.insert(*path, result?);
    }
    let slots = preset.slots();
    let mut values: [Option<SlotValue>; 4] = [None; 4];
    for (i, input) in inputs.iter().enumerate() {
        values[i] = match input {
            Some(SlotInput::File { path, source }) => Some(SlotValue::Image {
                raster: &rasters[path.as_path()],
                path,
                source: source.unwrap_or(slots[i].1.source),
            }),
            Some(SlotInput::Constant(c)) => Some(SlotValue::Constant(*c)),
            None => None,
        };
    }
    pack_rasters(preset, &values, options)
}

/// Packs decoded inputs by `preset` into one RGBA image.
///
/// ```
/// use cel_texpack::{pack_rasters, PackOptions, Preset, SlotValue};
/// let preset = Preset::builtin("orm").unwrap();
/// let grey = image::DynamicImage::ImageLuma8(image::GrayImage::from_pixel(2, 2, image::Luma([9])));
/// let raster = cel_texpack::Raster::new(grey);
/// let path = std::path::Path::new("ao.png");
/// let img = SlotValue::Image { raster: &raster, path, source: cel_texpack::Source::R };
/// let px = pack_rasters(&preset, &[Some(img), Some(SlotValue::Constant(1.0)), Some(SlotValue::Constant(0.0)), None],
///     &PackOptions::default()).unwrap();
/// assert_eq!(&px.bytes[..4], &[9, 255, 0, 255]); // A: the preset's constant 1.0
/// ```
pub fn pack_rasters(
    preset: &Preset,
    inputs: &[Option<SlotValue>; 4],
    options: &PackOptions,
) -> Result<Pixels, TexError> {
    // The size of the first image input, in slot order.
    let (width, height, reference) = inputs
        .iter()
        .find_map(|i| match i {
            Some(SlotValue::Image { raster, path, .. }) => {
                Some((raster.width(), raster.height(), *path))
            }
            _ => None,
        })
        .ok_or(TexError::NoSize)?;
    let depth = options.depth.unwrap_or_else(|| {
        let any16 = inputs.iter().any(|i| {
            matches!(i, Some(SlotValue::Image { raster, .. }) if raster.depth() == Depth::Sixteen)
        });
        if any16 {
            Depth::Sixteen
        } else {
            Depth::Eight
        }
    });
    let slots = preset.slots();
    let mut planes = Vec::with_capacity(4);
    for (i, input) in inputs.iter().enumerate() {
        let (ch, slot) = slots[i];
        let plane = match input {
            Some(SlotValue::Image {
                raster,
                path,
                source,
            }) => {
                let plane = raster
                    .plane(*source)
                    .ok_or_else(|| TexError::MissingChannel {
                        path: path.to_path_buf(),
                        slot: ch,
                        channel: source.name().to_string(),
                    })?;
                let plane = fit(plane, width, height, path, reference, options.resize)?;
                let plane = plane.to_depth(depth);
                if slot.invert {
                    plane.invert()
                } else {
                    plane
                }
            }
            Some(SlotValue::Constant(c)) => constant_plane(ch, *c, width, height, depth)?,
            None => match slot.constant {
                Some(c) => constant_plane(ch, c, width, height, depth)?,
                None => return Err(empty_slot(ch, slot)),
            },
        };
        planes.push(plane);
    }
    let refs: Vec<&Plane> = planes.iter().collect();
    Ok(Pixels::interleave(&refs, ChannelLayout::Rgba))
}

fn empty_slot(ch: char, slot: &Slot) -> TexError {
    TexError::EmptySlot {
        slot: ch,
        name: slot.name.clone(),
    }
}

fn fit(
    plane: Plane,
    width: u32,
    height: u32,
    path: &Path,
    reference: &Path,
    resize: Option<ResizeFilter>,
) -> Result<Plane, TexError> {
    if plane.width == width && plane.height == height {
        return Ok(plane);
    }
    match resize {
        Some(filter) => Ok(resize_plane(&plane, width, height, filter)),
        None => Err(TexError::SizeMismatch {
            path: path.to_path_buf(),
            width: plane.width,
            height: plane.height,
            reference: reference.to_path_buf(),
            expected_width: width,
            expected_height: height,
        }),
    }
}

fn constant_plane(
    ch: char,
    value: f32,
    width: u32,
    height: u32,
    depth: Depth,
) -> Result<Plane, TexError> {
    if !(0.0..=1.0).contains(&value) {
        return Err(TexError::BadConstant { slot: ch, value });
    }
    let sample = (value * f32::from(depth.max())).round() as u16;
    Ok(Plane::filled(width, height, depth, sample))
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::{DynamicImage, ImageBuffer, Luma};

    fn grey8(w: u32, h: u32, f: impl Fn(u32, u32) -> u8) -> Raster {
        Raster::new(DynamicImage::ImageLuma8(ImageBuffer::from_fn(
            w,
            h,
            |x, y| Luma([f(x, y)]),
        )))
    }

    fn grey16(w: u32, h: u32, f: impl Fn(u32, u32) -> u16) -> Raster {
        Raster::new(DynamicImage::ImageLuma16(ImageBuffer::from_fn(
            w,
            h,
            |x, y| Luma([f(x, y)]),
        )))
    }

    fn img<'a>(raster: &'a Raster, path: &'a str) -> Option<SlotValue<'a>> {
        Some(SlotValue::Image {
            raster,
            path: Path::new(path),
            source: Source::R,
        })
    }

    fn ilm() -> Preset {
        Preset::builtin("ggxrd-ilm").unwrap()
    }

    #[test]
    fn four_greys_land_in_their_channels_unchanged() {
        let r = grey8(4, 3, |x, y| (x * 10 + y) as u8);
        let g = grey8(4, 3, |x, _| 128 + x as u8);
        let b = grey8(4, 3, |_, y| y as u8);
        let a = grey8(4, 3, |x, y| if x == y { 0 } else { 255 });
        let inputs = [img(&r, "r"), img(&g, "g"), img(&b, "b"), img(&a, "a")];
        let px = pack_rasters(&ilm(), &inputs, &PackOptions::default()).unwrap();
        assert_eq!(px.depth, Depth::Eight);
        for (t, texel) in px.bytes.chunks_exact(4).enumerate() {
            let (x, y) = (t as u32 % 4, t as u32 / 4);
            assert_eq!(
                texel,
                [
                    (x * 10 + y) as u8,
                    128 + x as u8,
                    y as u8,
                    if x == y { 0 } else { 255 }
                ]
            );
        }
    }

    #[test]
    fn any_sixteen_bit_input_makes_a_sixteen_bit_pack() {
        let r = grey16(2, 2, |x, _| 1000 * x as u16);
        let g = grey8(2, 2, |_, _| 1);
        let inputs = [
            img(&r, "r"),
            img(&g, "g"),
            Some(SlotValue::Constant(0.5)),
            Some(SlotValue::Constant(1.0)),
        ];
        let px = pack_rasters(&ilm(), &inputs, &PackOptions::default()).unwrap();
        assert_eq!(px.depth, Depth::Sixteen);
        // Texel (1, 0): R 1000, G 1·257, B round(0.5·65535), A 65535.
        assert_eq!(&px.bytes[8..16], &[3, 232, 1, 1, 128, 0, 255, 255]);
    }

    #[test]
    fn asking_for_eight_bits_rounds_sixteen_bit_inputs() {
        let r = grey16(1, 1, |_, _| 257 * 100 + 129);
        let inputs = [img(&r, "r"), img(&r, "r"), img(&r, "r"), img(&r, "r")];
        let options = PackOptions {
            depth: Some(Depth::Eight),
            ..PackOptions::default()
        };
        let px = pack_rasters(&ilm(), &inputs, &options).unwrap();
        assert_eq!(px.bytes, vec![101; 4]);
    }

    #[test]
    fn invert_slot_stores_one_minus_value() {
        let rough = grey8(1, 1, |_, _| 55);
        let inputs = [
            img(&rough, "m"),
            img(&rough, "o"),
            img(&rough, "d"),
            img(&rough, "rough"),
        ];
        let px = pack_rasters(
            &Preset::builtin("unity-mask").unwrap(),
            &inputs,
            &PackOptions::default(),
        )
        .unwrap();
        assert_eq!(px.bytes, vec![55, 55, 55, 200]);
    }

    #[test]
    fn slot_without_input_or_constant_is_an_error_naming_it() {
        let r = grey8(1, 1, |_, _| 0);
        let inputs = [img(&r, "r"), img(&r, "g"), img(&r, "b"), None];
        let e = pack_rasters(&ilm(), &inputs, &PackOptions::default()).unwrap_err();
        assert!(matches!(e, TexError::EmptySlot { slot: 'a', .. }), "{e}");
        assert!(e.to_string().contains("lines"), "{e}");
    }

    #[test]
    fn constant_out_of_range_is_an_error() {
        let r = grey8(1, 1, |_, _| 0);
        let inputs = [img(&r, "r"), Some(SlotValue::Constant(1.5)), None, None];
        let e = pack_rasters(&ilm(), &inputs, &PackOptions::default()).unwrap_err();
        assert!(matches!(e, TexError::BadConstant { slot: 'g', .. }), "{e}");
    }

    #[test]
    fn size_mismatch_is_an_error_unless_resize_is_asked() {
        let r = grey8(4, 4, |_, _| 10);
        let g = grey8(2, 2, |_, _| 20);
        let inputs = [
            img(&r, "r.png"),
            img(&g, "g.png"),
            img(&r, "b"),
            img(&r, "a"),
        ];
        let e = pack_rasters(&ilm(), &inputs, &PackOptions::default()).unwrap_err();
        let text = e.to_string();
        assert!(
            text.starts_with("g.png: 2×2") && text.contains("r.png is 4×4"),
            "{text}"
        );
        let options = PackOptions {
            resize: Some(ResizeFilter::Nearest),
            ..PackOptions::default()
        };
        let px = pack_rasters(&ilm(), &inputs, &options).unwrap();
        assert_eq!((px.width, px.height), (4, 4));
        assert!(px.bytes.chunks_exact(4).all(|t| t[1] == 20));
    }

    #[test]
    fn alpha_source_on_an_image_without_alpha_is_an_error() {
        let r = grey8(1, 1, |_, _| 0);
        let a = SlotValue::Image {
            raster: &r,
            path: Path::new("lines.png"),
            source: Source::A,
        };
        let inputs = [img(&r, "r"), img(&r, "g"), img(&r, "b"), Some(a)];
        let e = pack_rasters(&ilm(), &inputs, &PackOptions::default()).unwrap_err();
        assert!(
            matches!(e, TexError::MissingChannel { slot: 'a', .. }),
            "{e}"
        );
    }

    #[test]
    fn all_constants_has_no_size() {
        let c = Some(SlotValue::Constant(0.0));
        let e = pack_rasters(&ilm(), &[c, c, c, c], &PackOptions::default()).unwrap_err();
        assert!(matches!(e, TexError::NoSize));
    }
}
