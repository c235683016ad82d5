//! Rule `LINE_DIAGONAL`: ink texels that touch other ink only at a corner.
//! In every 2×2 block, two ink texels on one diagonal with both texels of the
//! other diagonal not ink is a corner-only contact: the stair-step that
//! Motomura lines avoid (CONVENTIONS §6). Both ink texels are reported.

use cel_report::Finding;

use super::lines::{at, finding};
use super::{codes, texel_location, Marks};

/// The finding, if any corner-only contact exists.
pub fn check(
    ch: char,
    ink: &[bool],
    width: u32,
    height: u32,
    marks: &mut Marks,
) -> Option<Finding> {
    let mut hit = vec![false; ink.len()];
    let w = width as usize;
    for y in 0..i64::from(height) - 1 {
        for x in 0..i64::from(width) - 1 {
            let a = at(ink, width, height, x, y);
            let b = at(ink, width, height, x + 1, y);
            let c = at(ink, width, height, x, y + 1);
            let d = at(ink, width, height, x + 1, y + 1);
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
    let location = texel_location(&hit, width);
    if location.count == 0 {
        return None;
    }
    marks.set_where(&hit, Marks::DIAGONAL);
    Some(finding(
        codes::LINE_DIAGONAL,
        ch,
        "connect to other ink only diagonally",
        location,
        "draw the line as a horizontal or vertical texel run and bend it with the UV layout",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(rows: &[&str]) -> (Vec<bool>, u32, u32) {
        let ink = rows
            .iter()
            .flat_map(|r| r.chars().map(|c| c == '#'))
            .collect();
        (ink, rows[0].len() as u32, rows.len() as u32)
    }

    #[test]
    fn staircase_is_found_and_straight_runs_are_not() {
        let (ink, w, h) = grid(&["#...", ".#..", "..#.", "...."]);
        let f = check('a', &ink, w, h, &mut Marks::new(w, h)).unwrap();
        assert_eq!(f.location.unwrap().count, 3);
        let (ink, w, h) = grid(&["....", "####", "..#.", "..#."]);
        assert!(check('a', &ink, w, h, &mut Marks::new(w, h)).is_none());
    }

    #[test]
    fn anti_diagonal_and_filled_corner() {
        let (ink, w, h) = grid(&[".#", "#."]);
        assert!(check('a', &ink, w, h, &mut Marks::new(w, h)).is_some());
        // An L-shape joins the diagonal through an edge: not corner-only.
        let (ink, w, h) = grid(&["##", "#."]);
        assert!(check('a', &ink, w, h, &mut Marks::new(w, h)).is_none());
    }
}
