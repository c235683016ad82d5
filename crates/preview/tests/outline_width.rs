//! The hull's width on screen against the profile formula: a sphere at known
//! distances and fields of view, measured along the centre row. The surface
//! and background render white and the hull black, so each pixel's
//! darkness (decoded to linear) is the fraction of it the outline covers,
//! and the dark sum across the left rim is the width in pixels.

use cel_preview::geometry::Geometry;
use cel_preview::shapes::uv_sphere;
use cel_preview::{render, Lighting, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::srgb_to_linear;

const SIZE: u32 = 400;
const RADIUS: f32 = 0.5;

fn profile() -> Profile {
    let mut p = Profile::ggxrd();
    // A wider base width than the built-in 3 mm, so widths are several pixels.
    p.outline.width = 0.02;
    p
}

/// Measured rim width in pixels for controls (A, G), camera distance and fov.
fn measured(profile: &Profile, a: f32, g: f32, distance: f32, fov_deg: f32) -> f32 {
    let mut sphere = uv_sphere(256, 128, RADIUS);
    sphere.colors[0]
        .values
        .iter_mut()
        .for_each(|v| *v = [1.0, g, 0.0, a]);
    let mut model = Model::from_geometry(Geometry::from_primitives(&[sphere], profile));
    model.default_material.outline_color = [0.0, 0.0, 0.0, 1.0];
    let mut options = RenderOptions {
        width: SIZE,
        height: SIZE,
        ssaa: 16,
        outline: OutlineMode::Hull,
        background: [1.0; 4],
        // Shadow = base · SSS (0.7) · ambient = 1: the surface is white lit or not.
        lighting: Lighting {
            ambient: [1.0 / 0.7; 3],
            ..Lighting::default()
        },
        ..RenderOptions::default()
    };
    options.camera.distance = Some(distance);
    options.camera.fov_deg = fov_deg;
    let image = render(&model, profile, &options).unwrap();
    let y = SIZE / 2;
    (0..SIZE / 2)
        .map(|x| 1.0 - srgb_to_linear(image.pixel(x, y)[0] as f32 / 255.0))
        .sum()
}

/// The formula at the silhouette's view depth (`D − R²/D` for a sphere).
fn expected(profile: &Profile, a: f32, g: f32, distance: f32, fov_deg: f32) -> f32 {
    let depth = distance - RADIUS * RADIUS / distance;
    profile.outline_width_pixels(a, g, depth, fov_deg.to_radians(), SIZE as f32)
}

#[test]
fn hull_width_matches_the_formula_within_half_a_pixel() {
    let p = profile();
    for g in [0.0, 1.0] {
        for (distance, fov) in [(3.0, 30.0), (4.5, 30.0), (3.0, 45.0), (6.0, 20.0)] {
            let m = measured(&p, 0.5, g, distance, fov);
            let e = expected(&p, 0.5, g, distance, fov);
            assert!(
                (m - e).abs() < 0.5,
                "G={g} d={distance} fov={fov}: measured {m:.3} px, formula {e:.3} px"
            );
            assert!(
                e > 2.0,
                "the case must be wide enough to mean something: {e}"
            );
        }
    }
}

#[test]
fn doubling_a_doubles_the_width() {
    let p = profile();
    let one = measured(&p, 0.25, 0.0, 3.0, 30.0);
    let two = measured(&p, 0.5, 0.0, 3.0, 30.0);
    assert!(
        (two - 2.0 * one).abs() < 0.5,
        "A 0.25 → {one:.3} px, A 0.5 → {two:.3} px"
    );
}

#[test]
fn with_g_one_the_width_holds_when_the_distance_doubles() {
    let p = profile();
    let near = measured(&p, 0.5, 1.0, 3.0, 30.0);
    let far = measured(&p, 0.5, 1.0, 6.0, 30.0);
    assert!(
        (near - far).abs() < 0.5,
        "d 3 → {near:.3} px, d 6 → {far:.3} px"
    );
    // And with G = 0 it does not: it about halves.
    let near0 = measured(&p, 0.5, 0.0, 3.0, 30.0);
    let far0 = measured(&p, 0.5, 0.0, 6.0, 30.0);
    assert!(
        far0 < 0.6 * near0,
        "G = 0: d 3 → {near0:.3} px, d 6 → {far0:.3} px"
    );
}
