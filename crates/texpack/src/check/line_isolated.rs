//! Rule `LINE_ISOLATED`: an ink texel with no ink among its eight
//! neighbours (`cel_ink::isolated_texels`), a stray dot that shows its
//! square shape when magnified (CONVENTIONS §6).

use cel_report::Finding;

use super::lines::finding;
use super::{codes, texel_location, ChannelView, Marks};

/// The finding, if the channel holds lines with any isolated ink texel.
pub fn check(view: &ChannelView, marks: &mut Marks) -> Option<Finding> {
    let hit = cel_ink::isolated_texels(view.ink.as_ref()?);
    let location = texel_location(&hit, view.width);
    if location.count == 0 {
        return None;
    }
    marks.set_where(&hit, Marks::ISOLATED);
    Some(finding(
        codes::LINE_ISOLATED,
        view.ch,
        "are isolated ink with no ink around them",
        location,
        "remove the stray texel or extend it into a straight run",
    ))
}

#[cfg(test)]
mod tests {
    use super::super::testing::lines_view;
    use super::*;

    #[test]
    fn lone_texel_at_an_edge_is_isolated_and_a_pair_is_not() {
        let f = check(&lines_view(&["...", "#..", "..."]), &mut Marks::new(3, 3)).unwrap();
        assert_eq!(f.location.unwrap().first[0].texel, Some([0, 1]));
        assert!(check(&lines_view(&["...", "##.", "..."]), &mut Marks::new(3, 3)).is_none());
    }
}
