//! The `pack` stage: pack the sample's ilm from its separate maps, compare it with the bundled `ilm.png`, texcheck it with an overlay,
//! unpack it again, and derive an SSS texture from the base colour and the
//! designer's shadow colours.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Result};
use cel_profile::Profile;
use cel_report::render::{render, Format};
use cel_report::FilterOptions;
use cel_texpack::{
    derive_sss, pack_files, parse_hex_colour, read_image, Compression, PackOptions, Preset,
    ReadLimits, SlotInput, RULES, SSS_RULES,
};

use super::DemoPaths;
use crate::commands::texture::{check_file, design_rgb8, unpack_file, write_png};
use crate::common;

/// The ambient light the demo derives the SSS texture under (sRGB).
const DEMO_AMBIENT: &str = "#8080a0";

/// The separate ilm maps, in slot order r, g, b, a (the layout samples/README.md describes).
const ILM_MAPS: [&str; 4] = [
    "ilm_spec.png",
    "ilm_shadow.png",
    "ilm_ease.png",
    "ilm_lines.png",
];

fn sample(paths: &DemoPaths, name: &str) -> Result<PathBuf> {
    let path = paths.samples.join("textures").join(name);
    if !path.is_file() {
        bail!(
            "{}: missing; the bundled sample textures are not there (expected samples/textures/{name})",
            path.display()
        );
    }
    Ok(path)
}

/// The stage.
pub fn stage(paths: &DemoPaths) -> Result<Vec<PathBuf>> {
    let preset = Preset::builtin("ggxrd-ilm").expect("built in");
    let maps: Vec<PathBuf> = ILM_MAPS
        .iter()
        .map(|name| sample(paths, name))
        .collect::<Result<_>>()?;
    let reference = sample(paths, "ilm.png")?;
    let base = sample(paths, "base.png")?;
    let design = sample(paths, "shadow_design.png")?;
    let mut written = Vec::new();

    // Pack, and compare with the bundled ilm.png.
    let inputs: [Option<SlotInput>; 4] = std::array::from_fn(|i| {
        Some(SlotInput::File {
            path: maps[i].clone(),
            source: None,
        })
    });
    let packed = pack_files(&preset, &inputs, &PackOptions::default()).map_err(|e| anyhow!(e))?;
    let ilm = paths.output("ilm_packed.png");
    write_png(&ilm, &packed, Compression::default())?;
    written.push(ilm.clone());
    compare(&ilm, &reference)?;
    info!(
        "pack: {} has the same texels as {}",
        ilm.display(),
        reference.display()
    );

    // Texcheck with an overlay, the report in every format.
    let overlay = paths.output("ilm_overlay.png");
    let report = check_file(
        &ilm,
        &preset,
        &Profile::ggxrd(),
        &FilterOptions::default(),
        Some(&overlay),
        ReadLimits::default(),
    )?;
    written.push(overlay);
    for (format, ext) in [(Format::Json, "json"), (Format::Human, "txt")] {
        let out = paths.output(&format!("ilm.texcheck.{ext}"));
        let text = render(
            format,
            std::slice::from_ref(&report),
            RULES,
            "celkit texcheck",
            false,
        );
        common::write_atomic(&out, text.as_bytes())?;
        written.push(out);
    }
    info!("pack: texcheck found {} finding(s)", report.findings.len());

    // Unpack.
    let dir = paths.output("ilm_unpacked");
    written.extend(unpack_file(
        &ilm,
        &dir,
        &preset,
        None,
        Compression::default(),
        ReadLimits::default(),
    )?);

    // SSS from the colour design.
    let ambient = parse_hex_colour(DEMO_AMBIENT).expect("a valid colour");
    let base_image = read_image(&base, ReadLimits::default()).map_err(|e| anyhow!(e))?;
    let design_image = read_image(&design, ReadLimits::default()).map_err(|e| anyhow!(e))?;
    let sss_path = paths.output("sss_derived.png");
    let result = derive_sss(
        &base_image.raster,
        &design_image.raster,
        ambient,
        [&base, &design],
        &sss_path.display().to_string(),
    )
    .map_err(|e| anyhow!(e))?;
    write_png(&sss_path, &result.pixels, Compression::default())?;
    let bundled = paths.samples.join("textures").join("sss.png");
    if bundled.is_file() {
        let theirs = read_image(&bundled, ReadLimits::default()).map_err(|e| anyhow!(e))?;
        let theirs = design_rgb8(&theirs.raster);
        let worst = theirs
            .iter()
            .flatten()
            .zip(&result.pixels.bytes)
            .map(|(a, b)| a.abs_diff(*b))
            .max()
            .unwrap_or(0);
        info!(
            "pack: derived SSS is within {worst} level(s) of {}",
            bundled.display()
        );
    }
    written.push(sss_path);
    let sss_overlay = paths.output("sss_overlay.png");
    let background = design_rgb8(&design_image.raster);
    let pixels = cel_texpack::check::render_overlay(&background, &result.marks);
    write_png(&sss_overlay, &pixels, Compression::default())?;
    written.push(sss_overlay);
    let out = paths.output("sss.derive.json");
    let text = render(
        Format::Json,
        std::slice::from_ref(&result.report),
        SSS_RULES,
        "celkit sss derive",
        false,
    );
    common::write_atomic(&out, text.as_bytes())?;
    written.push(out);
    Ok(written)
}

/// Fails unless the two images decode to the same RGBA texels.
fn compare(ours: &Path, reference: &Path) -> Result<()> {
    let load = |p: &Path| -> Result<image::DynamicImage> {
        let decoded = read_image(p, ReadLimits::default()).map_err(|e| anyhow!(e))?;
        Ok(decoded.raster.into_image())
    };
    let (a, b) = (load(ours)?.to_rgba16(), load(reference)?.to_rgba16());
    if a.dimensions() != b.dimensions() {
        bail!(
            "{} is {:?} but {} is {:?}",
            ours.display(),
            a.dimensions(),
            reference.display(),
            b.dimensions()
        );
    }
    if let Some((i, _)) = a
        .pixels()
        .zip(b.pixels())
        .enumerate()
        .find(|(_, (p, q))| p != q)
    {
        let w = a.width() as usize;
        bail!(
            "{} differs from {} at texel ({}, {})",
            ours.display(),
            reference.display(),
            i % w,
            i / w
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grey(path: &Path, f: impl Fn(u32, u32) -> u8) {
        image::GrayImage::from_fn(16, 16, |x, y| image::Luma([f(x, y)]))
            .save(path)
            .unwrap();
    }

    fn samples(dir: &Path) {
        let t = dir.join("textures");
        std::fs::create_dir_all(&t).unwrap();
        let spec = |x: u32, _y: u32| (x * 16) as u8;
        let shadow = |_x: u32, y: u32| 100 + y as u8;
        let ease = |x: u32, y: u32| (x ^ y) as u8;
        let lines = |x: u32, y: u32| if y == 4 || (x == 9 && y > 6) { 0 } else { 255 };
        grey(&t.join("ilm_spec.png"), spec);
        grey(&t.join("ilm_shadow.png"), shadow);
        grey(&t.join("ilm_ease.png"), ease);
        grey(&t.join("ilm_lines.png"), lines);
        image::RgbaImage::from_fn(16, 16, |x, y| {
            image::Rgba([spec(x, y), shadow(x, y), ease(x, y), lines(x, y)])
        })
        .save(t.join("ilm.png"))
        .unwrap();
        image::RgbImage::from_fn(16, 16, |x, _| image::Rgb([200, 150, 100 + x as u8]))
            .save(t.join("base.png"))
            .unwrap();
        image::RgbImage::from_fn(16, 16, |x, _| {
            image::Rgb([120, 80, if x == 3 { 250 } else { 40 }])
        })
        .save(t.join("shadow_design.png"))
        .unwrap();
    }

    #[test]
    fn stage_packs_matches_checks_unpacks_and_derives() {
        let samples_dir = tempfile::tempdir().unwrap();
        let out = tempfile::tempdir().unwrap();
        samples(samples_dir.path());
        let paths =
            DemoPaths::new(samples_dir.path().to_path_buf(), out.path().to_path_buf()).unwrap();
        let written = stage(&paths).unwrap();
        for name in [
            "ilm_packed.png",
            "ilm_overlay.png",
            "ilm_unpacked/lines.png",
            "sss_derived.png",
            "sss.derive.json",
        ] {
            assert!(
                written.contains(&out.path().join(name)),
                "{name} in {written:?}"
            );
        }
        let report = std::fs::read_to_string(out.path().join("ilm.texcheck.json")).unwrap();
        assert!(
            !report.contains("LINE_"),
            "the generated lines are clean: {report}"
        );
        let sss = std::fs::read_to_string(out.path().join("sss.derive.json")).unwrap();
        assert!(
            sss.contains("SSS_OUT_OF_RANGE"),
            "texel x = 3 is brighter than base × ambient"
        );
        let unpacked = image::open(out.path().join("ilm_unpacked/lines.png")).unwrap();
        let original = image::open(samples_dir.path().join("textures/ilm_lines.png")).unwrap();
        assert_eq!(unpacked.as_bytes(), original.as_bytes());
    }

    #[test]
    fn stage_names_a_missing_sample() {
        let samples_dir = tempfile::tempdir().unwrap();
        let out = tempfile::tempdir().unwrap();
        samples(samples_dir.path());
        std::fs::remove_file(samples_dir.path().join("textures/ilm_ease.png")).unwrap();
        let paths =
            DemoPaths::new(samples_dir.path().to_path_buf(), out.path().to_path_buf()).unwrap();
        let e = stage(&paths).unwrap_err().to_string();
        assert!(e.contains("ilm_ease.png") && e.contains("missing"), "{e}");
    }

    #[test]
    fn stage_fails_when_the_bundled_ilm_differs() {
        let samples_dir = tempfile::tempdir().unwrap();
        let out = tempfile::tempdir().unwrap();
        samples(samples_dir.path());
        let t = samples_dir.path().join("textures");
        image::RgbaImage::from_pixel(16, 16, image::Rgba([1, 2, 3, 4]))
            .save(t.join("ilm.png"))
            .unwrap();
        let paths =
            DemoPaths::new(samples_dir.path().to_path_buf(), out.path().to_path_buf()).unwrap();
        let e = stage(&paths).unwrap_err().to_string();
        assert!(e.contains("differs") && e.contains("(0, 0)"), "{e}");
    }
}
