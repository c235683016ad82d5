//! Run analysis of a line mask: for every ink texel, the length of the
//! horizontal and the vertical run of ink through it, and which line
//! (8-connected component of ink texels) it belongs to. A texel of a
//! horizontal line has a long horizontal run, and its vertical run is the
//! line's thickness.

use std::collections::VecDeque;

use crate::LineMask;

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
}

impl Runs {
    /// Analyses `mask`.
    pub fn analyse(mask: &LineMask) -> Self {
        let (w, h) = (mask.width as usize, mask.height as usize);
        let ink: Vec<bool> = mask.values.iter().map(|&v| v < 0.5).collect();
        let mut h_run = vec![0u32; w * h];
        let mut v_run = vec![0u32; w * h];
        for y in 0..h {
            let mut x = 0;
            while x < w {
                if !ink[y * w + x] {
                    x += 1;
                    continue;
                }
                let start = x;
                while x < w && ink[y * w + x] {
                    x += 1;
                }
                h_run[y * w + start..y * w + x].fill((x - start) as u32);
            }
        }
        for x in 0..w {
            let mut y = 0;
            while y < h {
                if !ink[y * w + x] {
                    y += 1;
                    continue;
                }
                let start = y;
                while y < h && ink[y * w + x] {
                    y += 1;
                }
                for yy in start..y {
                    v_run[yy * w + x] = (y - start) as u32;
                }
            }
        }
        let mut line = vec![u32::MAX; w * h];
        let mut lines = 0;
        let mut queue = VecDeque::new();
        for start in 0..w * h {
            if !ink[start] || line[start] != u32::MAX {
                continue;
            }
            line[start] = lines;
            queue.push_back(start);
            while let Some(i) = queue.pop_front() {
                let (x, y) = ((i % w) as i64, (i / w) as i64);
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let (nx, ny) = (x + dx, y + dy);
                        if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                            continue;
                        }
                        let j = ny as usize * w + nx as usize;
                        if ink[j] && line[j] == u32::MAX {
                            line[j] = lines;
                            queue.push_back(j);
                        }
                    }
                }
            }
            lines += 1;
        }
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
            width: mask.width,
            height: mask.height,
            h_run,
            v_run,
            line,
            lines,
            thickness,
        }
    }

    fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.width as usize + x as usize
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
mod tests {
    use super::*;

    #[test]
    fn runs_thickness_and_lines() {
        let mut mask = LineMask::filled(10, 10, 1.0);
        for x in 1..9 {
            mask.set(x, 2, 0.0);
            mask.set(x, 3, 0.0);
        }
        for y in 5..10 {
            mask.set(4, y, 0.0);
        }
        let runs = Runs::analyse(&mask);
        assert_eq!(runs.lines, 2);
        assert_eq!(runs.orientation(3, 2), Some((Orientation::Horizontal, 2)));
        assert_eq!(runs.orientation(4, 7), Some((Orientation::Vertical, 1)));
        assert_eq!(runs.orientation(0, 0), None);
        assert_ne!(runs.line_at(3, 2), runs.line_at(4, 7));
        assert_eq!(runs.thickness, vec![2, 1]);
    }

    #[test]
    fn corners_of_a_box_border_are_junctions() {
        let mut mask = LineMask::filled(20, 20, 1.0);
        for i in 2..18 {
            for t in 0..2 {
                mask.set(i, 2 + t, 0.0);
                mask.set(i, 16 + t, 0.0);
                mask.set(2 + t, i, 0.0);
                mask.set(16 + t, i, 0.0);
            }
        }
        let runs = Runs::analyse(&mask);
        assert_eq!(runs.lines, 1);
        assert_eq!(runs.orientation(2, 2), Some((Orientation::Junction, 2)));
        assert_eq!(runs.orientation(9, 3), Some((Orientation::Horizontal, 2)));
        assert_eq!(runs.orientation(17, 9), Some((Orientation::Vertical, 2)));
    }
}
