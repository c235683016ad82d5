//! Near-plane clipping and determinism across thread counts, on meshes built in code.

use cel_preview::geometry::Geometry;
use cel_preview::shapes::{bumpy_sphere, tessellated_square};
use cel_preview::{render, DebugView, Image, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_scene::Primitive;

/// A floor running from far in front of the eye to behind it, and a marker
/// above it so the bounds are centred at eye height.
fn floor_through_the_eye() -> Model {
    let mut floor = Primitive::from_positions(vec![
        [-10.0, -0.5, -10.0],
        [10.0, -0.5, -10.0],
        [10.0, -0.5, 10.0],
        [-10.0, -0.5, 10.0],
    ]);
    floor.indices = Some(vec![0, 2, 1, 0, 3, 2]);
    floor.normals = Some(vec![[0.0, 1.0, 0.0]; 4]);
    let mut marker = Primitive::from_positions(vec![
        [0.0, 0.5, -10.0],
        [0.01, 0.5, -10.0],
        [0.0, 0.51, -10.0],
    ]);
    marker.normals = Some(vec![[0.0, 0.0, 1.0]; 3]);
    let profile = Profile::ggxrd();
    let mut model = Model::from_geometry(Geometry::from_primitives(&[floor, marker], &profile));
    model.default_material.double_sided = true;
    model
}

#[test]
fn a_floor_crossing_the_near_plane_is_clipped_not_flipped() {
    let model = floor_through_the_eye();
    let mut options = RenderOptions {
        width: 128,
        height: 128,
        ssaa: 1,
        outline: OutlineMode::None,
        background: [0.0, 0.0, 0.0, 0.0],
        ..RenderOptions::default()
    };
    // The eye at z = 2 on the floor's centre line: the floor's near corners are behind it.
    options.camera.distance = Some(2.0);
    let image = render(&model, &Profile::ggxrd(), &options).unwrap();
    let covered = |y: u32| (0..128).filter(|&x| image.pixel(x, y)[3] == 255).count();
    // Above the horizon (row 64) nothing of the floor shows; a flipped
    // projection of the corners behind the eye would paint there.
    for y in 0..60 {
        assert_eq!(covered(y), 0, "row {y} above the horizon is covered");
    }
    // The far edge is 12 units away: the floor fills every row from just below the horizon down.
    for y in 80..128 {
        assert_eq!(
            covered(y),
            128,
            "row {y} below the horizon is not fully covered"
        );
    }
}

fn in_pool(threads: usize, f: impl FnOnce() -> Image + Send) -> Image {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn output_bytes_do_not_depend_on_the_thread_count() {
    let profile = Profile::ggxrd();
    let sphere = bumpy_sphere(60, 31, 0.04);
    let square = tessellated_square(9);
    let model = Model::from_geometry(Geometry::from_primitives(&[sphere, square], &profile));
    for (outline, debug) in [
        (OutlineMode::Hull, None),
        (OutlineMode::Post, None),
        (OutlineMode::Hull, Some(DebugView::OutlineWidth)),
    ] {
        let options = RenderOptions {
            width: 160,
            height: 120,
            ssaa: 4,
            outline,
            debug,
            ..RenderOptions::default()
        };
        let one = in_pool(1, || render(&model, &profile, &options).unwrap());
        for threads in [2, 3, 5] {
            let many = in_pool(threads, || render(&model, &profile, &options).unwrap());
            assert!(
                one == many,
                "{outline:?} {debug:?}: {threads} threads differ from 1"
            );
        }
        assert_eq!(one.to_png().unwrap(), one.clone().to_png().unwrap());
    }
}

#[test]
fn supersampling_softens_the_silhouette() {
    let profile = Profile::ggxrd();
    let model = Model::from_geometry(Geometry::from_primitives(
        &[bumpy_sphere(40, 21, 0.0)],
        &profile,
    ));
    let grey_levels = |ssaa: u32| {
        let options = RenderOptions {
            width: 64,
            height: 64,
            ssaa,
            outline: OutlineMode::None,
            background: [0.0, 0.0, 0.0, 0.0],
            ..RenderOptions::default()
        };
        let image = render(&model, &profile, &options).unwrap();
        let mut alphas: Vec<u8> = (0..64 * 64)
            .map(|i| image.pixel(i % 64, i / 64)[3])
            .collect();
        alphas.sort();
        alphas.dedup();
        alphas.len()
    };
    assert_eq!(grey_levels(1), 2, "1 sample: covered or not");
    assert!(grey_levels(4) >= 4 && grey_levels(4) <= 5);
    assert!(grey_levels(16) > 8);
}
