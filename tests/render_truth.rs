//! The preview draws what the lint says the engine draws: no outline along
//! an open border (and the `findings` view shows that border), white for a
//! primitive without `COLOR_0`, and `--view front` facing a VRM 0.x
//! character's face, as `info` reports.

use std::path::{Path, PathBuf};

use crate::support::{celkit, s, standard_color, stderr, stdout};
use cel_scene::{write_new_asset, NewAsset, NewColor, NewMaterial, NewMesh};

fn write(dir: &Path, name: &str, meshes: Vec<NewMesh>, materials: Vec<NewMaterial>) -> PathBuf {
    let path = dir.join(name);
    let asset = NewAsset {
        generator: "render_truth test".into(),
        meshes,
        materials,
    };
    write_new_asset(&asset, &path).unwrap();
    path
}

/// Renders `model` with `args` into `out` and decodes the picture.
fn render(model: &Path, out: &Path, args: &[&str]) -> image::RgbaImage {
    let mut all = vec!["render", s(model), "-o", s(out), "--ssaa", "1"];
    all.extend_from_slice(args);
    let o = celkit(&all);
    assert!(o.status.success(), "{all:?}: {}", stderr(&o));
    image::open(out).unwrap().to_rgba8()
}

fn dark_pixels(image: &image::RgbaImage) -> usize {
    image
        .pixels()
        .filter(|p| p[0] < 64 && p[1] < 64 && p[2] < 64)
        .count()
}

/// Half the size of the test shapes: 10 cm across, so that the outline
/// (millimetres) is several pixels wide in a small picture.
const HALF: f32 = 0.05;

/// A 10 cm square facing +Z, `COLOR_0` with A = `a` (or none).
fn square(a: Option<f32>) -> NewMesh {
    let p = cel_preview::shapes::tessellated_square(8);
    NewMesh {
        name: "card".into(),
        color: a.map(|a| NewColor::F32(vec![standard_color(a); p.positions.len()])),
        normals: p.normals.clone(),
        indices: p.indices.clone().unwrap(),
        positions: p.positions.iter().map(|p| p.map(|c| c * HALF)).collect(),
        ..NewMesh::default()
    }
}

/// A closed cube 10 cm across, four vertices a face with its own normal,
/// `COLOR_0` with A = `a`; the faces whose normal is `only` (if given).
fn cube(a: f32, only: Option<[f32; 3]>, material: Option<usize>) -> NewMesh {
    let mut mesh = NewMesh {
        name: "cube".into(),
        material,
        normals: Some(Vec::new()),
        ..NewMesh::default()
    };
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let mut n = [0.0; 3];
            n[axis] = sign;
            if only.is_some_and(|o| o != n) {
                continue;
            }
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let first = mesh.positions.len() as u32;
            for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let mut p = [0.0; 3];
                p[axis] = sign * HALF;
                p[u] = x * sign * HALF;
                p[v] = y * HALF;
                mesh.positions.push(p);
                mesh.normals.as_mut().unwrap().push(n);
            }
            mesh.indices
                .extend([first, first + 1, first + 2, first, first + 2, first + 3]);
        }
    }
    mesh.color = Some(NewColor::F32(vec![standard_color(a); mesh.positions.len()]));
    mesh
}

#[test]
fn an_open_border_draws_no_outline_and_a_closed_cube_does() {
    let dir = tempfile::tempdir().unwrap();
    let card = write(dir.path(), "card.gltf", vec![square(Some(1.0))], Vec::new());
    let closed = write(
        dir.path(),
        "cube.gltf",
        vec![cube(1.0, None, None)],
        Vec::new(),
    );
    let size = ["--size", "200x200"];
    let card_image = render(&card, &dir.path().join("card.png"), &size);
    let cube_image = render(&closed, &dir.path().join("cube.png"), &size);
    assert_eq!(
        dark_pixels(&card_image),
        0,
        "a card has no line on its border"
    );
    assert!(
        dark_pixels(&cube_image) > 200,
        "{}",
        dark_pixels(&cube_image)
    );
    // The lint says the same: the card's border promises a line it cannot get.
    let lint = celkit(&["lint", s(&card), "--format", "json"]);
    let report: serde_json::Value = serde_json::from_slice(&lint.stdout).unwrap();
    let codes: Vec<&str> = report[0]["issues"]["messages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["code"].as_str().unwrap())
        .collect();
    assert!(codes.contains(&"OUTLINE_OPEN_BORDER"), "{codes:?}");
    let lint = celkit(&["lint", s(&closed), "--format", "json"]);
    assert!(!stdout(&lint).contains("OUTLINE_OPEN_BORDER"));
}

#[test]
fn the_findings_view_shows_the_open_border() {
    let dir = tempfile::tempdir().unwrap();
    let card = write(dir.path(), "card.gltf", vec![square(Some(0.5))], Vec::new());
    let out = dir.path().join("findings.png");
    let image = render(
        &card,
        &out,
        &["--size", "200x200", "--debug", "findings", "--lint"],
    );
    // Warning orange: strong red, some green, little blue.
    let orange = |p: &image::Rgba<u8>| p[0] > 200 && p[1] > 80 && p[1] < 200 && p[2] < 80;
    let (w, h) = image.dimensions();
    let centre = image.get_pixel(w / 2, h / 2);
    assert!(!orange(centre), "the inside is not marked: {centre:?}");
    // Along the middle row, the marked pixels lie at the card's two ends.
    let marked: Vec<u32> = (0..w)
        .filter(|&x| orange(image.get_pixel(x, h / 2)))
        .collect();
    assert!(!marked.is_empty(), "the border is painted");
    assert!(
        marked.iter().all(|&x| x < w / 4 || x > 3 * w / 4),
        "{marked:?}"
    );
}

#[test]
fn a_primitive_without_color_0_renders_as_white_colour_reads() {
    let dir = tempfile::tempdir().unwrap();
    // A card: without colours it reads white (A = 1, B = 1), like a white COLOR_0.
    let sphere = cel_preview::shapes::uv_sphere(32, 16, 1.0);
    let mesh = |color: Option<NewColor>| NewMesh {
        name: "sphere".into(),
        positions: sphere.positions.clone(),
        normals: sphere.normals.clone(),
        color,
        indices: sphere.indices.clone().unwrap(),
        ..NewMesh::default()
    };
    let white = NewColor::F32(vec![[1.0; 4]; sphere.positions.len()]);
    let bare = write(dir.path(), "bare.gltf", vec![mesh(None)], Vec::new());
    let painted = write(
        dir.path(),
        "white.gltf",
        vec![mesh(Some(white))],
        Vec::new(),
    );
    let size = ["--size", "120x120"];
    let a = render(&bare, &dir.path().join("bare.png"), &size);
    let b = render(&painted, &dir.path().join("white.png"), &size);
    assert!(a == b, "no COLOR_0 renders as white COLOR_0");
    // The thickest outline: more ink than the standard A = 0.5.
    let standard = NewColor::F32(vec![standard_color(0.5); sphere.positions.len()]);
    let half = write(
        dir.path(),
        "half.gltf",
        vec![mesh(Some(standard))],
        Vec::new(),
    );
    let c = render(&half, &dir.path().join("half.png"), &size);
    assert!(
        dark_pixels(&a) > dark_pixels(&c),
        "{} vs {}",
        dark_pixels(&a),
        dark_pixels(&c)
    );
}

/// A head-sized box whose −Z face (the face of a VRM 0.x character) is red
/// and the rest grey; with the VRM 0.x extension when `vrm0`.
fn head(dir: &Path, name: &str, vrm0: bool) -> PathBuf {
    let material = |name: &str, rgb: [f32; 3]| NewMaterial {
        name: name.into(),
        base_color_factor: [rgb[0], rgb[1], rgb[2], 1.0],
        ..NewMaterial::default()
    };
    let face = cube(0.5, Some([0.0, 0.0, -1.0]), Some(1));
    let mut rest = cube(0.5, None, Some(0));
    // Every face but −Z: drop the −Z face's two triangles (the second quad written).
    let minus_z_first = 4 * 4;
    rest.indices
        .retain(|&i| !(minus_z_first..minus_z_first + 4).contains(&i));
    let path = write(
        dir,
        name,
        vec![rest, face],
        vec![
            material("skin", [0.5, 0.5, 0.5]),
            material("face", [0.9, 0.05, 0.05]),
        ],
    );
    if vrm0 {
        let mut doc: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        doc["extensionsUsed"] = serde_json::json!(["VRM"]);
        doc["extensions"] = serde_json::json!({"VRM": {"specVersion": "0.0"}});
        std::fs::write(&path, serde_json::to_string(&doc).unwrap()).unwrap();
    }
    path
}

#[test]
fn view_front_shows_a_vrm_0_characters_face_and_info_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let reddish = |p: &image::Rgba<u8>| p[0] > 150 && p[1] < 100 && p[2] < 100;
    for (vrm0, face_in_front) in [(true, true), (false, false)] {
        let model = head(dir.path(), &format!("head{vrm0}.gltf"), vrm0);
        let out = dir.path().join(format!("front{vrm0}.png"));
        let image = render(&model, &out, &["--size", "64x64", "--view", "front"]);
        let centre = image.get_pixel(32, 32);
        assert_eq!(reddish(centre), face_in_front, "VRM 0.x {vrm0}: {centre:?}");
        // `back` shows the other side.
        let back = render(&model, &out, &["--size", "64x64", "--view", "back"]);
        assert_eq!(reddish(back.get_pixel(32, 32)), !face_in_front);
        let info = celkit(&["info", s(&model)]);
        let expected = if vrm0 { "-Z (VRM 0.x)" } else { "+Z (glTF)" };
        assert!(stdout(&info).contains(expected), "{}", stdout(&info));
    }
}

#[test]
fn a_vrm_1_material_extension_keeps_gltfs_facing() {
    // The shared MToon cube uses VRM 1.0's material extension only.
    let assets = cel_testassets::assets_or_skip!("a_vrm_1_material_extension_keeps_gltfs_facing");
    let cube = assets.join("models/ThreeVRM_MToonCube/cube.gltf");
    let info = celkit(&["info", s(&cube), "--format", "json"]);
    let doc: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
    assert_eq!(doc["assets"][0]["facing"], "+Z (glTF)", "{doc:#}");
}
