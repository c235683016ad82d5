//! The untextured fast path shades exactly like the general path: the same
//! sphere rendered with no textures, and with 1×1 textures holding the
//! defaults (which forces the general, textured path), gives the same bytes.

use std::sync::Arc;

use cel_preview::geometry::Geometry;
use cel_preview::materials::{BoundTexture, DEFAULT_ILM, DEFAULT_SSS};
use cel_preview::shapes::bumpy_sphere;
use cel_preview::{render, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::{Texture, Wrap};

#[test]
fn untextured_fast_path_equals_the_textured_path_with_default_texels() {
    let profile = Profile::ggxrd();
    let mut sphere = bumpy_sphere(40, 21, 0.04);
    // Vary R so the shadow offset matters.
    for (i, c) in sphere.colors[0].values.iter_mut().enumerate() {
        c[0] = (i % 7) as f32 / 6.0;
    }
    let mut plain = Model::from_geometry(Geometry::from_primitives(&[sphere], &profile));
    plain.default_material.base_factor = [0.9, 0.6, 0.3, 1.0];
    let bound = |v: [f32; 4]| BoundTexture {
        texture: Arc::new(Texture::constant(v)),
        texcoord: 0,
        wrap_s: Wrap::Repeat,
        wrap_t: Wrap::Repeat,
        nearest: false,
    };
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
    let a = render(&plain, &profile, &options).unwrap();
    let b = render(&textured, &profile, &options).unwrap();
    assert!(a == b, "fast and general paths differ");
    // And the picture has both lit and shadowed samples.
    let mut colours: Vec<[u8; 4]> = (0..96 * 96).map(|i| a.pixel(i % 96, i / 96)).collect();
    colours.sort();
    colours.dedup();
    assert!(colours.len() > 4);
}
