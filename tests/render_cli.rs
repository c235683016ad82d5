//! `celkit render` through the real binary: samples, generated models, every
//! real model in the shared assets, batches, debug views, findings, the
//! contact sheet, determinism across `--jobs`, and bad input.

use std::path::{Path, PathBuf};
use std::process::Output;

use crate::support::{celkit, code, s, sample, standard_color, stderr, store_light};
use cel_scene::{write_new_asset, NewAsset, NewColor, NewMesh};
use cel_testassets::assets_or_skip;

/// Runs `celkit render ARGS` and asserts it succeeded.
fn render_ok(args: &[&str]) -> Output {
    let mut all = vec!["render"];
    all.extend_from_slice(args);
    let o = celkit(&all);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

fn decode(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

/// A UV sphere written as a glTF, with `COLOR_0` A = `a` everywhere.
fn sphere_file(dir: &Path, name: &str, a: f32) -> PathBuf {
    let sphere = cel_preview::shapes::uv_sphere(48, 24, 1.0);
    let mesh = NewMesh {
        name: "sphere".into(),
        positions: sphere.positions.clone(),
        normals: sphere.normals.clone(),
        color: Some(NewColor::F32(vec![
            standard_color(a);
            sphere.positions.len()
        ])),
        indices: sphere.indices.clone().unwrap(),
        ..NewMesh::default()
    };
    let path = dir.join(name);
    let asset = NewAsset {
        generator: "render_cli test".into(),
        meshes: vec![mesh],
        materials: Vec::new(),
    };
    write_new_asset(&asset, &path).unwrap();
    path
}

fn dark_pixels(image: &image::RgbaImage) -> usize {
    image
        .pixels()
        .filter(|p| p[0] < 64 && p[1] < 64 && p[2] < 64)
        .count()
}

#[test]
fn renders_the_clean_sample() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("character.png");
    render_ok(&[
        &sample("character.gltf"),
        "-o",
        s(&out),
        "--size",
        "160x120",
    ]);
    let image = decode(&out);
    assert_eq!(image.dimensions(), (160, 120));
    let mut colours: Vec<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    colours.sort();
    colours.dedup();
    assert!(
        colours.len() > 50,
        "a shaded character has many colours, got {}",
        colours.len()
    );
    // The corners are background, the centre is not.
    let corner = image.get_pixel(0, 0).0;
    assert_ne!(image.get_pixel(80, 60).0, corner);
}

#[test]
fn hull_width_follows_color_0_alpha_in_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let thin = sphere_file(dir.path(), "thin.gltf", 0.0);
    let thick = sphere_file(dir.path(), "thick.gltf", 1.0);
    let render = |model: &Path, out: &str| {
        let out = dir.path().join(out);
        render_ok(&[s(model), "-o", s(&out), "--size", "600x600", "--ssaa", "1"]);
        decode(&out)
    };
    let none = dark_pixels(&render(&thin, "thin.png"));
    let some = dark_pixels(&render(&thick, "thick.png"));
    assert_eq!(none, 0, "A = 0 draws no outline");
    assert!(some > 500, "A = 1 draws an outline: {some} dark pixels");
    // --outline none removes it; post draws one without COLOR_0 control.
    let out = dir.path().join("none.png");
    render_ok(&[
        s(&thick),
        "-o",
        s(&out),
        "--size",
        "600x600",
        "--ssaa",
        "1",
        "--outline",
        "none",
    ]);
    assert_eq!(dark_pixels(&decode(&out)), 0);
    let out = dir.path().join("post.png");
    render_ok(&[
        s(&thin),
        "-o",
        s(&out),
        "--size",
        "600x600",
        "--ssaa",
        "1",
        "--outline",
        "post",
    ]);
    assert!(dark_pixels(&decode(&out)) > 100);
}

#[test]
fn same_bytes_for_any_jobs_and_runs() {
    let dir = tempfile::tempdir().unwrap();
    let mut outputs = Vec::new();
    for jobs in ["1", "2", "3"] {
        let out = dir.path().join(format!("j{jobs}.png"));
        render_ok(&[
            &sample("character.gltf"),
            "-o",
            s(&out),
            "--size",
            "96x96",
            "--jobs",
            jobs,
        ]);
        outputs.push(std::fs::read(&out).unwrap());
    }
    assert!(outputs.windows(2).all(|w| w[0] == w[1]));
}

#[test]
fn debug_all_writes_every_view_and_findings_paint_the_model() {
    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("lint.json");
    let lint = celkit(&[
        "lint",
        &sample("character_mistakes.gltf"),
        "--format",
        "json",
    ]);
    std::fs::write(&report, &lint.stdout).unwrap();
    let out = dir.path().join("m.png");
    render_ok(&[
        &sample("character_mistakes.gltf"),
        "-o",
        s(&out),
        "--size",
        "96x96",
        "--debug",
        "all",
        "--findings",
        s(&report),
    ]);
    for view in cel_preview::DebugView::ALL {
        let path = dir.path().join(format!("m-{}.png", view.name()));
        assert!(path.is_file(), "{} missing", path.display());
    }
    // The findings view differs from the same view without findings.
    let plain = dir.path().join("plain.png");
    let o = render_ok(&[
        &sample("character_mistakes.gltf"),
        "-o",
        s(&plain),
        "--size",
        "96x96",
        "--debug",
        "findings",
    ]);
    assert_ne!(decode(&plain), decode(&dir.path().join("m-findings.png")));
    assert!(stderr(&o).is_empty() || !stderr(&o).contains("error"));
    // `--lint` paints the same findings as the lint's own report.
    let inline = dir.path().join("inline.png");
    let o = render_ok(&[
        &sample("character_mistakes.gltf"),
        "-o",
        s(&inline),
        "--size",
        "96x96",
        "--debug",
        "findings",
        "--lint",
    ]);
    let linted = crate::support::report::only_report(&lint)["issues"]["messages"]
        .as_array()
        .map_or(0, Vec::len);
    assert!(linted >= 10, "{linted}");
    assert!(
        stderr(&o).contains(&format!("lint found {linted} finding(s)")),
        "{}",
        stderr(&o)
    );
    assert_eq!(decode(&inline), decode(&dir.path().join("m-findings.png")));
    // One source of findings at a time.
    let both = celkit(&[
        "render",
        &sample("character_mistakes.gltf"),
        "-o",
        s(&dir.path().join("both.png")),
        "--lint",
        "--findings",
        s(&report),
    ]);
    assert_eq!(both.status.code(), Some(2), "{}", stderr(&both));
    assert!(!dir.path().join("both.png").exists());
}

#[test]
fn sheet_lays_out_the_turntable() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sheet.png");
    render_ok(&[
        &sample("character.gltf"),
        "-o",
        s(&out),
        "--size",
        "40x50",
        "--sheet",
        "8",
        "--ssaa",
        "1",
    ]);
    let sheet = decode(&out);
    assert_eq!(sheet.dimensions(), (3 * 40, 3 * 50));
    // The front (first) and back (fifth) views differ.
    let cell =
        |k: u32| image::imageops::crop_imm(&sheet, (k % 3) * 40, (k / 3) * 50, 40, 50).to_image();
    assert_ne!(cell(0), cell(4));
}

#[test]
fn every_real_model_renders_in_one_batch() {
    let assets = assets_or_skip!("every_real_model_renders_in_one_batch");
    let dir = tempfile::tempdir().unwrap();
    let models = assets.join("models");
    let o = render_ok(&[
        s(&models),
        "-o",
        s(dir.path()),
        "--size",
        "48x48",
        "--ssaa",
        "1",
    ]);
    // One PNG per model, mirroring the models' folders.
    let written = crate::support::files::tree(dir.path());
    let inputs = stderr(&o)
        .lines()
        .filter(|l| l.contains(": wrote "))
        .count();
    assert!(inputs >= 20, "{}", stderr(&o));
    assert_eq!(
        written.len(),
        inputs,
        "one PNG per model, no name collisions"
    );
    // Each shows something: not every pixel is background.
    let image_name_is_edge_on = |name: &str| name.starts_with("TwoSidedPlane");
    for name in written {
        let path = dir.path().join(&name);
        let entry_name = path.file_name().unwrap().to_string_lossy().into_owned();
        let image = decode(&path);
        let bg = image.get_pixel(0, 0).0;
        let shows = image.pixels().any(|p| p.0 != bg);
        // An edge-on plane seen from the front may show nothing; everything else must.
        assert!(
            shows || image_name_is_edge_on(&entry_name),
            "{entry_name} is empty"
        );
    }
}

#[test]
fn bad_input_exits_2_with_the_file_named_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.png");
    let missing = dir.path().join("missing.gltf");
    let o = celkit(&["render", s(&missing), "-o", s(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("missing.gltf"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"));

    let corrupt = dir.path().join("corrupt.glb");
    std::fs::write(&corrupt, b"glTF\x02\x00\x00\x00garbage").unwrap();
    let o = celkit(&["render", s(&corrupt), "-o", s(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("corrupt.glb"), "{}", stderr(&o));
    assert!(!out.exists(), "no output for a model that cannot be read");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temporary file left behind"
    );

    let good = sphere_file(dir.path(), "good.gltf", 0.5);
    for (flags, named) in [
        (vec!["--ssaa", "3"], "--ssaa"),
        (vec!["--size", "0x10"], "--size"),
        (vec!["--size", "big"], "--size"),
        (vec!["--size", "8192x8192", "--ssaa", "16"], "--size"),
        (vec!["--fov", "0"], "--fov"),
        (vec!["--light", "0,0,0"], "--light"),
        (vec!["--light", "nan,1,1"], "--light"),
        (vec!["--outline", "ink"], "--outline"),
        (vec!["--debug", "nothing"], "--debug"),
        (vec!["--sheet", "0"], "--sheet"),
        (vec!["--distance", "-1"], "--distance"),
    ] {
        let mut args = vec!["render", s(&good), "-o", s(&out)];
        args.extend(flags.iter().copied());
        let o = celkit(&args);
        assert_eq!(o.status.code(), Some(2), "{flags:?}");
        assert!(stderr(&o).contains(named), "{flags:?}: {}", stderr(&o));
        assert!(!out.exists(), "{flags:?} wrote an output");
    }

    let report = dir.path().join("report.json");
    std::fs::write(&report, "{ not json").unwrap();
    let o = celkit(&[
        "render",
        s(&good),
        "-o",
        s(&out),
        "--debug",
        "findings",
        "--findings",
        s(&report),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("report.json") && stderr(&o).contains("line 1"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn non_finite_positions_are_named_not_rendered() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = NewMesh {
        name: "nan".into(),
        positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, f32::NAN, 0.0]],
        normals: Some(vec![[0.0, 0.0, 1.0]; 3]),
        indices: vec![0, 1, 2],
        ..NewMesh::default()
    };
    let path = dir.path().join("nan.gltf");
    let asset = NewAsset {
        generator: "render_cli test".into(),
        meshes: vec![mesh],
        materials: Vec::new(),
    };
    write_new_asset(&asset, &path).unwrap();
    let out = dir.path().join("nan.png");
    let o = celkit(&["render", s(&path), "-o", s(&out)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("nan.gltf"), "{}", stderr(&o));
    assert!(!out.exists());
}

#[test]
fn refuses_to_write_over_its_input() {
    let dir = tempfile::tempdir().unwrap();
    let model = sphere_file(dir.path(), "model.gltf", 0.5);
    let before = std::fs::read(&model).unwrap();
    let o = celkit(&["render", s(&model), "-o", s(&model)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--overwrite"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&model).unwrap(), before);
}

#[test]
fn help_has_an_example() {
    let o = render_ok(&["--help"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("celkit render samples/character.gltf -o"));
}

#[test]
fn a_skinned_avatar_is_posed_by_its_skeleton_not_its_node_scale() {
    // gltfpack keeps the dequantization of a skinned mesh in the inverse
    // bind matrices, and gives the skinned nodes a 0.01 scale that glTF
    // says to ignore: drawn through the node matrices, the teeth come out
    // larger than the body.
    let assets = assets_or_skip!("a_skinned_avatar_is_posed_by_its_skeleton_not_its_node_scale");
    let path = assets.join("models/VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb");
    let scene = cel_scene::Scene::load(&path).unwrap();
    let geometry =
        cel_preview::geometry::Geometry::from_scene(&scene, &cel_profile::Profile::ggxrd())
            .unwrap();
    let (lo, hi) = geometry.bounds().unwrap();
    let height = hi.y - lo.y;
    assert!(
        (1.4..2.0).contains(&height),
        "a person's height, not {height} m"
    );
    let teeth = geometry
        .items
        .iter()
        .find(|i| i.pointer.starts_with("/meshes/5/"))
        .expect("the lower teeth");
    let range = teeth.first_vertex as usize..(teeth.first_vertex + teeth.vertex_count) as usize;
    let points = &geometry.positions[range];
    let (t_lo, t_hi) = points
        .iter()
        .fold((points[0], points[0]), |(a, b), p| (a.min(*p), b.max(*p)));
    assert!(
        (t_hi - t_lo).max_element() < 0.1 * height,
        "teeth {} wide on a {height} m figure",
        (t_hi - t_lo).max_element()
    );
    assert!(
        t_lo.y > lo.y + 0.8 * height,
        "teeth from {t_lo}, not in the head"
    );
}

/// How much redder the right of a front view's centre row is than the left
/// (a sphere lit from +X is positive, from −X negative: the shadow is base
/// × 0.7 grey, the light white or reddish), and the red minus green of the
/// lit side.
fn light_side(image: &image::RgbaImage) -> (i32, i32) {
    let y = image.height() / 2;
    let at = |x: u32| image.get_pixel(x, y).0.map(i32::from);
    let (left, right) = (at(image.width() * 3 / 10), at(image.width() * 7 / 10));
    let lit = if right[0] > left[0] { right } else { left };
    (right[0] - left[0], lit[0] - lit[1])
}

#[test]
fn each_model_of_a_batch_uses_its_stored_light_unless_light_is_given() {
    let run = crate::support::texture::Run::new();
    std::fs::create_dir(run.path("models")).unwrap();
    let models = run.path("models");
    let from_scene = sphere_file(&models, "scene_light.gltf", 0.5);
    store_light(
        &from_scene,
        "/scenes/0",
        serde_json::json!({ "direction": [1, 0, 0] }),
    );
    let from_node = sphere_file(&models, "node_light.gltf", 0.5);
    let reddish = serde_json::json!({ "direction": [-1, 0, 0], "color": [1, 0.5, 0.5] });
    store_light(&from_node, "/nodes/0", reddish);
    sphere_file(&models, "no_light.gltf", 0.5);

    let o = run.celkit(&["render", "models", "-o", "out", "--size", "64x64"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("scene_light.gltf: light from /scenes/0/extras/celkit/light: direction [1.0, 0.0, 0.0], colour [1.0, 1.0, 1.0]"),
        "{err}"
    );
    assert!(
        err.contains("node_light.gltf: light from /nodes/0/extras/celkit/light: direction [-1.0, 0.0, 0.0], colour [1.0, 0.5, 0.5]"),
        "{err}"
    );
    assert!(!err.contains("no_light.gltf: light"), "{err}");
    let picture = |name: &str| decode(&run.path("out").join(name));
    let (side, red) = light_side(&picture("scene_light.gltf.png"));
    assert!(side > 20 && red == 0, "lit from +X in white: {side}, {red}");
    let (side, red) = light_side(&picture("node_light.gltf.png"));
    assert!(side < -20 && red > 20, "lit from −X in red: {side}, {red}");
    // The default light (0.3, 0.6, 0.7) is a little right of the eye.
    let (side, _) = light_side(&picture("no_light.gltf.png"));
    assert!((0..=20).contains(&side), "default light: {side}");

    // --light wins over every stored light, and says so.
    let o = run.celkit(&[
        "render", "models", "-o", "given", "--size", "64x64", "--light", "0,0,1",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("scene_light.gltf: --light given; the model's light (/scenes/0/extras/celkit/light) is not used"),
        "{err}"
    );
    for name in ["scene_light.gltf.png", "node_light.gltf.png"] {
        let (side, red) = light_side(&decode(&run.path("given").join(name)));
        assert!(
            side.abs() <= 2 && red == 0,
            "{name}: lit from the front: {side}, {red}"
        );
    }

    // A malformed stored light is an error naming its place; the rest of the batch renders.
    store_light(
        &from_node,
        "/nodes/0",
        serde_json::json!({ "direction": [0, 0, 0] }),
    );
    let o = run.celkit(&["render", "models", "-o", "bad", "--size", "32x32"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("node_light.gltf: /nodes/0/extras/celkit/light/direction: [0.0, 0.0, 0.0] must be finite and not zero"),
        "{}",
        stderr(&o)
    );
    assert!(run.path("bad").join("scene_light.gltf.png").is_file());
    assert!(!run.path("bad").join("node_light.gltf.png").exists());
}
