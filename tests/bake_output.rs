//! What `celkit bake` writes: relative URIs that are right from any working
//! directory (bare names, `./` names, absolute paths, other folders), a new
//! `.bin` named by its content and written before the `.gltf` is renamed
//! into place, so that a kill at any moment or two bakes racing to one path
//! leave the old pair or the new pair, never a mix.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::files::{celkit_in, copy_samples, read_json, run_in, tree};
use crate::support::{code, s, stderr};

/// The file URIs (buffers, then images) of the `.gltf` at `path`.
fn uris(path: &Path) -> Vec<String> {
    let doc = read_json(path);
    ["buffers", "images"]
        .iter()
        .flat_map(|k| doc[*k].as_array().cloned().unwrap_or_default())
        .filter_map(|v| v["uri"].as_str().map(str::to_string))
        .collect()
}

/// The `(code, pointer)` list of a lint of `model` run in `dir`.
fn lint_problems(dir: &Path, model: &str) -> Vec<(String, String)> {
    let o = celkit_in(dir, &["lint", model, "--format", "json"]);
    assert_ne!(code(&o), 2, "lint {model} in {dir:?}: {}", stderr(&o));
    crate::support::lint::problems(&crate::support::report::only_report(&o))
}

#[test]
fn regression_the_readmes_bake_example_writes_an_output_that_loads() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let bin = std::fs::read(samples.join("character.bin")).unwrap();
    let o = run_in(
        &samples,
        "bake outline-normals character.gltf -o character_outline.gltf",
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let written = uris(&samples.join("character_outline.gltf"));
    assert_eq!(written[0], "character.bin", "{written:?}");
    assert!(
        written[1].starts_with("character_outline.") && written[1].ends_with(".bin"),
        "{written:?}"
    );
    assert_eq!(
        &written[2..],
        ["textures/base.png", "textures/ilm.png", "textures/sss.png"]
    );
    assert_eq!(std::fs::read(samples.join("character.bin")).unwrap(), bin);
    let o = run_in(
        &samples,
        "render character_outline.gltf -o r.png --size 32x32",
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(lint_problems(&samples, "character_outline.gltf"), []);
}

#[test]
fn relative_uris_are_right_for_bare_dot_and_absolute_names_from_any_folder() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let expected = lint_problems(&samples, "character_mistakes.gltf")
        .into_iter()
        .filter(|(c, _)| c != "HULL_CRACK")
        .collect::<Vec<_>>();
    let abs = |p: &str| s(&dir.path().join(p)).to_string();
    // (working folder, input, output, the output as seen from the working folder)
    let cases: Vec<(PathBuf, String, String, String)> = vec![
        (
            samples.clone(),
            "character_mistakes.gltf".into(),
            "a.gltf".into(),
            "a.gltf".into(),
        ),
        (
            samples.clone(),
            "./character_mistakes.gltf".into(),
            "./b.gltf".into(),
            "b.gltf".into(),
        ),
        (
            samples.clone(),
            "character_mistakes.gltf".into(),
            "out/c.gltf".into(),
            "out/c.gltf".into(),
        ),
        (
            samples.clone(),
            "./character_mistakes.gltf".into(),
            "../d.gltf".into(),
            "../d.gltf".into(),
        ),
        (
            dir.path().to_path_buf(),
            "samples/character_mistakes.gltf".into(),
            "build/e.gltf".into(),
            "build/e.gltf".into(),
        ),
        (
            samples.join("textures"),
            "../character_mistakes.gltf".into(),
            "../f.gltf".into(),
            "../f.gltf".into(),
        ),
        (
            dir.path().to_path_buf(),
            abs("samples/character_mistakes.gltf"),
            abs("samples/g.glb"),
            "samples/g.glb".into(),
        ),
    ];
    for (cwd, input, output, seen) in cases {
        let o = celkit_in(&cwd, &["bake", "outline-normals", &input, "-o", &output]);
        assert_eq!(code(&o), 0, "{input} -> {output}: {}", stderr(&o));
        let problems = lint_problems(&cwd, &seen);
        assert_eq!(problems, expected, "{input} -> {output} in {cwd:?}");
    }
}

#[test]
fn regression_overwrite_keeps_the_inputs_bin_and_writes_a_new_one() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let bin = std::fs::read(samples.join("character_mistakes.bin")).unwrap();
    let gone = |codes: &[&str]| {
        let problems = lint_problems(&samples, "character_mistakes.gltf");
        let left: Vec<_> = problems
            .iter()
            .filter(|(c, _)| codes.contains(&c.as_str()))
            .collect();
        assert!(left.is_empty(), "{left:?}");
    };
    for (bake, codes) in [
        ("outline-normals", vec!["HULL_CRACK"]),
        // Baked again in place: the second .bin is named by its own content.
        ("fix-srgb", vec!["HULL_CRACK", "COLOR_SRGB_SUSPECT"]),
    ] {
        let o = run_in(
            &samples,
            &format!("bake {bake} character_mistakes.gltf --overwrite"),
        );
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        assert_eq!(
            std::fs::read(samples.join("character_mistakes.bin")).unwrap(),
            bin
        );
        gone(&codes);
    }
}

/// Two different bakes of the mistakes sample into `out.gltf`, each kept
/// with its `.bin` (name, bytes), to recognise which pair a folder holds.
struct Pairs {
    gltf: [Vec<u8>; 2],
    bins: [Vec<(String, Vec<u8>)>; 2],
}

const BAKES: [&str; 2] = ["outline-normals", "fix-srgb"];

fn reference_pairs(samples: &Path) -> Pairs {
    let mut gltf: [Vec<u8>; 2] = Default::default();
    let mut bins: [Vec<(String, Vec<u8>)>; 2] = Default::default();
    for (i, bake) in BAKES.iter().enumerate() {
        let out = samples.join(format!("ref{i}"));
        let o = run_in(
            samples,
            &format!("bake {bake} character_mistakes.gltf -o ref{i}/out.gltf"),
        );
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        gltf[i] = std::fs::read(out.join("out.gltf")).unwrap();
        for name in tree(&out).into_iter().filter(|n| n.ends_with(".bin")) {
            bins[i].push((name.clone(), std::fs::read(out.join(&name)).unwrap()));
        }
        assert_eq!(bins[i].len(), 1, "one new .bin");
    }
    assert_ne!(
        bins[0][0].0, bins[1][0].0,
        "different content, different names"
    );
    Pairs { gltf, bins }
}

/// Which reference pair `dir/out.gltf` and its `.bin` are (0 or 1), or
/// `None` for a mix or a broken pair.
fn which_pair(dir: &Path, pairs: &Pairs) -> Option<usize> {
    let gltf = std::fs::read(dir.join("out.gltf")).ok()?;
    let i = pairs.gltf.iter().position(|g| *g == gltf)?;
    let (name, bytes) = &pairs.bins[i][0];
    (std::fs::read(dir.join(name)).ok()? == *bytes).then_some(i)
}

fn bake_command(samples: &Path, bake: &str) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_celkit"));
    c.args([
        "bake",
        bake,
        "character_mistakes.gltf",
        "-o",
        "run/out.gltf",
    ])
    .current_dir(samples)
    .stdin(Stdio::null())
    .stdout(Stdio::null())
    .stderr(Stdio::null());
    c
}

/// Files in `dir` that are neither a reference `.gltf` or `.bin` name.
fn strays(dir: &Path, pairs: &Pairs) -> Vec<String> {
    tree(dir)
        .into_iter()
        .filter(|n| n != "out.gltf" && !pairs.bins.iter().flatten().any(|(b, _)| b == n))
        .collect()
}

#[test]
fn a_kill_at_any_moment_leaves_the_old_pair_or_the_new_pair() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let pairs = reference_pairs(&samples);
    let run = samples.join("run");
    // How long one bake takes here, to spread the kills over it.
    let start = Instant::now();
    assert!(bake_command(&samples, BAKES[0]).status().unwrap().success());
    let took = start.elapsed();
    let rounds = 40;
    let (mut old, mut new, mut mixed) = (0, 0, 0);
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    for round in 0..rounds {
        let before = which_pair(&run, &pairs).expect("a whole pair before the kill");
        let next = 1 - before;
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let delay = took.mul_f64((seed >> 11) as f64 / (1u64 << 53) as f64 * 1.5);
        let mut child = bake_command(&samples, BAKES[next]).spawn().unwrap();
        std::thread::sleep(delay);
        child.kill().ok(); // SIGKILL
        child.wait().unwrap();
        match which_pair(&run, &pairs) {
            Some(p) if p == before => old += 1,
            Some(_) => new += 1,
            None => {
                mixed += 1;
                eprintln!("round {round}: a mix after {delay:?}: {:?}", tree(&run));
            }
        }
    }
    let left = strays(&run, &pairs);
    eprintln!(
        "{rounds} kills over {took:?}: {old} old pair, {new} new pair, {mixed} mixed; {} temporary file(s) left by the killed bakes: {left:?}",
        left.len()
    );
    assert_eq!(mixed, 0, "{old} old, {new} new");
    assert!(
        old > 0 && new > 0,
        "the kills hit both sides: {old} old, {new} new"
    );
    // The next bake into the folder removes what the killed ones left
    // (once it is old enough that no live writer can still be starting).
    std::thread::sleep(Duration::from_millis(2100));
    assert!(bake_command(&samples, BAKES[0]).status().unwrap().success());
    assert_eq!(strays(&run, &pairs), Vec::<String>::new());
}

#[test]
fn concurrent_bakes_to_one_path_leave_one_whole_pair() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let pairs = reference_pairs(&samples);
    let run = samples.join("run");
    let rounds = 30;
    let mut seen = [0; 2];
    let mut mixed = 0;
    for _ in 0..rounds {
        let children: Vec<_> = BAKES
            .iter()
            .map(|b| bake_command(&samples, b).spawn().unwrap())
            .collect();
        for mut child in children {
            let status = child.wait().unwrap();
            assert!(status.success(), "a racing bake failed");
        }
        match which_pair(&run, &pairs) {
            Some(p) => seen[p] += 1,
            None => mixed += 1,
        }
    }
    let left = strays(&run, &pairs);
    eprintln!(
        "{rounds} rounds of two racing bakes: {} × {}, {} × {}, {mixed} mixed; stray files: {left:?}",
        seen[0], BAKES[0], seen[1], BAKES[1]
    );
    assert_eq!(mixed, 0);
    assert_eq!(left, Vec::<String>::new(), "no temporary file is left");
}
