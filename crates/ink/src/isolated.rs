//! Isolated ink: an ink texel with no ink among its eight neighbours, a
//! stray dot that shows its square shape when magnified (CONVENTIONS.md §6).

use crate::InkMap;

/// One flag per texel, row-major: true for ink with no ink around it.
///
/// ```
/// let values = [0.0, 1.0, 1.0, 1.0, 1.0, 0.0];
/// let ink = cel_ink::InkMap::from_values(&values, 3, 2);
/// assert_eq!(cel_ink::isolated_texels(&ink), vec![true, false, false, false, false, true]);
/// ```
pub fn isolated_texels(ink: &InkMap) -> Vec<bool> {
    let w = ink.width as usize;
    (0..ink.as_slice().len())
        .map(|i| {
            let (x, y) = ((i % w) as i64, (i / w) as i64);
            ink.as_slice()[i]
                && !(-1..=1)
                    .any(|dy| (-1..=1).any(|dx| (dx, dy) != (0, 0) && ink.at(x + dx, y + dy)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runs::tests::mask;

    #[test]
    fn lone_texel_at_an_edge_is_isolated_and_a_pair_is_not() {
        let hit = isolated_texels(&mask(3, 3, |x, y| (x, y) == (0, 1)));
        assert_eq!(hit.iter().position(|&h| h), Some(3));
        let pair = mask(3, 3, |x, y| y == 1 && x < 2);
        assert!(!isolated_texels(&pair).contains(&true));
    }
}
