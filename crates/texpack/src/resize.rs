//! Resampling one channel to the pack's size, for `--resize FILTER`: the
//! `image` crate's separable filters run on the integer samples, then are
//! clamped back into the plane's depth (Lanczos and Catmull-Rom overshoot).

use image::imageops::{self, FilterType};
use image::{ImageBuffer, Luma};

use crate::Plane;

/// The resampling filters `--resize` accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ResizeFilter {
    /// Nearest texel: keeps values exactly (data masks, line masks).
    Nearest,
    /// Linear (tent) filter.
    Triangle,
    /// Catmull-Rom cubic.
    CatmullRom,
    /// Lanczos with a 3-lobe window.
    Lanczos3,
}

impl ResizeFilter {
    /// Parses `nearest`, `triangle` (or `bilinear`), `catmull-rom` (or `cubic`), `lanczos3`.
    pub fn parse(text: &str) -> Option<ResizeFilter> {
        match text.to_ascii_lowercase().as_str() {
            "nearest" => Some(ResizeFilter::Nearest),
            "triangle" | "bilinear" | "linear" => Some(ResizeFilter::Triangle),
            "catmull-rom" | "cubic" => Some(ResizeFilter::CatmullRom),
            "lanczos3" | "lanczos" => Some(ResizeFilter::Lanczos3),
            _ => None,
        }
    }

    fn filter_type(self) -> FilterType {
        match self {
            ResizeFilter::Nearest => FilterType::Nearest,
            ResizeFilter::Triangle => FilterType::Triangle,
            ResizeFilter::CatmullRom => FilterType::CatmullRom,
            ResizeFilter::Lanczos3 => FilterType::Lanczos3,
        }
    }
}

/// `plane` resampled to `width × height` with `filter`.
///
/// ```
/// use cel_texpack::{resize_plane, Depth, Plane, ResizeFilter};
/// let p = Plane::filled(2, 2, Depth::Eight, 200);
/// let big = resize_plane(&p, 4, 4, ResizeFilter::Lanczos3);
/// assert_eq!((big.width, big.height), (4, 4));
/// assert!(big.values.iter().all(|&v| v == 200));
/// ```
pub fn resize_plane(plane: &Plane, width: u32, height: u32, filter: ResizeFilter) -> Plane {
    if plane.width == width && plane.height == height {
        return plane.clone();
    }
    let buffer: ImageBuffer<Luma<u16>, Vec<u16>> =
        ImageBuffer::from_raw(plane.width, plane.height, plane.values.clone())
            .expect("a plane holds width × height samples");
    let resized = imageops::resize(&buffer, width, height, filter.filter_type());
    let max = plane.depth.max();
    Plane {
        width,
        height,
        depth: plane.depth,
        values: resized.into_raw().into_iter().map(|v| v.min(max)).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Depth;

    #[test]
    fn lanczos_overshoot_stays_within_eight_bits() {
        let p = Plane {
            width: 4,
            height: 1,
            depth: Depth::Eight,
            values: vec![0, 0, 255, 255],
        };
        let big = resize_plane(&p, 16, 1, ResizeFilter::Lanczos3);
        assert!(big.values.iter().all(|&v| v <= 255));
        assert!(big.values.contains(&255));
    }

    #[test]
    fn nearest_keeps_only_existing_values() {
        let p = Plane {
            width: 2,
            height: 1,
            depth: Depth::Eight,
            values: vec![3, 250],
        };
        let big = resize_plane(&p, 6, 3, ResizeFilter::Nearest);
        assert!(big.values.iter().all(|&v| v == 3 || v == 250));
    }
}
