//! The flags of every command and the shell helpers: completion scripts
//! for each shell, the man pages, `--color` with `NO_COLOR` and
//! `CLICOLOR_FORCE`, `-q`, and progress that shows on a terminal only.

use std::path::Path;

use crate::support::{celkit_env, code, copy_mistakes_with_textures, project, stderr, stdout};

#[test]
fn completions_for_every_shell() {
    let dir = tempfile::tempdir().unwrap();
    for shell in ["bash", "zsh", "fish", "powershell", "elvish"] {
        let out = celkit_env(dir.path(), &["completions", shell], &[]);
        assert_eq!(code(&out), 0, "{shell}: {}", stderr(&out));
        let script = stdout(&out);
        // Every command and a flag of one are offered.
        for word in ["lint", "render", "completions", "max-memory"] {
            assert!(script.contains(word), "{shell} completes {word}");
        }
    }
    // bash parses its script.
    let out = celkit_env(dir.path(), &["completions", "bash", "--out-dir", "c"], &[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let script = dir.path().join("c/celkit.bash");
    let parsed = std::process::Command::new("bash")
        .arg("-n")
        .arg(&script)
        .status()
        .expect("bash runs");
    assert!(parsed.success(), "bash -n {}", script.display());
    let out = celkit_env(dir.path(), &["completions", "nushell"], &[]);
    assert_eq!(code(&out), 2);
}

#[test]
fn the_man_page_renders() {
    let dir = tempfile::tempdir().unwrap();
    let out = celkit_env(dir.path(), &["man"], &[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let page = stdout(&out);
    // clap_mangen's two lines of string definitions, then the title.
    let first_macro = page
        .lines()
        .find(|l| !l.starts_with(".ie") && !l.starts_with(".el"));
    assert_eq!(
        first_macro.map(|l| l.split(' ').take(3).collect::<Vec<_>>().join(" ")),
        Some(".TH celkit 1".into())
    );
    assert!(page.contains("lint"));
    let out = celkit_env(dir.path(), &["man", "--out-dir", "man1"], &[]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    for page in [
        "celkit.1",
        "celkit-lint.1",
        "celkit-lines-check.1",
        "celkit-config.1",
    ] {
        let text = std::fs::read_to_string(dir.path().join("man1").join(page)).expect(page);
        assert!(text.contains(".TH celkit"), "{page}");
    }
    // groff formats it, where it is installed.
    let groff = std::process::Command::new("groff")
        .args(["-man", "-Tutf8"])
        .arg(dir.path().join("man1/celkit-lint.1"))
        .output();
    match groff {
        Ok(o) if o.status.success() => {
            let text = String::from_utf8_lossy(&o.stdout);
            assert!(text.contains("--ignore"), "{text}");
        }
        _ => eprintln!("the_man_page_renders: SKIPPED the groff rendering (no groff); the roff is checked above"),
    }
}

fn mistakes_project() -> tempfile::TempDir {
    let dir = project();
    copy_mistakes_with_textures(dir.path());
    dir
}

#[test]
fn color_always_never_and_the_environment() {
    let dir = mistakes_project();
    let root = dir.path();
    let lint = |extra: &[&str], env: &[(&str, &str)]| {
        let mut args = vec!["lint", "character_mistakes.gltf"];
        args.extend(extra);
        let out = celkit_env(root, &args, env);
        assert_eq!(code(&out), 1, "{}", stderr(&out));
        stdout(&out).contains("\u{1b}[")
    };
    // The helper sets NO_COLOR; stdout is a pipe.
    assert!(!lint(&[], &[]));
    assert!(lint(&["--color", "always"], &[]));
    assert!(!lint(
        &["--color", "never"],
        &[("NO_COLOR", ""), ("CLICOLOR_FORCE", "1")]
    ));
    assert!(lint(&[], &[("NO_COLOR", ""), ("CLICOLOR_FORCE", "1")]));
    assert!(!lint(&[], &[("NO_COLOR", ""), ("CLICOLOR_FORCE", "0")]));
    // NO_COLOR wins over CLICOLOR_FORCE, as in clap's own help.
    assert!(!lint(&[], &[("CLICOLOR_FORCE", "1")]));
    // A file written with -o is never coloured.
    let out = celkit_env(
        root,
        &[
            "lint",
            "character_mistakes.gltf",
            "--color",
            "always",
            "-o",
            "r.txt",
        ],
        &[],
    );
    assert_eq!(code(&out), 1);
    let text = std::fs::read_to_string(root.join("r.txt")).unwrap();
    assert!(text.contains("COLOR_RANGE") && !text.contains('\u{1b}'));
}

#[test]
fn quiet_silences_information_but_not_errors() {
    let dir = mistakes_project();
    let root = dir.path();
    std::fs::write(root.join("broken.gltf"), "{ not json").unwrap();
    let out = celkit_env(
        root,
        &[
            "render",
            "character_mistakes.gltf",
            "-o",
            "a.png",
            "--size",
            "32x32",
            "--ssaa",
            "1",
        ],
        &[],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(stderr(&out).contains("wrote a.png"), "{}", stderr(&out));
    let out = celkit_env(
        root,
        &[
            "-q",
            "render",
            "character_mistakes.gltf",
            "-o",
            "b.png",
            "--size",
            "32x32",
            "--ssaa",
            "1",
        ],
        &[],
    );
    assert_eq!(code(&out), 0);
    assert_eq!(stderr(&out), "");
    assert!(root.join("b.png").is_file());
    // The batch summary goes; the error of an unreadable input stays.
    let out = celkit_env(root, &["lint", ".", "--quiet", "--format", "json"], &[]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("broken.gltf"), "{err}");
    assert!(!err.contains("file(s):"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    let out = celkit_env(root, &["lint", ".", "--format", "json"], &[]);
    assert!(stderr(&out).contains("celkit: 2 file(s): 0 clean, 1 failed, 1 unreadable"));
}

/// Runs `args` in `dir` under a pseudo-terminal (util-linux `script`) and
/// returns what the terminal showed, or `None` without `script`.
fn on_a_terminal(dir: &Path, args: &str) -> Option<String> {
    let command = format!("NO_COLOR=1 {} {args}", env!("CARGO_BIN_EXE_celkit"));
    let out = std::process::Command::new("script")
        .args(["-q", "-e", "-c", &command, "/dev/null"])
        .current_dir(dir)
        .env_remove("CELKIT_CONFIG")
        .output()
        .ok()?;
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}

#[test]
fn progress_shows_on_a_terminal_only() {
    let dir = mistakes_project();
    let root = dir.path();
    for copy in ["b", "c"] {
        copy_mistakes_with_textures(&root.join(copy));
    }
    let piped = celkit_env(
        root,
        &["lint", ".", "--format", "json", "-o", "r.json"],
        &[],
    );
    assert_eq!(code(&piped), 1);
    let err = stderr(&piped);
    assert!(!err.contains("ETA") && !err.contains('\r'), "{err}");
    let render = [
        "render",
        "character_mistakes.gltf",
        "-o",
        "s.png",
        "--sheet",
        "4",
        "--size",
        "48x48",
    ];
    let out = celkit_env(root, &render, &[]);
    assert!(!stderr(&out).contains("ETA"), "{}", stderr(&out));
    let Some(shown) = on_a_terminal(root, "lint . --format json -o r2.json") else {
        eprintln!("progress_shows_on_a_terminal_only: SKIPPED the terminal half (no `script`)");
        return;
    };
    assert!(
        shown.contains("lint [") && shown.contains("/3 files") && shown.contains("ETA"),
        "{shown}"
    );
    let sheet = on_a_terminal(
        root,
        "render character_mistakes.gltf -o t.png --sheet 4 --size 48x48",
    )
    .unwrap();
    assert!(
        sheet.contains("/192 rows") && sheet.contains("ETA"),
        "{sheet}"
    );
    let quiet = on_a_terminal(root, "-q lint . --format json -o r3.json").unwrap();
    assert!(!quiet.contains("ETA"), "{quiet}");
}
