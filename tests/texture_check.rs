//! `celkit texcheck` through the real binary: each finding on a texture
//! built in code with exactly that fault, a clean twin with none, the
//! formats, exit codes, overlays and batches.

use crate::support::texture::*;

const S: u32 = 64;

/// A clean ilm: neutral R, G, B; paper A with one horizontal and one vertical line.
fn clean_ilm(x: u32, y: u32) -> [u8; 4] {
    let line = (y == 10 && (5..40).contains(&x)) || (x == 50 && (20..50).contains(&y));
    [128, 128, 128, if line { 0 } else { 255 }]
}

fn save_ilm(run: &Run, name: &str, w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) {
    rgba8(&run.path(name), w, h, f);
}

/// One finding as the test sees it: code, count of texels, first texel.
type Seen = (String, u64, Option<[u64; 2]>);

/// Runs texcheck as JSON and returns (exit code, [(code, count, first texel)]).
fn check(run: &Run, file: &str, preset: &str, extra: &[&str]) -> (i32, Vec<Seen>) {
    let mut args = vec!["texcheck", file, "--preset", preset, "--format", "json"];
    args.extend_from_slice(extra);
    let out = run.celkit(&args);
    let json = crate::support::report::only_report(&out);
    let findings = json["issues"]["messages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            let location = &m["location"];
            let texel = location["first"][0]["texel"]
                .as_array()
                .map(|t| [t[0].as_u64().unwrap(), t[1].as_u64().unwrap()]);
            (
                m["code"].as_str().unwrap().to_string(),
                location["count"].as_u64().unwrap_or(0),
                texel,
            )
        })
        .collect();
    (code(&out), findings)
}

fn codes(findings: &[Seen]) -> Vec<&str> {
    findings.iter().map(|f| f.0.as_str()).collect()
}

#[test]
fn clean_ilm_has_no_findings() {
    let run = Run::new();
    save_ilm(&run, "ilm.png", S, S, clean_ilm);
    let (exit, findings) = check(&run, "ilm.png", "ggxrd-ilm", &["--deny", "warnings"]);
    assert_eq!(findings, vec![]);
    assert_eq!(exit, 0);
}

#[test]
fn not_power_of_two_is_a_warning() {
    let run = Run::new();
    save_ilm(&run, "ilm.png", 48, S, clean_ilm);
    let (exit, findings) = check(&run, "ilm.png", "ggxrd-ilm", &[]);
    assert_eq!(codes(&findings), ["TEX_NOT_POWER_OF_TWO"]);
    assert_eq!(exit, 0, "a warning alone passes");
    let (exit, _) = check(&run, "ilm.png", "ggxrd-ilm", &["--deny", "warnings"]);
    assert_eq!(exit, 1);
}

#[test]
fn srgb_and_gamma_chunks_on_data_are_found() {
    let data: Vec<u8> = (0..S * S).flat_map(|i| clean_ilm(i % S, i / S)).collect();
    for (srgb, gamma) in [(true, None), (false, Some(0.45455))] {
        let run = Run::new();
        let mut png = RawPng::new(S, S, png::ColorType::Rgba, &data);
        png.srgb = srgb;
        png.gamma = gamma;
        png.save(&run.path("ilm.png"));
        let (_, findings) = check(&run, "ilm.png", "ggxrd-ilm", &[]);
        assert_eq!(
            codes(&findings),
            ["TEX_COLOR_TAG"],
            "srgb {srgb} gamma {gamma:?}"
        );
    }
    // A gamma of exactly 1 says linear: fine.
    let run = Run::new();
    let mut png = RawPng::new(S, S, png::ColorType::Rgba, &data);
    png.gamma = Some(1.0);
    png.save(&run.path("ilm.png"));
    assert_eq!(check(&run, "ilm.png", "ggxrd-ilm", &[]).1, vec![]);
}

#[test]
fn out_of_range_alpha_in_an_orm_is_an_error_with_its_texel() {
    let run = Run::new();
    rgba8(&run.path("clean.png"), S, S, |x, y| {
        [x as u8, y as u8, 0, 255]
    });
    assert_eq!(check(&run, "clean.png", "orm", &[]), (0, vec![]));
    rgba8(&run.path("orm.png"), S, S, |x, y| {
        [
            x as u8,
            y as u8,
            0,
            if (x, y) == (3, 4) { 200 } else { 255 },
        ]
    });
    let (exit, findings) = check(&run, "orm.png", "orm", &[]);
    assert_eq!(
        findings,
        vec![("TEX_OUT_OF_RANGE".to_string(), 1, Some([3, 4]))]
    );
    assert_eq!(exit, 1);
}

#[test]
fn rgb_file_checked_as_ilm_misses_its_line_channel() {
    let run = Run::new();
    image::RgbImage::from_pixel(S, S, image::Rgb([128, 128, 128]))
        .save(run.path("ilm.png"))
        .unwrap();
    let (exit, findings) = check(&run, "ilm.png", "ggxrd-ilm", &[]);
    assert_eq!(codes(&findings), ["TEX_MISSING_CHANNEL"]);
    assert_eq!(exit, 1);
}

#[test]
fn permanent_shadow_and_always_lit_shares_are_reported() {
    let run = Run::new();
    // G = 0.1 in an 8×8 block (permanent shadow), G = 0.9 in a 4×4 block (always lit).
    save_ilm(&run, "ilm.png", S, S, |x, y| {
        let mut t = clean_ilm(x, y);
        if x < 8 && (20..28).contains(&y) {
            t[1] = 26;
        }
        if (60..64).contains(&x) && y < 4 {
            t[1] = 230;
        }
        t
    });
    let (exit, findings) = check(&run, "ilm.png", "ggxrd-ilm", &[]);
    assert_eq!(
        findings,
        vec![("TEX_SHADOW_SHARE".to_string(), 80, Some([60, 0]))]
    );
    assert_eq!(exit, 0, "a statistic, not a failure");
    let out = run.cmd("texcheck ilm.png --format json");
    let json = crate::support::report::only_report(&out);
    let stats = &json["info"]["shadowThreshold"];
    assert_eq!(stats["permanentShadowTexels"], 64);
    assert_eq!(stats["alwaysLitTexels"], 16);
}

#[test]
fn diagonal_only_line_is_found() {
    let run = Run::new();
    save_ilm(&run, "ilm.png", S, S, |x, y| {
        let mut t = clean_ilm(x, y);
        if (20..24).contains(&x) && y == x + 10 {
            t[3] = 0;
        }
        t
    });
    let (_, findings) = check(&run, "ilm.png", "ggxrd-ilm", &[]);
    assert_eq!(
        findings,
        vec![("LINE_DIAGONAL".to_string(), 4, Some([20, 30]))]
    );
}

#[test]
fn line_thinner_than_a_texel_is_found() {
    let run = Run::new();
    save_ilm(&run, "ilm.png", S, S, |x, y| {
        let mut t = clean_ilm(x, y);
        if y == 40 && (5..30).contains(&x) {
            t[3] = 153; // 0.6: a hairline that never reaches full ink
        }
        t
    });
    let (_, findings) = check(&run, "ilm.png", "ggxrd-ilm", &[]);
    assert_eq!(findings, vec![("LINE_THIN".to_string(), 25, Some([5, 40]))]);
}

#[test]
fn isolated_ink_texel_is_found_and_painted_in_the_overlay() {
    let run = Run::new();
    save_ilm(&run, "ilm.png", S, S, |x, y| {
        let mut t = clean_ilm(x, y);
        if (x, y) == (30, 50) {
            t[3] = 0;
        }
        t
    });
    let (_, findings) = check(&run, "ilm.png", "ggxrd-ilm", &["--overlay", "overlay.png"]);
    assert_eq!(
        findings,
        vec![("LINE_ISOLATED".to_string(), 1, Some([30, 50]))]
    );
    let overlay = image::open(run.path("overlay.png")).unwrap().to_rgb8();
    let scale = overlay.width() / S;
    assert!(scale >= 1 && overlay.height() == S * scale);
    let at = |x: u32, y: u32| {
        overlay
            .get_pixel(x * scale + scale / 2, y * scale + scale / 2)
            .0
    };
    assert_eq!(at(30, 50), [255, 0, 255], "magenta: isolated");
    let paper = at(0, 0);
    assert!(
        paper[0] == paper[1] && paper[1] == paper[2],
        "unmarked texels are grey: {paper:?}"
    );
    assert_eq!(at(10, 10), [0, 0, 0], "the clean line shows, dimmed black");
}

#[test]
fn line_mask_preset_checks_a_separate_grey_line_texture() {
    let run = Run::new();
    grey8(&run.path("lines.png"), S, S, |x, y| clean_ilm(x, y)[3]);
    assert_eq!(check(&run, "lines.png", "line-mask", &[]), (0, vec![]));
    grey8(&run.path("bad.png"), S, S, |x, y| {
        if (x, y) == (7, 7) {
            0
        } else {
            clean_ilm(x, y)[3]
        }
    });
    let (_, findings) = check(&run, "bad.png", "line-mask", &[]);
    assert_eq!(codes(&findings), ["LINE_ISOLATED"]);
}

#[test]
fn sarif_and_human_formats_carry_the_same_findings() {
    let run = Run::new();
    save_ilm(&run, "ilm.png", 48, S, |x, y| {
        if (x, y) == (30, 50) {
            [128, 128, 128, 0]
        } else {
            clean_ilm(x, y)
        }
    });
    let out = run.cmd("texcheck ilm.png --format sarif");
    let sarif: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let mut ids: Vec<&str> = sarif["runs"][0]["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["ruleId"].as_str().unwrap())
        .collect();
    ids.sort();
    assert_eq!(ids, ["LINE_ISOLATED", "TEX_NOT_POWER_OF_TWO"]);
    let out = run.cmd("texcheck ilm.png");
    let text = stdout(&out);
    assert!(
        text.contains("warning[LINE_ISOLATED]") && text.contains("texel (30, 50)"),
        "{text}"
    );
    assert!(
        stderr(&out).is_empty(),
        "machine output only on stdout: {}",
        stderr(&out)
    );
    let out = run.cmd("texcheck ilm.png --format json --ignore TEX_NOT_POWER_OF_TWO");
    assert!(!stdout(&out).contains("TEX_NOT_POWER_OF_TWO"));
    let out = run.cmd("texcheck ilm.png --ignore NO_SUCH_RULE");
    assert_eq!(code(&out), 2);
}

#[test]
fn a_folder_is_checked_in_parallel_with_one_summary() {
    let run = Run::new();
    std::fs::create_dir(run.path("tex")).unwrap();
    rgba8(&run.path("tex/b_clean.png"), S, S, |x, y| {
        [x as u8, y as u8, 0, 255]
    });
    rgba8(&run.path("tex/c_bad.png"), S, S, |x, y| {
        [x as u8, y as u8, 0, if x == 0 { 100 } else { 255 }]
    });
    rgba8(&run.path("tex/a_bad.png"), S, S, |_, _| [0, 0, 0, 7]);
    std::fs::write(run.path("tex/d_broken.png"), b"not a png").unwrap();
    let out = run.cmd("texcheck tex --preset orm --jobs 2 --overlay overlays");
    assert_eq!(code(&out), 2, "one file unreadable");
    let err = stderr(&out);
    assert!(
        err.contains("4 file(s): 1 clean, 2 failed, 1 unreadable"),
        "{err}"
    );
    let failed: Vec<&str> = err.lines().filter(|l| l.contains("failed: ")).collect();
    assert_eq!(failed.len(), 3, "{err}");
    assert!(
        failed[0].contains("a_bad")
            && failed[1].contains("c_bad")
            && failed[2].contains("d_broken"),
        "{err}"
    );
    for name in ["a_bad", "b_clean", "c_bad"] {
        assert!(
            run.path(&format!("overlays/{name}.overlay.png")).exists(),
            "{name}"
        );
    }
    let again = run.cmd("texcheck tex --preset orm --jobs 1");
    assert_eq!(
        stdout(&again),
        stdout(&run.cmd("texcheck tex --preset orm --jobs 4"))
    );
}

#[test]
fn explain_lists_every_rule() {
    let run = Run::new();
    let out = run.cmd("texcheck --explain");
    assert_eq!(code(&out), 0);
    for code in [
        "TEX_NOT_POWER_OF_TWO",
        "TEX_COLOR_TAG",
        "TEX_OUT_OF_RANGE",
        "TEX_SHADOW_SHARE",
        "LINE_DIAGONAL",
        "LINE_THIN",
        "LINE_ISOLATED",
        "TEX_MISSING_CHANNEL",
    ] {
        assert!(stdout(&out).contains(code), "{code}");
    }
}
