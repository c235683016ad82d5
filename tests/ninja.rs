//! `celkit ninja`: the build file builds a tree of assets (the sample
//! character with its ilm texture packed by a job file, and real models
//! from the shared assets), a second ninja run has no work, and a touched
//! texture runs again exactly the steps that read it. Needs Debian's
//! `ninja-build` (installed by `.ci/run`); skips loudly without it.

use std::path::Path;
use std::process::Command;

use crate::support::build::{tool_or_skip, touch};
use crate::support::files::{celkit_in, copy_tree};
use crate::support::{code, samples_dir, stderr};

/// The asset tree: `assets/character/` (model, buffer, base and SSS
/// textures, the four ilm maps and the job file that packs them into the
/// ilm texture the model names) and, where present, two shared models.
fn lay_out(root: &Path) -> bool {
    let character = root.join("assets/character");
    std::fs::create_dir_all(character.join("textures")).expect("folders");
    let samples = samples_dir();
    for file in ["character.gltf", "character.bin"] {
        std::fs::copy(samples.join(file), character.join(file)).expect("copy");
    }
    for map in [
        "base",
        "sss",
        "ilm_spec",
        "ilm_shadow",
        "ilm_ease",
        "ilm_lines",
    ] {
        let name = format!("textures/{map}.png");
        std::fs::copy(samples.join(&name), character.join(&name)).expect("copy");
    }
    let job = serde_json::json!({ "packs": [{
        "preset": "ggxrd-ilm", "output": "ilm.png",
        "r": "ilm_spec.png", "g": "ilm_shadow.png", "b": "ilm_ease.png", "a": "ilm_lines.png"
    }]});
    std::fs::write(character.join("textures/ilm.pack.json"), job.to_string()).expect("job");
    let Some(shared) = cel_testassets::require("ninja::lay_out (shared models)") else {
        return false;
    };
    for model in ["Cube", "Box"] {
        copy_tree(
            &shared.join("models").join(model),
            &root.join("assets").join(model),
        );
    }
    true
}

/// Runs ninja in `root`; returns the descriptions of the steps it ran.
fn ninja(root: &Path, args: &[&str]) -> Vec<String> {
    let out = Command::new("ninja")
        .args(args)
        .current_dir(root)
        .output()
        .expect("ninja runs");
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "ninja {args:?}: {text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut steps: Vec<String> = text
        .lines()
        .filter_map(|l| l.strip_prefix('[').and_then(|l| l.split_once("] ")))
        .map(|(_, step)| step.to_string())
        .collect();
    steps.sort();
    steps
}

#[test]
fn ninja_builds_the_tree_then_reruns_only_the_steps_a_touched_texture_feeds() {
    if !tool_or_skip("ninja", "ninja-build", "ninja::ninja_builds_the_tree") {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    let with_shared = lay_out(root);
    // The shared models have lint findings: reported, not fatal.
    let generate = celkit_in(
        root,
        &[
            "ninja",
            "assets",
            "-o",
            "build.ninja",
            "--size",
            "48x48",
            "--lint-gate",
            "off",
        ],
    );
    assert_eq!(code(&generate), 0, "{}", stderr(&generate));
    let first = ninja(root, &[]);
    let models = if with_shared { 5 } else { 1 };
    assert_eq!(first.len(), 3 * models + 1, "{first:?}");
    for output in [
        "assets/character/textures/ilm.png",
        "build/lint/character/character.gltf.json",
        "build/baked/character/character.gltf",
        "build/render/character/character.gltf.png",
    ] {
        assert!(root.join(output).is_file(), "{output}");
    }
    assert!(ninja(root, &[]).is_empty(), "a second build has no work");
    let dry = Command::new("ninja")
        .arg("-n")
        .current_dir(root)
        .output()
        .expect("ninja -n");
    assert!(String::from_utf8_lossy(&dry.stdout).contains("no work to do"));

    // One of the ilm maps: the pack, then the character's three steps.
    touch(&root.join("assets/character/textures/ilm_lines.png"));
    assert_eq!(
        ninja(root, &[]),
        [
            "bake assets/character/character.gltf",
            "lint assets/character/character.gltf",
            "pack assets/character/textures/ilm.pack.json",
            "render build/baked/character/character.gltf",
        ]
    );
    // The SSS texture: read by the model and by the render of its bake.
    touch(&root.join("assets/character/textures/sss.png"));
    assert_eq!(
        ninja(root, &[]),
        [
            "bake assets/character/character.gltf",
            "lint assets/character/character.gltf",
            "render build/baked/character/character.gltf",
        ]
    );
    if with_shared {
        touch(&root.join("assets/Cube/glTF/Cube_BaseColor.png"));
        assert_eq!(
            ninja(root, &[]),
            [
                "bake assets/Cube/glTF/Cube.gltf",
                "lint assets/Cube/glTF/Cube.gltf",
                "render build/baked/Cube/glTF/Cube.gltf",
            ]
        );
    }
    assert!(ninja(root, &[]).is_empty());
}

#[test]
fn with_the_lint_gate_on_an_error_fails_the_build() {
    if !tool_or_skip("ninja", "ninja-build", "ninja::with_the_lint_gate_on") {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    std::fs::create_dir_all(root.join("assets")).expect("folder");
    crate::support::copy_mistakes_sample(&root.join("assets"), "mistakes.gltf");
    let generate = celkit_in(root, &["ninja", "assets", "--size", "32x32"]);
    assert_eq!(code(&generate), 0, "{}", stderr(&generate));
    let out = Command::new("ninja")
        .args(["lint"])
        .current_dir(root)
        .output()
        .expect("ninja runs");
    assert!(!out.status.success(), "the mistakes sample has lint errors");
    assert!(String::from_utf8_lossy(&out.stdout).contains("FAILED"));
}
