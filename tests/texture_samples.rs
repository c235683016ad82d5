//! The bundled samples (`samples/textures/`, written by the sample
//! generator): packing the separate ilm maps gives the bundled `ilm.png`
//! texel for texel, it texchecks clean, and the SSS derived from the colour
//! design is close to the bundled `sss.png`. Skips loudly, and fails under CI,
//! when the samples are not in the tree (`CELKIT_SAMPLES=DIR` points elsewhere).

use std::path::PathBuf;

use crate::support::texture::*;

fn samples_or_skip(test: &str) -> Option<PathBuf> {
    let samples = std::env::var_os("CELKIT_SAMPLES")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("samples"));
    let dir = samples.join("textures");
    if dir.join("ilm.png").is_file() {
        return Some(dir);
    }
    let message = format!(
        "SKIPPED {test}: {} has no bundled sample textures",
        dir.display()
    );
    if std::env::var_os("CI").is_some() {
        panic!("{message}; CI must have them");
    }
    eprintln!("{message}");
    None
}

#[test]
fn sample_ilm_packs_from_its_separate_maps_and_texchecks_clean() {
    let Some(dir) = samples_or_skip("sample_ilm_packs_from_its_separate_maps_and_texchecks_clean")
    else {
        return;
    };
    let run = Run::new();
    let map = |name: &str| dir.join(name).display().to_string();
    let out = run.celkit(&[
        "pack",
        "--preset",
        "ggxrd-ilm",
        "--r",
        &map("ilm_spec.png"),
        "--g",
        &map("ilm_shadow.png"),
        "--b",
        &map("ilm_ease.png"),
        "--a",
        &map("ilm_lines.png"),
        "-o",
        "ilm.png",
    ]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(rgba16(&run.path("ilm.png")), rgba16(&dir.join("ilm.png")));
    let out = run.cmd("texcheck ilm.png --preset ggxrd-ilm --deny warnings --overlay overlay.png");
    assert_eq!(code(&out), 0, "{}", stdout(&out));
    assert!(run.path("overlay.png").exists());
}

#[test]
fn sample_sss_derives_back_from_the_colour_design() {
    let Some(dir) = samples_or_skip("sample_sss_derives_back_from_the_colour_design") else {
        return;
    };
    let run = Run::new();
    let file = |name: &str| dir.join(name).display().to_string();
    let out = run.celkit(&[
        "sss",
        "derive",
        "--base",
        &file("base.png"),
        "--shadow",
        &file("shadow_design.png"),
        "--ambient",
        "#8080a0",
        "-o",
        "sss.png",
    ]);
    assert_eq!(code(&out), 0, "{}", stdout(&out));
    let ours = image::open(run.path("sss.png")).unwrap().to_rgb8();
    let bundled = image::open(dir.join("sss.png")).unwrap().to_rgb8();
    // The design was rounded to 8 bits from the bundled SSS; dark base texels
    // amplify that rounding, so allow a few levels.
    let worst = ours
        .as_raw()
        .iter()
        .zip(bundled.as_raw())
        .map(|(a, b)| a.abs_diff(*b))
        .max()
        .unwrap();
    assert!(worst <= 5, "worst difference {worst} levels");
}
