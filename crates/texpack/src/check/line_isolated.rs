//! Rule `LINE_ISOLATED`: an ink texel with no ink among its eight
//! neighbours, a stray dot that shows its square shape when magnified
//! (CONVENTIONS §6).

use cel_report::Finding;

use super::lines::{at, finding};
use super::{codes, texel_location, Marks};

/// The finding, if any isolated ink texel exists.
pub fn check(
    ch: char,
    ink: &[bool],
    width: u32,
    height: u32,
    marks: &mut Marks,
) -> Option<Finding> {
    let hit: Vec<bool> = (0..ink.len())
        .map(|i| {
            let (x, y) = ((i % width as usize) as i64, (i / width as usize) as i64);
            ink[i]
                && !(-1..=1).any(|dy| {
                    (-1..=1).any(|dx| (dx, dy) != (0, 0) && at(ink, width, height, x + dx, y + dy))
                })
        })
        .collect();
    let location = texel_location(&hit, width);
    if location.count == 0 {
        return None;
    }
    marks.set_where(&hit, Marks::ISOLATED);
    Some(finding(
        codes::LINE_ISOLATED,
        ch,
        "are isolated ink with no ink around them",
        location,
        "remove the stray texel or extend it into a straight run",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lone_texel_at_an_edge_is_isolated_and_a_pair_is_not() {
        let mut ink = vec![false; 9];
        ink[3] = true; // (0, 1)
        let f = check('a', &ink, 3, 3, &mut Marks::new(3, 3)).unwrap();
        assert_eq!(f.location.unwrap().first[0].texel, Some([0, 1]));
        ink[4] = true;
        assert!(check('a', &ink, 3, 3, &mut Marks::new(3, 3)).is_none());
    }
}
