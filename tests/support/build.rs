//! Shared by the build-system tests (depfiles, the cache, hermetic runs,
//! ninja): reading a depfile back, hashing a folder's files, and finding an
//! external tool or saying loudly that it is missing.

use std::collections::BTreeMap;
use std::path::Path;

/// A depfile read back: its targets and its prerequisites, unescaped
/// (`\ `, `\#`, `$$`, line continuations), as make and ninja read it.
pub fn read_depfile(path: &Path) -> (Vec<String>, Vec<String>) {
    let text = std::fs::read_to_string(path).expect("the depfile reads");
    let mut words = Vec::new();
    let mut word = String::new();
    let mut chars = text.chars().peekable();
    let mut colon_at = None;
    while let Some(c) = chars.next() {
        match c {
            '\\' if matches!(chars.peek(), Some(' ' | '#')) => word.push(chars.next().unwrap()),
            '\\' if chars.peek() == Some(&'\n') => {
                chars.next();
            }
            '$' if chars.peek() == Some(&'$') => word.push(chars.next().unwrap()),
            ':' if colon_at.is_none() && matches!(chars.peek(), Some(' ' | '\n') | None) => {
                if !word.is_empty() {
                    words.push(std::mem::take(&mut word));
                }
                colon_at = Some(words.len());
            }
            ' ' | '\n' | '\t' => {
                if !word.is_empty() {
                    words.push(std::mem::take(&mut word));
                }
            }
            other => word.push(other),
        }
    }
    if !word.is_empty() {
        words.push(word);
    }
    let at = colon_at.expect("a depfile has a colon after its targets");
    let deps = words.split_off(at);
    (words, deps)
}

/// Every file under `dir`, relative to it, with its bytes.
pub fn contents(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    super::files::tree(dir)
        .into_iter()
        .map(|rel| {
            let bytes = std::fs::read(dir.join(&rel)).expect("read");
            (rel, bytes)
        })
        .collect()
}

/// True when `tool` runs (`tool --version`); otherwise prints a loud skip
/// for `test` and returns false. Under CI (`CI` set), where `.ci/run`
/// installs the tool first, a missing tool fails the test instead.
pub fn tool_or_skip(tool: &str, package: &str, test: &str) -> bool {
    let found = std::process::Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        let message = format!(
            "SKIPPED {test}: `{tool}` is not installed (apt-get install -y {package}; \
             .ci/run installs it before the tests)"
        );
        if std::env::var_os("CI").is_some() {
            panic!("{message}; CI must have it");
        }
        eprintln!("{message}");
    }
    found
}

/// Sets the modification time of `path` to now, as `touch` does.
pub fn touch(path: &Path) {
    std::fs::File::options()
        .write(true)
        .open(path)
        .and_then(|f| f.set_modified(std::time::SystemTime::now()))
        .expect("touched");
}
