//! Run analysis of a line mask: for every ink texel, the length of the
//! horizontal and the vertical run of ink through it, and which line
//! (8-connected component of ink texels) it belongs to. A texel of a
//! horizontal line has a long horizontal run, and its vertical run is the
//! line's thickness.

use crate::{label_components, InkMap};

/// How a line runs through a texel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Orientation {
    /// Along `u` (a texel row).
    Horizontal,
    /// Along `v` (a texel column).
    Vertical,
    /// Where a horizontal and a vertical run meet (a corner or crossing):
    /// both runs are longer than the line is thick.
    Junction,
}

/// The most bytes [`Runs::analyse`] holds per texel of the mask: the ink
/// flag and three `u32` per texel kept (both runs and the line label),
/// and while it works a component label per texel, a flag copy and one
/// `u32` per ink texel for the thickness medians.
pub const ANALYSIS_BYTES_PER_TEXEL: u64 = 1 + 3 * 4 + 4 + 1 + 4;

/// Per-texel runs and line labels of a mask.
#[derive(Debug, Clone)]
pub struct Runs {
    /// Width of the mask.
    pub width: u32,
    /// Height of the mask.
    pub height: u32,
    /// Horizontal run length through each texel (0 for paper).
    pub h_run: Vec<u32>,
    /// Vertical run length through each texel (0 for paper).
    pub v_run: Vec<u32>,
    /// Line index of each ink texel (`u32::MAX` for paper).
    pub line: Vec<u32>,
    /// Number of lines.
    pub lines: u32,
    /// Each line's thickness in texels: the median over its texels of the shorter run.
    pub thickness: Vec<u32>,
    ink: InkMap,
}

/// Lengths of the runs of true values along `count` texels starting at
/// `first`, `step` apart, written into `out` at the same places.
fn runs_along(ink: &[bool], first: usize, step: usize, count: usize, out: &mut [u32]) {
    let mut k = 0;
    while k < count {
        if !ink[first + k * step] {
            k += 1;
            continue;
        }
        let start = k;
        while k < count && ink[first + k * step] {
            k += 1;
        }
        for j in start..k {
            out[first + j * step] = (k - start) as u32;
        }
    }
}

impl Runs {
    /// Analyses the ink of a mask.
    pub fn analyse(ink: InkMap) -> Self {
        let (w, h) = (ink.width as usize, ink.height as usize);
        let flags = ink.as_slice();
        let mut h_run = vec![0u32; w * h];
        let mut v_run = vec![0u32; w * h];
        for y in 0..h {
            runs_along(flags, y * w, 1, w, &mut h_run);
        }
        for x in 0..w {
            runs_along(flags, x, w, h, &mut v_run);
        }
        let components = label_components(flags, ink.width, ink.height);
        let (line, lines) = (components.labels, components.count);
        let mut shorter: Vec<Vec<u32>> = vec![Vec::new(); lines as usize];
        for i in 0..w * h {
            if line[i] != u32::MAX {
                shorter[line[i] as usize].push(h_run[i].min(v_run[i]));
            }
        }
        let thickness = shorter
            .into_iter()
            .map(|mut s| {
                s.sort_unstable();
                s[s.len() / 2]
            })
            .collect();
        Runs {
            width: ink.width,
            height: ink.height,
            h_run,
            v_run,
            line,
            lines,
            thickness,
            ink,
        }
    }

    fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.width as usize + x as usize
    }

    /// The ink the runs were measured on.
    pub fn ink(&self) -> &InkMap {
        &self.ink
    }

    /// True for an ink texel.
    pub fn is_ink(&self, x: u32, y: u32) -> bool {
        self.line[self.index(x, y)] != u32::MAX
    }

    /// The line through an ink texel.
    pub fn line_at(&self, x: u32, y: u32) -> Option<u32> {
        let l = self.line[self.index(x, y)];
        (l != u32::MAX).then_some(l)
    }

    /// How the line runs through an ink texel (the longer run; horizontal on
    /// a tie), and its thickness across that direction in texels. Where both
    /// runs are longer than the line's thickness, the texel is a junction,
    /// with the line's thickness.
    pub fn orientation(&self, x: u32, y: u32) -> Option<(Orientation, u32)> {
        let i = self.index(x, y);
        let line = *self.line.get(i).filter(|&&l| l != u32::MAX)?;
        let thickness = self.thickness[line as usize];
        if self.h_run[i].min(self.v_run[i]) > thickness {
            return Some((Orientation::Junction, thickness));
        }
        Some(if self.h_run[i] >= self.v_run[i] {
            (Orientation::Horizontal, self.v_run[i])
        } else {
            (Orientation::Vertical, self.h_run[i])
        })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A `width × height` mask of paper with ink where `inked` says.
    pub fn mask(width: u32, height: u32, inked: impl Fn(u32, u32) -> bool) -> InkMap {
        let values: Vec<f32> = (0..height)
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .map(|(x, y)| if inked(x, y) { 0.0 } else { 1.0 })
            .collect();
        InkMap::from_values(&values, width, height)
    }

    #[test]
    fn runs_thickness_and_lines() {
        let runs = Runs::analyse(mask(10, 10, |x, y| {
            ((1..9).contains(&x) && (2..4).contains(&y)) || (x == 4 && y >= 5)
        }));
        assert_eq!(runs.lines, 2);
        assert_eq!(runs.orientation(3, 2), Some((Orientation::Horizontal, 2)));
        assert_eq!(runs.orientation(4, 7), Some((Orientation::Vertical, 1)));
        assert_eq!(runs.orientation(0, 0), None);
        assert_ne!(runs.line_at(3, 2), runs.line_at(4, 7));
        assert_eq!(runs.thickness, vec![2, 1]);
        assert_eq!(runs.h_run[2 * 10 + 1], 8);
        assert_eq!(runs.v_run[9 * 10 + 4], 5);
    }

    #[test]
    fn corners_of_a_box_border_are_junctions() {
        let band = |i: u32| (2..18).contains(&i);
        let edge = |t: u32| (2..4).contains(&t) || (16..18).contains(&t);
        let runs = Runs::analyse(mask(20, 20, |x, y| {
            (band(x) && edge(y)) || (band(y) && edge(x))
        }));
        assert_eq!(runs.lines, 1);
        assert_eq!(runs.orientation(2, 2), Some((Orientation::Junction, 2)));
        assert_eq!(runs.orientation(9, 3), Some((Orientation::Horizontal, 2)));
        assert_eq!(runs.orientation(17, 9), Some((Orientation::Vertical, 2)));
    }
}
