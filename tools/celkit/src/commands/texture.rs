//! `celkit pack`, `unpack`, `texcheck` and `sss derive`: glue between the
//! flags and `cel-texpack`. One file per command under `texture/`; the
//! per-file entry points are public for `celkit demo`.

mod pack;
mod presets;
mod sss;
mod texcheck;
mod unpack;

use std::path::Path;

use anyhow::{anyhow, Result};
use cel_texpack::{encode_png, Compression, Pixels};

use crate::common;

pub use pack::{pack, PackArgs};
pub use presets::Presets;
pub use sss::{design_rgb8, sss, SssCommand};
pub use texcheck::{check_file, texcheck, TexcheckArgs};
pub use unpack::{unpack, unpack_file, UnpackArgs};

/// Image extensions taken from folders.
const IMAGE_EXTENSIONS: &[&str] = &["png", "tga", "bmp", "jpg", "jpeg", "webp"];

/// Encodes `pixels` and writes them to `path` atomically.
pub fn write_png(path: &Path, pixels: &Pixels, compression: Compression) -> Result<()> {
    let bytes = encode_png(pixels, compression).map_err(|e| anyhow!("{}: {e}", path.display()))?;
    common::write_atomic(path, &bytes)
}

fn parse_compression(text: &str) -> Result<Compression, String> {
    Compression::parse(text)
        .ok_or_else(|| format!("unknown level `{text}` (fastest, fast, balanced, high)"))
}

fn parse_depth(text: &str) -> Result<cel_texpack::Depth, String> {
    cel_texpack::Depth::parse(text).ok_or_else(|| format!("`{text}`: the depth is 8 or 16"))
}
