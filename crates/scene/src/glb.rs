//! The GLB container (glTF 2.0 spec §4.4 "Binary glTF Layout"): a 12-byte
//! header (`glTF`, version 2, total length), a JSON chunk, and an optional
//! BIN chunk. Every length is checked against the bytes actually present
//! before anything is read or allocated. The JSON chunk is read; the BIN
//! chunk is only located, so its bytes are read where they are needed.

use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

use crate::SceneError;

const MAGIC: &[u8; 4] = b"glTF";
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

/// A split GLB file: the JSON text and the BIN chunk (if any).
pub(crate) struct Glb {
    /// The JSON chunk bytes.
    pub json: Vec<u8>,
    /// The BIN chunk's byte offset and length, `None` when the file has no
    /// BIN chunk.
    pub bin: Option<(u64, u64)>,
}

/// Random access to the container's bytes.
pub(crate) trait Source {
    /// Total length in bytes.
    fn total(&self) -> u64;
    /// `len` bytes from `offset`; the caller has checked they exist.
    fn read_range(&mut self, offset: u64, len: usize) -> std::io::Result<Vec<u8>>;
}

impl Source for &[u8] {
    fn total(&self) -> u64 {
        self.len() as u64
    }

    fn read_range(&mut self, offset: u64, len: usize) -> std::io::Result<Vec<u8>> {
        let start = offset as usize;
        Ok(self[start..start + len].to_vec())
    }
}

/// A file and its length.
pub(crate) struct FileSource<'a>(pub &'a std::fs::File, pub u64);

impl Source for FileSource<'_> {
    fn total(&self) -> u64 {
        self.1
    }

    fn read_range(&mut self, offset: u64, len: usize) -> std::io::Result<Vec<u8>> {
        let mut file = self.0;
        file.seek(SeekFrom::Start(offset))?;
        let mut out = vec![0u8; len];
        file.read_exact(&mut out)?;
        Ok(out)
    }
}

fn u32_at(bytes: &[u8], offset: usize) -> Option<u32> {
    let b = bytes.get(offset..offset.checked_add(4)?)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

/// True when `bytes` start with the GLB magic.
pub(crate) fn is_glb(bytes: &[u8]) -> bool {
    bytes.starts_with(MAGIC)
}

/// Splits a GLB container into its chunks, reading only what the checked
/// headers say is there.
pub(crate) fn split(path: &Path, mut src: impl Source) -> Result<Glb, SceneError> {
    let err = |offset: u64, reason: String| SceneError::Glb {
        path: path.to_path_buf(),
        offset,
        reason,
    };
    let io = |source| SceneError::Io {
        path: path.to_path_buf(),
        source,
    };
    let total = src.total();
    if total < 12 {
        return Err(err(
            0,
            format!("file is {total} bytes, shorter than the 12-byte GLB header"),
        ));
    }
    let header = src.read_range(0, 12).map_err(io)?;
    if !is_glb(&header) {
        return Err(err(0, "does not start with the GLB magic `glTF`".into()));
    }
    let version = u32_at(&header, 4).unwrap_or(0);
    if version != 2 {
        return Err(err(
            4,
            format!("GLB version {version}, only version 2 is supported"),
        ));
    }
    let declared = u64::from(u32_at(&header, 8).unwrap_or(0));
    if declared != total {
        return Err(err(
            8,
            format!("header says the file is {declared} bytes but it is {total} bytes"),
        ));
    }
    let mut offset = 12u64;
    let mut json: Option<Vec<u8>> = None;
    let mut bin: Option<(u64, u64)> = None;
    while offset < total {
        if total - offset < 8 {
            return Err(err(offset, "truncated chunk header".into()));
        }
        let chunk = src.read_range(offset, 8).map_err(io)?;
        let (length, kind) = (
            u32_at(&chunk, 0).unwrap_or(0),
            u32_at(&chunk, 4).unwrap_or(0),
        );
        let start = offset + 8;
        let end = start + u64::from(length);
        if end > total {
            return Err(err(
                offset,
                format!(
                    "chunk declares {length} bytes but only {} remain",
                    total - start
                ),
            ));
        }
        match kind {
            CHUNK_JSON if json.is_none() && offset == 12 => {
                json = Some(src.read_range(start, length as usize).map_err(io)?)
            }
            CHUNK_JSON => return Err(err(offset, "a second or misplaced JSON chunk".into())),
            CHUNK_BIN if json.is_none() => {
                return Err(err(offset, "BIN chunk before the JSON chunk".into()))
            }
            CHUNK_BIN if bin.is_some() => return Err(err(offset, "a second BIN chunk".into())),
            CHUNK_BIN => bin = Some((start, u64::from(length))),
            _ if json.is_none() => {
                return Err(err(
                    offset,
                    format!("first chunk has type 0x{kind:08x}, not JSON"),
                ))
            }
            _ => {} // Unknown chunks after JSON are ignored, as the spec says.
        }
        // Chunks are 4-byte aligned; a misaligned length is tolerated.
        offset = end;
    }
    let json = json.ok_or_else(|| err(12, "no JSON chunk".into()))?;
    Ok(Glb { json, bin })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glb_bytes;

    #[test]
    fn round_trips_what_the_writer_packs() {
        let glb = glb_bytes(
            &serde_json::json!({"asset": {"version": "2.0"}}),
            &[1, 2, 3],
        );
        let split = split(Path::new("t.glb"), glb.as_slice()).unwrap();
        assert!(split.json.starts_with(b"{"));
        let (start, len) = split.bin.unwrap();
        assert_eq!(&glb[start as usize..][..len as usize], &[1, 2, 3, 0]);
    }

    #[test]
    fn truncated_chunk_names_its_offset() {
        let mut glb = glb_bytes(&serde_json::json!({}), &[0; 8]);
        let n = glb.len() - 4;
        glb.truncate(n);
        glb[8..12].copy_from_slice(&(n as u32).to_le_bytes());
        let e = split(Path::new("t.glb"), glb.as_slice())
            .err()
            .unwrap()
            .to_string();
        assert!(
            e.contains("chunk declares 8 bytes but only 4 remain"),
            "{e}"
        );
    }

    #[test]
    fn short_and_wrong_files_are_errors() {
        assert!(split(Path::new("t.glb"), &[][..]).is_err());
        assert!(split(Path::new("t.glb"), &b"glTF\x01\0\0\0\x0c\0\0\0"[..]).is_err());
    }
}
