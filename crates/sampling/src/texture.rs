//! The texture type: a size, texels stored as decoded ([`Texels`]), and
//! whether the colour channels are sRGB-coded. Lookups return linear RGBA.
//! The texels sit behind an `Arc`, so one decoded image serves every
//! material and role that uses it (a colour view and a data view share them).

use std::sync::Arc;

use crate::texels::{unorm16_srgb, unorm8_linear, unorm8_srgb, Texels};
use crate::Wrap;

/// An RGBA texture, row 0 at the top, read as linear values.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    width: u32,
    height: u32,
    texels: Arc<Texels>,
    /// The colour channels of integer texels are sRGB-coded (alpha never is).
    srgb: bool,
}

impl Texture {
    fn sized(width: u32, height: u32, texels: Texels, srgb: bool) -> Option<Self> {
        let n = width as usize * height as usize;
        let len = match &texels {
            Texels::Unorm8(t) => t.len() / 4,
            Texels::Unorm16(t) => t.len() / 4,
            Texels::Float(t) => t.len(),
        };
        let exact = match &texels {
            Texels::Unorm8(t) => t.len() % 4 == 0,
            Texels::Unorm16(t) => t.len() % 4 == 0,
            Texels::Float(_) => true,
        };
        (width > 0 && height > 0 && exact && len == n).then(|| Texture {
            width,
            height,
            texels: Arc::new(texels),
            srgb,
        })
    }

    /// A texture from row-major linear texels; `None` if the sizes disagree or are zero.
    pub fn new(width: u32, height: u32, texels: Vec<[f32; 4]>) -> Option<Self> {
        Texture::sized(width, height, Texels::Float(texels), false)
    }

    /// A texture whose texel `(x, y)` is `f(x, y)`, linear.
    pub fn from_fn(width: u32, height: u32, f: impl Fn(u32, u32) -> [f32; 4]) -> Self {
        assert!(width > 0 && height > 0, "texture sizes must be positive");
        let texels = (0..height)
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .map(|(x, y)| f(x, y))
            .collect();
        Texture::new(width, height, texels).expect("sizes match")
    }

    /// A 1×1 texture of one value (the default when a material has no texture).
    pub fn constant(value: [f32; 4]) -> Self {
        Texture::new(1, 1, vec![value]).expect("one texel")
    }

    /// A texture from row-major RGBA8 bytes, kept as they are. With `srgb`
    /// the colour channels read through the sRGB curve (alpha never does);
    /// without it every channel reads as linear data, code / 255. `None` if
    /// the sizes disagree.
    ///
    /// ```
    /// let t = cel_sampling::Texture::from_rgba8(1, 1, &[255, 128, 0, 128], false).unwrap();
    /// assert!((t.texel(0, 0)[1] - 128.0 / 255.0).abs() < 1e-6);
    /// let s = t.with_srgb(true);
    /// assert!(s.texel(0, 0)[1] < 0.22 && s.texel(0, 0)[3] > 0.5);
    /// ```
    pub fn from_rgba8(width: u32, height: u32, rgba: &[u8], srgb: bool) -> Option<Texture> {
        Texture::from_rgba8_vec(width, height, rgba.to_vec(), srgb)
    }

    /// [`Texture::from_rgba8`] taking the bytes without a copy.
    pub fn from_rgba8_vec(width: u32, height: u32, rgba: Vec<u8>, srgb: bool) -> Option<Texture> {
        Texture::sized(width, height, Texels::Unorm8(rgba), srgb)
    }

    /// A texture from row-major RGBA16 samples, kept as they are (see
    /// [`Texture::from_rgba8`]; the codes read as code / 65535).
    ///
    /// ```
    /// let t = cel_sampling::Texture::from_rgba16_vec(1, 1, vec![65535, 0, 0, 32768], false).unwrap();
    /// assert_eq!(t.texel(0, 0)[0], 1.0);
    /// assert!((t.texel(0, 0)[3] - 0.5).abs() < 1e-4);
    /// ```
    pub fn from_rgba16_vec(
        width: u32,
        height: u32,
        rgba: Vec<u16>,
        srgb: bool,
    ) -> Option<Texture> {
        Texture::sized(width, height, Texels::Unorm16(rgba), srgb)
    }

    /// The same texels read with (or without) the sRGB curve on the colour
    /// channels; shares the storage. Linear `f32` texels ignore the flag.
    pub fn with_srgb(&self, srgb: bool) -> Texture {
        Texture {
            srgb,
            ..self.clone()
        }
    }

    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The colour channels of integer texels read through the sRGB curve.
    pub fn is_srgb(&self) -> bool {
        self.srgb && !matches!(*self.texels, Texels::Float(_))
    }

    /// Bytes the texels take.
    pub fn storage_bytes(&self) -> usize {
        match &*self.texels {
            Texels::Unorm8(t) => t.len(),
            Texels::Unorm16(t) => t.len() * 2,
            Texels::Float(t) => t.len() * 16,
        }
    }

    pub(crate) fn storage(&self) -> &Texels {
        &self.texels
    }

    pub(crate) fn from_storage(width: u32, height: u32, texels: Texels, srgb: bool) -> Texture {
        Texture::sized(width, height, texels, srgb).expect("a level of matching size")
    }

    /// Linear texels at row-major indices `at`, decoded in one pass.
    #[inline]
    fn fetch<const N: usize>(&self, at: [usize; N]) -> [[f32; 4]; N] {
        match &*self.texels {
            Texels::Float(t) => at.map(|i| t[i]),
            Texels::Unorm8(t) => {
                let data = unorm8_linear();
                let colour = if self.srgb { unorm8_srgb() } else { data };
                at.map(|i| {
                    let p = &t[4 * i..4 * i + 4];
                    [
                        colour[p[0] as usize],
                        colour[p[1] as usize],
                        colour[p[2] as usize],
                        data[p[3] as usize],
                    ]
                })
            }
            Texels::Unorm16(t) => {
                let srgb = self.srgb.then(unorm16_srgb);
                at.map(|i| {
                    let p = &t[4 * i..4 * i + 4];
                    let data = |c: u16| c as f32 / 65535.0;
                    let colour = |c: u16| match srgb {
                        Some(table) => table[c as usize],
                        None => data(c),
                    };
                    [colour(p[0]), colour(p[1]), colour(p[2]), data(p[3])]
                })
            }
        }
    }

    /// Texel `(x, y)`, both in range, linear.
    pub fn texel(&self, x: u32, y: u32) -> [f32; 4] {
        self.fetch([y as usize * self.width as usize + x as usize])[0]
    }

    /// Nearest-texel lookup at `uv`.
    pub fn nearest(&self, uv: [f32; 2], wrap_s: Wrap, wrap_t: Wrap) -> [f32; 4] {
        let x = (uv[0] * self.width as f32).floor() as i64;
        let y = (uv[1] * self.height as f32).floor() as i64;
        self.texel(wrap_s.texel(x, self.width), wrap_t.texel(y, self.height))
    }

    /// Bilinear lookup at `uv` between the four nearest texel centres.
    #[inline]
    pub fn bilinear(&self, uv: [f32; 2], wrap_s: Wrap, wrap_t: Wrap) -> [f32; 4] {
        let fx = uv[0] * self.width as f32 - 0.5;
        let fy = uv[1] * self.height as f32 - 0.5;
        let (x0, y0) = (fx.floor(), fy.floor());
        let (tx, ty) = (fx - x0, fy - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let xs = [
            wrap_s.texel(x0, self.width) as usize,
            wrap_s.texel(x0 + 1, self.width) as usize,
        ];
        let w = self.width as usize;
        let rows = [
            wrap_t.texel(y0, self.height) as usize * w,
            wrap_t.texel(y0 + 1, self.height) as usize * w,
        ];
        let taps = self.fetch([rows[0] + xs[0], rows[0] + xs[1], rows[1] + xs[0], rows[1] + xs[1]]);
        let weights = [
            (1.0 - ty) * (1.0 - tx),
            (1.0 - ty) * tx,
            ty * (1.0 - tx),
            ty * tx,
        ];
        // Summed tap by tap in this order: the same bits as the scalar loop.
        let mut out = [0.0f32; 4];
        for (t, w) in taps.iter().zip(weights) {
            for c in 0..4 {
                out[c] += w * t[c];
            }
        }
        out
    }
}
