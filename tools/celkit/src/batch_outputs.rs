//! Where each input of a batch writes: its path below the folder that
//! holds everything named on the command line, mirrored under the output
//! folder, so that no two inputs share an output.

use std::path::{Component, Path, PathBuf};

use anyhow::{bail, Result};

/// `path` made absolute, with `.` and `..` taken by their text.
pub fn lexical_absolute(path: &Path) -> PathBuf {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut out = PathBuf::new();
    for part in absolute.components() {
        match part {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    out
}

/// The output of each input of a batch: the input's path below the folder
/// that holds everything named on the command line (`named`: folders as
/// they are, files by their folder), with its name changed by `rename`,
/// under `out_dir`. So the input tree is mirrored and `a/b_c.glb` and
/// `a_b/c.glb` stay apart; two inputs that still meet (`x.gltf`, `x.glb`)
/// are refused, naming both, before anything is written.
pub fn mirrored_outputs(
    inputs: &[PathBuf],
    named: &[PathBuf],
    out_dir: &Path,
    rename: impl Fn(&Path) -> PathBuf,
) -> Result<Vec<PathBuf>> {
    let folders: Vec<PathBuf> = named
        .iter()
        .map(|p| {
            let p = lexical_absolute(p);
            match p.is_dir() {
                true => p,
                false => p.parent().map(Path::to_path_buf).unwrap_or(p),
            }
        })
        .collect();
    let base =
        folders
            .iter()
            .skip(1)
            .fold(folders.first().cloned().unwrap_or_default(), |base, f| {
                base.components()
                    .zip(f.components())
                    .take_while(|(a, b)| a == b)
                    .map(|(a, _)| a)
                    .collect()
            });
    let mut outputs: Vec<PathBuf> = Vec::new();
    for input in inputs {
        let absolute = lexical_absolute(input);
        let relative = absolute
            .strip_prefix(&base)
            .unwrap_or_else(|_| Path::new(absolute.file_name().unwrap_or_default()));
        let out = out_dir.join(rename(relative));
        if let Some(i) = outputs.iter().position(|o| *o == out) {
            bail!(
                "{} and {} would both write {}: give them in separate runs",
                inputs[i].display(),
                input.display(),
                out.display()
            );
        }
        outputs.push(out);
    }
    Ok(outputs)
}
