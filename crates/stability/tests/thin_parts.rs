//! Thin parts: a strand of few sides draws its line `cos(π/N)` thin when an
//! edge faces the side, and a baked plate's line at its rim leans with the
//! averaged normal, from face-on to grazing; each measured against the
//! geometry that explains it.

use cel_stability::thin_parts::{prism_line, tilted_plate};
use std::f32::consts::PI;

#[test]
fn a_strand_of_few_sides_loses_the_share_of_its_line_its_edge_leans_off() {
    for sides in [3u32, 4, 6, 12] {
        for turn in [0.0, PI / sides as f32] {
            let r = prism_line(sides, turn, 128);
            assert!(r.formula_px > 3.9, "{}", r.formula_px);
            assert!(
                (r.measured_px - r.predicted_px).abs() < 0.15,
                "{}: {:.3} px, the geometry says {:.3}",
                r.name,
                r.measured_px,
                r.predicted_px
            );
            // A vertex to the side keeps the formula's width; an edge on
            // three sides loses half of it.
            let share = r.measured_px / r.formula_px;
            if turn == 0.0 {
                assert!(share > 0.98, "{}: {share:.3} of the formula", r.name);
            } else if sides == 3 {
                assert!((share - 0.5).abs() < 0.03, "{}: {share:.3}", r.name);
            }
        }
    }
}

#[test]
fn a_thin_plates_rim_line_follows_its_averaged_normal_to_grazing() {
    for tilt in [0.0, 45.0, 89.0] {
        let r = tilted_plate(tilt, 128);
        assert!(
            (r.top_px - r.predicted_px).abs() < 0.15,
            "tilt {tilt}°: {:.3} px, the geometry says {:.3}",
            r.top_px,
            r.predicted_px
        );
        // Never the formula's width: the corner's normal leans out of every face.
        assert!(
            r.top_px < 0.85 * r.formula_px,
            "tilt {tilt}°: {:.3}",
            r.top_px
        );
        assert!(
            r.top_px > 0.5 * r.formula_px,
            "tilt {tilt}°: {:.3}",
            r.top_px
        );
    }
}
