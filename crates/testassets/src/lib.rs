//! Test support: where the shared third-party assets are (`../shared/assets`
//! beside the repository, or `$CELKIT_ASSETS`), and a loud skip when they are
//! missing. Under CI (`CI` set) a missing asset folder fails the test instead.
//!
//! ```
//! if let Some(dir) = cel_testassets::assets_dir() {
//!     assert!(dir.join("models").is_dir());
//! }
//! ```

use std::path::PathBuf;

/// The shared assets folder, if it exists.
pub fn assets_dir() -> Option<PathBuf> {
    let dir = match std::env::var_os("CELKIT_ASSETS") {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/assets"),
    };
    let dir = dir.canonicalize().unwrap_or(dir);
    dir.join("models").is_dir().then_some(dir)
}

/// The assets folder, or `None` after printing a loud skip notice naming
/// `test`. Panics under CI, where the assets must be present.
pub fn require(test: &str) -> Option<PathBuf> {
    let dir = assets_dir();
    if dir.is_none() {
        let message = format!(
            "SKIPPED {test}: shared test assets not found (put shared/ beside the repository, \
             or set CELKIT_ASSETS=/path/to/shared/assets)"
        );
        if std::env::var_os("CI").is_some() {
            panic!("{message}; CI must have them");
        }
        eprintln!("{message}");
    }
    dir
}

/// `let dir = assets_or_skip!("name");` returns from the test when the assets are missing.
#[macro_export]
macro_rules! assets_or_skip {
    ($test:expr) => {
        match $crate::require($test) {
            Some(dir) => dir,
            None => return,
        }
    };
}
