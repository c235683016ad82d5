//! Every command that writes an output is a hermetic action: it reads only
//! the asset root it is given and writes only its declared outputs, and the
//! same inputs give the same bytes wherever the root is and with any thread
//! count. Each command runs twice, in fresh copies of the samples at two
//! places (one with `--jobs 1`), with `--depfile`: the files each run
//! created are exactly the depfile's targets and the depfile, no file of the
//! root changed, every prerequisite lies in the root, and the two runs'
//! outputs are byte for byte the same.

use std::path::Path;

use crate::support::build::{contents, read_depfile};
use crate::support::files::{celkit_in, copy_samples};
use crate::support::{code, stderr};

/// A command line (split at spaces), and whether it takes `--jobs`.
struct Case {
    line: &'static str,
    jobs: bool,
}

const CASES: &[Case] = &[
    Case {
        line: "info samples/character.gltf --format json -o out/info.json",
        jobs: true,
    },
    Case {
        line: "lint samples --format json -o out/lint.json --profile profile.json",
        jobs: true,
    },
    Case {
        line: "bake outline-normals samples/character_mistakes.gltf -o out/baked.gltf",
        jobs: false,
    },
    Case {
        line: "bake fix-srgb samples/character_mistakes.gltf -o out/fixed.glb",
        jobs: false,
    },
    Case {
        line: "pack --preset preset.json --r samples/textures/ilm_spec.png --g samples/textures/ilm_shadow.png --b samples/textures/ilm_ease.png --a samples/textures/ilm_lines.png -o out/ilm.png",
        jobs: true,
    },
    Case {
        line: "unpack samples/textures/ilm.png --preset ggxrd-ilm -o out/maps",
        jobs: true,
    },
    Case {
        line: "texcheck samples/textures --preset ggxrd-ilm --overlay out/overlays --format json -o out/texcheck.json",
        jobs: true,
    },
    Case {
        line: "sss derive --base samples/textures/base.png --shadow samples/textures/shadow_design.png --ambient #8080a0 -o out/sss.png --overlay out/sss_overlay.png",
        jobs: false,
    },
    Case {
        line: "lines texture samples/lines.json -o out/lines.png",
        jobs: false,
    },
    Case {
        line: "lines strip samples/curves.json -o out/strips.gltf",
        jobs: false,
    },
    Case {
        line: "lines check samples/character.gltf --format json -o out/lines.json --overlay out/lines_overlay.png",
        jobs: true,
    },
    Case {
        line: "render samples -o out/render --size 64x64 --ssaa 1 --profile profile.json",
        jobs: true,
    },
    Case {
        line: "report samples/character_mistakes.gltf -o out/report.html --size 128 --ssaa 1",
        jobs: true,
    },
];

/// A fresh asset root at `root`: the samples, a profile file and a preset file.
fn lay_out(root: &Path) {
    copy_samples(root);
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("crates");
    let profile = crates.join("profile/profiles/ggxrd.json");
    std::fs::copy(profile, root.join("profile.json")).expect("profile");
    let preset = crates.join("texpack/presets/ggxrd-ilm.json");
    std::fs::copy(preset, root.join("preset.json")).expect("preset");
}

/// Runs `case` in a fresh root at `root`; returns what it wrote (relative
/// to the root, with bytes), after checking it wrote nothing else.
fn run_hermetic(case: &Case, root: &Path, one_thread: bool) -> Vec<(String, Vec<u8>)> {
    lay_out(root);
    let before = contents(root);
    let mut args: Vec<&str> = case.line.split(' ').collect();
    args.extend(["--depfile", "out/step.d"]);
    if one_thread && case.jobs {
        args.extend(["--jobs", "1"]);
    }
    let run = celkit_in(root, &args);
    assert!(code(&run) <= 1, "{}: {}", case.line, stderr(&run));
    let after = contents(root);
    for (file, bytes) in &before {
        assert_eq!(
            after.get(file),
            Some(bytes),
            "{}: changed {file}",
            case.line
        );
    }
    let created: Vec<&String> = after.keys().filter(|f| !before.contains_key(*f)).collect();
    let (targets, deps) = read_depfile(&root.join("out/step.d"));
    let mut declared: Vec<String> = targets.clone();
    declared.push("out/step.d".into());
    declared.sort();
    let mut made: Vec<String> = created.iter().map(|f| f.to_string()).collect();
    made.sort();
    assert_eq!(made, declared, "{}: files created vs declared", case.line);
    assert!(!targets.is_empty(), "{}: no output declared", case.line);
    for dep in &deps {
        assert!(
            !Path::new(dep).is_absolute() && before.contains_key(dep),
            "{}: prerequisite {dep} is not a file of the asset root",
            case.line
        );
    }
    created
        .into_iter()
        .map(|f| (f.clone(), after[f].clone()))
        .collect()
}

#[test]
fn every_command_reads_its_root_writes_its_outputs_and_gives_the_same_bytes_anywhere() {
    let dir = tempfile::tempdir().expect("temp dir");
    for (i, case) in CASES.iter().enumerate() {
        let first = run_hermetic(case, &dir.path().join(format!("a{i}")), true);
        let second = run_hermetic(case, &dir.path().join(format!("b{i}/deeper/root")), false);
        let names: Vec<&String> = first.iter().map(|(f, _)| f).collect();
        assert_eq!(
            names,
            second.iter().map(|(f, _)| f).collect::<Vec<_>>(),
            "{}",
            case.line
        );
        for ((file, a), (_, b)) in first.iter().zip(&second) {
            assert!(
                a == b,
                "{}: {file} differs between the two roots",
                case.line
            );
        }
    }
}

#[test]
fn a_depfile_names_the_profile_and_preset_files_a_run_reads() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    lay_out(root);
    for (line, file) in [
        (CASES[1].line, "profile.json"),
        (CASES[4].line, "preset.json"),
    ] {
        let mut args: Vec<&str> = line.split(' ').collect();
        args.extend(["--depfile", "step.d"]);
        let run = celkit_in(root, &args);
        assert!(code(&run) <= 1, "{line}: {}", stderr(&run));
        let (_, deps) = read_depfile(&root.join("step.d"));
        assert!(deps.iter().any(|d| d == file), "{line}: {deps:?}");
        std::fs::remove_dir_all(root.join("out")).expect("clean");
    }
}
