//! One entry point per reader of untrusted input, shared by the fuzz
//! targets (`fuzz/fuzz_targets/`, `cargo +nightly fuzz run NAME`) and the
//! stable mutation test of the main test suite (`tests/mutation.rs`
//! includes this file). Each takes arbitrary bytes, runs the reader and a
//! cheap consumer of what it read, and returns whether the input was read
//! (`Ok`) or refused (`Err`, with the message a user would see): a panic,
//! an abort or an allocation past [`BUDGET`] is the failure the callers
//! look for. Only library calls, no files: everything reads from memory.

use std::path::Path;

use cel_limits::{ImageLimits, MemoryBudget};
use cel_scene::{LoadOptions, Scene};

/// The memory budget each reader runs under: small, so that hostile sizes
/// are refused quickly, and large enough for every seed.
pub const BUDGET: MemoryBudget = MemoryBudget::bytes(64 << 20);

/// What a reader gave: `Ok` when the input was read, else the error text.
pub type Outcome = Result<(), String>;

/// A reader: arbitrary bytes in, [`Outcome`] out.
pub type Reader = fn(&[u8]) -> Outcome;

fn options() -> LoadOptions {
    LoadOptions {
        memory: BUDGET,
        ..LoadOptions::default()
    }
}

/// The scene's consumers that look at every primitive: the lint, the
/// renderer's geometry and the line check against a small mask.
fn consume(scene: &Scene) -> Outcome {
    let profile = cel_profile::Profile::ggxrd();
    let report = cel_lint::lint_scene(scene, &profile, "fuzz");
    let _ = report.findings.len();
    let geometry = cel_preview::geometry::Geometry::from_scene(scene, &profile);
    let _ = geometry.map(|g| g.triangles.len());
    let mut mask = cel_lines::LineMask::filled(16, 16, 1.0);
    for x in 2..14 {
        mask.set(x, 8, 0.0);
    }
    let runs = mask.runs();
    for primitive in scene.primitives().filter(|p| p.mode.is_triangles()) {
        let _ = cel_lines::check::check_primitive(primitive, 0, &runs, &profile);
    }
    for image in 0..scene.images.len() {
        let _ = scene.decode_image(image).map(|i| scene.release_image(&i));
    }
    Ok(())
}

fn scene(name: &str, bytes: &[u8]) -> Outcome {
    let scene = Scene::from_bytes(Path::new(name), bytes, &options()).map_err(|e| e.to_string())?;
    consume(&scene)
}

/// A `.gltf` document (JSON, buffers as `data:` URIs).
pub fn gltf_json(bytes: &[u8]) -> Outcome {
    scene("fuzz.gltf", bytes)
}

/// A `.glb` container.
pub fn glb(bytes: &[u8]) -> Outcome {
    scene("fuzz.glb", bytes)
}

/// A `data:` URI payload, as a buffer and as an image of one mesh.
pub fn data_uri(bytes: &[u8]) -> Outcome {
    let payload = String::from_utf8_lossy(bytes);
    let uri = format!("data:application/octet-stream;base64,{payload}");
    let doc = serde_json::json!({
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": 36, "uri": uri}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
        "images": [{"uri": format!("data:image/png;base64,{payload}")}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]
    });
    gltf_json(doc.to_string().as_bytes())
}

/// An `EXT_meshopt_compression` stream: the first bytes choose the mode,
/// filter, element size and count, the rest is the compressed stream in
/// the GLB's BIN chunk.
pub fn meshopt(bytes: &[u8]) -> Outcome {
    let [mode, filter, stride, count_lo, count_hi, stream @ ..] = bytes else {
        return Err("too short".into());
    };
    let mode = ["ATTRIBUTES", "TRIANGLES", "INDICES"][usize::from(*mode) % 3];
    let filter = ["NONE", "OCTAHEDRAL", "QUATERNION", "EXPONENTIAL"][usize::from(*filter) % 4];
    let stride = match mode {
        "ATTRIBUTES" => 4 * (1 + u64::from(*stride) % 16),
        _ => 2 + 2 * (u64::from(*stride) % 2),
    };
    let count = u64::from(u16::from_le_bytes([*count_lo, *count_hi]));
    let count = if mode == "ATTRIBUTES" {
        count
    } else {
        count - count % 3
    };
    let (component, kind) = match (mode, stride) {
        ("ATTRIBUTES", 8) => (5122, "VEC4"),
        ("ATTRIBUTES", 16) => (5126, "VEC4"),
        ("ATTRIBUTES", 12) => (5126, "VEC3"),
        ("ATTRIBUTES", _) => (5121, "SCALAR"),
        (_, 2) => (5123, "SCALAR"),
        _ => (5125, "SCALAR"),
    };
    let ext = serde_json::json!({"buffer": 0, "byteLength": stream.len(), "byteStride": stride,
        "count": count, "mode": mode, "filter": filter});
    let doc = serde_json::json!({
        "asset": {"version": "2.0"},
        "extensionsUsed": ["EXT_meshopt_compression"],
        "buffers": [{"byteLength": stream.len()}, {"byteLength": count * stride,
            "extensions": {"EXT_meshopt_compression": {"fallback": true}}}],
        "bufferViews": [{"buffer": 1, "byteLength": count * stride, "byteStride": stride,
            "extensions": {"EXT_meshopt_compression": ext}}],
        "accessors": [{"bufferView": 0, "componentType": component, "count": count, "type": kind}],
        "meshes": [{"primitives": [{"attributes": {"_DATA": 0}, "indices": 0}]}]
    });
    let json = doc.to_string();
    let mut glb = Vec::new();
    let pad = |n: usize| n.div_ceil(4) * 4;
    let (json_len, bin_len) = (pad(json.len()), pad(stream.len()));
    glb.extend_from_slice(b"glTF");
    glb.extend_from_slice(&2u32.to_le_bytes());
    glb.extend_from_slice(&((12 + 8 + json_len + 8 + bin_len) as u32).to_le_bytes());
    glb.extend_from_slice(&(json_len as u32).to_le_bytes());
    glb.extend_from_slice(b"JSON");
    glb.extend_from_slice(json.as_bytes());
    glb.resize(20 + json_len, b' ');
    glb.extend_from_slice(&(bin_len as u32).to_le_bytes());
    glb.extend_from_slice(b"BIN\0");
    glb.extend_from_slice(stream);
    glb.resize(28 + json_len + bin_len, 0);
    glb_bytes(&glb)
}

fn glb_bytes(bytes: &[u8]) -> Outcome {
    glb(bytes)
}

/// Image bytes in any format the loader takes (PNG, JPEG, WebP, TGA,
/// BMP; the first byte picks the hint given for signature-less TGA), read
/// as a texture (colour tags), a line mask and its ink analysis.
pub fn image(bytes: &[u8]) -> Outcome {
    let [pick, rest @ ..] = bytes else {
        return Err("empty".into());
    };
    let name = ["a.png", "a.tga", "a.jpg", "a.bmp", "a.webp"][usize::from(*pick) % 5];
    let limits = cel_texpack::ReadLimits {
        memory: BUDGET,
        ..cel_texpack::ReadLimits::default()
    };
    let decoded =
        cel_texpack::decode_image(rest, Path::new(name), limits).map_err(|e| e.to_string());
    let meter = BUDGET.meter();
    let hint = image::ImageFormat::from_path(name).ok();
    let image = cel_limits::decode_image(rest, hint, ImageLimits::default(), &meter, name)
        .map_err(|e| e.to_string())?;
    let mask = cel_lines::LineMask::charged(&image, 3, &meter).map_err(|e| e.to_string())?;
    let _ = mask.runs().lines;
    decoded.map(|_| ())
}

/// A `celkit lines texture` spec, generated.
pub fn line_spec(bytes: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(bytes);
    let spec = cel_lines::TextureSpec::from_json(&text, "spec.json").map_err(|e| e.to_string())?;
    let mask = cel_lines::generate(&spec).map_err(|e| e.to_string())?;
    let _ = cel_ink::off_axis_texels(&mask.runs());
    Ok(())
}

/// A `celkit lines strip` curve file, built into strips.
pub fn curves(bytes: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(bytes);
    let file = cel_lines::curves_file::CurvesFile::from_json(&text, "curves.json")
        .map_err(|e| e.to_string())?;
    file.build(&cel_profile::Profile::ggxrd())
        .map(|_| ())
        .map_err(|e| e.to_string())
}

/// A profile.
pub fn profile(bytes: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(bytes);
    cel_profile::Profile::from_json(&text, "profile.json")
        .map(|_| ())
        .map_err(|e| e.to_string())
}

/// A texture preset.
pub fn preset(bytes: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(bytes);
    cel_texpack::Preset::from_json(&text, "preset.json")
        .map(|_| ())
        .map_err(|e| e.to_string())
}

/// A `celkit pack --job` file (parsed; its inputs are not read).
pub fn pack_job(bytes: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(bytes);
    cel_texpack::parse_job_file(&text, "jobs.json", Path::new("."))
        .map(|_| ())
        .map_err(|e| e.to_string())
}

/// A findings report (`celkit render --findings`, a lint report in the
/// validator's shape), read and marked on a sphere.
pub fn findings(bytes: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(bytes);
    let reports = cel_report::reports_from_json(&text).map_err(|e| e.to_string())?;
    let profile = cel_profile::Profile::ggxrd();
    let sphere = cel_preview::shapes::uv_sphere(8, 4, 1.0);
    let geometry = cel_preview::geometry::Geometry::from_primitives(&[sphere], &profile);
    let materials = vec![None; geometry.items.len()];
    let marks = cel_preview::findings::FindingMarks::from_reports(&reports, &geometry, &materials);
    let _ = marks.messages;
    Ok(())
}

/// Every reader by name, in the order the fuzz targets and seed folders use.
pub const READERS: &[(&str, Reader)] = &[
    ("gltf_json", gltf_json),
    ("glb", glb),
    ("data_uri", data_uri),
    ("meshopt", meshopt),
    ("image", image),
    ("line_spec", line_spec),
    ("curves", curves),
    ("profile", profile),
    ("preset", preset),
    ("pack_job", pack_job),
    ("findings", findings),
];
