//! `celkit pack` and `celkit unpack` driven through the real binary: every
//! input format and depth, every preset, invert and constant, exact round
//! trips, determinism, job files, and bad input.

use crate::support::texture::*;

const W: u32 = 13;
const H: u32 = 7;

/// Packs `input` (read through `FILE:CH`) into R of an ilm, constants elsewhere.
fn pack_one(run: &Run, input: &str, channel: &str) -> std::process::Output {
    run.celkit(&[
        "pack",
        "--preset",
        "ggxrd-ilm",
        "--r",
        &format!("{input}:{channel}"),
        "--const",
        "g=0.5",
        "--const",
        "b=0",
        "--const",
        "a=1",
        "-o",
        "out.png",
    ])
}

/// The red samples of out.png at its own depth.
fn out_red(run: &Run) -> (Vec<u16>, u8) {
    let (color, depth) = color_type_and_depth(&run.path("out.png"));
    assert_eq!(color, 6, "always RGBA");
    let img = image::open(run.path("out.png")).unwrap();
    let red = match depth {
        8 => img.to_rgba8().pixels().map(|p| u16::from(p[0])).collect(),
        16 => img.to_rgba16().pixels().map(|p| p[0]).collect(),
        d => panic!("depth {d}"),
    };
    (red, depth)
}

#[test]
fn every_png_colour_type_and_depth_packs_its_channel_exactly() {
    use png::{BitDepth, ColorType};
    let cases: &[(ColorType, BitDepth, usize, &str, usize)] = &[
        // (colour type, depth, channels, channel read, index of that channel)
        (ColorType::Grayscale, BitDepth::Eight, 1, "r", 0),
        (ColorType::GrayscaleAlpha, BitDepth::Eight, 2, "a", 1),
        (ColorType::Rgb, BitDepth::Eight, 3, "g", 1),
        (ColorType::Rgba, BitDepth::Eight, 4, "a", 3),
        (ColorType::Grayscale, BitDepth::Sixteen, 1, "luma", 0),
        (ColorType::GrayscaleAlpha, BitDepth::Sixteen, 2, "a", 1),
        (ColorType::Rgb, BitDepth::Sixteen, 3, "b", 2),
        (ColorType::Rgba, BitDepth::Sixteen, 4, "r", 0),
    ];
    for &(color, depth, n, channel, index) in cases {
        let run = Run::new();
        let sixteen = depth == BitDepth::Sixteen;
        let texels = (W * H) as usize;
        let mut data = Vec::new();
        let mut expected = Vec::new();
        for t in 0..texels {
            for c in 0..n {
                let (x, y) = (t as u32 % W, t as u32 / W);
                if sixteen {
                    let v = pattern16(x, y, c as u32);
                    data.extend(v.to_be_bytes());
                    if c == index {
                        expected.push(v);
                    }
                } else {
                    let v = pattern(x, y, c as u32);
                    data.push(v);
                    if c == index {
                        expected.push(u16::from(v));
                    }
                }
            }
        }
        let mut png = RawPng::new(W, H, color, &data);
        png.depth = depth;
        png.save(&run.path("in.png"));
        let out = pack_one(&run, "in.png", channel);
        assert_eq!(code(&out), 0, "{color:?} {depth:?}: {}", stderr(&out));
        let (red, out_depth) = out_red(&run);
        assert_eq!(
            out_depth,
            if sixteen { 16 } else { 8 },
            "{color:?} {depth:?}"
        );
        assert_eq!(red, expected, "{color:?} {depth:?} channel {channel}");
    }
}

#[test]
fn palette_png_with_and_without_transparency() {
    let run = Run::new();
    let palette: Vec<u8> = (0..16u8).flat_map(|i| [i * 16, 255 - i * 16, i]).collect();
    let indices: Vec<u8> = (0..W * H).map(|i| (i % 16) as u8).collect();
    let mut png = RawPng::new(W, H, png::ColorType::Indexed, &indices);
    png.palette = Some(palette.clone());
    png.save(&run.path("pal.png"));
    let out = pack_one(&run, "pal.png", "g");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let expected: Vec<u16> = indices
        .iter()
        .map(|&i| u16::from(palette[i as usize * 3 + 1]))
        .collect();
    assert_eq!(out_red(&run).0, expected);
    // No tRNS chunk: no alpha channel to read.
    let out = pack_one(&run, "pal.png", "a");
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("pal.png") && stderr(&out).contains("no a channel"),
        "{}",
        stderr(&out)
    );
    let trns: Vec<u8> = (0..16u8).map(|i| i * 17).collect();
    png.trns = Some(trns.clone());
    png.save(&run.path("pal_a.png"));
    let out = pack_one(&run, "pal_a.png", "a");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let expected: Vec<u16> = indices
        .iter()
        .map(|&i| u16::from(trns[i as usize]))
        .collect();
    assert_eq!(out_red(&run).0, expected);
}

#[test]
fn tga_and_bmp_inputs_pack() {
    for ext in ["tga", "bmp"] {
        let run = Run::new();
        let name = format!("in.{ext}");
        image::RgbImage::from_fn(W, H, |x, y| {
            image::Rgb([pattern(x, y, 0), pattern(x, y, 1), pattern(x, y, 2)])
        })
        .save(run.path(&name))
        .unwrap();
        let out = pack_one(&run, &name, "b");
        assert_eq!(code(&out), 0, "{ext}: {}", stderr(&out));
        let expected: Vec<u16> = (0..W * H)
            .map(|i| u16::from(pattern(i % W, i / W, 2)))
            .collect();
        assert_eq!(out_red(&run).0, expected, "{ext}");
    }
    let run = Run::new();
    image::GrayImage::from_fn(W, H, |x, y| image::Luma([pattern(x, y, 5)]))
        .save(run.path("grey.tga"))
        .unwrap();
    let out = pack_one(&run, "grey.tga", "r");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let expected: Vec<u16> = (0..W * H)
        .map(|i| u16::from(pattern(i % W, i / W, 5)))
        .collect();
    assert_eq!(out_red(&run).0, expected);
}

fn write_maps(run: &Run, names: &[&str], sixteen: bool) {
    for (seed, name) in names.iter().enumerate() {
        if sixteen {
            grey16(&run.path(name), W, H, |x, y| pattern16(x, y, seed as u32));
        } else {
            grey8(&run.path(name), W, H, |x, y| pattern(x, y, seed as u32));
        }
    }
}

#[test]
fn ilm_pack_then_unpack_returns_the_inputs_bit_for_bit() {
    for sixteen in [false, true] {
        let run = Run::new();
        let names = ["spec.png", "shadow.png", "ease.png", "lines.png"];
        write_maps(&run, &names, sixteen);
        let out = run.cmd("pack --preset ggxrd-ilm --r spec.png --g shadow.png --b ease.png --a lines.png -o ilm.png");
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        assert_eq!(
            color_type_and_depth(&run.path("ilm.png")),
            (6, if sixteen { 16 } else { 8 })
        );
        let out = run.cmd("unpack ilm.png --preset ggxrd-ilm -o maps");
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        for (name, slot) in names.iter().zip(["specular", "shadow", "ease", "lines"]) {
            let back = run.path(&format!("maps/{slot}.png"));
            assert_eq!(
                grey_samples(&back),
                grey_samples(&run.path(name)),
                "{slot} 16={sixteen}"
            );
        }
    }
}

#[test]
fn every_preset_round_trips_and_unity_mask_inverts_roughness() {
    for preset in ["ggxrd-ilm", "orm", "unity-mask", "mra", "rma"] {
        let run = Run::new();
        let names = ["m0.png", "m1.png", "m2.png", "m3.png"];
        write_maps(&run, &names, false);
        let out = run.celkit(&[
            "pack",
            "--preset",
            preset,
            "--r",
            "m0.png",
            "--g",
            "m1.png",
            "--b",
            "m2.png",
            "--a",
            "m3.png",
            "-o",
            "packed.png",
        ]);
        assert_eq!(code(&out), 0, "{preset}: {}", stderr(&out));
        let packed = image::open(run.path("packed.png")).unwrap().to_rgba8();
        for (i, p) in packed.pixels().enumerate() {
            let (x, y) = (i as u32 % W, i as u32 / W);
            let a = pattern(x, y, 3);
            let expected_a = if preset == "unity-mask" { 255 - a } else { a };
            assert_eq!(
                p.0,
                [
                    pattern(x, y, 0),
                    pattern(x, y, 1),
                    pattern(x, y, 2),
                    expected_a
                ],
                "{preset}"
            );
        }
        let out = run.celkit(&["unpack", "packed.png", "--preset", preset, "-o", "maps"]);
        assert_eq!(code(&out), 0, "{preset}: {}", stderr(&out));
        let mut written: Vec<_> = std::fs::read_dir(run.path("maps"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        written.sort();
        assert_eq!(written.len(), 4, "{preset}");
        for (i, name) in names.iter().enumerate() {
            let slot = match (preset, i) {
                ("unity-mask", 3) => "roughness",
                _ => continue,
            };
            assert_eq!(
                grey_samples(&run.path(&format!("maps/{slot}.png"))),
                grey_samples(&run.path(name))
            );
        }
    }
}

#[test]
fn constants_fill_slots_and_preset_constants_apply() {
    let run = Run::new();
    write_maps(&run, &["ao.png", "rough.png", "metal.png"], false);
    let out = run.cmd("pack --preset orm --r ao.png --g rough.png --const b=0.25 -o orm.png");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let img = image::open(run.path("orm.png")).unwrap().to_rgba8();
    // B: round(0.25·255) = 64; A: the preset's constant 1.
    assert!(img.pixels().all(|p| p[2] == 64 && p[3] == 255));
    assert_eq!(img.get_pixel(3, 2)[1], pattern(3, 2, 1));
}

#[test]
fn alpha_zero_keeps_rgb_and_grey_inputs_are_not_reduced() {
    let run = Run::new();
    grey8(&run.path("v.png"), W, H, |x, y| pattern(x, y, 9));
    let out =
        run.cmd("pack --preset ggxrd-ilm --r v.png --g v.png --b v.png --const a=0 -o out.png");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    // R = G = B everywhere, alpha 0: still RGBA, colours untouched by alpha.
    assert_eq!(color_type_and_depth(&run.path("out.png")), (6, 8));
    let img = image::open(run.path("out.png")).unwrap().to_rgba8();
    for (i, p) in img.pixels().enumerate() {
        let v = pattern(i as u32 % W, i as u32 / W, 9);
        assert_eq!(p.0, [v, v, v, 0]);
    }
}

#[test]
fn output_has_no_colour_or_time_chunks_even_from_tagged_inputs() {
    let run = Run::new();
    let data: Vec<u8> = (0..W * H).map(|i| pattern(i % W, i / W, 1)).collect();
    let mut tagged = RawPng::new(W, H, png::ColorType::Grayscale, &data);
    tagged.srgb = true;
    tagged.gamma = Some(0.45455);
    tagged.save(&run.path("tagged.png"));
    assert!(chunk_types(&run.path("tagged.png"))
        .iter()
        .any(|c| c == "sRGB"));
    let out = pack_one(&run, "tagged.png", "r");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let chunks = chunk_types(&run.path("out.png"));
    assert_eq!(chunks.first().map(String::as_str), Some("IHDR"));
    assert!(
        chunks[1..chunks.len() - 1].iter().all(|c| c == "IDAT"),
        "{chunks:?}"
    );
    assert_eq!(chunks.last().map(String::as_str), Some("IEND"));
    // The tags did not change the samples: sRGB-tagged data stays data.
    assert_eq!(
        out_red(&run).0,
        data.iter().map(|&v| u16::from(v)).collect::<Vec<_>>()
    );
}

#[test]
fn same_inputs_give_the_same_bytes_for_any_thread_count() {
    let run = Run::new();
    write_maps(&run, &["a.png", "b.png", "c.png", "d.png"], false);
    let job = r#"{"packs":[
        {"preset":"ggxrd-ilm","output":"o1.png","r":"a.png","g":"b.png","b":"c.png","a":"d.png"},
        {"preset":"orm","output":"o2.png","r":"b.png","g":"c.png","b":"d.png"},
        {"preset":"rma","output":"o3.png","r":"c.png:luma","g":"a.png","b":0.5}]}"#;
    std::fs::write(run.path("jobs.json"), job).unwrap();
    let mut outputs = Vec::new();
    for jobs in ["1", "2", "4"] {
        let out = run.celkit(&["pack", "--job", "jobs.json", "--jobs", jobs]);
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        outputs.push(["o1.png", "o2.png", "o3.png"].map(|n| std::fs::read(run.path(n)).unwrap()));
    }
    assert_eq!(outputs[0], outputs[1]);
    assert_eq!(outputs[0], outputs[2]);
    let out =
        run.cmd("pack --preset ggxrd-ilm --r a.png --g b.png --b c.png --a d.png -o again.png");
    assert_eq!(code(&out), 0);
    assert_eq!(std::fs::read(run.path("again.png")).unwrap(), outputs[0][0]);
}

#[test]
fn a_failing_job_does_not_stop_the_others() {
    let run = Run::new();
    write_maps(&run, &["a.png"], false);
    let job = r#"{"packs":[
        {"preset":"orm","output":"bad.png","r":"missing.png","g":"a.png","b":"a.png"},
        {"preset":"orm","output":"good.png","r":"a.png","g":"a.png","b":"a.png"}]}"#;
    std::fs::write(run.path("jobs.json"), job).unwrap();
    let out = run.cmd("pack --job jobs.json");
    assert_eq!(code(&out), 2);
    assert!(run.path("good.png").exists());
    assert!(!run.path("bad.png").exists());
    let err = stderr(&out);
    assert!(
        err.contains("missing.png") && err.contains("failed:") && err.contains("bad.png"),
        "{err}"
    );
}

#[test]
fn sixteen_bit_inputs_packed_at_eight_bits_round() {
    let run = Run::new();
    grey16(&run.path("s.png"), 4, 1, |x, _| {
        [0, 257 * 10 + 128, 257 * 10 + 129, 65535][x as usize]
    });
    let out = run.cmd("pack --preset ggxrd-ilm --r s.png --const g=0 --const b=0 --const a=1 --depth 8 -o out.png");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(out_red(&run), (vec![0, 10, 11, 255], 8));
}

#[test]
fn mismatched_sizes_fail_unless_resize_is_given() {
    let run = Run::new();
    grey8(&run.path("big.png"), 8, 8, |_, _| 10);
    grey8(&run.path("small.png"), 4, 4, |x, _| x as u8 * 50);
    let args = [
        "pack",
        "--preset",
        "orm",
        "--r",
        "big.png",
        "--g",
        "small.png",
        "--const",
        "b=0",
        "-o",
        "out.png",
    ];
    let out = run.celkit(&args);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("small.png: 4×4") && stderr(&out).contains("--resize")
            || stderr(&out).contains("resize"),
        "{}",
        stderr(&out)
    );
    assert!(!run.path("out.png").exists());
    let mut with_resize = args.to_vec();
    with_resize.extend(["--resize", "nearest"]);
    let out = run.celkit(&with_resize);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let img = image::open(run.path("out.png")).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (8, 8));
    assert_eq!(img.get_pixel(7, 0)[1], 150);
}

#[test]
fn a_slot_without_source_or_constant_is_refused() {
    let run = Run::new();
    write_maps(&run, &["a.png"], false);
    let out = run.cmd("pack --preset ggxrd-ilm --r a.png --g a.png --b a.png -o out.png");
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("slot a (lines)"), "{}", stderr(&out));
    assert!(!run.path("out.png").exists());
}

#[test]
fn bad_inputs_give_one_clear_message_exit_2_and_no_output() {
    let run = Run::new();
    grey8(&run.path("ok.png"), 16, 16, |x, y| pattern(x, y, 0));
    let good = std::fs::read(run.path("ok.png")).unwrap();
    std::fs::write(run.path("truncated.png"), &good[..good.len() - 30]).unwrap();
    std::fs::write(run.path("text.png"), b"this is not an image").unwrap();
    std::fs::write(run.path("zero.png"), &good).unwrap();
    set_png_size(&run.path("zero.png"), 0, 16);
    std::fs::write(run.path("huge.png"), &good).unwrap();
    set_png_size(&run.path("huge.png"), 200_000, 200_000);
    let mut corrupt = good.clone();
    let n = corrupt.len();
    corrupt[n / 2] ^= 0xff;
    std::fs::write(run.path("corrupt.png"), &corrupt).unwrap();
    for (name, says) in [
        ("truncated.png", ""),
        ("text.png", ""),
        ("zero.png", "zero"),
        ("huge.png", "over the limit"),
        ("corrupt.png", ""),
        ("nonexistent.png", ""),
    ] {
        let out = run.celkit(&[
            "pack", "--preset", "orm", "--r", name, "--g", "ok.png", "--b", "ok.png", "-o",
            "out.png",
        ]);
        let err = stderr(&out);
        assert_eq!(code(&out), 2, "{name}: {err}");
        assert!(err.contains(name) && err.contains(says), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert_eq!(
            err.lines().filter(|l| l.contains("error")).count(),
            1,
            "{name}: {err}"
        );
        assert!(!run.path("out.png").exists(), "{name}");
    }
}

#[test]
fn refuses_to_overwrite_an_input_unless_asked() {
    let run = Run::new();
    write_maps(&run, &["a.png"], false);
    let before = std::fs::read(run.path("a.png")).unwrap();
    let args = [
        "pack", "--preset", "orm", "--r", "a.png", "--g", "a.png", "--b", "a.png", "-o", "a.png",
    ];
    let out = run.celkit(&args);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("--overwrite"), "{}", stderr(&out));
    assert_eq!(std::fs::read(run.path("a.png")).unwrap(), before);
    let mut forced = args.to_vec();
    forced.push("--overwrite");
    assert_eq!(code(&run.celkit(&forced)), 0);
    assert_ne!(std::fs::read(run.path("a.png")).unwrap(), before);
}

#[test]
fn user_preset_file_works_like_a_builtin() {
    let run = Run::new();
    write_maps(&run, &["a.png", "b.png"], false);
    let preset = r#"{"name":"mine","slots":{
        "r":{"name":"height","source":"r","range":[0,1]},
        "g":{"name":"mask","source":"r","range":[0,1],"invert":true},
        "b":{"name":"zero","source":"r","range":[0,0],"constant":0},
        "a":{"name":"one","source":"r","range":[1,1],"constant":1}}}"#;
    std::fs::write(run.path("mine.json"), preset).unwrap();
    let out = run.cmd("pack --preset mine.json --r a.png --g b.png -o out.png");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let img = image::open(run.path("out.png")).unwrap().to_rgba8();
    assert_eq!(
        img.get_pixel(2, 3).0,
        [pattern(2, 3, 0), 255 - pattern(2, 3, 1), 0, 255]
    );
    std::fs::write(
        run.path("bad.json"),
        preset.replace("\"invert\"", "\"invret\""),
    )
    .unwrap();
    let out = run.cmd("pack --preset bad.json --r a.png --g b.png -o out2.png");
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains("invret") && stderr(&out).contains("bad.json"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn unpack_of_several_files_writes_one_folder_each() {
    let run = Run::new();
    std::fs::create_dir(run.path("in")).unwrap();
    for name in ["x", "y"] {
        rgba8(&run.path(&format!("in/{name}.png")), 4, 4, |x, y| {
            [x as u8, y as u8, 7, 255]
        });
    }
    let out = run.cmd("unpack in --preset orm -o maps --jobs 2");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    for name in ["x", "y"] {
        for slot in ["occlusion", "roughness", "metallic", "alpha"] {
            assert!(
                run.path(&format!("maps/{name}/{slot}.png")).exists(),
                "{name}/{slot}"
            );
        }
    }
}

#[test]
fn real_texture_from_the_shared_assets_round_trips() {
    let assets = cel_testassets::assets_or_skip!("real_texture_from_the_shared_assets_round_trips");
    let run = Run::new();
    let src = assets.join("models/Suzanne/glTF/Suzanne_MetallicRoughness.png");
    let src = src.to_str().unwrap();
    // glTF metallic-roughness: G roughness, B metallic. Repack as ORM with a white AO.
    let out = run.celkit(&[
        "pack",
        "--preset",
        "orm",
        "--const",
        "r=1",
        "--g",
        &format!("{src}:g"),
        "--b",
        &format!("{src}:b"),
        "-o",
        "orm.png",
    ]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let original = image::open(src).unwrap().to_rgba16();
    let packed = rgba16(&run.path("orm.png"));
    assert_eq!(original.dimensions(), packed.dimensions());
    for (o, p) in original.pixels().zip(packed.pixels()) {
        assert_eq!((p[1], p[2]), (o[1], o[2]));
    }
}

#[test]
fn a_job_never_writes_over_the_preset_file_it_reads() {
    let run = Run::new();
    write_maps(&run, &["a.png"], false);
    let preset = include_str!("../crates/texpack/presets/orm.json");
    std::fs::write(run.path("mine.json"), preset).unwrap();
    // The second pack's output is the first pack's preset file.
    let job = r#"{"packs":[
        {"preset":"mine.json","output":"one.png","r":"a.png","g":"a.png","b":"a.png"},
        {"preset":"orm","output":"mine.json","r":"a.png","g":"a.png","b":"a.png"}]}"#;
    std::fs::write(run.path("jobs.json"), job).unwrap();
    let out = run.cmd("pack --job jobs.json");
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    assert!(stderr(&out).contains("mine.json"), "{}", stderr(&out));
    assert_eq!(
        std::fs::read_to_string(run.path("mine.json")).unwrap(),
        preset
    );
    // With the preset as a flag too.
    let out = run.cmd("pack --preset mine.json --r a.png --g a.png --b a.png -o mine.json");
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    assert_eq!(
        std::fs::read_to_string(run.path("mine.json")).unwrap(),
        preset
    );
}
