//! Shared by the file-safety tests: running the binary from a given folder
//! (the way a user types a command inside the asset's folder), with a time
//! limit for runs that could hang on a FIFO, copies of the bundled samples,
//! small hand-made glTF files whose URIs a test sets, and symlinks and
//! FIFOs.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use cel_scene::{write_new_asset, NewAsset, NewMesh};
use serde_json::Value;

/// Runs `celkit ARGS` with `dir` as the working directory.
pub fn celkit_in(dir: &Path, args: &[&str]) -> Output {
    celkit_in_within(dir, args, Duration::from_secs(120))
}

/// Runs the celkit command `line` (split at spaces: no argument of a test
/// line has one) with `dir` as the working directory.
pub fn run_in(dir: &Path, line: &str) -> Output {
    let args: Vec<&str> = line.split_whitespace().collect();
    celkit_in(dir, &args)
}

/// Runs `celkit ARGS` in `dir`, failing the test if it has not finished
/// within `limit` (it is killed first, so a hang cannot stall the suite).
/// Its stdout and stderr are read while it runs, so an output larger than a
/// pipe holds cannot stall it either.
pub fn celkit_in_within(dir: &Path, args: &[&str], limit: Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_celkit"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("celkit starts");
    let stdout = drain(child.stdout.take());
    let stderr = drain(child.stderr.take());
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status;
        }
        if start.elapsed() > limit {
            child.kill().ok();
            child.wait().ok();
            let stderr = stderr.join().expect("stderr");
            panic!(
                "celkit {args:?} in {} still running after {limit:?}: {}",
                dir.display(),
                String::from_utf8_lossy(&stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        status,
        stdout: stdout.join().expect("stdout"),
        stderr: stderr.join().expect("stderr"),
    }
}

/// Reads `pipe` to its end on a thread of its own.
fn drain<R: std::io::Read + Send + 'static>(pipe: Option<R>) -> std::thread::JoinHandle<Vec<u8>> {
    std::thread::spawn(move || {
        let mut bytes = Vec::new();
        if let Some(mut pipe) = pipe {
            pipe.read_to_end(&mut bytes).expect("read celkit's output");
        }
        bytes
    })
}

/// Copies the folder `from` with everything in it to `to`.
pub fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("create");
    for entry in std::fs::read_dir(from).expect("list") {
        let entry = entry.expect("entry");
        let target = to.join(entry.file_name());
        if entry.file_type().expect("type").is_dir() {
            copy_tree(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).expect("copy");
        }
    }
}

/// Copies the bundled `samples/` folder to `dest/samples` and returns it.
pub fn copy_samples(dest: &Path) -> PathBuf {
    let out = dest.join("samples");
    copy_tree(&super::samples_dir(), &out);
    out
}

/// One triangle as `dir/name` (`.gltf` gets `<stem>.bin` beside it).
pub fn triangle(dir: &Path, name: &str) -> PathBuf {
    let mesh = NewMesh {
        name: "tri".into(),
        positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        normals: Some(vec![[0.0, 0.0, 1.0]; 3]),
        indices: vec![0, 1, 2],
        ..NewMesh::default()
    };
    let asset = NewAsset {
        generator: "celkit tests".into(),
        meshes: vec![mesh],
        materials: Vec::new(),
    };
    std::fs::create_dir_all(dir).expect("create");
    let path = dir.join(name);
    write_new_asset(&asset, &path).expect("write test asset");
    path
}

/// Reads a `.gltf` file's JSON.
pub fn read_json(path: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(path).expect("read")).expect("JSON")
}

/// Sets the value at `pointer` (which must exist) of the `.gltf` at `path`.
pub fn set_json(path: &Path, pointer: &str, value: Value) {
    let mut doc = read_json(path);
    *doc.pointer_mut(pointer).expect("pointer exists") = value;
    std::fs::write(path, serde_json::to_vec_pretty(&doc).expect("JSON")).expect("write");
}

/// Adds an image with `uri` (and a texture and material using it as the
/// base colour) to the `.gltf` at `path`.
pub fn add_base_image(path: &Path, uri: &str) {
    let mut doc = read_json(path);
    doc["images"] = serde_json::json!([{ "uri": uri }]);
    doc["textures"] = serde_json::json!([{ "source": 0 }]);
    doc["materials"] =
        serde_json::json!([{ "pbrMetallicRoughness": { "baseColorTexture": { "index": 0 } } }]);
    doc["meshes"][0]["primitives"][0]["material"] = serde_json::json!(0);
    std::fs::write(path, serde_json::to_vec_pretty(&doc).expect("JSON")).expect("write");
}

/// A symlink at `link` to `target`.
pub fn symlink(target: &Path, link: &Path) {
    std::os::unix::fs::symlink(target, link).expect("symlink");
}

/// A FIFO at `path` (via `mkfifo`).
pub fn mkfifo(path: &Path) {
    let status = Command::new("mkfifo")
        .arg(path)
        .status()
        .expect("mkfifo runs");
    assert!(status.success(), "mkfifo {}", path.display());
}

/// Every file under `dir` (and every symlink, not followed), relative to
/// it, sorted.
pub fn tree(dir: &Path) -> Vec<String> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).expect("list").flatten() {
            let path = entry.path();
            if entry.file_type().expect("type").is_dir() {
                walk(base, &path, out);
            } else {
                let rel = path.strip_prefix(base).expect("inside");
                out.push(rel.to_string_lossy().into_owned());
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}
