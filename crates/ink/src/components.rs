//! 8-connected components of a texel mask (a line is one component of ink
//! texels), by breadth-first flood fill. Components are numbered in the
//! raster order of their first texel, so the numbers do not depend on how
//! the fill walks.

use std::collections::VecDeque;

/// The component of every texel.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Components {
    /// The component of each texel, row-major (`u32::MAX` outside the mask).
    pub labels: Vec<u32>,
    /// How many components there are.
    pub count: u32,
}

/// Labels the 8-connected components of the texels where `mask` is true.
///
/// ```
/// // Two texels touching at a corner are one component; the third is alone.
/// let mask = [true, false, false, false, true, false, false, false, true];
/// let c = cel_ink::label_components(&mask, 3, 3);
/// assert_eq!(c.count, 1);
/// let c = cel_ink::label_components(&[true, false, true], 3, 1);
/// assert_eq!(c.labels, vec![0, u32::MAX, 1]);
/// ```
pub fn label_components(mask: &[bool], width: u32, height: u32) -> Components {
    let (w, h) = (width as usize, height as usize);
    let mut labels = vec![u32::MAX; w * h];
    let mut count = 0;
    let mut queue = VecDeque::new();
    for start in 0..w * h {
        if !mask[start] || labels[start] != u32::MAX {
            continue;
        }
        labels[start] = count;
        queue.push_back(start);
        while let Some(i) = queue.pop_front() {
            let (x, y) = (i % w, i / w);
            for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
                for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                    let j = ny * w + nx;
                    if mask[j] && labels[j] == u32::MAX {
                        labels[j] = count;
                        queue.push_back(j);
                    }
                }
            }
        }
        count += 1;
    }
    Components { labels, count }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_follow_the_first_texel_in_raster_order() {
        // A U shape whose right arm starts on row 0 left of nothing else:
        // one component; a dot lower left that comes after it.
        let rows = ["#..#", "#..#", "####", "....", "#..."];
        let mask: Vec<bool> = rows
            .iter()
            .flat_map(|r| r.chars().map(|c| c == '#'))
            .collect();
        let c = label_components(&mask, 4, 5);
        assert_eq!(c.count, 2);
        assert_eq!(c.labels[3], 0);
        assert_eq!(c.labels[16], 1);
        assert_eq!(c.labels[1], u32::MAX);
    }
}
