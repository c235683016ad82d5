//! Which texels of a mask are ink, by [`crate::INK_BELOW`]. Texels outside
//! the texture count as paper (no wrap-around).

/// One flag per texel, row-major, row 0 at the top: true for ink.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InkMap {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    ink: Vec<bool>,
}

impl InkMap {
    /// The ink of `width × height` row-major mask values (1 paper, 0 ink).
    ///
    /// # Panics
    /// When `values` does not hold `width × height` values.
    pub fn from_values(values: &[f32], width: u32, height: u32) -> InkMap {
        assert_eq!(
            values.len(),
            width as usize * height as usize,
            "mask values must match the mask size"
        );
        InkMap {
            width,
            height,
            ink: values.iter().map(|&v| crate::is_ink(v)).collect(),
        }
    }

    /// The flags, row-major.
    pub fn as_slice(&self) -> &[bool] {
        &self.ink
    }

    /// Ink at texel `(x, y)`; false outside the texture.
    pub fn at(&self, x: i64, y: i64) -> bool {
        x >= 0
            && y >= 0
            && x < i64::from(self.width)
            && y < i64::from(self.height)
            && self.ink[y as usize * self.width as usize + x as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_grey_is_paper_and_outside_is_paper() {
        let map = InkMap::from_values(&[0.0, 0.5, 0.499, 1.0], 2, 2);
        assert_eq!(map.as_slice(), &[true, false, true, false]);
        assert!(map.at(0, 0) && map.at(0, 1) && !map.at(1, 0));
        assert!(!map.at(-1, 0) && !map.at(2, 0) && !map.at(0, 2));
    }
}
