//! Rule `LINE_THIN`: a line thinner than one texel (`cel_ink::thin_lines`):
//! a line whose texels never reach full ink was drawn narrower than a texel
//! (an anti-aliased hairline) and fades and breaks up under bilinear
//! filtering. Every texel of such a line is reported.

use cel_report::Finding;

use super::lines::finding;
use super::{codes, texel_location, ChannelView, Marks};

/// The finding, if the channel holds lines and any of them is thin.
pub fn check(view: &ChannelView, marks: &mut Marks) -> Option<Finding> {
    // Only a line channel has ink.
    view.ink.as_ref()?;
    let hit = cel_ink::thin_lines(&view.values, view.width, view.height);
    let location = texel_location(&hit, view.width);
    if location.count == 0 {
        return None;
    }
    marks.set_where(&hit, Marks::THIN);
    Some(finding(
        codes::LINE_THIN,
        view.ch,
        "belong to lines that never reach full ink (thinner than one texel)",
        location,
        "draw lines at least one full-ink texel wide, aligned to texel rows or columns",
    ))
}

#[cfg(test)]
mod tests {
    use super::super::testing::lines_view;
    use super::*;

    #[test]
    fn pale_hairline_is_thin_and_a_full_ink_line_with_soft_edges_is_not() {
        // Row 1 is a pale line (0.6): never full ink.
        let f = check(
            &lines_view(&["....", "6666", "...."]),
            &mut Marks::new(4, 3),
        )
        .unwrap();
        assert_eq!(f.location.unwrap().count, 4);
        // The same line at full ink with a grey fringe is fine.
        let view = lines_view(&["7777", "####", "...."]);
        assert!(check(&view, &mut Marks::new(4, 3)).is_none());
    }
}
