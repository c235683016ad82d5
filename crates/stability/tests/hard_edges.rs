//! Split normals at hard edges open the hull at the silhouette's corners;
//! the outline-normal bake closes it (no gap pixel left) at the price of a
//! thinner line where three faces meet (the averaged normal leans out of
//! each face by 1/√3).

use cel_stability::hard_edges::{measure, Side};

#[test]
fn split_normals_leave_gaps_in_the_hull_and_the_bake_leaves_none() {
    for side in Side::ALL {
        let r = measure(side, 128);
        let name = side.name();
        assert!(r.formula_px > 3.9, "{}", r.formula_px);
        assert!(r.band_px > 500, "{name}: band {}", r.band_px);
        assert_eq!(r.gaps_baked, 0, "{name}: gaps after the bake");
        // (gap pixels, and the line's mean width split and baked, px)
        let (gaps, split_width, baked_width) = match side {
            // The side faces' hulls draw the edges; the corners gape.
            Side::Front => (35..55, 3.6..4.0, 2.4..2.8),
            // Back faces seen askew push out by less than w, and part more.
            Side::ThreeQuarter => (75..105, 1.6..2.1, 2.8..3.2),
        };
        assert!(
            gaps.contains(&r.gaps_split),
            "{name}: {} gap pixels",
            r.gaps_split
        );
        for (what, width, bounds) in [
            ("split", r.width_split_px, split_width),
            ("baked", r.width_baked_px, baked_width),
        ] {
            assert!(
                bounds.contains(&width),
                "{name}, {what}: {width:.3} px wide"
            );
        }
        assert!(
            r.lint_split.iter().any(|c| c == "HULL_CRACK"),
            "{:?}",
            r.lint_split
        );
        assert!(
            !r.lint_baked.iter().any(|c| c == "HULL_CRACK"),
            "{:?}",
            r.lint_baked
        );
    }
}
