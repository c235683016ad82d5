//! Buffers and buffer views: each buffer's bytes (GLB BIN chunk, external
//! file or `data:` URI; an `EXT_meshopt_compression` fallback buffer has
//! none), and each view's byte range, checked against the bytes that back
//! it. Buffers in a file are not read whole: each view is read from the
//! file when an accessor needs it, into one reused scratch allocation, so
//! a load holds the decoded attributes and one view at a time. Compressed
//! views are decoded once, here (their buffer is read whole for that), and
//! views that name the same compressed stream share one decoded copy.

use std::cell::{RefCell, RefMut};
use std::collections::HashMap;
use std::fs::File;
use std::rc::Rc;

use serde_json::Value;

use crate::asset_root::open_regular;
use crate::buffer_source::{read_at, BufferSource};
use crate::json::Fields;
use crate::meshopt_decode::decode_view;
use crate::uri::{resolve, Resolved};
use crate::{AssetRoot, SceneError};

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
    /// Decoded bytes of a compressed view (replace the buffer range),
    /// shared by every view of the same stream.
    pub decoded: Option<Rc<Vec<u8>>>,
}

/// Where the GLB BIN chunk is.
pub(crate) enum Bin {
    /// No BIN chunk.
    None,
    /// The chunk's bytes.
    Memory(Vec<u8>),
    /// The chunk is `length` bytes at `offset` of this open file.
    File(File, u64, u64),
}

/// A buffer held in a file. The file is not kept open (a document may name
/// more buffers than a process may open files): [`Buffers`] opens one file
/// at a time, when a view is read from it.
pub(crate) struct Backing {
    /// Where it is and its fingerprint.
    pub source: BufferSource,
}

/// Every buffer's bytes and every view.
pub(crate) struct Buffers {
    /// Bytes of buffers held in memory (empty where a buffer has no data or
    /// is read from a file).
    pub data: Vec<Vec<u8>>,
    /// The file behind each buffer read from one.
    pub files: Vec<Option<Backing>>,
    /// Buffer views.
    pub views: Vec<View>,
    scratch: RefCell<Vec<u8>>,
    /// The one buffer file open now, by buffer index.
    open: RefCell<Option<(usize, File)>>,
}

/// The bytes of one view: borrowed from memory, in the reused scratch
/// allocation, or owned.
pub(crate) enum ViewBytes<'a> {
    /// Bytes held in memory.
    Slice(&'a [u8]),
    /// Read into the scratch allocation.
    Scratch(RefMut<'a, Vec<u8>>),
    /// Read into their own allocation.
    Owned(Vec<u8>),
}

impl std::ops::Deref for ViewBytes<'_> {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        match self {
            ViewBytes::Slice(s) => s,
            ViewBytes::Scratch(v) => v,
            ViewBytes::Owned(v) => v,
        }
    }
}

/// Each buffer's in-memory bytes and the file behind it, before views.
pub(crate) type RawBuffers = (Vec<Vec<u8>>, Vec<Option<Backing>>);

/// Reads every buffer of `doc` (file-backed ones are opened, fingerprinted
/// and closed, not read; their files must lie inside `root`). `bin` is
/// the GLB BIN chunk, if any.
pub(crate) fn read_buffers(
    f: Fields<'_>,
    doc: &Value,
    bin: Bin,
    root: &AssetRoot,
) -> Result<RawBuffers, SceneError> {
    let mut bin = Some(bin);
    let (mut data, mut files) = (Vec::new(), Vec::new());
    for (i, buffer) in f.list(doc, "buffers", "")?.iter().enumerate() {
        let at = format!("/buffers/{i}");
        let (bytes, backing) = match f.opt_str(buffer, "uri", &at)? {
            Some(uri) => match resolve(f, &format!("{at}/uri"), uri, root)? {
                Resolved::Data(bytes) => (bytes, None),
                Resolved::File(file) => {
                    let cannot = |e: std::io::Error| {
                        f.invalid(
                            format!("{at}/uri"),
                            format!("cannot read `{uri}` ({}): {e}", file.display()),
                        )
                    };
                    let open = open_regular(&file).map_err(cannot)?;
                    let meta = open.metadata().map_err(cannot)?;
                    let source = BufferSource::new(&file, &open, 0, meta.len()).map_err(cannot)?;
                    (Vec::new(), Some(Backing { source }))
                }
            },
            // The GLB BIN chunk is buffer 0 without a URI.
            None if i == 0 => match bin.take().unwrap_or(Bin::None) {
                Bin::None => (Vec::new(), None),
                Bin::Memory(bytes) => {
                    f.charge(&at, bytes.len() as u64, 1)?;
                    (bytes, None)
                }
                Bin::File(file, offset, length) => {
                    let source = BufferSource::new(f.path, &file, offset, length).map_err(|e| {
                        SceneError::Io {
                            path: f.path.to_path_buf(),
                            source: e,
                        }
                    })?;
                    (Vec::new(), Some(Backing { source }))
                }
            },
            None => (Vec::new(), None),
        };
        data.push(bytes);
        files.push(backing);
    }
    Ok((data, files))
}

/// Resolves every buffer view, decoding compressed ones.
pub(crate) fn read_views(
    f: Fields<'_>,
    doc: &Value,
    (mut data, files): RawBuffers,
) -> Result<Buffers, SceneError> {
    let mut views = Vec::new();
    // Decoded streams by their description (the extension object's text).
    let mut streams: HashMap<String, Rc<Vec<u8>>> = HashMap::new();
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
                // Compressed streams are read whole from their buffer, which
                // is kept for the rest of the load.
                let b = ext.get("buffer").and_then(Value::as_u64).unwrap_or(0) as usize;
                if let Some(Some(backing)) = files.get(b) {
                    if data[b].is_empty() {
                        let s = &backing.source;
                        f.charge(&format!("/buffers/{b}"), s.length, 1)?;
                        let io = |e| SceneError::Io {
                            path: s.path.clone(),
                            source: e,
                        };
                        let file = s.open_unchanged().map_err(io)?;
                        read_at(&file, s.offset, s.length, &mut data[b]).map_err(io)?;
                    }
                }
                let key = ext.to_string();
                let bytes = match streams.get(&key) {
                    Some(bytes) => bytes.clone(),
                    None => {
                        let bytes = Rc::new(decode_view(f, &at, ext, &data)?);
                        streams.insert(key, bytes.clone());
                        bytes
                    }
                };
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
    Ok(Buffers {
        data,
        files,
        views,
        scratch: RefCell::new(Vec::new()),
        open: RefCell::new(None),
    })
}

/// Reads `out.len()` bytes at `at` of `file` into `out`: in pieces read side
/// by side where the system reads at an offset without moving the file's
/// position (copying from the page cache is most of a large load).
fn read_exact_at(file: &File, at: u64, out: &mut [u8]) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use rayon::prelude::*;
        use std::os::unix::fs::FileExt;
        const PIECE: usize = 4 << 20;
        out.par_chunks_mut(PIECE)
            .enumerate()
            .try_for_each(|(i, piece)| file.read_exact_at(piece, at + (i * PIECE) as u64))
    }
    #[cfg(not(unix))]
    {
        let mut file = file;
        std::io::Seek::seek(&mut file, std::io::SeekFrom::Start(at))?;
        std::io::Read::read_exact(&mut file, out)
    }
}

impl Buffers {
    /// When view `index` is read from a file, reads `out.len()` bytes from
    /// `offset` within it straight into `out` and returns true; returns
    /// false (reading nothing) for views held in memory. The caller has
    /// checked the range against [`Buffers::view_len`].
    pub fn read_view_into(
        &self,
        index: usize,
        offset: u64,
        out: &mut [u8],
    ) -> Result<bool, SceneError> {
        let view = &self.views[index];
        let backing = self.files[view.buffer]
            .as_ref()
            .filter(|_| view.decoded.is_none() && self.data[view.buffer].is_empty());
        let Some(backing) = backing else {
            return Ok(false);
        };
        let at = backing.source.offset + view.offset + offset;
        self.with_file(view.buffer, backing, |file| read_exact_at(file, at, out))?;
        Ok(true)
    }

    /// Runs `read` on the open file of buffer `buffer` (opened now, and the
    /// file open before closed, unless it is the same buffer's).
    fn with_file<T>(
        &self,
        buffer: usize,
        backing: &Backing,
        read: impl FnOnce(&File) -> std::io::Result<T>,
    ) -> Result<T, SceneError> {
        let io = |source| SceneError::Io {
            path: backing.source.path.clone(),
            source,
        };
        let mut open = self.open.borrow_mut();
        if open.as_ref().is_none_or(|(b, _)| *b != buffer) {
            *open = None;
            *open = Some((buffer, backing.source.open_unchanged().map_err(io)?));
        }
        let (_, file) = open.as_ref().expect("opened above");
        read(file).map_err(io)
    }

    /// Length of view `index` when it is read from a file and lies inside
    /// its buffer, else `None`.
    pub fn file_view_len(&self, index: usize) -> Option<u64> {
        let view = &self.views[index];
        let backing = self.files[view.buffer].as_ref()?;
        let inside = view.decoded.is_none()
            && self.data[view.buffer].is_empty()
            && view.offset.saturating_add(view.length) <= backing.source.length;
        inside.then_some(view.length)
    }

    /// The bytes of view `index` and its stride; an error names `at` when the
    /// view's bytes are missing. A view read from a file goes into the
    /// shared scratch allocation when `scratch` is true (drop it before the
    /// next such call), else into its own.
    pub fn view_bytes(
        &self,
        f: Fields<'_>,
        index: usize,
        at: &str,
        scratch: bool,
    ) -> Result<(ViewBytes<'_>, Option<u64>), SceneError> {
        let view = &self.views[index];
        if let Some(decoded) = &view.decoded {
            return Ok((ViewBytes::Slice(decoded), view.stride));
        }
        let data = &self.data[view.buffer];
        let backing = self.files[view.buffer].as_ref().filter(|_| data.is_empty());
        let len = backing.map_or(data.len() as u64, |b| b.source.length);
        let end = view.offset.saturating_add(view.length);
        if end > len {
            return Err(f.invalid(
                at.to_string(),
                format!(
                    "buffer view {index} needs bytes {}..{end} of buffer {}, which has {len} bytes",
                    view.offset, view.buffer,
                ),
            ));
        }
        let Some(backing) = backing else {
            return Ok((
                ViewBytes::Slice(&data[view.offset as usize..end as usize]),
                view.stride,
            ));
        };
        let read = |out: &mut Vec<u8>| {
            self.with_file(view.buffer, backing, |file| {
                read_at(file, backing.source.offset + view.offset, view.length, out)
            })
        };
        let bytes = if scratch {
            let mut buf = self.scratch.borrow_mut();
            read(&mut buf)?;
            ViewBytes::Scratch(buf)
        } else {
            let mut buf = Vec::new();
            read(&mut buf)?;
            ViewBytes::Owned(buf)
        };
        Ok((bytes, view.stride))
    }
}
