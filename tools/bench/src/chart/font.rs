//! The one font every chart's text is laid out and drawn with. plotters
//! draws text through `ab_glyph`, which needs the font's bytes: the file
//! named by `CEL_BENCH_FONT`, else the first of a few common sans-serif
//! fonts of Linux distributions. Registered once, for the process.

use std::path::PathBuf;
use std::sync::OnceLock;

use anyhow::{anyhow, Result};
use plotters::style::FontStyle;

/// Font files tried in order when `CEL_BENCH_FONT` is not set.
const CANDIDATES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/liberation-sans/LiberationSans-Regular.ttf",
    "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf",
];

/// Registers the chart font under plotters' `sans-serif` family (the only
/// family the charts use); an error names what was tried.
pub fn ensure() -> Result<()> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            let tried: Vec<PathBuf> = match std::env::var_os("CEL_BENCH_FONT") {
                Some(path) => vec![PathBuf::from(path)],
                None => CANDIDATES.iter().map(PathBuf::from).collect(),
            };
            let Some((path, bytes)) = tried
                .iter()
                .find_map(|p| std::fs::read(p).ok().map(|b| (p, b)))
            else {
                return Err(format!(
                    "no font for chart text: set CEL_BENCH_FONT to a .ttf file (tried {})",
                    tried
                        .iter()
                        .map(|p| p.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
            };
            // The font lives as long as the process, as plotters requires.
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
                .map_err(|_| format!("{}: not a font plotters can read", path.display()))
        })
        .clone()
        .map_err(|e| anyhow!(e))
}
