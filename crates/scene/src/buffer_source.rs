//! Buffers backed by a file (a GLB's BIN chunk, an external `.bin`): the
//! loader reads each buffer view from the file when an accessor needs it
//! instead of keeping the whole buffer in memory, and the writer and image
//! decoder read the bytes again later. A later read first checks that the
//! file is unchanged since the load: same length, same modification time,
//! and the same hash of up to 64 blocks of 4 KiB spread evenly over the
//! buffer (a cheap fingerprint, not a full checksum).

use std::fs::File;
use std::hash::Hasher;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::time::SystemTime;

use crate::asset_root::open_regular;
use crate::SceneError;

const SAMPLES: u64 = 64;
const SAMPLE_BYTES: u64 = 4096;

/// Where a buffer's bytes are in a file, and the fingerprint that tells
/// whether the file changed after it was loaded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BufferSource {
    /// The file holding the bytes.
    pub path: PathBuf,
    /// Where the buffer starts in the file.
    pub offset: u64,
    /// The buffer's length in bytes.
    pub length: u64,
    /// The file's length when it was loaded.
    pub file_length: u64,
    /// The file's modification time when it was loaded, where known.
    pub modified: Option<SystemTime>,
    /// Hash of the sampled blocks of the buffer when it was loaded.
    pub sample_hash: u64,
}

/// Reads `len` bytes at `offset` of `file` into `out` (cleared first),
/// without zero-filling the allocation first.
pub(crate) fn read_at(
    file: &File,
    offset: u64,
    len: u64,
    out: &mut Vec<u8>,
) -> std::io::Result<()> {
    out.clear();
    out.reserve_exact(len as usize);
    let mut f = file;
    f.seek(SeekFrom::Start(offset))?;
    let got = f.take(len).read_to_end(out)?;
    if got as u64 != len {
        return Err(std::io::Error::new(
            std::io::ErrorKind::UnexpectedEof,
            format!("expected {len} bytes at byte {offset}, the file ended after {got}"),
        ));
    }
    Ok(())
}

fn sample_hash(file: &File, offset: u64, length: u64) -> std::io::Result<u64> {
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    let mut block = Vec::new();
    if length <= SAMPLES * SAMPLE_BYTES {
        read_at(file, offset, length, &mut block)?;
        hasher.write(&block);
    } else {
        let step = (length - SAMPLE_BYTES) / (SAMPLES - 1);
        for i in 0..SAMPLES {
            read_at(file, offset + i * step, SAMPLE_BYTES, &mut block)?;
            hasher.write(&block);
        }
    }
    Ok(hasher.finish())
}

impl BufferSource {
    /// Fingerprints `length` bytes at `offset` of the open `file` at `path`.
    pub(crate) fn new(
        path: &Path,
        file: &File,
        offset: u64,
        length: u64,
    ) -> std::io::Result<BufferSource> {
        let meta = file.metadata()?;
        Ok(BufferSource {
            path: path.to_path_buf(),
            offset,
            length,
            file_length: meta.len(),
            modified: meta.modified().ok(),
            sample_hash: sample_hash(file, offset, length)?,
        })
    }

    /// Opens the file again for reading during the load, failing when it
    /// no longer has the length and modification time it had when it was
    /// fingerprinted (a cheap check; [`BufferSource::read`] also compares
    /// the sampled blocks).
    pub(crate) fn open_unchanged(&self) -> std::io::Result<File> {
        let file = open_regular(&self.path)?;
        let meta = file.metadata()?;
        if meta.len() != self.file_length || meta.modified().ok() != self.modified {
            return Err(std::io::Error::other(
                "the file changed while it was being loaded",
            ));
        }
        Ok(file)
    }

    /// Reads the buffer again from its file, failing if the file changed
    /// since it was loaded.
    ///
    /// ```
    /// # let dir = tempfile::tempdir().unwrap();
    /// # let path = dir.path().join("tri.glb");
    /// use cel_scene::{write_new_asset, NewAsset, NewMesh, Scene};
    /// let mesh = NewMesh {
    ///     positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    ///     indices: vec![0, 1, 2],
    ///     ..Default::default()
    /// };
    /// write_new_asset(&NewAsset { meshes: vec![mesh], ..Default::default() }, &path).unwrap();
    /// let scene = Scene::load(&path).unwrap();
    /// let source = scene.buffer_sources[0].as_ref().unwrap();
    /// assert_eq!(source.read().unwrap().len() as u64, source.length);
    /// ```
    pub fn read(&self) -> Result<Vec<u8>, SceneError> {
        self.read_range(0, self.length)
    }

    /// Reads `length` bytes from `offset` within the buffer, failing if the
    /// file changed since it was loaded or the range is outside the buffer.
    pub fn read_range(&self, offset: u64, length: u64) -> Result<Vec<u8>, SceneError> {
        let io = |source| SceneError::Io {
            path: self.path.clone(),
            source,
        };
        let end = offset.saturating_add(length);
        if end > self.length {
            return Err(io(std::io::Error::other(format!(
                "bytes {offset}..{end} are outside the {}-byte buffer",
                self.length
            ))));
        }
        let file = open_regular(&self.path).map_err(io)?;
        let meta = file.metadata().map_err(io)?;
        let changed = meta.len() != self.file_length
            || meta.modified().ok() != self.modified
            || sample_hash(&file, self.offset, self.length).map_err(io)? != self.sample_hash;
        if changed {
            return Err(io(std::io::Error::other(
                "the file changed after it was loaded; load it again before saving or reading its images",
            )));
        }
        let mut out = Vec::new();
        read_at(&file, self.offset + offset, length, &mut out).map_err(io)?;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_changed_file_is_refused_not_read() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("b.bin");
        std::fs::write(&path, vec![7u8; 600_000]).unwrap();
        let file = File::open(&path).unwrap();
        let source = BufferSource::new(&path, &file, 100, 500_000).unwrap();
        assert_eq!(source.read_range(10, 3).unwrap(), vec![7, 7, 7]);
        assert!(source.read_range(499_999, 2).is_err());
        // Same length, one sampled byte changed: caught even if the
        // modification time did not move.
        let mut bytes = std::fs::read(&path).unwrap();
        bytes[100] = 8;
        std::fs::write(&path, &bytes).unwrap();
        let e = source.read().unwrap_err().to_string();
        assert!(
            e.contains("b.bin: the file changed after it was loaded"),
            "{e}"
        );
        std::fs::write(&path, [0u8; 10]).unwrap();
        assert!(source.read().is_err());
    }
}
