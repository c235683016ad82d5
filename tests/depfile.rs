//! `--depfile FILE`: the outputs, then every file the run read, escaped as
//! make reads them; none left behind by a run that could not finish; make
//! rebuilds from it exactly when a texture changes.

use crate::support::build::{read_depfile, tool_or_skip, touch};
use crate::support::files::{celkit_in, copy_samples};
use crate::support::{code, stderr};

#[test]
fn a_render_batch_names_every_png_then_each_model_its_buffer_and_textures() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    let run = celkit_in(
        root,
        &[
            "render",
            "samples",
            "-o",
            "out",
            "--size",
            "32x32",
            "--ssaa",
            "1",
            "--depfile",
            "r.d",
        ],
    );
    assert_eq!(code(&run), 0, "{}", stderr(&run));
    let (targets, deps) = read_depfile(&root.join("r.d"));
    assert_eq!(
        targets,
        ["out/character.gltf.png", "out/character_mistakes.gltf.png"]
    );
    for file in [
        "samples/character.gltf",
        "samples/character.bin",
        "samples/character_mistakes.gltf",
        "samples/character_mistakes.bin",
        "samples/textures/base.png",
        "samples/textures/ilm.png",
        "samples/textures/sss.png",
    ] {
        assert!(
            deps.iter().any(|d| d == file),
            "{file} missing from {deps:?}"
        );
    }
    assert!(
        !deps.iter().any(|d| d.ends_with("ilm_spec.png")),
        "only files a model reads: {deps:?}"
    );
}

#[test]
fn a_bake_names_its_gltf_first_then_its_new_bin() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    let run = celkit_in(
        root,
        &[
            "bake",
            "outline-normals",
            "samples/character.gltf",
            "-o",
            "b/c.gltf",
            "--depfile",
            "b.d",
        ],
    );
    assert_eq!(code(&run), 0, "{}", stderr(&run));
    let (targets, deps) = read_depfile(&root.join("b.d"));
    assert_eq!(targets.len(), 2, "{targets:?}");
    assert_eq!(targets[0], "b/c.gltf");
    assert!(targets[1].starts_with("b/c.") && targets[1].ends_with(".bin"));
    assert!(root.join(&targets[1]).is_file());
    assert_eq!(deps[0], "samples/character.gltf");
    assert!(
        deps.iter().any(|d| d == "samples/textures/ilm.png"),
        "{deps:?}"
    );
}

#[test]
fn spaces_hashes_and_dollars_are_escaped_for_make() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    let folder = root.join("my assets");
    std::fs::create_dir_all(&folder).expect("folder");
    crate::support::copy_mistakes_sample(&folder, "char$1 #a.gltf");
    let run = celkit_in(
        root,
        &[
            "lint",
            "my assets/char$1 #a.gltf",
            "-o",
            "r #1.json",
            "--depfile",
            "x.d",
        ],
    );
    assert_eq!(code(&run), 1, "findings: {}", stderr(&run));
    let text = std::fs::read_to_string(root.join("x.d")).expect("depfile");
    assert!(text.starts_with("r\\ \\#1.json:"), "{text}");
    assert!(text.contains("my\\ assets/char$$1\\ \\#a.gltf"), "{text}");
    let (targets, deps) = read_depfile(&root.join("x.d"));
    assert_eq!(targets, ["r #1.json"]);
    assert_eq!(deps[0], "my assets/char$1 #a.gltf");
    assert!(deps.iter().all(|d| root.join(d).is_file()), "{deps:?}");
}

#[test]
fn a_run_that_cannot_finish_leaves_no_depfile() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    std::fs::write(root.join("broken.gltf"), "{ not json").expect("broken");
    std::fs::write(root.join("old.d"), "r.json: broken.gltf\n").expect("stale");
    let run = celkit_in(
        root,
        &[
            "lint",
            "broken.gltf",
            "--format",
            "json",
            "-o",
            "r.json",
            "--depfile",
            "old.d",
        ],
    );
    assert_eq!(code(&run), 2);
    assert!(!root.join("old.d").exists(), "the stale depfile is removed");
    // Without an output file there is nothing to name.
    copy_samples(root);
    let run = celkit_in(
        root,
        &["lint", "samples/character.gltf", "--depfile", "l.d"],
    );
    assert_eq!(code(&run), 2);
    assert!(
        stderr(&run).contains("--depfile l.d: the run wrote no file"),
        "{}",
        stderr(&run)
    );
    assert!(!root.join("l.d").exists());
}

#[test]
fn make_rebuilds_from_the_depfile_exactly_when_a_texture_changes() {
    if !tool_or_skip("make", "make", "depfile::make_rebuilds") {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    let makefile = format!(
        "out.png: samples/character.gltf\n\t'{}' render $< -o $@ --size 32x32 --ssaa 1 --depfile out.d\n-include out.d\n",
        env!("CARGO_BIN_EXE_celkit")
    );
    std::fs::write(root.join("Makefile"), makefile).expect("Makefile");
    let make = |args: &[&str]| {
        std::process::Command::new("make")
            .args(args)
            .current_dir(root)
            .output()
            .expect("make runs")
    };
    assert!(make(&[]).status.success());
    assert_eq!(make(&["-q"]).status.code(), Some(0), "up to date");
    touch(&root.join("samples/textures/sss.png"));
    assert_eq!(make(&["-q"]).status.code(), Some(1), "the texture is newer");
    assert!(make(&[]).status.success());
    assert_eq!(make(&["-q"]).status.code(), Some(0), "rebuilt");
    // A texture the model does not use changes nothing; one it uses does.
    touch(&root.join("samples/textures/ilm_spec.png"));
    assert_eq!(make(&["-q"]).status.code(), Some(0), "not a prerequisite");
    touch(&root.join("samples/character.bin"));
    assert_eq!(make(&["-q"]).status.code(), Some(1), "the buffer is one");
}

#[test]
fn the_config_and_the_profile_it_names_are_prerequisites() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    copy_samples(root);
    let profile =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/profile/profiles/ggxrd.json");
    std::fs::copy(&profile, root.join("p.json")).expect("profile");
    std::fs::write(root.join("celkit.toml"), "profile = \"p.json\"\n").expect("config");
    let run = celkit_in(
        root,
        &[
            "lint",
            "samples/character.gltf",
            "-o",
            "lint.json",
            "--depfile",
            "lint.d",
        ],
    );
    assert_eq!(code(&run), 0, "{}", stderr(&run));
    let (targets, deps) = read_depfile(&root.join("lint.d"));
    assert_eq!(targets, ["lint.json"]);
    for file in ["celkit.toml", "p.json", "samples/character.gltf"] {
        assert!(
            deps.iter().any(|d| d == file),
            "{file} missing from {deps:?}"
        );
    }
}
