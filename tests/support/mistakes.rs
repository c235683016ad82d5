//! Inputs that make the rules the bundled samples do not fire fire, one
//! mistake each, written into a test's folder: for the tests that need
//! every rule's finding in a real report (`output_schemas`).

use std::path::{Path, PathBuf};

use cel_scene::{NewColor, NewMaterial, NewMesh};

use super::files::{read_json, set_json};
use super::lines::{line_texels, strip_mesh, texture, write_ilm, write_meshes};
use super::lint::{colors_mut, grid, seam_copies, write};
use super::texture::{rgba8, RawPng};

/// A model with one lint mistake per mesh: a zero normal, no normals, split
/// outline normals, an open border that carries a line, and a surface in
/// permanent shadow (`NORMAL_INVALID` twice, `OUTLINE_NORMAL_SPLIT`,
/// `OUTLINE_OPEN_BORDER`, `ALWAYS_SHADOW`).
pub fn lint_model(dir: &Path) -> PathBuf {
    let size = 4;
    let mut zero_normal = grid(size);
    zero_normal.normals.as_mut().unwrap()[size + 2] = [0.0; 3];
    let no_normals = NewMesh {
        normals: None,
        ..grid(size)
    };
    let mut split = grid(size);
    let mut outline = vec![[0.0, 0.0, 1.0]; split.positions.len()];
    for i in seam_copies(&split, size) {
        outline[i] = [1.0, 0.0, 0.0];
    }
    outline[size + 2] = [0.0; 3];
    split.outline_normals = Some(outline);
    let mut open = grid(size);
    for rgba in colors_mut(&mut open) {
        rgba[3] = 0.5;
    }
    let mut shadow = grid(size);
    for rgba in colors_mut(&mut shadow) {
        rgba[0] = 0.0;
    }
    write(
        dir,
        "lint_mistakes.gltf",
        vec![zero_normal, no_normals, split, open, shadow],
    )
}

/// A model whose `COLOR_0` is unsigned bytes without `normalized`, a
/// format glTF does not allow for colours (`COLOR_FORMAT`).
pub fn color_format_model(dir: &Path) -> PathBuf {
    let mesh = grid(2);
    let bytes = match &mesh.color {
        Some(NewColor::F32(values)) => values
            .iter()
            .map(|v| v.map(|c| (c * 255.0).round() as u8))
            .collect(),
        _ => unreachable!("grid meshes have float colours"),
    };
    let path = write(
        dir,
        "color_format.gltf",
        vec![NewMesh {
            color: Some(NewColor::U8(bytes)),
            ..mesh
        }],
    );
    let doc = read_json(&path);
    let accessor = doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"]
        .as_u64()
        .expect("COLOR_0 accessor");
    set_json(
        &path,
        &format!("/accessors/{accessor}/normalized"),
        serde_json::json!(false),
    );
    path
}

/// A model of line strips over one ilm, each strip a layout mistake, the
/// ilm holding a diagonal stroke too: a folded strip (`LINE_UV_FLIPPED`), a
/// strip whose UVs cross the line at 45° (`LINE_OBLIQUE_TOPOLOGY`), one with
/// a cell collapsed in UV (`LINE_UV_DEGENERATE`), one with a UV seam across
/// its line (`LINE_SEAM_CUT`), one a thousand times smaller
/// (`LINE_MINIFIED`), one without UVs (`LINE_NO_TEXCOORD`), and the
/// texture's `LINE_DIAGONAL`; a checked strip also has its `LINE_WIDTH`.
pub fn lines_model(dir: &Path) -> PathBuf {
    let mut ink = line_texels();
    ink.extend((0..6).map(|i| (40 + i, 10 + i)));
    write_ilm(&dir.join("ilm.png"), &ink);
    let mut tiny = strip_mesh(false);
    for p in &mut tiny.positions {
        *p = p.map(|c| c * 0.001);
    }
    let no_uvs = NewMesh {
        texcoords: Vec::new(),
        ..strip_mesh(false)
    };
    let mut turned = strip_mesh(false);
    let centre = [32.0 / 64.0, 31.0 / 64.0];
    let (sin, cos) = std::f32::consts::FRAC_PI_4.sin_cos();
    for uv in &mut turned.texcoords[0] {
        let (u, v) = (uv[0] - centre[0], uv[1] - centre[1]);
        *uv = [centre[0] + cos * u - sin * v, centre[1] + sin * u + cos * v];
    }
    // Station 4's two UVs onto station 3's: the cell between them has no UV area.
    let mut collapsed = strip_mesh(false);
    let uvs = &mut collapsed.texcoords[0];
    (uvs[8], uvs[9]) = (uvs[6], uvs[7]);
    let material = NewMaterial {
        ilm: Some(texture("ilm.png")),
        ..Default::default()
    };
    write_meshes(
        dir,
        vec![
            strip_mesh(true),
            turned,
            collapsed,
            seamed_strip(),
            tiny,
            no_uvs,
        ],
        material,
    )
}

/// The strip of [`strip_mesh`] split at its middle station, the cells after
/// it moved 6 texels down in UV: the two sides of the seam read different
/// rows, so the line breaks there.
fn seamed_strip() -> NewMesh {
    let mut mesh = strip_mesh(false);
    let at = 4;
    let base = mesh.positions.len() as u32;
    mesh.positions.extend_from_within(2 * at..2 * at + 2);
    let uvs = &mut mesh.texcoords[0];
    uvs.extend_from_within(2 * at..2 * at + 2);
    // Every vertex after the station's pair, the copies included.
    for uv in uvs[2 * at + 2..].iter_mut() {
        uv[1] += 6.0 / 64.0;
    }
    if let Some(NewColor::F32(colors)) = &mut mesh.color {
        colors.extend_from_within(2 * at..2 * at + 2);
    }
    // The triangles of the cell after the station use the copies.
    for i in mesh.indices[6 * at..6 * at + 6].iter_mut() {
        if *i == 2 * at as u32 {
            *i = base;
        } else if *i == 2 * at as u32 + 1 {
            *i = base + 1;
        }
    }
    mesh
}

/// Textures for `texcheck --preset ggxrd-ilm`, one rule or more each, as
/// file names in `dir`: an ilm with permanent shadow, a diagonal stroke, a
/// pale hairline and a stray dot (`TEX_SHADOW_SHARE`, `LINE_DIAGONAL`,
/// `LINE_THIN`, `LINE_ISOLATED`); an RGB file of 12 × 12 texels
/// (`TEX_MISSING_CHANNEL`, `TEX_NOT_POWER_OF_TWO`); an sRGB-tagged ilm
/// (`TEX_COLOR_TAG`).
pub fn ilm_textures(dir: &Path) -> Vec<String> {
    rgba8(&dir.join("ilm_faults.png"), 32, 32, |x, y| {
        let shadow = if x < 8 { 0 } else { 128 };
        let diagonal = (20..26).contains(&x) && y == x - 16;
        let hairline = (4..28).contains(&x) && y == 20;
        let dot = (x, y) == (28, 28);
        let a = if diagonal || dot {
            0
        } else if hairline {
            160
        } else {
            255
        };
        [128, shadow, 128, a]
    });
    let rgb: Vec<u8> = (0..12 * 12).flat_map(|_| [128, 128, 128]).collect();
    RawPng::new(12, 12, png::ColorType::Rgb, &rgb).save(&dir.join("rgb_12.png"));
    let rgba: Vec<u8> = (0..16 * 16).flat_map(|_| [128, 128, 128, 255]).collect();
    let mut tagged = RawPng::new(16, 16, png::ColorType::Rgba, &rgba);
    tagged.srgb = true;
    tagged.save(&dir.join("tagged.png"));
    ["ilm_faults.png", "rgb_12.png", "tagged.png"]
        .map(String::from)
        .to_vec()
}

/// An ORM texture whose alpha is not opaque at one texel, for
/// `texcheck --preset orm` (`TEX_OUT_OF_RANGE`), as a file name in `dir`.
pub fn orm_texture(dir: &Path) -> String {
    rgba8(&dir.join("orm.png"), 16, 16, |x, y| {
        [
            x as u8,
            y as u8,
            0,
            if (x, y) == (3, 4) { 200 } else { 255 },
        ]
    });
    "orm.png".into()
}

/// A base colour and a shadow design brighter than base × ambient on the
/// left half, for `sss derive` (`SSS_OUT_OF_RANGE`): `(base, shadow)` file
/// names in `dir`.
pub fn sss_inputs(dir: &Path) -> (String, String) {
    rgba8(&dir.join("base.png"), 8, 8, |_, _| [200, 120, 90, 255]);
    rgba8(&dir.join("design.png"), 8, 8, |x, _| {
        if x < 4 {
            [255, 255, 255, 255]
        } else {
            [90, 50, 40, 255]
        }
    });
    ("base.png".into(), "design.png".into())
}
