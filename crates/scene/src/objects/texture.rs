//! A texture (glTF 2.0 spec, "Textures" and "Samplers"): which image it
//! shows and how its sampler says to sample it. Wrap modes are
//! `cel_sampling::Wrap`, the type the samplers use.

use cel_sampling::Wrap;

/// glTF sampler magnification filter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Filter {
    /// 9728
    Nearest,
    /// 9729 (and the default when unset)
    #[default]
    Linear,
}

/// A glTF texture as the file declares it: the image it shows and how its
/// sampler says to sample it (the texels themselves are decoded on request).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TextureSource {
    /// Image index (`source`, or an extension's source such as `EXT_texture_webp`).
    pub source: Option<usize>,
    /// Horizontal wrap.
    pub wrap_s: Wrap,
    /// Vertical wrap.
    pub wrap_t: Wrap,
    /// Magnification filter.
    pub mag_filter: Filter,
    /// The minification filter uses mipmaps: `minFilter` absent (the
    /// implementation chooses; engines mip) or one of the four `*_MIPMAP_*`.
    pub mipmaps: bool,
}
