//! The generator's rule as a check: ink texels that are not part of a
//! horizontal or vertical run. A texel is off-axis when it touches other
//! ink only at a corner ([`crate::corner_contacts`]), or when neither its
//! horizontal nor its vertical run reaches [`crate::MIN_RUN`] texels (an
//! isolated texel or a short staircase step). Motomura's observation
//! (CONVENTIONS.md §6): such texels show their square shape when magnified;
//! runs along a row or column, smoothed by bilinear filtering, do not.

use crate::{corner_contacts, Runs, MIN_RUN};

/// The off-axis ink texels of `runs`, in row order.
pub fn off_axis_texels(runs: &Runs) -> Vec<[u32; 2]> {
    let corners = corner_contacts(runs.ink());
    let w = runs.width as usize;
    (0..runs.line.len())
        .filter(|&i| {
            runs.line[i] != u32::MAX
                && (corners[i] || (runs.h_run[i] < MIN_RUN && runs.v_run[i] < MIN_RUN))
        })
        .map(|i| [(i % w) as u32, (i / w) as u32])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runs::tests::mask;

    #[test]
    fn staircase_and_lone_texels_are_off_axis_and_straight_lines_are_not() {
        let straight = |x: u32, y: u32| {
            (y == 4 && (2..14).contains(&x)) || ((8..10).contains(&x) && (6..14).contains(&y))
        };
        assert!(off_axis_texels(&Runs::analyse(mask(16, 16, straight))).is_empty());
        let stairs = |x: u32, y: u32| {
            straight(x, y) || ((8..12).contains(&y) && x == 12 + (y - 8) % 2) || (x, y) == (0, 15)
        };
        let texels = off_axis_texels(&Runs::analyse(mask(16, 16, stairs)));
        assert!(
            texels.contains(&[12, 8]) && texels.contains(&[13, 9]),
            "{texels:?}"
        );
        assert!(texels.contains(&[0, 15]));
        assert!(!texels.contains(&[5, 4]));
        // A two-texel dash is too short for a run.
        let dash = |x: u32, y: u32| y == 1 && (1..3).contains(&x);
        assert_eq!(
            off_axis_texels(&Runs::analyse(mask(4, 3, dash))),
            vec![[1, 1], [2, 1]]
        );
    }
}
