//! The hull's width on screen against the profile formula: a sphere at known
//! distances and fields of view, measured along the centre row; spheres at
//! the centre, edges and corners of frames up to 90° wide, measured on rays
//! across their rims; and the profile's pixel clamp. The surface and
//! background render white and the hull black, so each pixel's darkness
//! (decoded to linear) is the fraction of it the outline covers, and the
//! dark sum across a rim is its width in pixels.

use cel_preview::geometry::Geometry;
use cel_preview::shapes::uv_sphere;
use cel_preview::{
    frame_camera, render, Camera, Image, Lighting, Model, OutlineMode, RenderOptions,
};
use cel_profile::Profile;
use cel_sampling::srgb_to_linear;
use cel_scene::Primitive;

const SIZE: u32 = 400;
const RADIUS: f32 = 0.5;

pub(crate) fn profile() -> Profile {
    let mut p = Profile::ggxrd();
    // A wider base width than the built-in 3 mm, so widths are several pixels.
    p.outline.width = 0.02;
    p
}

/// `spheres` rendered white (lit or not) with a black hull at SIZE² and 16
/// samples per pixel, from `distance` with vertical field of view
/// `fov_deg`, over white of alpha `background_alpha`; and the camera.
fn black_hull(
    profile: &Profile,
    spheres: &[Primitive],
    distance: f32,
    fov_deg: f32,
    background_alpha: f32,
) -> (Image, Camera) {
    let mut model = Model::from_geometry(Geometry::from_primitives(spheres, profile));
    model.default_material.outline_color = [0.0, 0.0, 0.0, 1.0];
    let mut options = RenderOptions {
        width: SIZE,
        height: SIZE,
        ssaa: 16,
        outline: OutlineMode::Hull,
        background: [1.0, 1.0, 1.0, background_alpha],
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
    (image, frame_camera(&model, &options).unwrap())
}

/// Measured rim width in pixels for controls (A, G), camera distance and fov.
pub(crate) fn measured(profile: &Profile, a: f32, g: f32, distance: f32, fov_deg: f32) -> f32 {
    let mut sphere = uv_sphere(256, 128, RADIUS);
    sphere.colors[0]
        .values
        .iter_mut()
        .for_each(|v| *v = [1.0, g, 0.0, a]);
    let (image, _) = black_hull(profile, &[sphere], distance, fov_deg, 1.0);
    let y = SIZE / 2;
    (0..SIZE / 2)
        .map(|x| 1.0 - srgb_to_linear(image.pixel(x, y)[0] as f32 / 255.0))
        .sum()
}

/// The formula at the silhouette's view depth (`D − R²/D` for a sphere).
pub(crate) fn expected(profile: &Profile, a: f32, g: f32, distance: f32, fov_deg: f32) -> f32 {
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

/// The hull's darkness at `(x, y)` (pixels), bilinear in linear light
/// between pixel centres, over a transparent background.
fn darkness(image: &Image, x: f32, y: f32) -> f32 {
    let (x, y) = (x - 0.5, y - 0.5);
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let at = |i: f32, j: f32| {
        let last = SIZE as f32 - 1.0;
        let [red, _, _, alpha] = image.pixel(i.clamp(0.0, last) as u32, j.clamp(0.0, last) as u32);
        (1.0 - srgb_to_linear(red as f32 / 255.0)) * alpha as f32 / 255.0
    };
    let top = at(x0, y0) * (1.0 - fx) + at(x0 + 1.0, y0) * fx;
    let bottom = at(x0, y0 + 1.0) * (1.0 - fx) + at(x0 + 1.0, y0 + 1.0) * fx;
    top * (1.0 - fy) + bottom * fy
}

/// The dark integral along a ray of `length` pixels: the rim's width where
/// the ray crosses it along the rim's normal.
fn dark_along(image: &Image, from: [f32; 2], direction: [f32; 2], length: f32) -> f32 {
    const STEP: f32 = 0.05;
    (0..(length / STEP) as u32)
        .map(|k| {
            let s = k as f32 * STEP;
            darkness(
                image,
                from[0] + direction[0] * s,
                from[1] + direction[1] * s,
            ) * STEP
        })
        .sum()
}

/// The centroid of the covered pixels (alpha) in the box of half-side
/// `half` around `around`: the centre of the silhouette there.
fn centroid(image: &Image, around: [f32; 2], half: f32) -> [f32; 2] {
    let (mut sum, mut sx, mut sy) = (0.0f32, 0.0f32, 0.0f32);
    for j in (around[1] - half) as u32..(around[1] + half) as u32 {
        for i in (around[0] - half) as u32..(around[0] + half) as u32 {
            let a = image.pixel(i, j)[3] as f32;
            sum += a;
            sx += a * (i as f32 + 0.5);
            sy += a * (j as f32 + 0.5);
        }
    }
    [sx / sum, sy / sum]
}

/// Spheres 14 px in radius at the centre of the frame, near its left and
/// right edges and near two opposite corners (at 78 % of the half frame,
/// in pairs so the bounds stay centred), with G = 1 and A = 0.5, seen from
/// 3 m with vertical field of view `fov_deg` over a transparent background.
/// Returns the outline widths in pixels measured on rays from each
/// silhouette's centre, outward and inward along the direction from the
/// frame's centre (radial) and across it (tangential): `[centre, edge
/// radial, edge tangential, corner radial, corner tangential]`, each the
/// mean of the rays it names.
fn widths_across_the_frame(profile: &Profile, fov_deg: f32) -> [f32; 5] {
    const DISTANCE: f32 = 3.0;
    // World units per pixel at the distance of the spheres' centres.
    let unit = 2.0 * DISTANCE * (fov_deg.to_radians() * 0.5).tan() / SIZE as f32;
    let reach = 0.78 * 0.5 * SIZE as f32 * unit;
    let centres = [
        [0.0, 0.0],
        [reach, 0.0],
        [-reach, 0.0],
        [reach, reach],
        [-reach, -reach],
    ];
    let spheres: Vec<_> = centres
        .iter()
        .map(|[x, y]| {
            let mut s = uv_sphere(192, 96, 14.0 * unit);
            s.positions.iter_mut().for_each(|p| {
                p[0] += x;
                p[1] += y;
            });
            s.colors[0]
                .values
                .iter_mut()
                .for_each(|v| *v = [1.0, 1.0, 0.0, 0.5]);
            s
        })
        .collect();
    let (image, camera) = black_hull(profile, &spheres, DISTANCE, fov_deg, 0.0);
    const HALF: f32 = 30.0;
    let measured: Vec<[f32; 2]> = centres
        .iter()
        .map(|&[x, y]| {
            let clip = camera.view_projection * glam::Vec4::new(x, y, 0.0, 1.0);
            let projected = [
                (clip.x / clip.w + 1.0) * 0.5 * SIZE as f32,
                (1.0 - clip.y / clip.w) * 0.5 * SIZE as f32,
            ];
            let c = centroid(&image, projected, HALF);
            let (dx, dy) = (c[0] - SIZE as f32 * 0.5, c[1] - SIZE as f32 * 0.5);
            let l = (dx * dx + dy * dy).sqrt();
            let radial = if l < 1.0 {
                [1.0, 0.0]
            } else {
                [dx / l, dy / l]
            };
            let tangent = [-radial[1], radial[0]];
            let both_ways = |d: [f32; 2]| {
                0.5 * (dark_along(&image, c, d, HALF) + dark_along(&image, c, [-d[0], -d[1]], HALF))
            };
            [both_ways(radial), both_ways(tangent)]
        })
        .collect();
    [
        0.5 * (measured[0][0] + measured[0][1]),
        0.5 * (measured[1][0] + measured[2][0]),
        0.5 * (measured[1][1] + measured[2][1]),
        0.5 * (measured[3][0] + measured[4][0]),
        0.5 * (measured[3][1] + measured[4][1]),
    ]
}

#[test]
fn with_g_one_the_width_holds_across_the_frame() {
    // Off the view axis a world step across the view ray shows up to
    // 1/cos θ longer (here 49 % at the corners of the 90° frame); the hull
    // corrects for it, so the rim is the formula's width everywhere.
    let p = profile();
    for fov in [30.0f32, 60.0, 90.0] {
        let formula = p.outline_width_pixels(0.5, 1.0, 3.0, fov.to_radians(), SIZE as f32);
        assert!(formula > 4.0, "wide enough to mean something: {formula}");
        let [centre, rest @ ..] = widths_across_the_frame(&p, fov);
        assert!(
            (centre / formula - 1.0).abs() < 0.05,
            "fov {fov}: centre {centre:.3} px, formula {formula:.3} px"
        );
        let names = [
            "edge radial",
            "edge tangential",
            "corner radial",
            "corner tangential",
        ];
        for (name, width) in names.iter().zip(rest) {
            assert!(
                (width / centre - 1.0).abs() < 0.10,
                "fov {fov}: {name} {width:.3} px against {centre:.3} px at the centre"
            );
        }
    }
}

#[test]
fn the_profile_pixel_clamp_bounds_the_hull_width() {
    let mut p = profile();
    let free = measured(&p, 0.5, 0.0, 3.0, 30.0);
    assert!((4.0..6.0).contains(&free), "{free}");
    for (min_px, max_px, want) in [(None, Some(3.0), 3.0), (Some(8.0), None, 8.0)] {
        p.outline.min_px = min_px;
        p.outline.max_px = max_px;
        let m = measured(&p, 0.5, 0.0, 3.0, 30.0);
        assert!(
            (m - want).abs() < 0.5,
            "min {min_px:?} max {max_px:?}: {m:.3} px, not {want}"
        );
        // The formula the lint reads says the same.
        let e = expected(&p, 0.5, 0.0, 3.0, 30.0);
        assert!((e - want).abs() < 1e-3, "{e}");
    }
    // A bound the width lies within changes nothing.
    p.outline.min_px = Some(1.0);
    p.outline.max_px = Some(20.0);
    assert_eq!(measured(&p, 0.5, 0.0, 3.0, 30.0), free);
}
