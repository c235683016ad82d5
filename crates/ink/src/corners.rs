//! Corner-only contacts: in a 2×2 block, two ink texels on one diagonal
//! with both texels of the other diagonal paper. That is the stair-step of a
//! diagonal line drawn in texels, which shows its squares when magnified
//! (CONVENTIONS.md §6). Both ink texels of every such block are flagged.

use crate::InkMap;

/// One flag per texel, row-major: true for ink that touches other ink only at a corner.
///
/// ```
/// let values = [0.0, 1.0, 1.0, 0.0];
/// let ink = cel_ink::InkMap::from_values(&values, 2, 2);
/// assert_eq!(cel_ink::corner_contacts(&ink), vec![true, false, false, true]);
/// ```
pub fn corner_contacts(ink: &InkMap) -> Vec<bool> {
    let w = ink.width as usize;
    let mut hit = vec![false; ink.as_slice().len()];
    for y in 0..i64::from(ink.height) - 1 {
        for x in 0..i64::from(ink.width) - 1 {
            let a = ink.at(x, y);
            let b = ink.at(x + 1, y);
            let c = ink.at(x, y + 1);
            let d = ink.at(x + 1, y + 1);
            let (xu, yu) = (x as usize, y as usize);
            if a && d && !b && !c {
                hit[yu * w + xu] = true;
                hit[(yu + 1) * w + xu + 1] = true;
            }
            if b && c && !a && !d {
                hit[yu * w + xu + 1] = true;
                hit[(yu + 1) * w + xu] = true;
            }
        }
    }
    hit
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runs::tests::mask;

    fn grid(rows: &[&str]) -> InkMap {
        let (w, h) = (rows[0].len() as u32, rows.len() as u32);
        mask(w, h, |x, y| rows[y as usize].as_bytes()[x as usize] == b'#')
    }

    fn count(hit: &[bool]) -> usize {
        hit.iter().filter(|&&h| h).count()
    }

    #[test]
    fn staircase_is_found_and_straight_runs_are_not() {
        assert_eq!(
            count(&corner_contacts(&grid(&["#...", ".#..", "..#.", "...."]))),
            3
        );
        assert_eq!(
            count(&corner_contacts(&grid(&["....", "####", "..#.", "..#."]))),
            0
        );
    }

    #[test]
    fn anti_diagonal_and_filled_corner() {
        assert_eq!(count(&corner_contacts(&grid(&[".#", "#."]))), 2);
        // An L-shape joins the diagonal through an edge: not corner-only.
        assert_eq!(count(&corner_contacts(&grid(&["##", "#."]))), 0);
        // A single row or column has no 2×2 block.
        assert_eq!(count(&corner_contacts(&grid(&["#.#"]))), 0);
    }
}
