//! Warns at build time when the shared test assets are missing, so that the
//! tests that need them being skipped is never silent.

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-env-changed=CELKIT_ASSETS");
    let dir = match std::env::var_os("CELKIT_ASSETS") {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/assets"),
    };
    println!("cargo:rerun-if-changed={}", dir.display());
    if !dir.join("models").is_dir() {
        println!(
            "cargo:warning=shared test assets not found at {}: the tests that read real glTF files will be SKIPPED. \
             Put the shared/ folder beside the repository, or set CELKIT_ASSETS=/path/to/shared/assets.",
            dir.display()
        );
    }
}
