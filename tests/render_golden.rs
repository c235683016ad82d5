//! Golden images of `celkit render`: the samples (shaded from the front,
//! the back and the side, hull and post outlines, a contact sheet), two real
//! models, and every debug view of the seeded-mistake sample with a fixed
//! findings report. (What the back view must not show, a stripe or a broken
//! line at the UV seams, is measured in `render_seams`.)
//!
//! Tolerance: a pixel matches when every RGBA channel is within 3/255 of the
//! golden; at most 0.5 % of the pixels may miss. Re-bless deliberately with
//! `CELKIT_BLESS=1 cargo test --test tests render_golden`, which rewrites
//! `tests/golden/*.png`.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::support::sample;
use cel_testassets::assets_or_skip;

const CHANNEL_TOLERANCE: i32 = 3;
const MISS_FRACTION: f64 = 0.005;

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// Renders with `args`, then compares `out` (or blesses it) with the golden `name`.
fn check(name: &str, model: &str, args: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join(name);
    let o = Command::new(env!("CARGO_BIN_EXE_celkit"))
        .args(["render", model, "-o", out.to_str().unwrap()])
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    compare_or_bless(name, &out);
}

fn compare_or_bless(name: &str, out: &Path) {
    let golden = golden_dir().join(name);
    if std::env::var_os("CELKIT_BLESS").is_some_and(|v| v == "1") {
        std::fs::create_dir_all(golden_dir()).unwrap();
        std::fs::copy(out, &golden).unwrap();
        eprintln!("blessed {}", golden.display());
        return;
    }
    assert!(
        golden.is_file(),
        "{} missing: bless it with CELKIT_BLESS=1",
        golden.display()
    );
    let got = image::open(out).unwrap().to_rgba8();
    let want = image::open(&golden).unwrap().to_rgba8();
    assert_eq!(got.dimensions(), want.dimensions(), "{name}: size");
    let mut misses = 0usize;
    let mut worst = 0;
    for (a, b) in got.pixels().zip(want.pixels()) {
        let d = (0..4)
            .map(|c| (a[c] as i32 - b[c] as i32).abs())
            .max()
            .unwrap();
        worst = worst.max(d);
        misses += (d > CHANNEL_TOLERANCE) as usize;
    }
    let total = (got.width() * got.height()) as f64;
    assert!(
        misses as f64 <= MISS_FRACTION * total,
        "{name}: {misses} of {total} pixels differ by more than {CHANNEL_TOLERANCE}/255 (worst {worst}); \
         if the change is intended, re-bless with CELKIT_BLESS=1"
    );
}

#[test]
fn golden_samples() {
    check(
        "character.png",
        &sample("character.gltf"),
        &["--size", "128x128"],
    );
    check(
        "character_back.png",
        &sample("character.gltf"),
        &["--size", "128x128", "--view", "back"],
    );
    check(
        "character_side.png",
        &sample("character.gltf"),
        &["--size", "128x128", "--view", "side"],
    );
    check(
        "character_post.png",
        &sample("character.gltf"),
        &["--size", "128x128", "--outline", "post"],
    );
    check(
        "character_three_quarter.png",
        &sample("character.gltf"),
        &[
            "--size",
            "128x128",
            "--view",
            "three-quarter",
            "--pitch",
            "15",
        ],
    );
    check(
        "character_area_lines.png",
        &sample("character.gltf"),
        &["--size", "64x64", "--line-filter", "area"],
    );
    check(
        "character_distance_lines.png",
        &sample("character.gltf"),
        &["--size", "64x64", "--line-filter", "distance"],
    );
    check(
        "character_sheet.png",
        &sample("character.gltf"),
        &["--size", "48x48", "--sheet", "4"],
    );
}

#[test]
fn golden_debug_views_with_findings() {
    // A fixed report, so the picture does not move when lint messages change.
    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("findings.json");
    std::fs::write(
        &report,
        r#"{"issues": {"messages": [
            {"code": "A", "severity": 0, "pointer": "/meshes/0/primitives/0/attributes/COLOR_0",
             "location": {"kind": "vertex", "count": 3, "total": 9, "first": [{"index": 0}, {"index": 10}, {"index": 20}]}},
            {"code": "B", "severity": 1, "pointer": "/meshes/1/primitives/0/attributes/COLOR_0"}
        ]}}"#,
    )
    .unwrap();
    let out = dir.path().join("mistakes.png");
    let o = Command::new(env!("CARGO_BIN_EXE_celkit"))
        .args([
            "render",
            &sample("character_mistakes.gltf"),
            "-o",
            out.to_str().unwrap(),
        ])
        .args([
            "--size",
            "96x96",
            "--debug",
            "all",
            "--findings",
            report.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for view in cel_preview::DebugView::ALL {
        let name = format!("mistakes-{}.png", view.name());
        compare_or_bless(&name, &dir.path().join(&name));
    }
}

#[test]
fn golden_real_models() {
    let assets = assets_or_skip!("golden_real_models");
    let models = assets.join("models");
    let suzanne = models.join("Suzanne/glTF/Suzanne.gltf");
    let fox = models.join("Fox/glTF-Binary/Fox.glb");
    check(
        "suzanne.png",
        suzanne.to_str().unwrap(),
        &["--size", "128x128"],
    );
    check(
        "fox.png",
        fox.to_str().unwrap(),
        &["--size", "128x128", "--view", "side"],
    );
}
