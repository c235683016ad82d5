//! Every reader of untrusted input, fed a few thousand seeded mutations of
//! real inputs on the stable toolchain, so CI catches what the nightly
//! fuzz targets (`fuzz/`) would, without nightly. The readers are the fuzz
//! targets' own entry points (`fuzz/src/readers.rs`, included here), each
//! run under the memory budget `readers::BUDGET`. Every mutated input must
//! give Ok or a clean error, never a panic; the mutations run in a child
//! process whose address space is limited (`ulimit -v`), so an allocation
//! past the budget, or an abort, fails the test too.
//!
//! A failure prints the reader, the seed and mutation number, and the
//! mutated bytes' file, which reproduces it (`cargo +nightly fuzz run
//! NAME FILE`); keep it as a test in `regressions`.

#[path = "../fuzz/src/readers.rs"]
#[allow(dead_code)]
mod readers;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::process::Command;

use base64::Engine;

use crate::support;

/// Mutations per reader.
const MUTATIONS: usize = 300;
/// The child's address space: the test binary, its threads, the budget and
/// its decoders' slack, with room to spare, and far below what any
/// unbounded allocation asks for.
const ADDRESS_SPACE_KIB: u64 = 3 << 20;

/// splitmix64: a fixed sequence for a fixed seed, on every platform.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Numbers that break size arithmetic, written over a number in the text.
const NUMBERS: &[&str] = &[
    "0",
    "-1",
    "1",
    "3",
    "255",
    "65535",
    "65536",
    "4194304",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "1e7",
    "3e38",
    "1e308",
    "-3e38",
    "0.5",
    "2147483648",
    "16384",
    "8192",
    "null",
    "[]",
    "{}",
    "\"\"",
];

/// One mutation of `data`: a bit flip, a byte set to an edge value, a
/// range deleted, duplicated or overwritten, or a number in the text
/// replaced by one from [`NUMBERS`].
fn mutate(data: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut out = data.to_vec();
    for _ in 0..1 + rng.below(3) {
        let len = out.len();
        match rng.below(7) {
            0 if len > 0 => {
                let i = rng.below(len);
                out[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let i = rng.below(len);
                out[i] = [0, 0xFF, 0x7F, 0x80, b'9', b'-', b'"'][rng.below(7)];
            }
            2 if len > 1 => {
                let start = rng.below(len);
                let end = (start + 1 + rng.below(64)).min(len);
                out.drain(start..end);
            }
            3 if len > 1 => {
                let start = rng.below(len);
                let end = (start + 1 + rng.below(256)).min(len);
                let copy = out[start..end].to_vec();
                let at = rng.below(len);
                out.splice(at..at, copy);
            }
            4 if len > 4 => {
                // A little-endian length or count set to something huge.
                let i = rng.below(len - 4);
                let v = [u32::MAX, 0x7FFF_FFFF, 1 << 24, 0][rng.below(4)];
                out[i..i + 4].copy_from_slice(&v.to_le_bytes());
            }
            5 if len > 0 => out.truncate(rng.below(len)),
            _ => {
                let digits: Vec<usize> = (0..len).filter(|&i| out[i].is_ascii_digit()).collect();
                if digits.is_empty() {
                    continue;
                }
                let mut start = digits[rng.below(digits.len())];
                while start > 0 && (out[start - 1].is_ascii_digit() || out[start - 1] == b'.') {
                    start -= 1;
                }
                let mut end = start;
                while end < len
                    && (out[end].is_ascii_digit() || out[end] == b'.' || out[end] == b'e')
                {
                    end += 1;
                }
                let number = NUMBERS[rng.below(NUMBERS.len())].as_bytes().to_vec();
                out.splice(start..end, number);
            }
        }
    }
    out
}

/// A glTF of `asset` with its buffer folded into a data URI.
fn embedded_gltf(asset: &cel_scene::NewAsset) -> Vec<u8> {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("m.gltf");
    cel_scene::write_new_asset(asset, &path).expect("written");
    let mut doc: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&path).expect("read")).expect("json");
    for buffer in doc["buffers"].as_array_mut().expect("buffers") {
        let uri = buffer["uri"].as_str().expect("uri").to_string();
        let bytes = std::fs::read(dir.path().join(uri)).expect("bin");
        buffer["uri"] = format!(
            "data:application/octet-stream;base64,{}",
            base64::engine::general_purpose::STANDARD.encode(bytes)
        )
        .into();
    }
    doc.to_string().into_bytes()
}

fn glb_of(asset: &cel_scene::NewAsset) -> Vec<u8> {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("m.glb");
    cel_scene::write_new_asset(asset, &path).expect("written");
    std::fs::read(path).expect("read")
}

/// The seeds of reader `name`: small real inputs, built here or read from
/// the bundled samples.
fn seeds(name: &str) -> Vec<Vec<u8>> {
    let samples = support::samples_dir();
    let read = |p: &str| std::fs::read(samples.join(p)).expect("sample");
    let grid = cel_scene::synthetic_grid(16);
    match name {
        "gltf_json" => vec![embedded_gltf(&grid)],
        "glb" => vec![glb_of(&grid)],
        "data_uri" => {
            let payload: Vec<u8> = (0u8..36).collect();
            let png = read("textures/ilm_spec.png");
            [payload, png]
                .iter()
                .map(|b| base64::engine::general_purpose::STANDARD.encode(b).into_bytes())
                .collect()
        }
        // A zero-filled attribute stream: header, 4 bytes of group headers
        // per byte of a 16-byte element, the 32-byte tail.
        "meshopt" => vec![[&[0u8, 0, 3, 0, 1, 0xA0][..], &[0; 64], &[0; 32]].concat()],
        "image" => vec![
            [&[0u8][..], &read("textures/ilm_spec.png")].concat(),
            [&[0u8][..], &read("textures/ilm_lines.png")].concat(),
        ],
        "line_spec" => vec![read("lines.json")],
        "curves" => vec![read("curves.json")],
        "profile" => vec![cel_profile_text()],
        "preset" => vec![std::fs::read(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/texpack/presets/ggxrd-ilm.json"),
        )
        .expect("built-in preset")],
        "pack_job" => vec![br#"{"packs": [{"preset": "orm", "output": "o.png", "r": "ao.png", "g": 0.5, "b": "m.png:g", "depth": 16, "resize": "nearest"}]}"#.to_vec()],
        "findings" => vec![findings_seed()],
        other => panic!("no seeds for reader {other}"),
    }
}

fn cel_profile_text() -> Vec<u8> {
    std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/profile/profiles/ggxrd.json"))
        .expect("built-in profile")
}

/// A lint report in the validator's shape, as `celkit render --findings`
/// reads it: the lint of the mistakes sample, written by the JSON renderer.
fn findings_seed() -> Vec<u8> {
    let scene = cel_scene::Scene::load(&support::samples_dir().join("character_mistakes.gltf"))
        .expect("the sample loads");
    let report = cel_lint::lint_scene(&scene, &cel_profile::Profile::ggxrd(), "m.gltf");
    cel_report::render::render(
        cel_report::render::Format::Json,
        &[report],
        cel_lint::RULES,
        "celkit lint",
        false,
    )
    .into_bytes()
}

/// Runs every reader over its seeds and their mutations in this process;
/// returns the failures (a panic) as text.
fn run_mutations() -> Vec<String> {
    let mut failures = Vec::new();
    let out = std::env::var_os("CELKIT_MUTATION_OUT").map(std::path::PathBuf::from);
    for (r, (name, reader)) in readers::READERS.iter().enumerate() {
        let seeds = seeds(name);
        for (s, seed) in seeds.iter().enumerate() {
            assert!(
                reader(seed).is_ok(),
                "{name}: seed {s} must be read: {:?}",
                reader(seed)
            );
            let mut rng = Rng(0xCE1C_0000 + (r * 100 + s) as u64);
            for m in 0..MUTATIONS / seeds.len() {
                let input = mutate(seed, &mut rng);
                if let Some(dir) = &out {
                    std::fs::write(dir.join("current"), &input).expect("written");
                }
                if catch_unwind(AssertUnwindSafe(|| reader(&input))).is_err() {
                    let file = out.as_ref().map(|dir| {
                        let path = dir.join(format!("{name}-{s}-{m}"));
                        std::fs::write(&path, &input).expect("written");
                        path.display().to_string()
                    });
                    failures.push(format!(
                        "{name}: seed {s}, mutation {m} panicked ({file:?})"
                    ));
                }
            }
        }
    }
    failures
}

#[test]
#[ignore = "run by every_reader_survives_seeded_mutation, in a child process with a bounded address space"]
fn mutations_in_a_bounded_process() {
    let failures = run_mutations();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_reader_survives_seeded_mutation() {
    let dir = tempfile::tempdir().expect("temp dir");
    let exe = std::env::current_exe().expect("the test binary");
    let output = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v {ADDRESS_SPACE_KIB} && exec \"$0\" --exact mutation::mutations_in_a_bounded_process --include-ignored --test-threads 1"
        ))
        .arg(&exe)
        .env("CELKIT_MUTATION_OUT", dir.path())
        .env("RUST_BACKTRACE", "0")
        .output()
        .expect("the child runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = support::stderr(&output);
    let passed = output.status.success() && stdout.contains("1 passed");
    // On failure the folder stays, with the input that stopped the child.
    let dir = if passed {
        dir.path().to_path_buf()
    } else {
        dir.keep()
    };
    let current = dir.join("current");
    assert!(
        passed,
        "mutations failed (exit {:?}); the input being read when it stopped is {} ({} bytes)\n{stdout}\n{stderr}",
        output.status.code(),
        current.display(),
        std::fs::metadata(&current).map_or(0, |m| m.len()),
    );
}
