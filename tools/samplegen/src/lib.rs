//! The deterministic generator of celkit's bundled samples (`samples/`): a
//! small stylised character that follows the conventions of CONVENTIONS.md,
//! a copy with seeded convention mistakes, its textures, the line-texture
//! spec it was drawn from, example curves, and the README that documents
//! them. Same code, same bytes.
//!
//! ```
//! let dir = tempfile::tempdir().unwrap();
//! let written = cel_samplegen::generate(dir.path()).unwrap();
//! assert!(written.iter().any(|p| p.ends_with("character.gltf")));
//! assert!(dir.path().join("textures/ilm.png").is_file());
//! ```

pub mod atlas;
pub mod body;
pub mod character;
pub mod check;
pub mod curves;
pub mod det;
pub mod grid;
pub mod mistakes;
pub mod normals;
pub mod paint;
pub mod png_out;
pub mod readme;
pub mod strand;
pub mod textures;

use std::path::{Path, PathBuf};

use cel_profile::Profile;

/// Why the samples could not be written.
#[derive(Debug, thiserror::Error)]
pub enum SampleError {
    /// A file or folder could not be written.
    #[error("{}: cannot write", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A PNG could not be encoded.
    #[error("{}: PNG encoding failed", path.display())]
    Png {
        /// The image path.
        path: PathBuf,
        /// The cause.
        source: cel_sampling::PngError,
    },
    /// The glTF writer failed.
    #[error(transparent)]
    Scene(#[from] cel_scene::SceneError),
}

/// The clean character's file name.
pub const CLEAN: &str = "character.gltf";
/// The seeded-mistake copy's file name.
pub const MISTAKES: &str = "character_mistakes.gltf";

fn write_text(path: &Path, text: &str) -> Result<(), SampleError> {
    cel_scene::write_file_atomic(path, text.as_bytes())?;
    Ok(())
}

fn write_json(path: &Path, value: &serde_json::Value) -> Result<(), SampleError> {
    let mut text = serde_json::to_string_pretty(value).expect("JSON values always serialise");
    text.push('\n');
    write_text(path, &text)
}

/// Writes every sample into `out` (created if needed) and returns the files
/// written, sorted.
pub fn generate(out: &Path) -> Result<Vec<PathBuf>, SampleError> {
    let textures_dir = out.join("textures");
    std::fs::create_dir_all(&textures_dir).map_err(|source| SampleError::Io {
        path: textures_dir.clone(),
        source,
    })?;
    let profile = Profile::ggxrd();
    let mut written = Vec::new();

    let t = textures::paint();
    let size = grid::ATLAS;
    use cel_sampling::PngColor::{Grey, Rgb, Rgba};
    for (name, color, pixels) in [
        ("base.png", Rgb, &t.base),
        ("sss.png", Rgb, &t.sss),
        ("ilm.png", Rgba, &t.ilm),
        ("ilm_spec.png", Grey, &t.spec),
        ("ilm_shadow.png", Grey, &t.shadow),
        ("ilm_ease.png", Grey, &t.ease),
        ("ilm_lines.png", Grey, &t.lines),
        ("shadow_design.png", Rgb, &t.shadow_design),
    ] {
        let path = textures_dir.join(name);
        png_out::write(&path, size, color, pixels)?;
        written.push(path);
    }

    for (name, value) in [
        ("lines.json", atlas::line_spec()),
        ("curves.json", curves::curves()),
    ] {
        let path = out.join(name);
        write_json(&path, &value)?;
        written.push(path);
    }

    let clean = character::clean_pieces(&profile);
    let mut mistaken = clean.clone();
    for data in &mut mistaken {
        mistakes::apply(data, &profile);
    }
    for (name, pieces) in [(CLEAN, &clean), (MISTAKES, &mistaken)] {
        let path = out.join(name);
        cel_scene::write_new_asset(&character::asset(pieces), &path)?;
        written.push(path.with_extension("bin"));
        written.push(path);
    }

    let path = out.join("README.md");
    write_text(&path, &readme::render(&clean, &profile, &t))?;
    written.push(path);
    written.sort();
    Ok(written)
}

#[cfg(test)]
mod tests {
    #[test]
    fn unwritable_folder_is_an_error_naming_it() {
        let file = tempfile::NamedTempFile::new().unwrap();
        let out = file.path().join("samples");
        let err = super::generate(&out).unwrap_err();
        assert!(matches!(err, super::SampleError::Io { .. }), "{err:?}");
        assert!(err.to_string().contains("samples"), "{err}");
    }
}
