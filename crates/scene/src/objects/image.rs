//! An image (glTF 2.0 spec, "Images") as the file declares it: where
//! its encoded bytes are, not decoded until a tool asks.

use std::path::PathBuf;

/// Where an image's bytes are.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ImageSource {
    /// An external file, resolved against the glTF's folder.
    File(PathBuf),
    /// A `data:` URI, already decoded to bytes.
    Embedded(Vec<u8>),
    /// A buffer view.
    BufferView(usize),
}

/// An image in its encoded form (PNG, JPEG, …): its name, MIME type and
/// where the bytes are; decoded only when a tool asks.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EncodedImage {
    /// Index in `images`.
    pub index: usize,
    /// Name, if any.
    pub name: Option<String>,
    /// Declared MIME type.
    pub mime_type: Option<String>,
    /// The bytes' location.
    pub source: ImageSource,
}
