//! Destroying what it works on: no output flag may land on a file the run
//! reads (the model, its .bin, its textures, a findings report, a profile or
//! preset), compared by identity after following symlinks, not by path
//! text; two inputs of one batch never share an output; an output folder is
//! created when missing, and a file output naming a folder is refused the
//! same way by every command. Commands run from the asset's folder with
//! bare names, `./` names, symlinks and hard links.

use std::path::Path;

use crate::support::files::{copy_samples, run_in, symlink, tree, triangle};
use crate::support::{code, stderr};

/// Every file under `dir` with its bytes (a symlink: its target), to show
/// a refused run left them alone.
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    tree(dir)
        .into_iter()
        .map(|name| {
            let path = dir.join(&name);
            let bytes = match std::fs::read_link(&path) {
                Ok(target) => target.to_string_lossy().into_owned().into_bytes(),
                Err(_) => std::fs::read(&path).unwrap(),
            };
            (name, bytes)
        })
        .collect()
}

/// Runs `line` in `dir` and checks that it exits 2 with a message holding
/// `says`, with every file under `dir` unchanged.
fn refused_with(dir: &Path, line: &str, says: &str) {
    let before = snapshot(dir);
    let o = run_in(dir, line);
    assert_eq!(code(&o), 2, "{line}: {}", stderr(&o));
    assert!(stderr(&o).contains(says), "{line}: {}", stderr(&o));
    assert!(before == snapshot(dir), "{line} changed files in {dir:?}");
}

/// Runs `line` in `dir` and checks that it refused to write over a file
/// the run reads, with every file under `dir` unchanged.
fn refused(dir: &Path, line: &str) {
    refused_with(dir, line, "refusing to write over");
}

/// Runs `line` in `dir` and checks that it succeeded.
fn ok(dir: &Path, line: &str) {
    let o = run_in(dir, line);
    assert_eq!(code(&o), 0, "{line}: {}", stderr(&o));
}

#[test]
fn regression_lint_o_onto_the_models_bin_is_refused_and_the_bin_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    symlink(Path::new("character.bin"), &samples.join("bin_link"));
    symlink(Path::new("."), &samples.join("same"));
    std::fs::hard_link(samples.join("character.bin"), samples.join("hard.bin")).unwrap();
    for out in [
        "character.bin",
        "./character.bin",
        "bin_link",
        "same/character.bin",
        "hard.bin",
        "textures/base.png",
        "same/textures/ilm.png",
    ] {
        refused(
            &samples,
            &format!("lint character.gltf --format json -o {out}"),
        );
    }
    // A folder of models: the output is checked against what each reads.
    refused(&samples, "lint . -o character_mistakes.bin");
}

#[test]
fn every_output_flag_is_checked_against_every_file_the_run_reads() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let o = run_in(
        &samples,
        "lint character_mistakes.gltf --format json -o mistakes.json",
    );
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/profile/profiles/ggxrd.json"),
        samples.join("studio.json"),
    )
    .unwrap();
    let render = "render character_mistakes.gltf --size 16x16 --ssaa 1";
    for line in [
        format!("{render} -o textures/base.png"),
        format!("{render} -o ./character_mistakes.bin"),
        format!("{render} --debug findings --findings mistakes.json -o mistakes.json"),
        format!("{render} --profile studio.json -o studio.json"),
        "lint character.gltf --profile studio.json -o studio.json".into(),
        "lines check character.gltf --overlay textures/ilm.png".into(),
        "lines check character.gltf -o character.bin".into(),
        "bake outline-normals character.gltf -o textures/base.png".into(),
        "bake outline-normals character.gltf --profile studio.json -o studio.json".into(),
        "texcheck textures/ilm.png --overlay textures/ilm.png".into(),
        "texcheck textures/ilm.png --profile studio.json -o studio.json".into(),
    ] {
        refused(&samples, &line);
    }
}

#[test]
fn bake_through_a_symlinked_output_folder_keeps_the_inputs_bin() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    symlink(Path::new("."), &samples.join("same"));
    // The output is the input, reached through the symlink.
    refused(
        &samples,
        "bake outline-normals character.gltf -o same/character.gltf",
    );
    // A new name through the symlink writes a new .bin beside it and
    // leaves the input's .bin as it was.
    let bin = std::fs::read(samples.join("character.bin")).unwrap();
    ok(
        &samples,
        "bake outline-normals character.gltf -o same/character_outline.gltf",
    );
    assert_eq!(std::fs::read(samples.join("character.bin")).unwrap(), bin);
    ok(&samples, "lint character_outline.gltf");
}

#[test]
fn render_batches_mirror_the_input_tree_so_no_output_is_lost() {
    let dir = tempfile::tempdir().unwrap();
    let m = dir.path().join("m");
    triangle(&m.join("a"), "b_c.glb");
    triangle(&m.join("a_b"), "c.glb");
    triangle(&m, "top.glb");
    ok(dir.path(), "render m -o out --size 16x16 --ssaa 1");
    assert_eq!(
        tree(&dir.path().join("out")),
        ["a/b_c.glb.png", "a_b/c.glb.png", "top.glb.png"]
    );
    // Files named one by one: mirrored under their common folder.
    ok(
        dir.path(),
        "render m/a/b_c.glb ./m/a_b/c.glb -o named --size 16x16",
    );
    assert_eq!(
        tree(&dir.path().join("named")),
        ["a/b_c.glb.png", "a_b/c.glb.png"]
    );
    // `x.gltf` and `x.glb` side by side keep their own names.
    triangle(&m, "top.gltf");
    ok(dir.path(), "render m -o both --size 16x16");
    assert!(dir.path().join("both/top.gltf.png").is_file());
    assert!(dir.path().join("both/top.glb.png").is_file());
}

#[test]
fn two_inputs_with_one_output_name_are_refused_naming_both() {
    let dir = tempfile::tempdir().unwrap();
    let x = dir.path().join("x");
    std::fs::create_dir(&x).unwrap();
    let ilm = image::open(crate::support::samples_dir().join("textures/ilm.png")).unwrap();
    ilm.save(x.join("ilm.png")).unwrap();
    ilm.save(x.join("ilm.tga")).unwrap();
    // Both would unpack into maps/ilm/.
    refused_with(
        dir.path(),
        "unpack x --preset ggxrd-ilm -o maps",
        "x/ilm.tga",
    );
    refused_with(
        dir.path(),
        "unpack x --preset ggxrd-ilm -o maps",
        "x/ilm.png",
    );
    assert!(!dir.path().join("maps").exists());
}

#[test]
fn unpack_and_texcheck_of_two_ilm_png_keep_both() {
    let dir = tempfile::tempdir().unwrap();
    let ilm = crate::support::samples_dir().join("textures/ilm.png");
    for sub in ["a", "b"] {
        std::fs::create_dir_all(dir.path().join(sub)).unwrap();
        std::fs::copy(&ilm, dir.path().join(sub).join("ilm.png")).unwrap();
    }
    ok(
        dir.path(),
        "unpack a/ilm.png b/ilm.png --preset ggxrd-ilm -o maps",
    );
    let maps = tree(&dir.path().join("maps"));
    assert_eq!(maps.len(), 8, "{maps:?}");
    assert!(maps.iter().any(|m| m.starts_with("a/")) && maps.iter().any(|m| m.starts_with("b/")));
    let o = run_in(dir.path(), "texcheck a b --overlay overlays");
    assert_ne!(code(&o), 2, "{}", stderr(&o));
    assert_eq!(
        tree(&dir.path().join("overlays")),
        ["a/ilm.overlay.png", "b/ilm.overlay.png"]
    );
}

#[test]
fn a_pack_job_file_with_one_output_twice_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let textures = copy_samples(dir.path()).join("textures");
    let job = serde_json::json!({ "packs": [
        { "preset": "ggxrd-ilm", "r": "ilm_spec.png", "g": "ilm_shadow.png", "b": "ilm_ease.png", "a": "ilm_lines.png", "output": "out.png" },
        { "preset": "ggxrd-ilm", "r": "ilm_spec.png", "g": "ilm_shadow.png", "b": "ilm_ease.png", "a": 1, "output": "./out.png" }
    ]});
    std::fs::write(textures.join("job.json"), job.to_string()).unwrap();
    refused_with(
        &textures,
        "pack --job job.json",
        "two packs write ./out.png",
    );
    assert!(!textures.join("out.png").exists());
}

#[test]
fn output_folders_are_created_and_a_file_output_naming_a_folder_is_refused_alike() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    std::fs::create_dir(samples.join("existing")).unwrap();
    // A missing folder is created, by bake as by every other command.
    for line in [
        "bake outline-normals character.gltf -o new1/deeper/out.gltf",
        "lint character.gltf -o new2/lint.txt",
        "render character.gltf -o new3/r.png --size 16x16",
        "lines strip curves.json -o new4/strips.gltf",
    ] {
        ok(&samples, line);
    }
    // A file output that names a folder: exit 2, nothing written, no stray .bin.
    for line in [
        "bake outline-normals character.gltf -o existing",
        "bake outline-normals character.gltf -o existing/",
        "bake outline-normals character.gltf -o .",
        "lint character.gltf -o existing",
        "lines strip curves.json -o existing",
        "lines texture lines.json -o existing/",
        "lines check character.gltf --overlay existing",
        "texcheck textures/ilm.png -o existing",
    ] {
        refused_with(&samples, line, "is a folder");
    }
}
