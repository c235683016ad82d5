//! Rule `LINE_DIAGONAL`: ink texels that touch other ink only at a corner
//! (`cel_ink::corner_contacts`): the stair-step that Motomura lines avoid
//! (CONVENTIONS §6). Both ink texels of each contact are reported.

use cel_report::Finding;

use super::lines::finding;
use super::{codes, texel_location, ChannelView, Marks};

/// The finding, if the channel holds lines with any corner-only contact.
pub fn check(view: &ChannelView, marks: &mut Marks) -> Option<Finding> {
    let hit = cel_ink::corner_contacts(view.ink.as_ref()?);
    let location = texel_location(&hit, view.width);
    if location.count == 0 {
        return None;
    }
    marks.set_where(&hit, Marks::DIAGONAL);
    Some(finding(
        codes::LINE_DIAGONAL,
        view.ch,
        "connect to other ink only diagonally",
        location,
        "draw the line as a horizontal or vertical texel run and bend it with the UV layout",
    ))
}

#[cfg(test)]
mod tests {
    use super::super::testing::lines_view;
    use super::*;

    #[test]
    fn staircase_is_found_and_straight_runs_are_not() {
        let view = lines_view(&["#...", ".#..", "..#.", "...."]);
        let mut marks = Marks::new(4, 4);
        let f = check(&view, &mut marks).unwrap();
        assert_eq!(f.code, "LINE_DIAGONAL");
        assert_eq!(f.location.unwrap().count, 3);
        assert_eq!(marks.count(Marks::DIAGONAL), 3);
        let view = lines_view(&["....", "####", "..#.", "..#."]);
        assert!(check(&view, &mut Marks::new(4, 4)).is_none());
    }
}
