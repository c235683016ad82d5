//! Meshes and primitives (glTF 2.0 spec §3.7 "Geometry"): every attribute
//! decoded to `f32` with its declared format kept, `COLOR_n` of any format
//! (invalid ones decoded as far as they go, for the lint), indices of any
//! width, the topology, and morph targets counted. What was tolerated is
//! written to `notes`.

use serde_json::Value;

use crate::accessor::{decode_f32, decode_u32, parse, Accessor};
use crate::buffers::Buffers;
use crate::json::{escape_token, Fields};
use crate::{
    AttributeInfo, ColorSet, ComponentType, IndexFormat, Mesh, Mode, Primitive, SceneError,
};

/// Highest `TEXCOORD_n` / `COLOR_n` set kept (the numbering indexes a vector).
const MAX_SET: u32 = 31;

struct Ctx<'a> {
    f: Fields<'a>,
    doc: &'a Value,
    bufs: &'a Buffers,
    materials: usize,
    accessors: usize,
}

/// Reads every mesh of `doc`.
pub(crate) fn read_meshes(
    f: Fields<'_>,
    doc: &Value,
    bufs: &Buffers,
    notes: &mut Vec<String>,
) -> Result<Vec<Mesh>, SceneError> {
    let ctx = Ctx {
        f,
        doc,
        bufs,
        materials: f.list(doc, "materials", "")?.len(),
        accessors: f.list(doc, "accessors", "")?.len(),
    };
    let mut meshes = Vec::new();
    for (m, mesh) in f.list(doc, "meshes", "")?.iter().enumerate() {
        let at = format!("/meshes/{m}");
        let mut primitives = Vec::new();
        for (p, prim) in f.list(mesh, "primitives", &at)?.iter().enumerate() {
            primitives.push(read_primitive(&ctx, m, p, prim, notes)?);
        }
        meshes.push(Mesh {
            index: m,
            name: f.opt_str(mesh, "name", &at)?.map(str::to_string),
            pointer: at,
            primitives,
        });
    }
    Ok(meshes)
}

fn read_primitive(
    ctx: &Ctx<'_>,
    mesh: usize,
    index: usize,
    prim: &Value,
    notes: &mut Vec<String>,
) -> Result<Primitive, SceneError> {
    let f = ctx.f;
    let at = format!("/meshes/{mesh}/primitives/{index}");
    let mut p = Primitive::from_positions(Vec::new());
    p.mesh = mesh;
    p.index = index;
    p.pointer = at.clone();
    let code = f.opt_u64(prim, "mode", &at)?.unwrap_or(4);
    p.mode = Mode::from_code(code)
        .ok_or_else(|| f.invalid(format!("{at}/mode"), format!("unknown mode {code}")))?;
    p.material = f.opt_index(prim, "material", &at, ctx.materials, "material")?;
    p.morph_targets = f.list(prim, "targets", &at)?.len();
    let attributes = match prim.get("attributes") {
        Some(Value::Object(map)) => map,
        _ => return Err(f.invalid(format!("{at}/attributes"), "must be an object")),
    };
    let mut parsed: Vec<(String, Accessor, String)> = Vec::new();
    for (name, value) in attributes {
        let pointer = format!("{at}/attributes/{}", escape_token(name));
        let index = value
            .as_u64()
            .ok_or_else(|| f.invalid(pointer.clone(), "must be an accessor index"))?;
        let acc = accessor_at(ctx, index, &pointer)?;
        p.attributes.push(AttributeInfo {
            name: name.clone(),
            accessor: acc.index,
            format: acc.format,
            count: acc.count,
            pointer: pointer.clone(),
        });
        parsed.push((name.clone(), acc, pointer));
    }
    let Some(position) = parsed.iter().find(|(n, _, _)| n == "POSITION") else {
        notes.push(format!(
            "{at}: no POSITION attribute; the primitive's other attributes are not decoded"
        ));
        return Ok(p);
    };
    p.positions = decode_f32(
        f,
        ctx.bufs,
        &position.1,
        [0.0; 3],
        position.1.format.normalized,
    )?;
    let vertices = p.positions.len();
    if position.1.format.dimensions.components() != 3 {
        notes.push(format!(
            "{}: POSITION is {}, read as far as it goes",
            position.2,
            position.1.format.describe()
        ));
    }
    for (name, acc, pointer) in &parsed {
        if acc.count != vertices {
            return Err(f.invalid(
                pointer.clone(),
                format!(
                    "{name} has {} elements but POSITION has {vertices}",
                    acc.count
                ),
            ));
        }
        if acc.zero_filled() {
            notes.push(format!(
                "{pointer}: accessor {} has no buffer view; read as zeros{}",
                acc.index,
                if acc.has_sparse() {
                    " with its sparse values"
                } else {
                    ""
                }
            ));
        }
        read_attribute(ctx, &mut p, name, acc, pointer, notes)?;
    }
    if let Some(i) = f.opt_u64(prim, "indices", &at)? {
        let acc = accessor_at(ctx, i, &format!("{at}/indices"))?;
        p.index_format = match acc.format.component {
            ComponentType::U8 => Some(IndexFormat::U8),
            ComponentType::U16 => Some(IndexFormat::U16),
            ComponentType::U32 => Some(IndexFormat::U32),
            _ => None,
        };
        if p.index_format.is_none() || acc.format.dimensions.components() != 1 {
            notes.push(format!(
                "{at}/indices: indices are {}, not SCALAR unsigned integers; read as far as they go",
                acc.format.describe()
            ));
        }
        let indices: Vec<u32> = decode_u32::<1>(f, ctx.bufs, &acc)?
            .into_iter()
            .map(|[i]| i)
            .collect();
        let outside = indices.iter().filter(|&&i| i as usize >= vertices).count();
        if outside > 0 {
            notes.push(format!(
                "{at}/indices: {outside} of {} indices are not below the vertex count {vertices}; triangles using them are dropped",
                indices.len()
            ));
        }
        p.indices = Some(indices);
    }
    Ok(p)
}

/// Accessor `index`, referenced from `pointer`.
fn accessor_at(ctx: &Ctx<'_>, index: u64, pointer: &str) -> Result<Accessor, SceneError> {
    if index >= ctx.accessors as u64 {
        return Err(ctx.f.invalid(
            pointer,
            format!(
                "accessor {index} does not exist (the file has {})",
                ctx.accessors
            ),
        ));
    }
    parse(ctx.f, ctx.doc, index as usize, ctx.bufs.views.len())
}

fn set_number(name: &str, prefix: &str) -> Option<u32> {
    name.strip_prefix(prefix)?.parse().ok()
}

fn read_attribute(
    ctx: &Ctx<'_>,
    p: &mut Primitive,
    name: &str,
    acc: &Accessor,
    pointer: &str,
    notes: &mut Vec<String>,
) -> Result<(), SceneError> {
    let (f, bufs) = (ctx.f, ctx.bufs);
    let norm = acc.format.normalized;
    match name {
        "NORMAL" => p.normals = Some(decode_f32(f, bufs, acc, [0.0; 3], norm)?),
        "TANGENT" => p.tangents = Some(decode_f32(f, bufs, acc, [0.0, 0.0, 0.0, 1.0], norm)?),
        "_OUTLINE_NORMAL" => p.outline_normals = Some(decode_f32(f, bufs, acc, [0.0; 3], norm)?),
        "WEIGHTS_0" => p.weights = Some(decode_f32(f, bufs, acc, [0.0; 4], norm)?),
        "JOINTS_0" => {
            let joints = decode_u32::<4>(f, bufs, acc)?;
            p.joints = Some(
                joints
                    .into_iter()
                    .map(|j| j.map(|v| v.min(u32::from(u16::MAX)) as u16))
                    .collect(),
            );
        }
        _ => {
            if let Some(n) = set_number(name, "TEXCOORD_") {
                if n > MAX_SET {
                    notes.push(format!(
                        "{pointer}: texture coordinate set {n} is beyond {MAX_SET}; not read"
                    ));
                    return Ok(());
                }
                let uv = decode_f32(f, bufs, acc, [0.0; 2], norm)?;
                let n = n as usize;
                if p.texcoords.len() <= n {
                    p.texcoords.resize(n + 1, Vec::new());
                }
                p.texcoords[n] = uv;
            } else if let Some(n) = set_number(name, "COLOR_") {
                if n > MAX_SET {
                    notes.push(format!(
                        "{pointer}: colour set {n} is beyond {MAX_SET}; not read"
                    ));
                    return Ok(());
                }
                // Integers are always scaled to [0, 1] (or [−1, 1]) so that an
                // invalid non-normalized colour still reads as a colour.
                let force = acc.format.component != ComponentType::F32;
                let values = decode_f32(f, bufs, acc, [0.0, 0.0, 0.0, 1.0], norm || force)?;
                if !acc.format.is_valid_color() {
                    notes.push(format!(
                        "{pointer}: {} is not a colour format glTF allows; read with integers scaled to [0, 1], missing channels 0 and alpha 1",
                        acc.format.describe()
                    ));
                }
                p.colors.push(ColorSet {
                    set: n,
                    values,
                    format: acc.format,
                    pointer: pointer.to_string(),
                    accessor: acc.index,
                });
                p.colors.sort_by_key(|c| c.set);
            }
        }
    }
    Ok(())
}
