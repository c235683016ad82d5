//! Where methods fail, measured: each test renders a generated scene at the
//! input a method is known to fail on and asserts the value it measures
//! there (docs/ACCURACY.md shows the same numbers), so a regression, or a
//! fix, changes a number here.

use cel_preview::geometry::Geometry;
use cel_preview::shapes::uv_sphere;
use cel_preview::{render, LineFilter, Model, OutlineMode, RenderOptions};

use super::distance_line::{ink_image, middle_column, square_height_px};
use super::outline_width::{expected, measured, profile};

#[test]
fn the_hull_keeps_the_formula_width_from_10_to_90_degrees_of_field_of_view() {
    let p = profile();
    for (fov, distance) in [(10.0, 9.0), (90.0, 1.2)] {
        let m = measured(&p, 0.5, 1.0, distance, fov);
        let e = expected(&p, 0.5, 1.0, distance, fov);
        assert!(e > 2.0, "wide enough to mean something: {e}");
        assert!(
            (m - e).abs() < 0.5,
            "fov {fov}°: measured {m:.3} px, formula {e:.3} px"
        );
    }
}

#[test]
fn a_camera_at_or_inside_the_near_plane_renders_without_failing() {
    let p = profile();
    let model = Model::from_geometry(Geometry::from_primitives(&[uv_sphere(64, 32, 0.5)], &p));
    for distance in [0.5, 0.25, 0.01] {
        let mut options = RenderOptions {
            width: 64,
            height: 64,
            outline: OutlineMode::Hull,
            ..RenderOptions::default()
        };
        options.camera.distance = Some(distance);
        let image = render(&model, &p, &options).unwrap();
        let (w, h) = (image.width, image.height);
        assert_eq!((w, h), (64, 64), "distance {distance}");
    }
}

#[test]
fn at_an_eighth_of_a_pixel_per_texel_each_line_filter_flickers_this_much() {
    // A one-texel ink row of 320 on a square 40 px tall: 0.125 px per texel.
    let rows = 320;
    let px_per_texel = square_height_px() / rows as f32;
    assert!((px_per_texel - 0.125).abs() < 0.01, "{px_per_texel}");
    let flicker = |filter| -> (f32, f32) {
        let inks: Vec<f32> = (0..8)
            .map(|k| {
                let image = ink_image(rows, |y| y == rows / 2, filter, 4, k as f32 / 8.0);
                middle_column(&image).iter().sum()
            })
            .collect();
        let hi = inks.iter().cloned().fold(f32::MIN, f32::max);
        let lo = inks.iter().cloned().fold(f32::MAX, f32::min);
        (hi - lo, inks.iter().sum::<f32>() / 8.0)
    };
    // (filter, the spread of its ink over eight pans and its bounds, px):
    // nearest catches the row at some pans and not at others, and draws it
    // one sample tall when it does; bilinear sees it only near a sample;
    // box mipmaps nearly hold it; area and distance hold it exactly.
    let cases = [
        (LineFilter::Nearest, 0.45..0.55),
        (LineFilter::Bilinear, 0.2..0.3),
        (LineFilter::Mip, 0.01..0.03),
        (LineFilter::Area, 0.0..0.005),
        (LineFilter::Distance, 0.0..0.005),
    ];
    for (filter, bounds) in cases {
        let (spread, mean) = flicker(filter);
        assert!(
            bounds.contains(&spread),
            "{filter:?}: the ink swings by {spread:.4} px over sub-pixel pans, not within {bounds:?}"
        );
        let width_bounds = if filter == LineFilter::Nearest {
            0.15..0.22
        } else {
            0.115..0.135
        };
        assert!(
            width_bounds.contains(&mean),
            "{filter:?}: {mean:.4} px of ink on average, not within {width_bounds:?}"
        );
    }
}
