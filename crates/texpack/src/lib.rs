//! Channel packing, unpacking and checking of the ilm texture (CONVENTIONS.md
//! §2) and other channel-packed maps (ORM, Unity mask map, MRA, RMA), by a
//! declared schema: a [`Preset`]. Data stays data: samples are integers from
//! input to output, never gamma-converted, premultiplied or reduced to grey,
//! and output PNGs carry no colour-space or time chunks.
//!
//! Also the texture check ([`check_texture`]: sizes, colour tags, ranges,
//! shadow-threshold shares, Motomura line faults) and the SSS derivation
//! from a colour designer's shadow colours ([`derive_sss`]).
//!
//! ```
//! use cel_texpack::{pack_rasters, unpack, PackOptions, Preset, Raster, SlotValue, Source};
//! let preset = Preset::builtin("ggxrd-ilm").unwrap();
//! let grey = Raster::new(image::GrayImage::from_pixel(4, 4, image::Luma([77])).into());
//! let slot = Some(SlotValue::Image { raster: &grey, path: "g.png".as_ref(), source: Source::R });
//! let packed = pack_rasters(&preset, &[slot, slot, slot, slot], &PackOptions::default()).unwrap();
//! assert!(packed.bytes.iter().all(|&b| b == 77));
//! ```

pub mod check;
mod error;
mod job;
mod pack;
mod pixel_buffers;
mod preset;
mod read;
mod resize;
mod srgb;
mod sss;
mod unpack;
mod write;

pub use check::{check_texture, CheckInput, Marks, INFO, RULES};
pub use error::TexError;
pub use job::{parse_job_file, parse_slot_file, read_job_file, PackJob};
pub use pack::{pack_files, pack_rasters, PackOptions, SlotInput, SlotValue};
pub use pixel_buffers::{convert_sample, ChannelLayout, Depth, Pixels, Plane, Raster};
pub use preset::{Preset, Role, Slot, Slots, Source, CHANNELS};
pub use read::{decode_image, read_image, ColorTags, Decoded, ReadLimits};
pub use resize::{resize_plane, ResizeFilter};
pub use srgb::{linear_to_srgb, parse_hex_colour, srgb_to_linear};
pub use sss::{derive_sss, SssResult, SSS_INFO, SSS_RULES};
pub use unpack::{unpack, UnpackedMap};
pub use write::{encode_png, png_chunk_types, Compression};
