//! A reader that stops early (`celkit lint … | head`) ends a run quietly:
//! no message, and the exit code the run would have had if everything had
//! been read (a pipeline with `pipefail` sees the findings' verdict, not a
//! spurious failure).

use std::path::Path;
use std::process::{Command, Stdio};

use crate::support::{copy_mistakes_sample, s, samples_dir};

/// A folder of eight copies of the mistakes sample: `lint --format json`
/// on it prints far more than a pipe holds (64 KiB), so the writer is still
/// writing when the reader goes.
fn many_mistakes() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for i in 0..8 {
        copy_mistakes_sample(dir.path(), &format!("m{i}.gltf"));
    }
    dir
}

/// Runs `celkit ARGS` with stdout on a pipe whose reading end is closed
/// before celkit starts; returns the exit code and stderr.
fn with_stdout_closed(args: &[&str]) -> (i32, String) {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let out = Command::new(env!("CARGO_BIN_EXE_celkit"))
        .args(args)
        .env("NO_COLOR", "1")
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    (
        out.status.code().expect("exited, not killed by a signal"),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn exit_code_when_read(args: &[&str]) -> i32 {
    crate::support::code(&crate::support::celkit(args))
}

#[test]
fn a_closed_stdout_keeps_the_exit_code_and_prints_nothing() {
    let dir = many_mistakes();
    for format in ["json", "sarif", "human"] {
        let args = ["lint", s(dir.path()), "--format", format];
        let (exit, stderr) = with_stdout_closed(&args);
        assert_eq!(exit, exit_code_when_read(&args), "{format}: {stderr}");
        assert_eq!(exit, 1, "{format}: the mistakes fail the lint");
        assert!(!stderr.contains("pipe"), "{format}: {stderr}");
        assert!(!stderr.contains("error"), "{format}: {stderr}");
    }
    let clean = samples_dir().join("character.gltf");
    let (exit, stderr) = with_stdout_closed(&["lint", s(&clean), "--format", "json"]);
    assert_eq!((exit, stderr.as_str()), (0, ""));
    let (exit, stderr) = with_stdout_closed(&["info", s(&clean)]);
    assert_eq!((exit, stderr.as_str()), (0, ""));
    let (exit, stderr) = with_stdout_closed(&["lint", "--explain"]);
    assert_eq!((exit, stderr.as_str()), (0, ""));
}

/// The shell pipeline a user types, stdout and stderr both into `head`,
/// which reads a few bytes and exits while celkit is still writing.
fn through_head(dir: &Path, format: &str) -> (String, String) {
    let script = format!(
        "set -o pipefail; '{}' lint . --format {format} 2>&1 | head -c 64 >/dev/null; echo $?",
        env!("CARGO_BIN_EXE_celkit")
    );
    let out = Command::new("bash")
        .args(["-c", &script])
        .current_dir(dir)
        .output()
        .expect("bash runs");
    (
        String::from_utf8_lossy(&out.stdout).trim().to_string(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn lint_into_head_exits_with_the_findings_verdict() {
    let dir = many_mistakes();
    for format in ["json", "human"] {
        let (status, shell_stderr) = through_head(dir.path(), format);
        assert_eq!(status, "1", "{format}: {shell_stderr}");
        assert_eq!(shell_stderr, "", "{format}");
    }
}
