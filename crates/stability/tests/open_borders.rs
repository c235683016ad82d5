//! Cards and single-sided strands: the hull draws no line round an open
//! border (and fills a one-sided card seen from behind), and
//! `OUTLINE_OPEN_BORDER` gives the border's whole length; a thin closed
//! plate keeps its line and the rule is quiet.

use cel_stability::open_borders::{measure, Case};

#[test]
fn open_borders_draw_no_line_and_the_lint_gives_their_length() {
    for case in Case::ALL {
        let r = measure(case, 128);
        let name = case.name();
        assert!(r.formula_px > 3.9, "{}", r.formula_px);
        // (line outside the part, px; share of the part inked; border length)
        let (line, fill, border) = match case {
            Case::ThinPlate => (2.4..2.8, 0.0..0.01, None),
            // The moved copy lies farther away, so it fills a little less than the card.
            Case::CardBack => (0.0..0.02, 0.95..0.99, Some(4.0)),
            Case::Strand => (0.0..0.02, 0.0..0.01, Some(2.0 * 1.0 + 2.0 * 0.08)),
            _ => (0.0..0.02, 0.0..0.01, Some(4.0)),
        };
        assert!(
            line.contains(&r.line_px),
            "{name}: a line {:.3} px wide",
            r.line_px
        );
        assert!(fill.contains(&r.fill), "{name}: {:.3} of it inked", r.fill);
        match (border, r.open_border) {
            (Some(want), Some((edges, length))) => {
                assert!(
                    (length / want - 1.0).abs() < 0.01,
                    "{name}: border {length} long"
                );
                assert!(edges >= 16, "{name}: {edges} edges");
            }
            (None, None) => {}
            (want, got) => panic!("{name}: OUTLINE_OPEN_BORDER {got:?}, expected {want:?}"),
        }
    }
}
