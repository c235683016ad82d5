//! Reading outside the asset: every file a model refers to (buffer and
//! image URIs, sidecar textures) must resolve, after percent-decoding and
//! after following symlinks, inside the asset root: the working directory
//! when the input lies inside it, else the folder walked or the input's own
//! folder, or `--root DIR`. FIFOs and devices are refused before they are
//! opened. Each command runs the way a user types it, from the asset's
//! folder with bare names.

use std::path::Path;
use std::time::Duration;

use serde_json::json;

use crate::support::files::{
    add_base_image, celkit_in, celkit_in_within, copy_samples, mkfifo, read_json, set_json,
    symlink, triangle,
};
use crate::support::{code, s, stderr, stdout};

/// A folder holding `secret.bin` (as long as the triangle's buffer, so it
/// would decode) and `assets/model.gltf` with its `model.bin`.
fn layout() -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let model = triangle(&dir.path().join("assets"), "model.gltf");
    std::fs::write(dir.path().join("secret.bin"), vec![0x41u8; 4096]).unwrap();
    std::fs::write(dir.path().join("secret.png"), vec![0x41u8; 64]).unwrap();
    (dir, model)
}

/// Runs each model-reading command on `model` from its folder and checks
/// that each exits 2 naming `uri` and the root.
fn refused_everywhere(model: &Path, uri: &str) {
    let folder = model.parent().unwrap();
    let root = std::fs::canonicalize(folder).unwrap();
    let name = model.file_name().unwrap().to_str().unwrap();
    for args in [
        vec!["info", name],
        vec!["lint", name, "--format", "json"],
        vec![
            "render", name, "-o", "out.png", "--size", "16x16", "--ssaa", "1",
        ],
        vec!["lines", "check", name],
        vec!["bake", "outline-normals", name, "-o", "baked.gltf"],
    ] {
        let o = celkit_in(folder, &args);
        let err = stderr(&o);
        assert_eq!(code(&o), 2, "{args:?} with `{uri}`: {err}");
        assert!(
            err.contains(&format!("`{uri}`")) && err.contains(s(&root)),
            "{args:?}: the message names the URI `{uri}` and the root {}: {err}",
            root.display()
        );
        assert!(err.contains("outside the asset root"), "{args:?}: {err}");
        assert!(!folder.join("out.png").exists() && !folder.join("baked.gltf").exists());
    }
}

#[test]
fn buffer_uris_out_of_the_root_are_refused_however_spelled() {
    let (dir, model) = layout();
    let secret = dir.path().join("secret.bin");
    for uri in [
        "../secret.bin".to_string(),
        "%2E%2E/secret.bin".to_string(),
        "..%2Fsecret.bin".to_string(),
        "./sub/../../secret.bin".to_string(),
        s(&secret).to_string(),
        format!("file://{}", s(&secret)),
    ] {
        set_json(&model, "/buffers/0/uri", json!(uri));
        refused_everywhere(&model, &uri);
    }
}

#[test]
fn a_symlink_pointing_out_of_the_root_is_refused() {
    let (dir, model) = layout();
    let folder = model.parent().unwrap();
    symlink(&dir.path().join("secret.bin"), &folder.join("link.bin"));
    set_json(&model, "/buffers/0/uri", json!("link.bin"));
    refused_everywhere(&model, "link.bin");
    // A symlinked folder on the way out is caught the same way.
    symlink(dir.path(), &folder.join("up"));
    set_json(&model, "/buffers/0/uri", json!("up/secret.bin"));
    refused_everywhere(&model, "up/secret.bin");
}

#[test]
fn image_uris_out_of_the_root_are_refused() {
    let (_dir, model) = layout();
    add_base_image(&model, "../secret.png");
    refused_everywhere(&model, "../secret.png");
}

#[test]
fn regression_a_buffer_at_etc_passwd_does_not_leak_into_the_lint_report() {
    let (_dir, model) = layout();
    let uri = "../../../../../../../../../../etc/passwd";
    set_json(&model, "/buffers/0/uri", json!(uri));
    let o = celkit_in(
        model.parent().unwrap(),
        &["lint", "model.gltf", "--format", "json"],
    );
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains(uri), "{}", stderr(&o));
    // Nothing read from the buffer reaches the report.
    assert!(!stdout(&o).contains("/meshes/0"), "{}", stdout(&o));
}

#[test]
fn a_sidecar_texture_that_is_a_symlink_out_of_the_root_is_refused() {
    let (dir, model) = layout();
    let folder = model.parent().unwrap();
    std::fs::copy(
        crate::support::samples_dir().join("textures/base.png"),
        folder.join("base.png"),
    )
    .unwrap();
    add_base_image(&model, "base.png");
    symlink(&dir.path().join("secret.png"), &folder.join("base_ilm.png"));
    let o = celkit_in(folder, &["info", "model.gltf"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("base_ilm.png"), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("outside the asset root"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_working_directory_is_the_root_when_the_input_lies_inside_it() {
    // A pipeline runs from its repository root; a bake written to build/
    // refers to ../src/.
    let dir = tempfile::tempdir().unwrap();
    let repo = dir.path();
    triangle(&repo.join("src"), "model.gltf");
    std::fs::copy(
        crate::support::samples_dir().join("textures/base.png"),
        repo.join("src/base.png"),
    )
    .unwrap();
    let built = repo.join("build/model.gltf");
    std::fs::create_dir_all(built.parent().unwrap()).unwrap();
    std::fs::copy(repo.join("src/model.gltf"), &built).unwrap();
    set_json(&built, "/buffers/0/uri", json!("../src/model.bin"));
    add_base_image(&built, "../src/base.png");
    for args in [
        vec!["info", "build/model.gltf"],
        vec!["lint", "build/model.gltf"],
        vec!["lint", "build"],
        vec![
            "render",
            "build/model.gltf",
            "-o",
            "out.png",
            "--size",
            "16x16",
        ],
    ] {
        let o = celkit_in(repo, &args);
        assert_ne!(code(&o), 2, "{args:?}: {}", stderr(&o));
    }
    // From build/ itself the root is build/, and ../src is outside it…
    let o = celkit_in(&repo.join("build"), &["info", "model.gltf"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("`../src/model.bin`"), "{}", stderr(&o));
    // …unless --root says otherwise.
    let o = celkit_in(&repo.join("build"), &["info", "model.gltf", "--root", ".."]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    // Absolute and file:// URIs inside the root are read.
    let bin = std::fs::canonicalize(repo.join("src/model.bin")).unwrap();
    for uri in [s(&bin).to_string(), format!("file://{}", s(&bin))] {
        set_json(&built, "/buffers/0/uri", json!(uri));
        let o = celkit_in(repo, &["info", "build/model.gltf"]);
        assert_eq!(code(&o), 0, "{uri}: {}", stderr(&o));
    }
}

#[test]
fn outside_the_working_directory_the_root_is_the_folder_walked_or_the_inputs_folder() {
    let dir = tempfile::tempdir().unwrap();
    let elsewhere = tempfile::tempdir().unwrap();
    let assets = dir.path().join("assets");
    let model = triangle(&assets.join("a"), "model.gltf");
    std::fs::rename(assets.join("a/model.bin"), assets.join("shared.bin")).unwrap();
    set_json(&model, "/buffers/0/uri", json!("../shared.bin"));
    // The folder walked is the root: ../shared.bin is inside assets/.
    let o = celkit_in(elsewhere.path(), &["lint", s(&assets)]);
    assert_ne!(code(&o), 2, "{}", stderr(&o));
    // The file named alone has its own folder as the root.
    let o = celkit_in(elsewhere.path(), &["lint", s(&model)]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(
        stderr(&o).contains(s(&std::fs::canonicalize(assets.join("a")).unwrap())),
        "{}",
        stderr(&o)
    );
    let o = celkit_in(elsewhere.path(), &["lint", s(&model), "--root", s(&assets)]);
    assert_ne!(code(&o), 2, "{}", stderr(&o));
    // A --root that is not a folder is refused.
    let o = celkit_in(elsewhere.path(), &["lint", s(&model), "--root", "missing"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("--root"), "{}", stderr(&o));
}

#[test]
fn root_is_taken_by_every_command_that_reads_models() {
    let (dir, model) = layout();
    let folder = model.parent().unwrap();
    std::fs::rename(folder.join("model.bin"), dir.path().join("model.bin")).unwrap();
    set_json(&model, "/buffers/0/uri", json!("../model.bin"));
    let root = s(dir.path());
    for args in [
        vec!["info", "model.gltf"],
        vec!["lint", "model.gltf"],
        vec!["render", "model.gltf", "-o", "out.png", "--size", "16x16"],
        vec!["bake", "outline-normals", "model.gltf", "-o", "baked.gltf"],
    ] {
        let o = celkit_in(folder, &args);
        assert_eq!(code(&o), 2, "{args:?} without --root: {}", stderr(&o));
        let mut with_root = args.clone();
        with_root.extend(["--root", root]);
        let o = celkit_in(folder, &with_root);
        assert_ne!(code(&o), 2, "{with_root:?}: {}", stderr(&o));
    }
    // lines check reads the model too (and then finds it has no line texture).
    let o = celkit_in(folder, &["lines", "check", "model.gltf", "--root", root]);
    assert!(stderr(&o).contains("no line texture"), "{}", stderr(&o));
}

#[test]
fn fifos_and_devices_are_refused_without_hanging() {
    let limit = Duration::from_secs(30);
    let dir = tempfile::tempdir().unwrap();
    let model = triangle(dir.path(), "model.gltf");
    mkfifo(&dir.path().join("fifo.bin"));
    mkfifo(&dir.path().join("fifo.png"));
    mkfifo(&dir.path().join("fifo.gltf"));
    let commands = |name: &str| {
        [
            vec!["info".to_string(), name.to_string()],
            vec!["lint".into(), name.into()],
            vec![
                "render".into(),
                name.into(),
                "-o".into(),
                "out.png".into(),
                "--size".into(),
                "16x16".into(),
            ],
        ]
    };
    let check = |name: &str, extra: &[&str], named: &str| {
        for mut args in commands(name) {
            args.extend(extra.iter().map(|a| a.to_string()));
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let o = celkit_in_within(dir.path(), &args, limit);
            assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
            assert!(stderr(&o).contains(named), "{args:?}: {}", stderr(&o));
            assert!(
                stderr(&o).contains("not a regular file"),
                "{args:?}: {}",
                stderr(&o)
            );
        }
    };
    // The input itself.
    check("fifo.gltf", &[], "fifo.gltf");
    // A buffer.
    set_json(&model, "/buffers/0/uri", json!("fifo.bin"));
    check("model.gltf", &[], "fifo.bin");
    // An image.
    set_json(&model, "/buffers/0/uri", json!("model.bin"));
    add_base_image(&model, "fifo.png");
    check("model.gltf", &[], "fifo.png");
    // A device, inside a root that holds it, directly and through a symlink.
    let doc = read_json(&model);
    std::fs::write(&model, serde_json::to_vec(&doc).unwrap()).unwrap();
    let plain = triangle(dir.path(), "dev.gltf");
    set_json(&plain, "/buffers/0/uri", json!("/dev/zero"));
    check("dev.gltf", &["--root", "/"], "/dev/zero");
    symlink(Path::new("/dev/zero"), &dir.path().join("zero.bin"));
    set_json(&plain, "/buffers/0/uri", json!("zero.bin"));
    check("dev.gltf", &["--root", "/"], "zero.bin");
    // A texture command given a FIFO, as in a folder an outsourcer sent.
    let o = celkit_in_within(dir.path(), &["texcheck", "."], limit);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("fifo.png: not a regular file"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn lines_strip_checks_the_texture_it_writes_into_its_output() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    let curves = read_json(&samples.join("curves.json"));
    let with_texture = |texture: &str| {
        let mut c = curves.clone();
        c["texture"] = json!(texture);
        std::fs::write(samples.join("c.json"), serde_json::to_vec(&c).unwrap()).unwrap();
    };
    let root = std::fs::canonicalize(&samples).unwrap();
    for texture in [
        "../../../../../etc/passwd",
        "file:///etc/passwd",
        "/etc/passwd",
        "%2E%2E/outside.png",
    ] {
        with_texture(texture);
        let o = celkit_in(&samples, &["lines", "strip", "c.json", "-o", "strips.gltf"]);
        assert_eq!(code(&o), 2, "{texture}: {}", stderr(&o));
        assert!(
            stderr(&o).contains(&format!("`{texture}`")) && stderr(&o).contains(s(&root)),
            "{texture}: {}",
            stderr(&o)
        );
        assert!(!samples.join("strips.gltf").exists());
        assert!(!samples.join("strips.bin").exists());
    }
    // Inside the root: a bare name is kept, an absolute path becomes
    // relative to the output's folder.
    let absolute = root.join("textures/ilm_lines.png");
    for (texture, written) in [
        ("textures/ilm_lines.png", "../textures/ilm_lines.png"),
        (s(&absolute), "../textures/ilm_lines.png"),
    ] {
        with_texture(texture);
        let o = celkit_in(
            &samples,
            &["lines", "strip", "c.json", "-o", "out/strips.gltf"],
        );
        assert_eq!(code(&o), 0, "{texture}: {}", stderr(&o));
        let doc = read_json(&samples.join("out/strips.gltf"));
        assert_eq!(doc["images"][0]["uri"], json!(written), "{texture}");
        let o = celkit_in(&samples, &["info", "out/strips.gltf"]);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
    }
}
