//! The B sweep: the overlap line over the wall thins from its inner edge
//! and goes at the B the geometry predicts; the silhouette stays whole.

use cel_stability::z_offset::measure;

#[test]
fn b_removes_the_overlap_line_where_the_geometry_says_and_keeps_the_silhouette() {
    let mut silhouettes = Vec::new();
    for b in [0.0, 0.3, 0.4, 0.45, 0.5, 1.0] {
        let r = measure(b, 96);
        assert!(
            r.formula_px > 2.5,
            "wide enough to measure: {}",
            r.formula_px
        );
        assert!(
            (r.overlap_px - r.predicted_overlap_px).abs() < 0.15,
            "B {b}: the line over the wall is {:.3} px, the geometry says {:.3}",
            r.overlap_px,
            r.predicted_overlap_px
        );
        assert!(
            (r.silhouette_px - r.formula_px).abs() < 0.15,
            "B {b}: the silhouette is {:.3} px, the formula {:.3}",
            r.silhouette_px,
            r.formula_px
        );
        silhouettes.push(r.silhouette_px);
        match b {
            // Whole below the onset, half gone at 0.4, gone from 0.5.
            0.0 | 0.3 => assert!((r.overlap_px - r.silhouette_px).abs() < 0.05),
            0.4 => assert!((0.3..0.5).contains(&(r.overlap_px / r.formula_px))),
            _ if b >= 0.5 => assert!(r.overlap_px < 0.15, "B {b}: {}", r.overlap_px),
            _ => {}
        }
    }
    let spread = silhouettes.iter().cloned().fold(f32::MIN, f32::max)
        - silhouettes.iter().cloned().fold(f32::MAX, f32::min);
    assert!(
        spread < 0.02,
        "the silhouette moved by {spread} px over the sweep"
    );
}
