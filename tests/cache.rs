//! `--cache DIR`: a second run with nothing changed restores every output
//! byte for byte and replays stdout and the exit code; one changed texture
//! runs again exactly the models that use it; a corrupt entry is never
//! trusted; a whole-run command (bake) is one unit.

use std::path::Path;

use crate::support::build::contents;
use crate::support::files::{celkit_in, copy_samples, copy_tree};
use crate::support::{code, stderr, stdout};

/// The inputs a run's stderr names as cache hits.
fn hits(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| l.strip_suffix(": cache hit"))
        .map(str::to_string)
        .collect()
}

/// The cache's summary line: (hits, runs).
fn tally(text: &str) -> (usize, usize) {
    let line = text
        .lines()
        .find(|l| l.starts_with("celkit: cache "))
        .unwrap_or_else(|| panic!("no cache summary in {text}"));
    let numbers: Vec<usize> = line
        .rsplit(": ")
        .next()
        .expect("counts")
        .split(|c: char| !c.is_ascii_digit())
        .filter_map(|n| n.parse().ok())
        .collect();
    (numbers[0], numbers[1])
}

#[test]
fn a_second_run_restores_every_output_and_replays_stdout_and_exit_code() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    for line in [
        "lint samples --format sarif",
        "render samples -o out/render --size 64x64 --ssaa 1 --debug all",
        "texcheck samples/textures --preset ggxrd-ilm --overlay out/overlays --format json",
    ] {
        let args: Vec<&str> = line.split(' ').chain(["--cache", "cache"]).collect();
        std::fs::remove_dir_all(root.join("out")).ok();
        let first = celkit_in(root, &args);
        let outputs = || match root.join("out").is_dir() {
            true => contents(&root.join("out")),
            false => Default::default(),
        };
        let written = outputs();
        std::fs::remove_dir_all(root.join("out")).ok();
        let second = celkit_in(root, &args);
        assert_eq!(tally(&stderr(&first)).0, 0, "{line}: {}", stderr(&first));
        let (hit, ran) = tally(&stderr(&second));
        assert!(hit > 0 && ran == 0, "{line}: {}", stderr(&second));
        assert_eq!(code(&first), code(&second), "{line}");
        assert_eq!(stdout(&first), stdout(&second), "{line}");
        assert!(!stdout(&first).is_empty() || !written.is_empty(), "{line}");
        assert!(written == outputs(), "{line}: outputs differ");
    }
}

#[test]
fn one_changed_texture_runs_again_exactly_the_models_that_use_it() {
    let assets = cel_testassets::assets_or_skip!("cache::one_changed_texture");
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_tree(&assets.join("models"), &root.join("models"));
    let args = [
        "render", "models", "-o", "out", "--size", "32x32", "--ssaa", "1", "--cache", "cache",
    ];
    let first = celkit_in(root, &args);
    assert!(code(&first) <= 1, "{}", stderr(&first));
    let (_, models) = tally(&stderr(&first));
    // The UV test meshes share one base colour texture; no other model uses it.
    let texture = root.join("models/AssetGenerator_Mesh_PrimitivesUV/Textures/BaseColor_Plane.png");
    let users: Vec<String> = (1..=8)
        .map(|i| format!("models/AssetGenerator_Mesh_PrimitivesUV/Mesh_PrimitivesUV_0{i}.gltf"))
        .collect();
    let mut image = image::open(&texture).expect("decodes").to_rgba8();
    let texel = image.get_pixel_mut(0, 0);
    texel.0[0] ^= 0x40;
    image.save(&texture).expect("changed");
    let bytes = std::fs::read(&texture).expect("texture");
    let second = celkit_in(root, &args);
    let (hit, ran) = tally(&stderr(&second));
    assert_eq!(
        (hit, ran),
        (models - users.len(), users.len()),
        "{}",
        stderr(&second)
    );
    let hit_inputs = hits(&stderr(&second));
    for user in &users {
        assert!(!hit_inputs.contains(user), "{user} was restored, not run");
    }
    // Touching (same bytes, new time) runs nothing again.
    std::fs::write(&texture, &bytes).expect("touched");
    let third = celkit_in(root, &args);
    assert_eq!(tally(&stderr(&third)), (models, 0), "{}", stderr(&third));
}

#[test]
fn a_corrupt_entry_is_run_again_not_trusted() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    let args = [
        "render",
        "samples/character.gltf",
        "-o",
        "out.png",
        "--size",
        "48x48",
        "--ssaa",
        "1",
        "--cache",
        "cache",
    ];
    let first = celkit_in(root, &args);
    assert_eq!(code(&first), 0, "{}", stderr(&first));
    let good = std::fs::read(root.join("out.png")).expect("png");
    for blob in crate::support::files::tree(&root.join("cache/blobs")) {
        let path = root.join("cache/blobs").join(blob);
        let mut bytes = std::fs::read(&path).expect("blob");
        bytes[0] ^= 0xff;
        std::fs::write(&path, bytes).expect("corrupted");
    }
    std::fs::remove_file(root.join("out.png")).expect("removed");
    let second = celkit_in(root, &args);
    assert_eq!(tally(&stderr(&second)), (0, 1), "{}", stderr(&second));
    assert_eq!(std::fs::read(root.join("out.png")).expect("png"), good);
    // The entry it stored again is whole.
    let third = celkit_in(root, &args);
    assert_eq!(tally(&stderr(&third)), (1, 0), "{}", stderr(&third));
    assert_eq!(std::fs::read(root.join("out.png")).expect("png"), good);
}

#[test]
fn a_bake_is_one_unit_restored_with_its_bin_and_message() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    let args = [
        "bake",
        "outline-normals",
        "samples/character.gltf",
        "-o",
        "baked/c.gltf",
        "--cache",
        "c",
    ];
    let first = celkit_in(root, &args);
    assert_eq!(code(&first), 0, "{}", stderr(&first));
    let baked = contents(&root.join("baked"));
    assert_eq!(baked.len(), 2, "the .gltf and its .bin");
    std::fs::remove_dir_all(root.join("baked")).expect("removed");
    let second = celkit_in(root, &args);
    assert!(stderr(&second).contains("samples/character.gltf: cache hit"));
    assert!(
        stderr(&second).contains("wrote _OUTLINE_NORMAL on"),
        "{}",
        stderr(&second)
    );
    assert!(baked == contents(&root.join("baked")));
    // Another output name is another bake (the .bin is named after it).
    let other = celkit_in(
        root,
        &[
            "bake",
            "outline-normals",
            "samples/character.gltf",
            "-o",
            "baked/d.gltf",
            "--cache",
            "c",
        ],
    );
    assert!(!stderr(&other).contains("cache hit"), "{}", stderr(&other));
}

#[test]
fn a_changed_option_or_profile_file_is_a_miss() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    let profile = Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/profile/profiles/ggxrd.json");
    std::fs::copy(&profile, root.join("p.json")).expect("profile");
    let lint = |extra: &[&str]| {
        let mut args = vec![
            "lint",
            "samples/character.gltf",
            "--profile",
            "p.json",
            "--cache",
            "c",
        ];
        args.extend(extra);
        tally(&stderr(&celkit_in(root, &args)))
    };
    assert_eq!(lint(&[]), (0, 1));
    assert_eq!(
        lint(&["--jobs", "1", "--format", "json"]),
        (1, 0),
        "neither decides a report"
    );
    assert_eq!(lint(&["--ignore", "COLOR_UNPAINTED"]), (0, 1));
    let mut text = std::fs::read_to_string(root.join("p.json")).expect("profile");
    text = text.replacen("\"k_g\": 2.0", "\"k_g\": 1.5", 1);
    assert!(text.contains("\"k_g\": 1.5"), "the profile changed");
    std::fs::write(root.join("p.json"), text).expect("edited");
    assert_eq!(lint(&[]), (0, 1));
}

#[test]
fn celkit_toml_names_the_cache_and_keys_every_unit_with_its_settings() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    let profile = Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/profile/profiles/ggxrd.json");
    std::fs::copy(&profile, root.join("p.json")).expect("profile");
    let config = |extra: &str| {
        let text = format!("profile = \"p.json\"\ncache = \"from-config\"\n{extra}");
        std::fs::write(root.join("celkit.toml"), text).expect("config");
    };
    let lint = || celkit_in(root, &["lint", "samples", "--format", "json"]);
    config("");
    let first = lint();
    assert_eq!(tally(&stderr(&first)), (0, 2), "{}", stderr(&first));
    assert!(
        root.join("from-config").is_dir(),
        "the config's cache folder"
    );
    let again = lint();
    assert_eq!(tally(&stderr(&again)), (2, 0), "{}", stderr(&again));
    assert_eq!(stdout(&first), stdout(&again));
    // A rule the config leaves out changes every file's report: no unit may hit.
    let reports: serde_json::Value = serde_json::from_str(&stdout(&first)).expect("json");
    let code = reports
        .as_array()
        .expect("reports")
        .iter()
        .flat_map(|r| {
            r["issues"]["messages"]
                .as_array()
                .cloned()
                .unwrap_or_default()
        })
        .find_map(|m| m["code"].as_str().map(str::to_string))
        .expect("the mistakes sample has findings");
    config(&format!("[rules]\nignore = [\"{code}\"]\n"));
    let ignored = lint();
    assert_eq!(tally(&stderr(&ignored)), (0, 2), "{}", stderr(&ignored));
    assert!(
        !stdout(&ignored).contains(&format!("\"{code}\"")),
        "{code} left out"
    );
    assert_eq!(tally(&stderr(&lint())), (2, 0));
    // The profile the config names is an input of every unit too.
    let text = std::fs::read_to_string(root.join("p.json")).expect("profile");
    let edited = text.replacen("\"k_g\": 2.0", "\"k_g\": 1.5", 1);
    assert_ne!(text, edited, "the profile changed");
    std::fs::write(root.join("p.json"), edited).expect("edited");
    assert_eq!(tally(&stderr(&lint())), (0, 2));
}
