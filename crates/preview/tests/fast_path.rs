//! The untextured fast path shades exactly like the general path: the same
//! sphere rendered with no textures, and with 1×1 textures holding the
//! defaults (which forces the general, textured path), gives the same bytes.

use cel_preview::geometry::Geometry;
use cel_preview::materials::{BoundTexture, DEFAULT_ILM, DEFAULT_SSS};
use cel_preview::shapes::bumpy_sphere;
use cel_preview::{render, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::{Texture, Wrap};

/// Renders the sphere both ways and asserts the same bytes; returns the
/// number of distinct colours of the picture.
fn same_both_ways(profile: &Profile, shadow_offset: impl Fn(usize) -> f32) -> usize {
    let mut sphere = bumpy_sphere(40, 21, 0.04);
    for (i, c) in sphere.colors[0].values.iter_mut().enumerate() {
        c[0] = shadow_offset(i);
    }
    let mut plain = Model::from_geometry(Geometry::from_primitives(&[sphere], profile));
    plain.default_material.base_factor = [0.9, 0.6, 0.3, 1.0];
    let bound = |v: [f32; 4]| BoundTexture::new(Texture::constant(v), Wrap::Repeat, Wrap::Repeat);
    let mut textured = plain.clone();
    textured.default_material.ilm = Some(bound(DEFAULT_ILM));
    textured.default_material.sss = Some(bound(DEFAULT_SSS));
    let options = RenderOptions {
        width: 96,
        height: 96,
        ssaa: 4,
        outline: OutlineMode::Hull,
        ..RenderOptions::default()
    };
    let a = render(&plain, profile, &options).unwrap();
    let b = render(&textured, profile, &options).unwrap();
    assert!(a == b, "fast and general paths differ");
    let mut colours: Vec<[u8; 4]> = (0..96 * 96).map(|i| a.pixel(i % 96, i / 96)).collect();
    colours.sort();
    colours.dedup();
    colours.len()
}

#[test]
fn untextured_fast_path_equals_the_textured_path_with_default_texels() {
    for name in Profile::builtin_names() {
        let profile = Profile::builtin(name).unwrap();
        // R varying from vertex to vertex: most triangles need the per-sample test.
        let varied = same_both_ways(&profile, |i| (i % 7) as f32 / 6.0);
        // R constant: most triangles are wholly lit or wholly in shadow and
        // take the one-answer path; the terminator still needs samples.
        let constant = same_both_ways(&profile, |_| 1.0);
        let partial = same_both_ways(&profile, |_| 0.8);
        // R below 0.5 (lit in part under the full-range formula, never under
        // the scaled one), R = 0 (shadow by rule under the additive one) and
        // zeros next to painted values, where a triangle's box of R reaches 0.
        let low = same_both_ways(&profile, |_| 0.3);
        same_both_ways(&profile, |_| 0.0);
        same_both_ways(&profile, |i| if i % 3 == 0 { 0.0 } else { 0.6 });
        // Each picture has lit and shadowed samples, and edges between them.
        for (what, n) in [("varied", varied), ("1.0", constant), ("0.8", partial)] {
            assert!(n > 4, "{name}, R {what}: only {n} colours");
        }
        if name == "ggxrd" {
            assert!(
                low > 4,
                "R 0.3 is lit in part under the full-range formula: {low}"
            );
        }
    }
}
