//! Minified colour textures: with mipmaps a fine checker far away renders as
//! its mean grey, as an engine shows it; without (a sampler whose
//! `minFilter` is LINEAR) it aliases into noise.

use std::sync::Arc;

use cel_preview::geometry::Geometry;
use cel_preview::materials::BoundTexture;
use cel_preview::{render, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::{MipChain, Texture, Wrap};

/// The spread (max − min) of the red channel over the centre of the frame.
fn spread(mips: bool) -> u8 {
    let profile = Profile::ggxrd();
    let square = cel_preview::shapes::textured_square(1);
    let mut model = Model::from_geometry(Geometry::from_primitives(&[square], &profile));
    let checker = Texture::from_fn(256, 256, |x, y| {
        let v = ((x + y) % 2) as f32;
        [v, v, v, 1.0]
    });
    let mut base = BoundTexture::new(checker, Wrap::Repeat, Wrap::Repeat);
    base.mips = mips.then(|| Arc::new(MipChain::new(&base.texture)));
    model.default_material.base = Some(base);
    let options = RenderOptions {
        width: 40,
        height: 40,
        ssaa: 1,
        outline: OutlineMode::None,
        ..RenderOptions::default()
    };
    let image = render(&model, &profile, &options).unwrap();
    let reds: Vec<u8> = (14..26)
        .flat_map(|y| (14..26).map(move |x| (x, y)))
        .map(|(x, y)| image.pixel(x, y)[0])
        .collect();
    reds.iter().max().unwrap() - reds.iter().min().unwrap()
}

#[test]
fn mipmaps_turn_a_minified_checker_into_its_mean_and_plain_bilinear_aliases() {
    let (with, without) = (spread(true), spread(false));
    assert!(with <= 8, "with mipmaps: spread {with}");
    assert!(without >= 60, "without: spread {without}");
}
