//! One drawing, written as SVG and as PNG: the drawing code is generic over
//! plotters' backend and runs once per format; the PNG's pixels go through
//! celkit's one PNG writer.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use cel_sampling::{encode_png, Compression, PngColor, PngDepth, PngImage};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Something that draws itself on any plotters backend.
pub trait Drawing {
    /// Draws on `root` (already the full picture).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static;
}

/// Writes `drawing` at `size` to `stem.svg` and `stem.png`; returns both paths.
pub fn svg_and_png(drawing: &impl Drawing, size: (u32, u32), stem: &Path) -> Result<[PathBuf; 2]> {
    super::font::ensure()?;
    let svg = stem.with_extension("svg");
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        drawing.draw(&root)?;
        root.present()
            .with_context(|| format!("{}: cannot write", svg.display()))?;
    }
    let png = stem.with_extension("png");
    let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
        drawing.draw(&root)?;
        root.present()?;
    }
    let bytes = encode_png(
        &PngImage {
            width: size.0,
            height: size.1,
            color: PngColor::Rgb,
            depth: PngDepth::Eight,
            samples: &rgb,
        },
        Compression::Balanced,
    )?;
    std::fs::write(&png, bytes).with_context(|| format!("{}: cannot write", png.display()))?;
    Ok([svg, png])
}
