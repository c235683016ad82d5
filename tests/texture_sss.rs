//! `celkit sss derive` through the real binary: the derived SSS reproduces
//! the design under the shader's formula, out-of-range texels are reported
//! and painted, bad input writes nothing.

use crate::support::texture::*;

fn to_linear(v: u8) -> f64 {
    let v = f64::from(v) / 255.0;
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

fn to_srgb8(v: f64) -> f64 {
    let s = if v <= 0.0031308 {
        v * 12.92
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    };
    s * 255.0
}

fn base(x: u32, y: u32) -> [u8; 3] {
    [
        180 + (x % 60) as u8,
        120 + (y % 90) as u8,
        90 + ((x + y) % 100) as u8,
    ]
}

fn design(x: u32, y: u32) -> [u8; 3] {
    base(x, y).map(|c| (u32::from(c) * (40 + (x % 30)) / 100) as u8)
}

#[test]
fn derived_sss_reproduces_the_design_under_base_times_sss_times_ambient() {
    let run = Run::new();
    image::RgbImage::from_fn(32, 16, |x, y| image::Rgb(base(x, y)))
        .save(run.path("base.png"))
        .unwrap();
    image::RgbImage::from_fn(32, 16, |x, y| image::Rgb(design(x, y)))
        .save(run.path("design.png"))
        .unwrap();
    let out =
        run.cmd("sss derive --base base.png --shadow design.png --ambient #e0e0f0 -o sss.png");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(
        stdout(&out).is_empty(),
        "nothing to report: {}",
        stdout(&out)
    );
    assert_eq!(
        color_type_and_depth(&run.path("sss.png")),
        (2, 8),
        "RGB, 8-bit"
    );
    let sss = image::open(run.path("sss.png")).unwrap().to_rgb8();
    let ambient = [0xe0u8, 0xe0, 0xf0].map(to_linear);
    let mut worst = 0.0f64;
    for (x, y, p) in sss.enumerate_pixels() {
        let (b, d) = (base(x, y), design(x, y));
        for c in 0..3 {
            let shaded = to_srgb8(to_linear(b[c]) * to_linear(p[c]) * ambient[c]);
            worst = worst.max((shaded - f64::from(d[c])).abs());
        }
    }
    // 8-bit SSS quantisation: within 1.5 levels of the designed colour.
    assert!(worst <= 1.5, "worst difference {worst} levels");
}

#[test]
fn a_design_brighter_than_base_times_ambient_is_reported_with_an_overlay() {
    let run = Run::new();
    image::RgbImage::from_pixel(16, 16, image::Rgb([100, 100, 100]))
        .save(run.path("base.png"))
        .unwrap();
    image::RgbImage::from_fn(16, 16, |x, y| {
        image::Rgb(if (x, y) == (5, 9) {
            [120, 20, 20]
        } else {
            [20, 20, 20]
        })
    })
    .save(run.path("design.png"))
    .unwrap();
    let out = run.cmd("sss derive --base base.png --shadow design.png --ambient #808080 -o sss.png --overlay where.png --format json");
    assert_eq!(code(&out), 1, "{}", stderr(&out));
    let json = crate::support::report::only_report(&out);
    let messages = json["issues"]["messages"].as_array().unwrap();
    assert_eq!(messages.len(), 1);
    assert_eq!(messages[0]["code"], "SSS_OUT_OF_RANGE");
    assert_eq!(messages[0]["location"]["count"], 1);
    assert_eq!(
        messages[0]["location"]["first"][0]["texel"],
        serde_json::json!([5, 9])
    );
    let overlay = image::open(run.path("where.png")).unwrap().to_rgb8();
    let scale = overlay.width() / 16;
    assert_eq!(overlay.get_pixel(5 * scale, 9 * scale).0, [255, 0, 0]);
    assert_ne!(overlay.get_pixel(0, 0).0, [255, 0, 0]);
    // The output is still written, clamped.
    assert_eq!(
        image::open(run.path("sss.png"))
            .unwrap()
            .to_rgb8()
            .get_pixel(5, 9)[0],
        255
    );
}

#[test]
fn bad_inputs_write_nothing() {
    let run = Run::new();
    image::RgbImage::from_pixel(16, 16, image::Rgb([100, 100, 100]))
        .save(run.path("base.png"))
        .unwrap();
    image::RgbImage::from_pixel(8, 8, image::Rgb([10, 10, 10]))
        .save(run.path("small.png"))
        .unwrap();
    std::fs::write(run.path("broken.png"), b"\x89PNG\r\n\x1a\n").unwrap();
    for (shadow, ambient, says) in [
        ("small.png", "#808080", "small.png: 8×8"),
        ("broken.png", "#808080", "broken.png"),
        ("base.png", "grey", "--ambient"),
        ("base.png", "#800080", "ambient"),
    ] {
        let out = run.celkit(&[
            "sss",
            "derive",
            "--base",
            "base.png",
            "--shadow",
            shadow,
            "--ambient",
            ambient,
            "-o",
            "sss.png",
        ]);
        assert_eq!(code(&out), 2, "{shadow} {ambient}");
        assert!(
            stderr(&out).contains(says),
            "{shadow} {ambient}: {}",
            stderr(&out)
        );
        assert!(!run.path("sss.png").exists());
    }
}
