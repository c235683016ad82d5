//! `celkit info`: what an asset holds — meshes, primitives, vertex and
//! triangle counts, attributes with their stored formats, materials with
//! their base/ilm/SSS textures, the model's own light, extensions — as text
//! or JSON.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use cel_scene::{CelTexture, ImageSource, Scene, TextureRef};
use serde_json::{json, Value};

use crate::cache::{Done, Reads, Units};
use crate::common::{
    collect_inputs, emit, refuse_outputs_over, run_parallel, summarise, FileStatus,
};
use crate::invocation::BuildArgs;
use crate::limits::MemoryArg;
use crate::models::{ModelLoader, RootArg};

/// Output format of `celkit info`.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum InfoFormat {
    /// Indented text for people.
    Human,
    /// One JSON document: `{"schemaVersion": 1, "assets": [...]}`, in input order.
    Json,
}

/// `celkit info` arguments.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  celkit info samples/character.gltf\n  \
    celkit info assets/ --format json --jobs 4\n\n\
    Exit codes: 0 every file read, 2 a file could not be read (the rest are still described).")]
pub struct Args {
    /// glTF files (.gltf, .glb) or folders to walk for them.
    #[arg(required = true)]
    paths: Vec<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "human")]
    format: InfoFormat,
    /// Files read at once (0 = one per core).
    #[arg(long, short = 'j', default_value_t = 0)]
    jobs: usize,
    /// Write the description here instead of stdout.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    #[command(flatten)]
    root: RootArg,
    #[command(flatten)]
    memory: MemoryArg,
    #[command(flatten)]
    build: BuildArgs,
}

fn image_label(scene: &Scene, image: usize) -> String {
    let Some(img) = scene.images.get(image) else {
        return format!("image {image}");
    };
    match &img.source {
        ImageSource::File(path) => path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        ),
        ImageSource::Embedded(_) => img.name.clone().unwrap_or_else(|| "data: URI".into()),
        ImageSource::BufferView(v) => img
            .name
            .clone()
            .unwrap_or_else(|| format!("buffer view {v}")),
    }
}

fn texture_json(scene: &Scene, t: &TextureRef) -> Value {
    let image = scene.textures.get(t.texture).and_then(|t| t.source);
    let mut v = json!({
        "texture": t.texture,
        "image": image.map(|i| image_label(scene, i)),
        "texCoord": t.texcoord,
        "pointer": t.pointer,
    });
    if let Some(tr) = &t.transform {
        v["transform"] = json!({"offset": tr.offset, "rotation": tr.rotation, "scale": tr.scale});
    }
    v
}

fn cel_texture_json(scene: &Scene, t: Option<&CelTexture>) -> Value {
    match t {
        None => Value::Null,
        Some(CelTexture::Extras(r)) => {
            let mut v = texture_json(scene, r);
            v["from"] = json!("extras");
            v
        }
        Some(CelTexture::Sidecar(path)) => json!({
            "image": path.file_name().map(|n| n.to_string_lossy().into_owned()),
            "from": "sidecar",
        }),
    }
}

/// The description of one loaded asset, as JSON (the human text is drawn from it).
pub fn describe(scene: &Scene) -> Value {
    let meshes: Vec<Value> = scene
        .meshes
        .iter()
        .map(|m| {
            let primitives: Vec<Value> = m
                .primitives
                .iter()
                .map(|p| {
                    json!({
                        "pointer": p.pointer,
                        "mode": format!("{:?}", p.mode),
                        "vertices": p.vertex_count(),
                        "triangles": p.triangle_count(),
                        "indices": p.index_format.map(|f| format!("{f:?}")),
                        "material": p.material,
                        "morphTargets": p.morph_targets,
                        "attributes": p.attributes.iter().map(|a| json!({
                            "name": a.name,
                            "format": a.format.describe(),
                            "count": a.count,
                            "pointer": a.pointer,
                        })).collect::<Vec<_>>(),
                    })
                })
                .collect();
            json!({ "index": m.index, "name": m.name, "pointer": m.pointer, "primitives": primitives })
        })
        .collect();
    let materials: Vec<Value> = scene
        .materials
        .iter()
        .map(|m| {
            json!({
                "index": m.index,
                "name": m.name,
                "pointer": m.pointer,
                "baseColorFactor": m.base_color_factor,
                "baseColorTexture": m.base_color_texture.as_ref().map(|t| texture_json(scene, t)),
                "ilmTexture": cel_texture_json(scene, m.ilm_texture.as_ref()),
                "sssTexture": cel_texture_json(scene, m.sss_texture.as_ref()),
                "lineTexture": cel_texture_json(scene, m.line_texture.as_ref()),
                "outlineColor": m.outline_color,
                "doubleSided": m.double_sided,
            })
        })
        .collect();
    json!({
        "path": scene.path.display().to_string(),
        "container": if scene.binary { "glb" } else { "gltf" },
        "meshCount": scene.meshes.len(),
        "primitiveCount": scene.primitives().count(),
        "vertices": scene.primitives().map(|p| p.vertex_count()).sum::<usize>(),
        "triangles": scene.triangle_count(),
        "nodes": scene.nodes.len(),
        "mirroredNodes": scene.nodes.iter().filter(|n| n.mirrored).count(),
        "skins": scene.skins.len(),
        "animations": scene.animations,
        "textures": scene.textures.len(),
        "images": scene.images.len(),
        "facing": scene.facing().describe(),
        "extensionsUsed": scene.extensions_used,
        "extensionsRequired": scene.extensions_required,
        "meshes": meshes,
        "materials": materials,
        "light": scene.light.as_ref().map(|l| {
            // The shortest decimals that read back as the stored f32s: 0.9, not 0.8999999761581421.
            let short = |v: [f32; 3]| v.map(|c| c.to_string().parse::<f64>().unwrap_or(f64::NAN));
            json!({ "direction": short(l.direction), "color": short(l.color), "pointer": l.pointer })
        }),
        "notes": scene.notes,
    })
}

fn text_of(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Null => "-".into(),
        other => other.to_string(),
    }
}

fn texture_text(v: &Value) -> String {
    if v.is_null() {
        return "none".into();
    }
    let mut s = match v.get("texture") {
        Some(t) => format!("texture {} ({})", t, text_of(&v["image"])),
        None => text_of(&v["image"]),
    };
    if let Some(from) = v.get("from") {
        s.push_str(&format!(", from {}", text_of(from)));
    }
    if v.get("texCoord").and_then(Value::as_u64).unwrap_or(0) != 0 {
        s.push_str(&format!(", TEXCOORD_{}", v["texCoord"]));
    }
    if let Some(tr) = v.get("transform") {
        s.push_str(&format!(
            ", transformed (offset {}, rotation {}, scale {})",
            tr["offset"], tr["rotation"], tr["scale"]
        ));
    }
    s
}

/// The JSON document of `celkit info --format json`: the schema version and
/// the descriptions (or read errors) of the assets, in input order.
pub fn document(assets: Vec<Value>) -> Value {
    json!({ "schemaVersion": cel_report::SCHEMA_VERSION, "assets": assets })
}

/// The human text for one description.
pub fn human(d: &Value) -> String {
    let mut out = String::new();
    let mut line = |indent: usize, text: String| {
        out.push_str(&" ".repeat(indent));
        out.push_str(&text);
        out.push('\n');
    };
    line(
        0,
        format!(
            "{} ({})",
            text_of(&d["path"]),
            text_of(&d["container"]).to_uppercase()
        ),
    );
    line(
        2,
        format!(
            "{} meshes, {} primitives, {} vertices, {} triangles",
            d["meshCount"], d["primitiveCount"], d["vertices"], d["triangles"]
        ),
    );
    line(
        2,
        format!(
            "facing {} (what `render --view front` looks at)",
            text_of(&d["facing"])
        ),
    );
    for m in d["meshes"].as_array().into_iter().flatten() {
        let name = m["name"]
            .as_str()
            .map(|n| format!(" \"{n}\""))
            .unwrap_or_default();
        line(
            2,
            format!("mesh {}{name} ({})", m["index"], text_of(&m["pointer"])),
        );
        for p in m["primitives"].as_array().into_iter().flatten() {
            line(
                4,
                format!(
                    "{}: {}, {} vertices, {} triangles, indices {}, material {}{}",
                    text_of(&p["pointer"]),
                    text_of(&p["mode"]).to_lowercase(),
                    p["vertices"],
                    p["triangles"],
                    text_of(&p["indices"]).to_lowercase(),
                    text_of(&p["material"]),
                    match p["morphTargets"].as_u64() {
                        Some(0) | None => String::new(),
                        Some(n) => format!(", {n} morph targets"),
                    }
                ),
            );
            for a in p["attributes"].as_array().into_iter().flatten() {
                line(
                    6,
                    format!("{:<16} {}", text_of(&a["name"]), text_of(&a["format"])),
                );
            }
        }
    }
    let materials = d["materials"].as_array().map_or(&[][..], Vec::as_slice);
    if !materials.is_empty() {
        line(2, "materials:".into());
    }
    for m in materials {
        let name = m["name"]
            .as_str()
            .map(|n| format!(" \"{n}\""))
            .unwrap_or_default();
        line(
            4,
            format!(
                "material {}{name}: base colour factor {}",
                m["index"], m["baseColorFactor"]
            ),
        );
        line(
            6,
            format!("base colour: {}", texture_text(&m["baseColorTexture"])),
        );
        line(6, format!("ilm: {}", texture_text(&m["ilmTexture"])));
        line(6, format!("sss: {}", texture_text(&m["sssTexture"])));
        if !m["lineTexture"].is_null() {
            line(6, format!("lines: {}", texture_text(&m["lineTexture"])));
        }
    }
    line(
        2,
        format!(
            "{} nodes ({} mirrored), {} skins, {} animations, {} textures, {} images",
            d["nodes"], d["mirroredNodes"], d["skins"], d["animations"], d["textures"], d["images"]
        ),
    );
    if let Some(light) = d["light"].as_object() {
        line(
            2,
            format!(
                "light: direction {}, colour {} ({}; render uses it without --light)",
                light["direction"],
                light["color"],
                text_of(&light["pointer"])
            ),
        );
    }
    let list = |v: &Value| {
        let items: Vec<String> = v.as_array().into_iter().flatten().map(text_of).collect();
        if items.is_empty() {
            "none".to_string()
        } else {
            items.join(", ")
        }
    };
    line(
        2,
        format!("extensions used: {}", list(&d["extensionsUsed"])),
    );
    line(
        2,
        format!("extensions required: {}", list(&d["extensionsRequired"])),
    );
    for note in d["notes"].as_array().into_iter().flatten() {
        line(2, format!("note: {}", text_of(note)));
    }
    out
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let loader = ModelLoader::new(&args.root, &args.paths)?.with_memory(args.memory);
    let files = collect_inputs(&args.paths, &["gltf", "glb"])?;
    let inputs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    refuse_outputs_over(
        &inputs,
        &args.output.as_deref().into_iter().collect::<Vec<_>>(),
        false,
    )?;
    let units = Units::new(&["paths", "output", "format"], &[])?;
    let progress = crate::progress::Progress::new("info", files.len());
    let results = run_parallel(&files, args.jobs, |path: &PathBuf| {
        let described = units.run(
            &[path],
            &[],
            || Reads::Listed(loader.files_of(path)),
            || {
                let scene = loader.load(path)?;
                Ok(Done {
                    value: describe(&scene),
                    wrote: Vec::new(),
                })
            },
        );
        progress.tick();
        described.map(|done| done.value).map_err(|e| e.to_string())
    });
    progress.finish();
    units.finish();
    let mut statuses = Vec::new();
    let mut entries = Vec::new();
    let mut text = String::new();
    for (path, result) in files.iter().zip(results) {
        match result {
            Ok(d) => {
                if args.format == InfoFormat::Human {
                    text.push_str(&human(&d));
                    text.push('\n');
                }
                entries.push(d);
                statuses.push((path.clone(), FileStatus::Ok));
            }
            Err(message) => {
                log!("celkit: error: {message}");
                entries.push(json!({ "path": path.display().to_string(), "error": message }));
                statuses.push((path.clone(), FileStatus::Unreadable));
            }
        }
    }
    for (folder, message) in crate::walk::failures() {
        entries.push(json!({ "path": folder.display().to_string(), "error": message }));
    }
    if args.format == InfoFormat::Json {
        text = serde_json::to_string_pretty(&document(entries))?;
        text.push('\n');
    }
    emit(args.output.as_deref(), &text)?;
    Ok(summarise(&statuses))
}
