//! Records what `celkit --version --format json` reports about the build:
//! the git commit of the checkout (`CELKIT_GIT_COMMIT` when set, for a
//! build from a source archive; "unknown" outside a git checkout of this
//! repository) and the build profile (debug or release).

use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-env-changed=CELKIT_GIT_COMMIT");
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let commit = match std::env::var("CELKIT_GIT_COMMIT") {
        Ok(commit) if !commit.trim().is_empty() => {
            let commit = commit.trim().to_ascii_lowercase();
            let hex = commit.chars().all(|c| c.is_ascii_hexdigit());
            assert!(
                hex && (7..=64).contains(&commit.len()),
                "CELKIT_GIT_COMMIT=`{commit}`: give a commit hash (7 to 64 hex digits)"
            );
            commit
        }
        _ => git_commit(&manifest).unwrap_or_else(|| "unknown".to_string()),
    };
    println!("cargo:rustc-env=CELKIT_GIT_COMMIT={commit}");
    // Cargo's base profile: "debug" for dev and test builds, "release" for release and bench.
    let profile = std::env::var("PROFILE").unwrap_or_else(|_| "unknown".to_string());
    println!("cargo:rustc-env=CELKIT_BUILD_PROFILE={profile}");
}

/// `git` in `dir`, its trimmed stdout when it succeeds.
fn git(dir: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .arg("-C")
        .arg(dir)
        .args(args)
        .output()
        .ok()?;
    let text = String::from_utf8(out.stdout).ok()?;
    (out.status.success() && !text.trim().is_empty()).then(|| text.trim().to_string())
}

/// The commit checked out at `manifest`, when `manifest` is the top of a
/// git checkout (a source archive unpacked inside some other repository
/// must not report that repository's commit). Asks cargo to run this again
/// when HEAD moves: the files behind `HEAD` and the branch it names.
fn git_commit(manifest: &Path) -> Option<String> {
    let top = git(manifest, &["rev-parse", "--show-toplevel"])?;
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if !same(Path::new(&top), manifest) {
        return None;
    }
    let mut watched = vec!["HEAD".to_string(), "packed-refs".to_string()];
    watched.extend(git(manifest, &["symbolic-ref", "-q", "HEAD"]));
    for name in watched {
        // A missing file would make cargo run this on every build.
        if let Some(path) = git(manifest, &["rev-parse", "--git-path", &name])
            .map(|p| manifest.join(p))
            .filter(|p| p.exists())
        {
            println!("cargo:rerun-if-changed={}", path.display());
        }
    }
    git(manifest, &["rev-parse", "HEAD"])
}
