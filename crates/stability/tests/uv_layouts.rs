//! Line layouts: what `lines check` reports and what the render shows.

use cel_preview::LineFilter;
use cel_stability::uv_layouts::{diagonal, flipped_island, fold, seam};

fn codes(check: &[(String, Option<u64>)]) -> Vec<&str> {
    check.iter().map(|(c, _)| c.as_str()).collect()
}

#[test]
fn painted_diagonal_ink_beads_where_a_mapped_row_stays_even() {
    // (painted, filter, width variation along the line)
    let cases = [
        (true, LineFilter::Nearest, 0.50..0.60),
        (true, LineFilter::Bilinear, 0.15..0.25),
        // The distance line draws each lone texel as a sharp square: as nearest.
        (true, LineFilter::Distance, 0.50..0.60),
        (false, LineFilter::Bilinear, 0.0..0.01),
        (false, LineFilter::Distance, 0.0..0.02),
    ];
    for (painted, filter, variation) in cases {
        let r = diagonal(painted, filter, 128);
        assert!(
            variation.contains(&r.width_variation),
            "{}: the width varies by {:.3} of its mean",
            r.name,
            r.width_variation
        );
        // Either way the line keeps its ink: a texel's area along the diagonal
        // (4/√2 px) painted, a texel's width (4 px) mapped.
        let width = if painted { 4.0 / 2f32.sqrt() } else { 4.0 };
        assert!(
            (r.width_px - width).abs() < 0.1,
            "{}: {:.3} px",
            r.name,
            r.width_px
        );
        assert!(
            r.staircase_px < 0.05,
            "{}: staircase {:.3}",
            r.name,
            r.staircase_px
        );
        if painted {
            assert_eq!(r.check, [("LINE_DIAGONAL".to_string(), Some(32))]);
        } else {
            assert!(r.check.is_empty(), "{:?}", r.check);
        }
    }
}

#[test]
fn a_line_stopping_short_of_the_seam_shows_a_gap_of_both_stops() {
    let stops = seam(true, 128);
    assert_eq!(stops.check, [("LINE_STOPS_AT_SEAM".to_string(), Some(2))]);
    assert!(
        (stops.gap_px - stops.two_texels_px).abs() < 0.5,
        "a gap of {:.2} px, two texels are {:.2} px",
        stops.gap_px,
        stops.two_texels_px
    );
    let across = seam(false, 128);
    assert!(across.check.is_empty(), "{:?}", across.check);
    assert_eq!(across.gap_px, 0.0);
}

#[test]
fn a_uv_fold_draws_its_line_three_times_and_a_mirrored_island_mirrors_it() {
    let folded = fold(true, 64);
    assert_eq!(codes(&folded.check), ["LINE_UV_FLIPPED"]);
    assert_eq!(folded.check[0].1, Some(8), "the middle third's triangles");
    assert_eq!(folded.lines_seen, 3, "{:?}", folded.positions);
    let flat = fold(false, 64);
    assert!(flat.check.is_empty(), "{:?}", flat.check);
    assert_eq!(flat.lines_seen, 1, "{:?}", flat.positions);
    // A mirrored island is a layout of its own: nothing to report, and the
    // line a quarter of the way across shows three quarters of the way.
    let mirrored = flipped_island(true, 64);
    assert!(mirrored.check.is_empty(), "{:?}", mirrored.check);
    let [a, b] = mirrored.positions[..] else {
        panic!("{:?}", mirrored.positions)
    };
    assert!(
        (a - 0.266).abs() < 0.03 && (b - 0.734).abs() < 0.03,
        "{a} {b}"
    );
    let plain = flipped_island(false, 64);
    assert!(
        (plain.positions[1] - 0.266).abs() < 0.03,
        "{:?}",
        plain.positions
    );
}
