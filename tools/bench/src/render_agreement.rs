//! How closely celkit's frame matches the llvmpipe peer's, on the same GLB
//! and camera: every pixel of each image is classified as background, lit
//! or shadow by its nearest reference colour (the peer writes `base` lit and
//! `0.6·base` in shadow, unencoded; celkit's `lit` debug view has its own two
//! colours), then the two class maps are compared. Both use the light
//! (0.3, 0.6, 0.7) and, with R = 1 and G = 0.5, the same terminator N·L = 0,
//! so disagreement is rasterization and interpolation, not convention. No
//! outline on either side: the peer's hull width follows its own formula.

use std::path::Path;

use anyhow::{Context, Result};
use cel_preview::{render, DebugView, Model, OutlineMode, RenderOptions};
use cel_sampling::linear_to_srgb;

/// Background, lit, shadow.
type References = [[f32; 3]; 3];

/// The peer's colours: its clear colour, then base and 0.6·base, as written.
fn peer_references() -> References {
    let base = [0.9, 0.72, 0.55];
    [[0.35, 0.4, 0.5], base, base.map(|c| c * 0.6)].map(|c| c.map(|v| v * 255.0))
}

/// celkit's `lit` view colours and the background, sRGB-encoded as written.
fn celkit_references(background: [f32; 3]) -> References {
    [background, [0.95, 0.95, 0.92], [0.03, 0.05, 0.25]]
        .map(|c| c.map(|v| linear_to_srgb(v) * 255.0))
}

fn classify(rgb: [u8; 3], references: &References) -> usize {
    let distance = |r: &[f32; 3]| -> f32 { (0..3).map(|c| (rgb[c] as f32 - r[c]).powi(2)).sum() };
    (0..3)
        .min_by(|&a, &b| distance(&references[a]).total_cmp(&distance(&references[b])))
        .expect("three classes")
}

/// The comparison's result.
pub struct Agreement {
    /// Pixels that are model (not background) in both, over those in either.
    pub silhouette_iou: f64,
    /// Of the pixels that are model in both, the share whose lit/shadow class agrees.
    pub lit_agreement: f64,
    /// Pixels that are model in both with a different lit/shadow class.
    pub disagreeing: usize,
    /// Pixels compared.
    pub pixels: usize,
}

/// Renders `glb` with celkit (4× supersampling, no outline, `lit` view) and
/// compares it with the peer's PNG of the same file and size; celkit's
/// frame is written beside the peer's as `celkit_lit.png`.
pub fn compare(glb: &Path, peer_png: &Path, size: u32) -> Result<Agreement> {
    let profile = cel_profile::Profile::ggxrd();
    let scene = cel_scene::Scene::load(glb).with_context(|| format!("{}", glb.display()))?;
    let model = Model::from_scene(&scene, &profile)?;
    let background = [0.6, 0.6, 0.62];
    let mut options = RenderOptions {
        width: size,
        height: size,
        ssaa: 4,
        outline: OutlineMode::None,
        debug: Some(DebugView::LitMask),
        background: [background[0], background[1], background[2], 1.0],
        ..RenderOptions::default()
    };
    crate::render::frame_like_the_peer(&model, &mut options)?;
    let ours = render(&model, &profile, &options)?;
    let ours_png = peer_png.with_file_name("celkit_lit.png");
    std::fs::write(&ours_png, ours.to_png()?).with_context(|| format!("{}", ours_png.display()))?;
    let theirs = image::open(peer_png)
        .with_context(|| format!("{}", peer_png.display()))?
        .to_rgb8();
    anyhow::ensure!(
        theirs.dimensions() == (size, size),
        "{}: {}×{}, expected {size}²",
        peer_png.display(),
        theirs.width(),
        theirs.height()
    );
    let (ours_refs, peer_refs) = (celkit_references(background), peer_references());
    let (mut either, mut both, mut agree) = (0usize, 0usize, 0usize);
    for y in 0..size {
        for x in 0..size {
            let o = ours.pixel(x, y);
            let a = classify([o[0], o[1], o[2]], &ours_refs);
            let b = classify(theirs.get_pixel(x, y).0, &peer_refs);
            if a != 0 || b != 0 {
                either += 1;
            }
            if a != 0 && b != 0 {
                both += 1;
                agree += (a == b) as usize;
            }
        }
    }
    Ok(Agreement {
        silhouette_iou: both as f64 / either.max(1) as f64,
        lit_agreement: agree as f64 / both.max(1) as f64,
        disagreeing: both - agree,
        pixels: (size * size) as usize,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_reference_colour_is_its_own_class_and_others_go_to_the_nearest() {
        for refs in [peer_references(), celkit_references([0.6, 0.6, 0.62])] {
            for (class, r) in refs.iter().enumerate() {
                let rgb = r.map(|v| v.round() as u8);
                assert_eq!(classify(rgb, &refs), class);
            }
        }
        let peer = peer_references();
        // Just brighter than the shadow colour: still shadow.
        let near_shadow = peer[2].map(|v| (v + 6.0).round() as u8);
        assert_eq!(classify(near_shadow, &peer), 2);
    }
}
