//! The clean sample seen from behind, where its UV seams are: measured on
//! the rendered picture, not only compared with a golden. A texture bleed
//! shows as a column of pixels brighter than the surface on both sides of
//! the seam; a line that stops at the seam shows as a light gap in a dark
//! line running across it. The twin that fails: the same sample with its
//! atlas gutters left unpainted (white, lines missing), which is what an
//! atlas without gutters shows.

use std::path::Path;

use crate::support::{celkit, s, samples_dir, stderr};

/// Render size; the seam runs down the middle column.
const SIZE: u32 = 256;
/// Columns either side of the middle searched for the seam.
const WINDOW: i32 = 8;

/// Renders the model's back view and returns its grey levels (mean of R, G, B), row-major.
fn back_view(model: &Path, out: &Path) -> Vec<f32> {
    let o = celkit(&[
        "render",
        s(model),
        "-o",
        s(out),
        "--view",
        "back",
        "--size",
        &format!("{SIZE}x{SIZE}"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let image = image::open(out).unwrap().to_rgb8();
    image
        .pixels()
        .map(|p| (p[0] as f32 + p[1] as f32 + p[2] as f32) / 3.0)
        .collect()
}

fn at(grey: &[f32], x: i32, y: i32) -> f32 {
    grey[(y * SIZE as i32 + x) as usize]
}

/// Rows where a column near the middle is brighter, by more than 8 levels,
/// than the surface 3 pixels to either side, where that surface is even
/// (the two sides and 2 pixels beyond them within 4 levels): a stripe.
fn stripe_rows(grey: &[f32]) -> Vec<i32> {
    let mid = SIZE as i32 / 2;
    (0..SIZE as i32)
        .filter(|&y| {
            (mid - WINDOW..=mid + WINDOW).any(|x| {
                let (left, centre, right) =
                    (at(grey, x - 3, y), at(grey, x, y), at(grey, x + 3, y));
                let even = (left - right).abs() <= 4.0
                    && (at(grey, x - 5, y) - left).abs() <= 4.0
                    && (at(grey, x + 5, y) - right).abs() <= 4.0;
                even && centre - left.max(right) > 8.0
            })
        })
        .collect()
}

/// Rows where a dark line (under 15 levels 12 pixels either side of the
/// middle) is lighter somewhere across the middle: a broken line.
fn broken_line_rows(grey: &[f32]) -> (usize, Vec<i32>) {
    let mid = SIZE as i32 / 2;
    let ink = |x: i32, y: i32| at(grey, x, y) < 15.0;
    let lines: Vec<i32> = (0..SIZE as i32)
        .filter(|&y| ink(mid - 12, y) && ink(mid + 12, y))
        .collect();
    let broken = lines
        .iter()
        .copied()
        .filter(|&y| !(mid - WINDOW..=mid + WINDOW).all(|x| ink(x, y)))
        .collect();
    (lines.len(), broken)
}

/// A copy of the samples whose atlas gutters are left unpainted: white in
/// the base colour, paper in the line mask.
fn unpadded_samples(dir: &Path) -> std::path::PathBuf {
    let copy = dir.join("samples");
    std::fs::create_dir_all(copy.join("textures")).unwrap();
    for name in ["character.gltf", "character.bin"] {
        std::fs::copy(samples_dir().join(name), copy.join(name)).unwrap();
    }
    let textures = samples_dir().join("textures");
    let mut base = image::open(textures.join("base.png")).unwrap().to_rgb8();
    let mut ilm = image::open(textures.join("ilm.png")).unwrap().to_rgba8();
    let g = cel_samplegen::grid::GUTTER as u32;
    for cell in cel_samplegen::atlas::cells() {
        let [x0, y0, w, h] = [cell.x, cell.y, cell.w, cell.h].map(|v| v as u32);
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                let border = x < x0 + g || x >= x0 + w - g || y < y0 + g || y >= y0 + h - g;
                if border {
                    base.put_pixel(x, y, image::Rgb([255, 255, 255]));
                    ilm.get_pixel_mut(x, y)[3] = 255;
                }
            }
        }
    }
    base.save(copy.join("textures/base.png")).unwrap();
    ilm.save(copy.join("textures/ilm.png")).unwrap();
    std::fs::copy(textures.join("sss.png"), copy.join("textures/sss.png")).unwrap();
    copy.join("character.gltf")
}

/// The longest run of consecutive rows in `rows` (sorted).
fn longest_run(rows: &[i32]) -> usize {
    let (mut best, mut run) = (0, 0);
    for (k, &y) in rows.iter().enumerate() {
        run = if k > 0 && rows[k - 1] + 1 == y {
            run + 1
        } else {
            1
        };
        best = best.max(run);
    }
    best
}

#[test]
fn the_clean_sample_seen_from_behind_has_no_stripe_and_no_broken_line() {
    let dir = tempfile::tempdir().unwrap();
    let clean = back_view(
        &samples_dir().join("character.gltf"),
        &dir.path().join("clean.png"),
    );
    // Isolated bright pixels happen (a strand's tip, the tuft); a stripe runs down many rows.
    let stripes = stripe_rows(&clean);
    assert!(
        longest_run(&stripes) <= 2,
        "a stripe down the seam on rows {stripes:?}"
    );
    let (lines, broken) = broken_line_rows(&clean);
    // The belt's two lines cross the seam (the collar is under the hair).
    assert!(lines >= 2, "only {lines} dark rows cross the middle");
    assert_eq!(broken, Vec::<i32>::new(), "lines break at the seam");

    // The twin: gutters left unpainted show both faults.
    let unpadded = back_view(
        &unpadded_samples(dir.path()),
        &dir.path().join("unpadded.png"),
    );
    let stripes = stripe_rows(&unpadded);
    assert!(longest_run(&stripes) >= 20, "stripe on only {stripes:?}");
    let (lines, broken) = broken_line_rows(&unpadded);
    assert!(!broken.is_empty(), "none of {lines} dark rows breaks");
}
