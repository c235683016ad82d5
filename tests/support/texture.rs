//! What is shared by the texture integration tests: run the real binary in
//! a temp dir, write test images built in code, read PNG chunks and texels.

pub use super::{code, stderr, stdout};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A temp dir for one test, and the binary.
pub struct Run {
    pub dir: tempfile::TempDir,
}

impl Run {
    pub fn new() -> Run {
        Run {
            dir: tempfile::tempdir().expect("temp dir"),
        }
    }

    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }

    /// Runs `celkit` with `line` split at spaces (no quoting: test arguments have no spaces).
    pub fn cmd(&self, line: &str) -> Output {
        let args: Vec<&str> = line.split_whitespace().collect();
        self.celkit(&args)
    }

    /// Runs `celkit ARGS` in the temp dir under the shell resource limits
    /// `limits` (`ulimit` options, such as `-v 1048576` for 1 GiB of
    /// address space or `-n 256` open files).
    pub fn celkit_limited(&self, limits: &str, args: &[&str]) -> Output {
        Command::new("sh")
            .arg("-c")
            .arg(format!("ulimit {limits} && exec \"$0\" \"$@\""))
            .arg(env!("CARGO_BIN_EXE_celkit"))
            .args(args)
            .current_dir(self.dir.path())
            .env("NO_COLOR", "1")
            .output()
            .expect("celkit runs")
    }

    /// Runs `celkit ARGS` in the temp dir.
    pub fn celkit(&self, args: &[&str]) -> Output {
        Command::new(env!("CARGO_BIN_EXE_celkit"))
            .args(args)
            .current_dir(self.dir.path())
            .env("NO_COLOR", "1")
            .output()
            .expect("celkit runs")
    }
}

/// A deterministic 8-bit pattern, different per `seed`.
pub fn pattern(x: u32, y: u32, seed: u32) -> u8 {
    ((x * 37 + y * 101 + seed * 53) ^ (x * y + seed)) as u8
}

/// A deterministic 16-bit pattern, different per `seed`, using all 16 bits.
pub fn pattern16(x: u32, y: u32, seed: u32) -> u16 {
    ((x * 7919 + y * 104_729 + seed * 15_485_863) ^ (x * y * 31 + seed)) as u16
}

/// Saves an 8-bit greyscale PNG.
pub fn grey8(path: &Path, w: u32, h: u32, f: impl Fn(u32, u32) -> u8) {
    image::GrayImage::from_fn(w, h, |x, y| image::Luma([f(x, y)]))
        .save(path)
        .expect("save");
}

/// Saves a 16-bit greyscale PNG.
pub fn grey16(path: &Path, w: u32, h: u32, f: impl Fn(u32, u32) -> u16) {
    image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::from_fn(w, h, |x, y| image::Luma([f(x, y)]))
        .save(path)
        .expect("save");
}

/// Saves an 8-bit RGBA PNG.
pub fn rgba8(path: &Path, w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) {
    image::RgbaImage::from_fn(w, h, |x, y| image::Rgba(f(x, y)))
        .save(path)
        .expect("save");
}

/// Writes a PNG with the `png` crate: any colour type and depth, optional
/// palette and colour chunks. `data` is in PNG sample order.
pub struct RawPng<'a> {
    pub width: u32,
    pub height: u32,
    pub color: png::ColorType,
    pub depth: png::BitDepth,
    pub data: &'a [u8],
    pub palette: Option<Vec<u8>>,
    pub trns: Option<Vec<u8>>,
    pub srgb: bool,
    pub gamma: Option<f32>,
}

impl<'a> RawPng<'a> {
    pub fn new(width: u32, height: u32, color: png::ColorType, data: &'a [u8]) -> Self {
        RawPng {
            width,
            height,
            color,
            depth: png::BitDepth::Eight,
            data,
            palette: None,
            trns: None,
            srgb: false,
            gamma: None,
        }
    }

    pub fn save(&self, path: &Path) {
        let mut out = Vec::new();
        {
            let mut e = png::Encoder::new(&mut out, self.width, self.height);
            e.set_color(self.color);
            e.set_depth(self.depth);
            if let Some(p) = &self.palette {
                e.set_palette(p.clone());
            }
            if let Some(t) = &self.trns {
                e.set_trns(t.clone());
            }
            if self.srgb {
                e.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
            }
            if let Some(g) = self.gamma {
                e.set_source_gamma(png::ScaledFloat::new(g));
            }
            let mut w = e.write_header().expect("header");
            w.write_image_data(self.data).expect("data");
        }
        std::fs::write(path, out).expect("write");
    }
}

/// The chunk types of a PNG file, in order.
pub fn chunk_types(path: &Path) -> Vec<String> {
    cel_texpack::png_chunk_types(&std::fs::read(path).expect("read"))
}

/// A PNG's IHDR colour type and bit depth.
pub fn color_type_and_depth(path: &Path) -> (u8, u8) {
    let png = std::fs::read(path).expect("read");
    (png[25], png[24])
}

/// Decodes any image to RGBA16 texels.
pub fn rgba16(path: &Path) -> image::ImageBuffer<image::Rgba<u16>, Vec<u16>> {
    image::open(path).expect("decodes").to_rgba16()
}

/// The decoded samples of a greyscale image as u16, at its own depth.
pub fn grey_samples(path: &Path) -> Vec<u16> {
    match image::open(path).expect("decodes") {
        image::DynamicImage::ImageLuma8(i) => i.into_raw().into_iter().map(u16::from).collect(),
        image::DynamicImage::ImageLuma16(i) => i.into_raw(),
        other => panic!("{}: not grey but {:?}", path.display(), other.color()),
    }
}

/// The PNG chunk CRC (ISO 3309).
pub fn crc32(data: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &byte in data {
        crc ^= u32::from(byte);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// Rewrites the IHDR size of a PNG file (with a valid CRC).
pub fn set_png_size(path: &Path, width: u32, height: u32) {
    let mut bytes = std::fs::read(path).expect("read");
    bytes[16..20].copy_from_slice(&width.to_be_bytes());
    bytes[20..24].copy_from_slice(&height.to_be_bytes());
    let crc = crc32(&bytes[12..29]);
    bytes[29..33].copy_from_slice(&crc.to_be_bytes());
    std::fs::write(path, bytes).expect("write");
}
