//! The GLB container (glTF 2.0 spec §4.4 "Binary glTF Layout"): a 12-byte
//! header (`glTF`, version 2, total length), a JSON chunk, and an optional
//! BIN chunk. Every length is checked against the bytes actually present
//! before anything is sliced; the BIN chunk is moved to the front of the
//! file's own allocation instead of being copied.

use std::path::Path;

use crate::SceneError;

const MAGIC: &[u8; 4] = b"glTF";
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

/// A split GLB file: the JSON text and the BIN chunk (if any).
pub(crate) struct Glb {
    /// The JSON chunk bytes.
    pub json: Vec<u8>,
    /// The BIN chunk bytes, `None` when the file has no BIN chunk.
    pub bin: Option<Vec<u8>>,
}

fn u32_at(bytes: &[u8], offset: usize) -> Option<u32> {
    let b = bytes.get(offset..offset.checked_add(4)?)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

/// True when `bytes` start with the GLB magic.
pub(crate) fn is_glb(bytes: &[u8]) -> bool {
    bytes.starts_with(MAGIC)
}

/// Splits GLB `bytes` (the whole file) into its chunks.
pub(crate) fn split(path: &Path, mut bytes: Vec<u8>) -> Result<Glb, SceneError> {
    let err = |offset: usize, reason: String| SceneError::Glb {
        path: path.to_path_buf(),
        offset: offset as u64,
        reason,
    };
    if bytes.len() < 12 {
        return Err(err(
            0,
            format!(
                "file is {} bytes, shorter than the 12-byte GLB header",
                bytes.len()
            ),
        ));
    }
    if !is_glb(&bytes) {
        return Err(err(0, "does not start with the GLB magic `glTF`".into()));
    }
    let version = u32_at(&bytes, 4).unwrap_or(0);
    if version != 2 {
        return Err(err(
            4,
            format!("GLB version {version}, only version 2 is supported"),
        ));
    }
    let declared = u32_at(&bytes, 8).unwrap_or(0) as usize;
    if declared != bytes.len() {
        return Err(err(
            8,
            format!(
                "header says the file is {declared} bytes but it is {} bytes",
                bytes.len()
            ),
        ));
    }
    let mut offset = 12usize;
    let mut json: Option<(usize, usize)> = None;
    let mut bin: Option<(usize, usize)> = None;
    while offset < bytes.len() {
        let (Some(length), Some(kind)) = (u32_at(&bytes, offset), u32_at(&bytes, offset + 4))
        else {
            return Err(err(offset, "truncated chunk header".into()));
        };
        let start = offset + 8;
        let end = start
            .checked_add(length as usize)
            .filter(|&end| end <= bytes.len())
            .ok_or_else(|| {
                err(
                    offset,
                    format!(
                        "chunk declares {length} bytes but only {} remain",
                        bytes.len().saturating_sub(start)
                    ),
                )
            })?;
        match kind {
            CHUNK_JSON if json.is_none() && offset == 12 => json = Some((start, end)),
            CHUNK_JSON => return Err(err(offset, "a second or misplaced JSON chunk".into())),
            CHUNK_BIN if json.is_none() => {
                return Err(err(offset, "BIN chunk before the JSON chunk".into()))
            }
            CHUNK_BIN if bin.is_some() => return Err(err(offset, "a second BIN chunk".into())),
            CHUNK_BIN => bin = Some((start, end)),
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
    let Some((json_start, json_end)) = json else {
        return Err(err(12, "no JSON chunk".into()));
    };
    let json_bytes = bytes[json_start..json_end].to_vec();
    let bin = bin.map(|(start, end)| {
        bytes.truncate(end);
        bytes.drain(..start);
        bytes
    });
    Ok(Glb {
        json: json_bytes,
        bin,
    })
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
        let split = split(Path::new("t.glb"), glb).unwrap();
        assert!(split.json.starts_with(b"{"));
        assert_eq!(split.bin.unwrap(), vec![1, 2, 3, 0]);
    }

    #[test]
    fn truncated_chunk_names_its_offset() {
        let mut glb = glb_bytes(&serde_json::json!({}), &[0; 8]);
        let n = glb.len() - 4;
        glb.truncate(n);
        glb[8..12].copy_from_slice(&(n as u32).to_le_bytes());
        let e = split(Path::new("t.glb"), glb).err().unwrap().to_string();
        assert!(
            e.contains("chunk declares 8 bytes but only 4 remain"),
            "{e}"
        );
    }

    #[test]
    fn short_and_wrong_files_are_errors() {
        assert!(split(Path::new("t.glb"), vec![]).is_err());
        assert!(split(Path::new("t.glb"), b"glTF\x01\0\0\0\x0c\0\0\0".to_vec()).is_err());
    }
}
