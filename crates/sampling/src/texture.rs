//! The texture type: a size, texels stored as decoded ([`Texels`]), and
//! whether the colour channels are sRGB-coded. Lookups return linear RGBA.
//! The texels sit behind an `Arc`, so one decoded image serves every
//! material and role that uses it (a colour view and a data view share them).

use std::sync::Arc;

use glam::Vec4;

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
    /// 8-bit codes to linear values: the colour channels' table (the sRGB
    /// curve or `code / 255`) and the data table, held here so that a
    /// lookup does not go through the tables' one-time initialisation.
    tables: (&'static [f32; 256], &'static [f32; 256]),
}

/// The four texels and weights of one bilinear lookup: worked out once for
/// a UV, and read from every texture of that size and those wrap modes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Taps {
    size: (u32, u32),
    at: [usize; 4],
    weights: [f32; 4],
}

/// The linear texels of the last bilinear lookup of one texture. A
/// magnified texture is read at the same four texels by many neighbouring
/// samples; [`Texture::filter_cached`] decodes them once for all of those.
#[derive(Debug, Clone, Copy, Default)]
pub struct TexelCache {
    /// The texture (its address) and the texels the cached values are of.
    key: Option<(usize, [usize; 4])>,
    texels: [[f32; 4]; 4],
}

/// `(⌊v⌋ as i64, v − ⌊v⌋)` without the library call that `f32::floor` is on
/// baseline x86-64, with the same bits: below 2²³ in magnitude the
/// truncation is exact; above it every `f32` is an integer.
#[inline(always)]
fn floor_split(v: f32) -> (i64, f32) {
    if v.abs() >= 8_388_608.0 {
        // `v − ⌊v⌋` is 0 there, and NaN for an infinity, as the library gives.
        let fraction = if v.is_finite() { 0.0 } else { f32::NAN };
        return (v as i64, fraction);
    }
    let t = v as i64;
    let t = if (t as f32) > v { t - 1 } else { t };
    (t, v - t as f32)
}

fn tables(srgb: bool) -> (&'static [f32; 256], &'static [f32; 256]) {
    let data = unorm8_linear();
    (if srgb { unorm8_srgb() } else { data }, data)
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
            tables: tables(srgb),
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
    pub fn from_rgba16_vec(width: u32, height: u32, rgba: Vec<u16>, srgb: bool) -> Option<Texture> {
        Texture::sized(width, height, Texels::Unorm16(rgba), srgb)
    }

    /// The same texels read with (or without) the sRGB curve on the colour
    /// channels; shares the storage. Linear `f32` texels ignore the flag.
    pub fn with_srgb(&self, srgb: bool) -> Texture {
        Texture {
            srgb,
            tables: tables(srgb),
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

    /// Linear texels at row-major indices `at`, decoded in one pass (the
    /// storage is matched once for all of them).
    #[inline]
    fn fetch<const N: usize>(&self, at: [usize; N]) -> [[f32; 4]; N] {
        let mut out = [[0.0; 4]; N];
        match &*self.texels {
            Texels::Float(t) => {
                for (o, &i) in out.iter_mut().zip(&at) {
                    *o = t[i];
                }
            }
            Texels::Unorm8(t) => {
                let (colour, data) = self.tables;
                for (o, &i) in out.iter_mut().zip(&at) {
                    let p: &[u8; 4] = t[4 * i..4 * i + 4].try_into().expect("four codes");
                    *o = [
                        colour[p[0] as usize],
                        colour[p[1] as usize],
                        colour[p[2] as usize],
                        data[p[3] as usize],
                    ];
                }
            }
            Texels::Unorm16(t) => {
                let srgb = self.srgb.then(unorm16_srgb);
                let data = |c: u16| c as f32 / 65535.0;
                let colour = |c: u16| match srgb {
                    Some(table) => table[c as usize],
                    None => data(c),
                };
                for (o, &i) in out.iter_mut().zip(&at) {
                    let p = &t[4 * i..4 * i + 4];
                    *o = [colour(p[0]), colour(p[1]), colour(p[2]), data(p[3])];
                }
            }
        }
        out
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
        self.filter(&self.taps(uv, wrap_s, wrap_t))
    }

    /// The taps of a bilinear lookup at `uv`, for this texture or any other
    /// of its size ([`Texture::filter`]). Always inlined: a renderer works
    /// out the taps of several samples side by side.
    #[inline(always)]
    pub fn taps(&self, uv: [f32; 2], wrap_s: Wrap, wrap_t: Wrap) -> Taps {
        let (x0, tx) = floor_split(uv[0] * self.width as f32 - 0.5);
        let (y0, ty) = floor_split(uv[1] * self.height as f32 - 0.5);
        let xs = [
            wrap_s.texel(x0, self.width) as usize,
            wrap_s.texel(x0 + 1, self.width) as usize,
        ];
        let w = self.width as usize;
        let rows = [
            wrap_t.texel(y0, self.height) as usize * w,
            wrap_t.texel(y0 + 1, self.height) as usize * w,
        ];
        Taps {
            size: (self.width, self.height),
            at: [
                rows[0] + xs[0],
                rows[0] + xs[1],
                rows[1] + xs[0],
                rows[1] + xs[1],
            ],
            weights: [
                (1.0 - ty) * (1.0 - tx),
                (1.0 - ty) * tx,
                ty * (1.0 - tx),
                ty * tx,
            ],
        }
    }

    /// The bilinear lookup of `taps`, which must come from a texture of
    /// this size.
    #[inline]
    pub fn filter(&self, taps: &Taps) -> [f32; 4] {
        assert_eq!(taps.size, (self.width, self.height), "taps of another size");
        weigh(&self.fetch(taps.at), taps)
    }

    /// [`Texture::filter`], with the four texels taken from `cache` where
    /// its last lookup read the same ones of this texture (the same bits:
    /// only the decoding is saved).
    #[inline]
    pub fn filter_cached(&self, taps: &Taps, cache: &mut TexelCache) -> [f32; 4] {
        assert_eq!(taps.size, (self.width, self.height), "taps of another size");
        let key = Some((self as *const Texture as usize, taps.at));
        if cache.key != key {
            cache.texels = self.fetch(taps.at);
            cache.key = key;
        }
        weigh(&cache.texels, taps)
    }
}

/// The bilinear mean of four texels with the weights of `taps`: four
/// channels at once, summed tap by tap in this order (the same bits as a
/// scalar loop over the channels).
#[inline]
fn weigh(texels: &[[f32; 4]; 4], taps: &Taps) -> [f32; 4] {
    let mut out = Vec4::ZERO;
    for (t, w) in texels.iter().zip(taps.weights) {
        out += Vec4::from_array(*t) * w;
    }
    out.to_array()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_split_floor_is_floor() {
        let mut v = -70_000.0f32;
        while v < 70_000.0 {
            for x in [v, v + 0.5, -v - 0.25, f32::from_bits(v.to_bits() + 1)] {
                let (i, f) = floor_split(x);
                assert_eq!((i, f), (x.floor() as i64, x - x.floor()), "{x}");
            }
            v += 13.37;
        }
        for x in [1e20f32, -1e20, 8_388_608.5, -0.0, 0.99999994, -1e-30] {
            let (i, f) = floor_split(x);
            assert_eq!((i, f), (x.floor() as i64, x - x.floor()), "{x}");
        }
        let (i, f) = floor_split(f32::NAN);
        assert_eq!(i, f32::NAN.floor() as i64);
        assert!(f.is_nan());
    }

    #[test]
    fn taps_of_one_texture_read_another_of_its_size() {
        let a = Texture::from_fn(4, 4, |x, y| [x as f32, y as f32, 0.0, 1.0]);
        let b = Texture::from_rgba8(4, 4, &[200; 64], true).unwrap();
        let uv = [0.3, 0.8];
        let taps = a.taps(uv, Wrap::Repeat, Wrap::Clamp);
        assert_eq!(a.filter(&taps), a.bilinear(uv, Wrap::Repeat, Wrap::Clamp));
        assert_eq!(b.filter(&taps), b.bilinear(uv, Wrap::Repeat, Wrap::Clamp));
    }

    #[test]
    fn cached_lookups_equal_plain_ones_across_texels_and_textures() {
        let a =
            Texture::from_rgba8_vec(5, 3, (0..60).map(|v| (v * 37 % 256) as u8).collect(), true)
                .unwrap();
        // The same storage read as data: a cache of one must not serve the other.
        let b = a.with_srgb(false);
        let mut cache = TexelCache::default();
        let mut reused = 0;
        for k in 0..200 {
            let uv = [(k % 23) as f32 / 37.0, (k % 11) as f32 / 19.0];
            let texture = if k % 3 == 0 { &b } else { &a };
            let taps = texture.taps(uv, Wrap::Repeat, Wrap::Mirror);
            reused += (cache.key == Some((texture as *const Texture as usize, taps.at))) as usize;
            assert_eq!(
                texture.filter_cached(&taps, &mut cache),
                texture.filter(&taps),
                "lookup {k}"
            );
        }
        assert!(reused > 10, "{reused} lookups reused the cache");
    }
}
