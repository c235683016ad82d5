//! Resource bounds: no input makes celkit allocate far more than the bytes
//! behind it, run away in time, or die by a panic or an abort. Each test is
//! a file that did one of those: it now gets exit 2 with one message naming
//! the file, the place and the memory budget, or is read within the budget.
//! Runs that could take gigabytes run under `ulimit -v`, so a regression
//! fails here instead of swapping the machine.

use std::path::Path;
use std::time::Instant;

use base64::Engine;
use serde_json::{json, Value};

use crate::support::texture::{code, stderr, Run};

/// 1 GiB of address space, in KiB (`ulimit -v`): the debug binary, its
/// threads and a few hundred MiB of data.
const ONE_GIB: u64 = 1 << 20;

fn write_json(run: &Run, name: &str, doc: &Value) {
    std::fs::write(run.path(name), doc.to_string()).expect("written");
}

fn data_uri(bytes: &[u8]) -> String {
    format!(
        "data:application/octet-stream;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(bytes)
    )
}

fn floats(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// A PNG of `w × h` zero samples, streamed (8192² RGBA8 is 256 MiB of
/// samples and about 260 KB of file).
fn zero_png(path: &Path, w: u32, h: u32, color: png::ColorType, depth: png::BitDepth) {
    let file = std::io::BufWriter::new(std::fs::File::create(path).expect("created"));
    let mut encoder = png::Encoder::new(file, w, h);
    encoder.set_color(color);
    encoder.set_depth(depth);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header().expect("header");
    let row = w as usize * color.samples() * (depth as usize).div_ceil(8);
    let mut stream = writer.stream_writer().expect("stream");
    let zeros = vec![0u8; row];
    for _ in 0..h {
        std::io::Write::write_all(&mut stream, &zeros).expect("row");
    }
    stream.finish().expect("finished");
}

/// A PNG header declaring `w × h` RGBA8 with no pixel data: whatever
/// refuses it must do so from the header alone.
fn png_header(path: &Path, w: u32, h: u32, color: png::ColorType, depth: png::BitDepth) {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, w, h);
    encoder.set_color(color);
    encoder.set_depth(depth);
    let mut writer = encoder.write_header().expect("header");
    writer.write_chunk(png::chunk::IDAT, &[]).expect("chunk");
    drop(writer);
    std::fs::write(path, out).expect("written");
}

/// One triangle with UVs whose material names `base` (and `ilm`, `sss`).
fn textured(run: &Run, name: &str, base: &str, cel: Option<&str>) {
    let mut bytes = floats(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    bytes.extend(floats(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0]));
    let mut material = json!({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}});
    let mut images = vec![json!({"uri": base})];
    if let Some(cel) = cel {
        material["extras"] =
            json!({"celkit": {"ilmTexture": {"index": 1}, "sssTexture": {"index": 2}}});
        images.extend([json!({"uri": cel}), json!({"uri": cel})]);
    }
    let textures: Vec<Value> = (0..images.len()).map(|i| json!({"source": i})).collect();
    write_json(
        run,
        name,
        &json!({
            "asset": {"version": "2.0"},
            "buffers": [{"byteLength": 60, "uri": data_uri(&bytes)}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
            "accessors": [
                {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
            "images": images, "textures": textures, "materials": [material],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
            "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
        }),
    );
}

fn refused_by_the_budget(out: &std::process::Output, file: &str, budget: &str, place: &str) {
    let err = stderr(out);
    assert_eq!(code(out), 2, "{err}");
    assert!(
        err.contains(file)
            && err.contains(&format!("memory budget of {budget}"))
            && err.contains(place),
        "the error names {file}, {place} and the {budget} budget: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn regression_lines_check_seam_uvs_of_3e38_and_1e7_neither_panic_nor_abort() {
    // 6 vertices: two triangles sharing an edge on the model with different
    // UVs (a seam), the UVs scaled far past the texture. At 3e38 the seam
    // check overflowed a capacity (panic), at 1e7 it asked for 122 GB (abort).
    let run = Run::new();
    let mut mask = vec![0u8; 64 * 64];
    mask[..64].fill(255);
    crate::support::texture::grey8(&run.path("lines.png"), 64, 64, |x, y| {
        mask[(y * 64 + x) as usize]
    });
    for big in [3e38f32, 1e7] {
        let positions = [
            0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0,
            0.0,
        ];
        let uvs = [
            0.0,
            0.0,
            big,
            0.0,
            0.0,
            big,
            big * 0.5,
            0.0,
            0.0,
            big * 0.5,
            big,
            big,
        ];
        let mut bytes = floats(&positions);
        bytes.extend(floats(&uvs));
        write_json(
            &run,
            "seam.gltf",
            &json!({
                "asset": {"version": "2.0"},
                "buffers": [{"byteLength": 120, "uri": data_uri(&bytes)}],
                "bufferViews": [{"buffer": 0, "byteLength": 72}, {"buffer": 0, "byteOffset": 72, "byteLength": 48}],
                "accessors": [
                    {"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                    {"bufferView": 1, "componentType": 5126, "count": 6, "type": "VEC2"}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}]
            }),
        );
        let started = Instant::now();
        let out = run.celkit_limited(
            &format!("-v {ONE_GIB}"),
            &[
                "lines",
                "check",
                "seam.gltf",
                "--texture",
                "lines.png",
                "--format",
                "json",
            ],
        );
        let err = stderr(&out);
        assert!(matches!(code(&out), 0 | 1), "UVs {big}: {err}");
        assert!(!err.contains("panicked"), "UVs {big}: {err}");
        let report: Value = serde_json::from_slice(&out.stdout).expect("a JSON report");
        assert!(
            report.to_string().contains("\"primitivesChecked\":1"),
            "UVs {big}: the check ran: {report}"
        );
        assert!(
            started.elapsed().as_secs() < 60,
            "UVs {big}: {:?}",
            started.elapsed()
        );
    }
}

#[test]
fn regression_a_uv_layout_repeating_the_texture_is_refused_not_scanned() {
    // 2000 triangles, each covering the whole 64² texture many times over:
    // 8 M texel places to scan, far more than a line texture layout needs.
    let run = Run::new();
    crate::support::texture::grey8(
        &run.path("lines.png"),
        64,
        64,
        |_, y| if y == 8 { 0 } else { 255 },
    );
    let (mut positions, mut uvs) = (Vec::new(), Vec::new());
    for t in 0..2000 {
        let x = t as f32;
        positions.extend([x, 0.0, 0.0, x + 1.0, 0.0, 0.0, x, 1.0, 0.0]);
        uvs.extend([0.0, 0.0, 50.0, 0.0, 0.0, 50.0]);
    }
    let mut bytes = floats(&positions);
    let n = bytes.len();
    bytes.extend(floats(&uvs));
    write_json(
        &run,
        "tiled.gltf",
        &json!({
            "asset": {"version": "2.0"},
            "buffers": [{"byteLength": bytes.len(), "uri": data_uri(&bytes)}],
            "bufferViews": [{"buffer": 0, "byteLength": n}, {"buffer": 0, "byteOffset": n, "byteLength": bytes.len() - n}],
            "accessors": [
                {"bufferView": 0, "componentType": 5126, "count": 6000, "type": "VEC3", "min": [0, 0, 0], "max": [2000, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 6000, "type": "VEC2"}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}]
        }),
    );
    let out = run.celkit(&["lines", "check", "tiled.gltf", "--texture", "lines.png"]);
    let err = stderr(&out);
    assert_eq!(code(&out), 2, "{err}");
    assert!(
        err.contains(
            "tiled.gltf: /meshes/0/primitives/0/attributes/TEXCOORD_0: the UV triangles cover"
        ),
        "{err}"
    );
}

/// Eight primitives, each with its own zero-filled 4M-element POSITION:
/// 1.1 KB of JSON that took 3.7 GiB in `render`.
fn zero_filled(run: &Run) {
    let n = 1u64 << 22;
    write_json(
        run,
        "zeros.gltf",
        &json!({
            "asset": {"version": "2.0"},
            "accessors": (0..8).map(|_| json!({"componentType": 5126, "count": n, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 0]})).collect::<Vec<_>>(),
            "meshes": [{"primitives": (0..8).map(|i| json!({"attributes": {"POSITION": i}})).collect::<Vec<_>>()}],
            "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
        }),
    );
}

#[test]
fn regression_zero_filled_accessors_are_charged_to_the_memory_budget() {
    let run = Run::new();
    zero_filled(&run);
    assert!(std::fs::metadata(run.path("zeros.gltf")).unwrap().len() < 1500);
    // The load alone (384 MiB of positions) passes 64 MiB, at the accessor.
    let out = run.celkit(&["info", "zeros.gltf", "--max-memory", "64M"]);
    refused_by_the_budget(&out, "zeros.gltf", "64 MiB", "/accessors/");
    // The default budget takes the load; the render's geometry is refused,
    // within 1 GiB of address space, before it is built.
    let out = run.celkit_limited(
        &format!("-v {ONE_GIB}"),
        &["render", "zeros.gltf", "-o", "z.png"],
    );
    refused_by_the_budget(
        &out,
        "zeros.gltf",
        "2 GiB",
        "the render's geometry (33554424 vertices",
    );
    assert!(!run.path("z.png").exists());
}

#[test]
fn regression_meshopt_views_sharing_one_stream_decode_it_once() {
    // 64 buffer views name the same 262 KB stream of zeros (16 MiB each
    // decoded): `info` took 1 GiB. The stream is decoded once and shared.
    let run = Run::new();
    let (stride, blocks) = (16u64, 4095u64);
    let mut stream = vec![0xA0u8];
    stream.resize(1 + (stride * 4 * blocks) as usize + 32, 0);
    std::fs::write(run.path("stream.bin"), &stream).expect("written");
    let count = blocks * 256;
    let ext = json!({"buffer": 0, "byteLength": stream.len(), "byteStride": stride, "count": count, "mode": "ATTRIBUTES"});
    let views: Vec<Value> = (0..64)
        .map(|_| json!({"buffer": 1, "byteLength": count * stride, "byteStride": stride, "extensions": {"EXT_meshopt_compression": ext}}))
        .collect();
    let accessors: Vec<Value> = (0..64)
        .map(|i| json!({"bufferView": i, "componentType": 5126, "count": count, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 0]}))
        .collect();
    let primitives: Vec<Value> = (0..64)
        .map(|i| json!({"attributes": {"POSITION": i}}))
        .collect();
    write_json(
        &run,
        "shared.gltf",
        &json!({
            "asset": {"version": "2.0"},
            "extensionsUsed": ["EXT_meshopt_compression"], "extensionsRequired": ["EXT_meshopt_compression"],
            "buffers": [{"byteLength": stream.len(), "uri": "stream.bin"},
                {"byteLength": count * stride, "extensions": {"EXT_meshopt_compression": {"fallback": true}}}],
            "bufferViews": views, "accessors": accessors, "meshes": [{"primitives": [primitives[0].clone()]}]
        }),
    );
    let out = run.celkit_limited("-v 524288", &["info", "shared.gltf"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    // Every view used: 64 × 12 MiB of positions is 768 MiB, over 256 MiB.
    let mut doc: Value =
        serde_json::from_str(&std::fs::read_to_string(run.path("shared.gltf")).unwrap()).unwrap();
    doc["meshes"][0]["primitives"] = primitives.into();
    write_json(&run, "shared.gltf", &doc);
    let out = run.celkit_limited(
        "-v 524288",
        &["info", "shared.gltf", "--max-memory", "256M"],
    );
    refused_by_the_budget(&out, "shared.gltf", "256 MiB", "/accessors/");
}

#[test]
fn regression_an_8192_texture_renders_within_the_budget_or_is_refused_cleanly() {
    // 261 KB of PNG, 8192² RGBA8: `render` took 2.4 GiB as the base colour
    // and 7.2 GiB as base, ilm and SSS.
    let run = Run::new();
    zero_png(
        &run.path("big.png"),
        8192,
        8192,
        png::ColorType::Rgba,
        png::BitDepth::Eight,
    );
    assert!(std::fs::metadata(run.path("big.png")).unwrap().len() < 2 << 20);
    textured(&run, "base.gltf", "big.png", None);
    textured(&run, "three.gltf", "big.png", Some("big.png"));
    for (model, limit) in [("base.gltf", 3 * ONE_GIB), ("three.gltf", 3 * ONE_GIB)] {
        let out = run.celkit_limited(
            &format!("-v {limit}"),
            &[
                "render", model, "-o", "out.png", "--size", "64x64", "--ssaa", "1",
            ],
        );
        let err = stderr(&out);
        match code(&out) {
            0 => assert!(run.path("out.png").exists(), "{err}"),
            _ => refused_by_the_budget(&out, model, "2 GiB", "8192×8192"),
        }
    }
    // Under a small budget it is refused at the decode, from the header.
    let out = run.celkit(&[
        "render",
        "base.gltf",
        "-o",
        "small.png",
        "--max-memory",
        "300M",
    ]);
    refused_by_the_budget(
        &out,
        "base.gltf",
        "300 MiB",
        "/images/0: the image (8192×8192 Rgba8",
    );
    assert!(!run.path("small.png").exists());
}

#[test]
fn regression_a_16384_rgba16_bomb_is_refused_before_it_decodes() {
    // 2 GiB of RGBA16 samples declared by a header: refused before any
    // pixel decodes (it once reached the decoder, which panicked).
    let run = Run::new();
    png_header(
        &run.path("bomb.png"),
        16384,
        16384,
        png::ColorType::Rgba,
        png::BitDepth::Sixteen,
    );
    textured(&run, "bomb.gltf", "bomb.png", None);
    let out = run.celkit(&["render", "bomb.gltf", "-o", "out.png"]);
    refused_by_the_budget(
        &out,
        "bomb.gltf",
        "2 GiB",
        "/images/0: the image (16384×16384 Rgba16",
    );
    let out = run.celkit(&["lines", "check", "bomb.gltf", "--texture", "bomb.png"]);
    refused_by_the_budget(&out, "bomb.png", "2 GiB", "16384×16384 Rgba16");
    let out = run.celkit(&[
        "texcheck",
        "bomb.png",
        "--preset",
        "ggxrd-ilm",
        "--max-memory",
        "1G",
    ]);
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    assert!(stderr(&out).contains("bomb.png"), "{}", stderr(&out));
}

#[test]
fn regression_lines_check_on_a_16384_grey_bomb_is_refused_in_seconds() {
    // 260 KB of PNG, 16384² grey: the ink analysis took 162 s (and 6 GiB).
    let run = Run::new();
    zero_png(
        &run.path("grey.png"),
        16384,
        16384,
        png::ColorType::Grayscale,
        png::BitDepth::Eight,
    );
    let model = crate::support::sample("character.gltf");
    let started = Instant::now();
    let out = run.celkit_limited(
        &format!("-v {ONE_GIB}"),
        &["lines", "check", &model, "--texture", "grey.png"],
    );
    refused_by_the_budget(
        &out,
        "grey.png",
        "2 GiB",
        "the 16384×16384 line mask and its ink analysis",
    );
    assert!(started.elapsed().as_secs() < 30, "{:?}", started.elapsed());
}

#[test]
fn regression_5000_buffer_files_load_under_a_limit_of_256_open_files() {
    let run = Run::new();
    let n = 5000;
    let tri = floats(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    for i in 0..n {
        std::fs::write(run.path(&format!("b{i}.bin")), &tri).expect("written");
    }
    write_json(
        &run,
        "many.gltf",
        &json!({
            "asset": {"version": "2.0"},
            "buffers": (0..n).map(|i| json!({"byteLength": 36, "uri": format!("b{i}.bin")})).collect::<Vec<_>>(),
            "bufferViews": (0..n).map(|i| json!({"buffer": i, "byteLength": 36})).collect::<Vec<_>>(),
            "accessors": (0..n).map(|i| json!({"bufferView": i, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]})).collect::<Vec<_>>(),
            "meshes": [{"primitives": (0..n).map(|i| json!({"attributes": {"POSITION": i}})).collect::<Vec<_>>()}]
        }),
    );
    let out = run.celkit_limited("-n 256", &["info", "many.gltf", "--format", "json"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(
        crate::support::stdout(&out).contains("\"triangles\": 5000"),
        "{}",
        crate::support::stdout(&out)
    );
}

#[test]
fn profile_numbers_out_of_their_physical_range_are_refused_naming_the_key() {
    let run = Run::new();
    let builtin: Value = serde_json::from_str(
        &std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/profile/profiles/ggxrd.json"),
        )
        .unwrap(),
    )
    .unwrap();
    for (section, key, value) in [
        ("tolerances", "hull_crack_angle_deg", json!(4194304.0)),
        ("outline", "width", json!(2147483648.0)),
        ("tolerances", "seam_position", json!(2147483648.0)),
    ] {
        let mut profile = builtin.clone();
        profile[section][key] = value;
        write_json(&run, "p.json", &profile);
        let out = run.celkit(&[
            "lint",
            &crate::support::sample("character.gltf"),
            "--profile",
            "p.json",
        ]);
        let err = stderr(&out);
        assert_eq!(code(&out), 2, "{section}.{key}: {err}");
        assert!(
            err.contains(&format!("`{section}.{key}`")) && err.contains("must be a number in"),
            "{err}"
        );
    }
}

#[test]
fn max_memory_takes_sizes_with_units_and_refuses_others() {
    let run = Run::new();
    let model = crate::support::sample("character.gltf");
    for ok in ["2G", "512M", "1.5GiB", "100000000"] {
        let out = run.celkit(&["info", &model, "--max-memory", ok]);
        assert_eq!(code(&out), 0, "{ok}: {}", stderr(&out));
    }
    for bad in ["2X", "0", "-1G", "lots"] {
        let out = run.celkit(&["lint", &model, &format!("--max-memory={bad}")]);
        assert_eq!(code(&out), 2, "{bad}");
        assert!(
            stderr(&out).contains("is not a memory size"),
            "{bad}: {}",
            stderr(&out)
        );
    }
    // Too small for the sample itself: refused, naming the budget.
    let out = run.celkit(&["lint", &model, "--max-memory", "150K"]);
    refused_by_the_budget(&out, "character.gltf", "150 KiB", "/accessors/");
}
