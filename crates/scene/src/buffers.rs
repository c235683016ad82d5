//! Buffers and buffer views: each buffer's bytes (GLB BIN chunk, external
//! file or `data:` URI; an `EXT_meshopt_compression` fallback buffer has
//! none), and each view's byte range, checked against the bytes that back
//! it. Compressed views are decoded once, here.

use std::path::Path;

use serde_json::Value;

use crate::json::Fields;
use crate::meshopt_decode::decode_view;
use crate::uri::{resolve, Resolved};
use crate::SceneError;

/// One buffer view, resolved.
pub(crate) struct View {
    /// Buffer index.
    pub buffer: usize,
    /// Start within the buffer.
    pub offset: u64,
    /// Length in bytes.
    pub length: u64,
    /// `byteStride`, if declared (or the meshopt element size).
    pub stride: Option<u64>,
    /// Decoded bytes of a compressed view (replace the buffer range).
    pub decoded: Option<Vec<u8>>,
}

/// Every buffer's bytes and every view.
pub(crate) struct Buffers {
    /// Buffer bytes (empty where a buffer has no data).
    pub data: Vec<Vec<u8>>,
    /// Buffer views.
    pub views: Vec<View>,
}

/// Reads every buffer of `doc`. `bin` is the GLB BIN chunk, if any.
pub(crate) fn read_buffers(
    f: Fields<'_>,
    doc: &Value,
    mut bin: Option<Vec<u8>>,
) -> Result<Vec<Vec<u8>>, SceneError> {
    let base = f.path.parent().unwrap_or(Path::new(""));
    let mut out = Vec::new();
    for (i, buffer) in f.list(doc, "buffers", "")?.iter().enumerate() {
        let at = format!("/buffers/{i}");
        let data = match f.opt_str(buffer, "uri", &at)? {
            Some(uri) => match resolve(uri, base).map_err(|r| f.invalid(format!("{at}/uri"), r))? {
                Resolved::Data(bytes) => bytes,
                Resolved::File(file) => std::fs::read(&file).map_err(|e| {
                    f.invalid(
                        format!("{at}/uri"),
                        format!("cannot read {}: {e}", file.display()),
                    )
                })?,
            },
            // The GLB BIN chunk is buffer 0 without a URI.
            None if i == 0 => bin.take().unwrap_or_default(),
            None => Vec::new(),
        };
        out.push(data);
    }
    Ok(out)
}

/// Resolves every buffer view, decoding compressed ones.
pub(crate) fn read_views(
    f: Fields<'_>,
    doc: &Value,
    data: Vec<Vec<u8>>,
) -> Result<Buffers, SceneError> {
    let mut views = Vec::new();
    for (i, view) in f.list(doc, "bufferViews", "")?.iter().enumerate() {
        let at = format!("/bufferViews/{i}");
        let buffer = f.index(view, "buffer", &at, data.len(), "buffer")?;
        let offset = f.opt_u64(view, "byteOffset", &at)?.unwrap_or(0);
        let length = f.u64(view, "byteLength", &at)?;
        let mut stride = f.opt_u64(view, "byteStride", &at)?;
        if let Some(s) = stride {
            if !(4..=252).contains(&s) {
                return Err(f.invalid(
                    format!("{at}/byteStride"),
                    format!("byteStride {s} is outside 4..=252"),
                ));
            }
        }
        let ext = view.pointer("/extensions/EXT_meshopt_compression");
        let decoded = match ext {
            Some(ext) => {
                let bytes = decode_view(f, &at, ext, &data)?;
                stride = Some(f.u64(ext, "byteStride", &at)?);
                Some(bytes)
            }
            None => None,
        };
        // Ranges are checked when an accessor reads the view, so an unused
        // view over a missing buffer does not stop the load.
        views.push(View {
            buffer,
            offset,
            length,
            stride,
            decoded,
        });
    }
    Ok(Buffers { data, views })
}

impl Buffers {
    /// The bytes of view `index` and its stride; an error names `at` when the
    /// view's bytes are missing.
    pub fn view_bytes(
        &self,
        f: Fields<'_>,
        index: usize,
        at: &str,
    ) -> Result<(&[u8], Option<u64>), SceneError> {
        let view = &self.views[index];
        if let Some(decoded) = &view.decoded {
            return Ok((decoded, view.stride));
        }
        let data = &self.data[view.buffer];
        let end = view.offset.saturating_add(view.length);
        if end > data.len() as u64 {
            return Err(f.invalid(
                at.to_string(),
                format!(
                    "buffer view {index} needs bytes {}..{end} of buffer {}, which has {} bytes",
                    view.offset,
                    view.buffer,
                    data.len()
                ),
            ));
        }
        Ok((&data[view.offset as usize..end as usize], view.stride))
    }
}
