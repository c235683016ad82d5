//! The malformed-input corpus (`../shared/assets/invalid/`): every file
//! either loads or fails with one clear message naming the file and the
//! place, exit code 2 — never a panic, in the binary or in-process. Plus
//! truncated and corrupted copies of real files, made here in code.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::process::Command;

use cel_scene::Scene;
use cel_testassets::assets_or_skip;

fn corpus(dir: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if matches!(
                path.extension().and_then(|e| e.to_str()),
                Some("gltf" | "glb")
            ) {
                out.push(path);
            }
        }
    }
    let mut out = Vec::new();
    walk(&dir.join("invalid"), &mut out);
    out.sort();
    out
}

/// Loads `path` in-process; a panic fails the test with the file's name.
fn load_without_panic(path: &Path) -> Result<Scene, String> {
    match catch_unwind(AssertUnwindSafe(|| Scene::load(path))) {
        Ok(result) => result.map_err(|e| e.to_string()),
        Err(_) => panic!("Scene::load panicked on {}", path.display()),
    }
}

#[test]
fn every_corpus_file_loads_or_fails_cleanly_in_process() {
    let dir = assets_or_skip!("every_corpus_file_loads_or_fails_cleanly_in_process");
    let files = corpus(&dir);
    assert!(files.len() >= 50, "corpus has {} files", files.len());
    let mut failed = 0;
    for path in &files {
        if let Err(message) = load_without_panic(path) {
            failed += 1;
            // One line, naming the file, and a JSON pointer or a byte offset.
            assert!(!message.contains('\n'), "{message}");
            assert!(
                message.starts_with(&path.display().to_string()),
                "{message}"
            );
            let place = message.contains(": /")
                || message.contains("GLB byte")
                || message.contains("JSON line");
            assert!(place, "no place named: {message}");
        }
    }
    // The container- and JSON-level breakage must be refused…
    for name in [
        "glb/empty_file.glb",
        "glb/invalid_magic.glb",
        "glb/truncated_chunk_data.glb",
        "json/invalid_syntax.gltf",
        "json/bom.gltf",
        "buffer/not_found.gltf",
    ] {
        let path = dir.join("invalid/glTF-Validator/test/base/data").join(name);
        assert!(load_without_panic(&path).is_err(), "{name} loaded");
    }
    // …and the files the validator passes must load.
    for name in [
        "glb/valid.glb",
        "mesh/primitive_no_position.gltf",
        "mesh_data/index_buffer_degenerate_triangle.gltf",
    ] {
        let path = dir.join("invalid/glTF-Validator/test/base/data").join(name);
        assert!(load_without_panic(&path).is_ok(), "{name} did not load");
    }
    assert!(
        failed > 10 && failed < files.len(),
        "{failed} of {} failed",
        files.len()
    );
}

#[test]
fn every_corpus_file_exits_0_or_2_through_the_binary() {
    let dir = assets_or_skip!("every_corpus_file_exits_0_or_2_through_the_binary");
    for path in corpus(&dir) {
        let out = Command::new(env!("CARGO_BIN_EXE_celkit"))
            .arg("info")
            .arg(&path)
            .env("NO_COLOR", "1")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{}: {stderr}", path.display());
        match out.status.code() {
            Some(0) => assert!(!out.stdout.is_empty(), "{}", path.display()),
            Some(2) => {
                let errors: Vec<_> = stderr
                    .lines()
                    .filter(|l| l.starts_with("celkit: error:"))
                    .collect();
                assert_eq!(errors.len(), 1, "{}: {stderr}", path.display());
                assert!(
                    errors[0].contains(&*path.file_name().unwrap().to_string_lossy()),
                    "{stderr}"
                );
            }
            other => panic!("{}: exit {other:?}: {stderr}", path.display()),
        }
    }
}

/// Deterministic byte positions for corruption (a small LCG; no clock, no RNG crate).
fn positions(len: usize, n: usize, seed: u64) -> Vec<usize> {
    let mut x = seed;
    (0..n)
        .map(|_| {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (x >> 33) as usize % len.max(1)
        })
        .collect()
}

fn mangle_and_load(original: &Path, cases: usize) {
    let bytes = std::fs::read(original).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join(original.file_name().unwrap());
    for (i, at) in positions(bytes.len(), cases, 7).into_iter().enumerate() {
        let mut copy = bytes.clone();
        if i % 3 == 0 {
            copy.truncate(at);
        } else {
            for k in at..(at + 16).min(copy.len()) {
                copy[k] ^= 0x5A ^ (i as u8);
            }
        }
        std::fs::write(&path, &copy).unwrap();
        let _ = load_without_panic(&path);
    }
}

#[test]
fn truncated_and_corrupted_glbs_never_panic() {
    let dir = assets_or_skip!("truncated_and_corrupted_glbs_never_panic");
    mangle_and_load(&dir.join("models/CesiumMan/glTF-Binary/CesiumMan.glb"), 150);
}

#[test]
fn corrupted_meshopt_streams_never_panic() {
    let dir = assets_or_skip!("corrupted_meshopt_streams_never_panic");
    mangle_and_load(
        &dir.join("models/VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb"),
        60,
    );
}
