//! How folders are walked: `.gitignore` (inside a git repository) and
//! hidden names left out unless `--no-ignore` / `--hidden`, symlinked
//! folders followed only under `-L` and a loop among them ending the walk
//! of that branch, and a folder that cannot be listed reported while the
//! rest of the run goes on, with exit code 2.

use std::path::Path;
use std::process::Output;

use crate::support::{
    celkit_env, code, codes_per_report, copy_mistakes_with_textures, project, stderr, stdout,
};

/// The report URIs of `celkit lint . --format json` with `extra` flags.
fn linted(dir: &Path, extra: &[&str]) -> (Output, Vec<String>) {
    let mut args = vec!["lint", ".", "--format", "json", "--only", "COLOR_UNPAINTED"];
    args.extend(extra);
    let out = celkit_env(dir, &args, &[]);
    let uris = codes_per_report(&stdout(&out))
        .into_iter()
        .map(|r| r.0)
        .collect();
    (out, uris)
}

#[test]
fn gitignore_is_respected_and_no_ignore_reads_everything() {
    let dir = project();
    let root = dir.path();
    for folder in ["keep", "build", "keep/old"] {
        copy_mistakes_with_textures(&root.join(folder));
    }
    std::fs::write(root.join(".gitignore"), "/build/\n").unwrap();
    std::fs::write(root.join("keep/.ignore"), "old/\n").unwrap();
    let (out, uris) = linted(root, &[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(uris, ["./keep/character_mistakes.gltf"]);
    let (_, all) = linted(root, &["--no-ignore"]);
    assert_eq!(
        all,
        [
            "./build/character_mistakes.gltf",
            "./keep/character_mistakes.gltf",
            "./keep/old/character_mistakes.gltf",
        ]
    );
    // Outside a git repository a .gitignore is not git's, but .ignore still is.
    std::fs::remove_dir(root.join(".git")).unwrap();
    let (_, outside) = linted(root, &[]);
    assert_eq!(
        outside,
        [
            "./build/character_mistakes.gltf",
            "./keep/character_mistakes.gltf"
        ]
    );
}

#[test]
fn hidden_files_and_folders_are_left_out_unless_asked() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(&root.join("seen"));
    copy_mistakes_with_textures(&root.join(".backup"));
    std::fs::copy(
        root.join("seen/character_mistakes.gltf"),
        root.join("seen/.draft.gltf"),
    )
    .unwrap();
    let (_, uris) = linted(root, &[]);
    assert_eq!(uris, ["./seen/character_mistakes.gltf"]);
    let (_, hidden) = linted(root, &["--hidden"]);
    assert_eq!(
        hidden,
        [
            "./.backup/character_mistakes.gltf",
            "./seen/.draft.gltf",
            "./seen/character_mistakes.gltf",
        ]
    );
    // Named on the command line, a hidden file or folder is taken.
    let out = celkit_env(
        root,
        &["lint", ".backup", "seen/.draft.gltf", "--format", "json"],
        &[],
    );
    assert_eq!(codes_per_report(&stdout(&out)).len(), 2, "{}", stderr(&out));
}

#[cfg(unix)]
#[test]
fn symlinked_folders_are_followed_under_l_and_a_loop_ends() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(&root.join("assets/a"));
    copy_mistakes_with_textures(&root.join("elsewhere"));
    // A link back up the tree (a loop) and one to a folder outside it.
    std::os::unix::fs::symlink("..", root.join("assets/a/up")).unwrap();
    std::os::unix::fs::symlink("../elsewhere", root.join("assets/linked")).unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec![
            "lint",
            "assets",
            "--format",
            "json",
            "--only",
            "COLOR_UNPAINTED",
        ];
        args.extend(extra);
        let out = celkit_env(root, &args, &[]);
        let uris: Vec<String> = codes_per_report(&stdout(&out))
            .into_iter()
            .map(|r| r.0)
            .collect();
        (out, uris)
    };
    let (out, plain) = run(&[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(plain, ["assets/a/character_mistakes.gltf"]);
    let start = std::time::Instant::now();
    let (out, followed) = run(&["-L"]);
    assert!(start.elapsed().as_secs() < 60, "the walk ended");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(
        followed,
        [
            "assets/a/character_mistakes.gltf",
            "assets/linked/character_mistakes.gltf"
        ]
    );
    assert!(
        stderr(&out).contains("a symlink loop back to"),
        "{}",
        stderr(&out)
    );
}

/// Whether this process can be kept out of a folder by its mode (not as root).
fn permissions_bind() -> bool {
    let probe = tempfile::tempdir().unwrap();
    let locked = probe.path().join("locked");
    std::fs::create_dir(&locked).unwrap();
    set_mode(&locked, 0o000);
    let bound = std::fs::read_dir(&locked).is_err();
    set_mode(&locked, 0o755);
    bound
}

fn set_mode(path: &Path, mode: u32) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(mode)).unwrap();
}

#[cfg(unix)]
#[test]
fn an_unreadable_subfolder_is_reported_and_the_rest_runs() {
    let dir = project();
    let root = dir.path();
    copy_mistakes_with_textures(&root.join("a"));
    copy_mistakes_with_textures(&root.join("b/locked"));
    copy_mistakes_with_textures(&root.join("c"));
    set_mode(&root.join("b/locked"), 0o000);
    // As root a folder's mode does not keep the walker out: run celkit as
    // `nobody` (setpriv) so the case is exercised all the same.
    let as_root = !permissions_bind();
    let mut args: Vec<String> = Vec::new();
    if as_root {
        let setpriv = ["/usr/bin/setpriv", "/bin/setpriv"]
            .into_iter()
            .find(|p| Path::new(p).exists());
        let Some(setpriv) = setpriv else {
            set_mode(&root.join("b/locked"), 0o755);
            eprintln!(
                "SKIPPED an_unreadable_subfolder_is_reported_and_the_rest_runs: running as root \
                 without setpriv, a folder's mode cannot keep celkit out (install util-linux)"
            );
            return;
        };
        eprintln!("walking: running as root, so celkit runs as nobody through {setpriv}");
        // The temporary folder is the owner's only (0700): open it to nobody.
        set_mode(root, 0o755);
        args.extend([
            setpriv.into(),
            "--reuid=65534".into(),
            "--regid=65534".into(),
            "--clear-groups".into(),
        ]);
    }
    args.push(env!("CARGO_BIN_EXE_celkit").into());
    args.extend(["lint", ".", "--format", "json"].map(String::from));
    let out = std::process::Command::new(&args[0])
        .args(&args[1..])
        .current_dir(root)
        .env("NO_COLOR", "1")
        .env_remove("CELKIT_CONFIG")
        .output()
        .expect("celkit runs");
    set_mode(&root.join("b/locked"), 0o755);
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    let err = stderr(&out);
    assert!(
        err.contains("./b/locked: cannot list the folder: Permission denied"),
        "{err}"
    );
    assert!(err.contains("1 unreadable"), "{err}");
    let reports = codes_per_report(&stdout(&out));
    let uris: Vec<&str> = reports.iter().map(|r| r.0.as_str()).collect();
    assert_eq!(
        uris,
        [
            "./a/character_mistakes.gltf",
            "./c/character_mistakes.gltf",
            "./b/locked"
        ]
    );
    assert!(reports[0].1.contains("COLOR_RANGE"));
    assert_eq!(reports[2].1.iter().collect::<Vec<_>>(), ["IO_ERROR"]);
}
