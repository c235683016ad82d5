//! The distance-field line (`--line-filter distance`) through the renderer:
//! a square facing the camera carries one Motomura ink row in its ilm.A,
//! and the ink each pixel shows is read back from the frame (against the
//! same frame with paper and with ink everywhere, so shading cancels out).
//! Magnified, the line's edge rises within about a pixel where bilinear
//! smears it over the texel; minified, the line's ink in a column of pixels
//! stays the same under sub-pixel pans where bilinear's comes and goes; at
//! both, the line is as wide on screen as its texels are.

use cel_preview::geometry::Geometry;
use cel_preview::materials::BoundTexture;
use cel_preview::{render, LineFilter, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::{srgb_to_linear, MipChain, Texture, Wrap};
use std::sync::Arc;

/// Frame size in pixels.
const SIZE: u32 = 64;

/// A square facing the camera whose ilm is `size` texels tall with ink in
/// the rows `ink(y)` says.
fn square(size: u32, ink: impl Fn(u32) -> bool) -> Model {
    let profile = Profile::ggxrd();
    let square = cel_preview::shapes::textured_square(1);
    let mut model = Model::from_geometry(Geometry::from_primitives(&[square], &profile));
    let ilm = Texture::from_fn(size, size, |_, y| {
        [0.0, 0.5, 0.0, if ink(y) { 0.0 } else { 1.0 }]
    });
    // With box mipmaps, for `--line-filter mip`; the other filters ignore them.
    let mut bound = BoundTexture::new(ilm, Wrap::Clamp, Wrap::Clamp);
    bound.mips = Some(Arc::new(MipChain::new(&bound.texture)));
    model.default_material.ilm = Some(bound);
    model
}

fn red(model: &Model, options: &RenderOptions) -> Vec<f32> {
    let image = render(model, &Profile::ggxrd(), options).unwrap();
    (0..SIZE * SIZE)
        .map(|i| srgb_to_linear(image.pixel(i % SIZE, i / SIZE)[0] as f32 / 255.0))
        .collect()
}

/// Per pixel, the share of ink the frame shows (0 paper, 1 ink), for an
/// ilm of `size` rows with ink where `ink` says.
pub(crate) fn ink_image(
    size: u32,
    ink: impl Fn(u32) -> bool,
    filter: LineFilter,
    ssaa: u32,
    shift: f32,
) -> Vec<f32> {
    let options = RenderOptions {
        width: SIZE,
        height: SIZE,
        ssaa,
        outline: OutlineMode::None,
        line_filter: filter,
        pixel_shift: [0.0, shift],
        ..RenderOptions::default()
    };
    let paper = red(&square(size, |_| false), &options);
    let full = red(&square(size, |_| true), &options);
    let frame = red(&square(size, ink), &options);
    cel_preview::inner_lines::ink_coverage(&frame, &paper, &full)
}

/// The column of pixels through the middle of the frame.
pub(crate) fn middle_column(image: &[f32]) -> Vec<f32> {
    (0..SIZE)
        .map(|y| image[(y * SIZE + SIZE / 2) as usize])
        .collect()
}

/// Pixels the square spans down the middle column: its texel density is
/// this over the texture's size.
pub(crate) fn square_height_px() -> f32 {
    let all = ink_image(4, |_| true, LineFilter::Nearest, 4, 0.0);
    middle_column(&all).iter().sum()
}

/// Rise of the ink from 10 % to 90 % of its peak along `column`, on the
/// line's upper edge (pixels, linear between pixel centres).
fn rise_px(column: &[f32]) -> f32 {
    let peak = column.iter().cloned().fold(0.0, f32::max);
    let top = column.iter().position(|&v| v >= peak * 0.999).unwrap();
    let cross = |level: f32| -> f32 {
        let level = level * peak;
        let i = (1..=top).rev().find(|&i| column[i - 1] < level).unwrap();
        let (a, b) = (column[i - 1], column[i]);
        (i - 1) as f32 + (level - a) / (b - a)
    };
    cross(0.9) - cross(0.1)
}

#[test]
fn magnified_the_distance_line_is_sharp_and_as_wide_as_its_texel() {
    // An 8-row ilm with ink in row 3: about 5 pixels per texel.
    let px_per_texel = square_height_px() / 8.0;
    assert!((4.0..8.0).contains(&px_per_texel), "{px_per_texel}");
    let column = |filter| middle_column(&ink_image(8, |y| y == 3, filter, 4, 0.0));
    let (distance, bilinear) = (column(LineFilter::Distance), column(LineFilter::Bilinear));
    let (sharp, soft) = (rise_px(&distance), rise_px(&bilinear));
    assert!(sharp < 1.0, "distance rise {sharp} px");
    assert!(soft > 0.6 * px_per_texel, "bilinear rise {soft} px");
    let width: f32 = distance.iter().sum();
    assert!(
        (width - px_per_texel).abs() < 0.1,
        "distance width {width} px against {px_per_texel}"
    );
    let peak = distance.iter().cloned().fold(0.0, f32::max);
    assert!(peak > 0.99, "full ink inside the line: {peak}");
}

#[test]
fn minified_the_distance_line_keeps_its_ink_under_sub_pixel_pans() {
    // A 256-row ilm with ink in row 128: about a fifth of a pixel per texel.
    let px_per_texel = square_height_px() / 256.0;
    assert!((0.1..0.3).contains(&px_per_texel), "{px_per_texel}");
    // The line's ink down the middle column, at eight pans of an eighth of a pixel.
    let inks = |filter, ssaa| -> Vec<f32> {
        (0..8)
            .map(|k| {
                let image = ink_image(256, |y| y == 128, filter, ssaa, k as f32 / 8.0);
                middle_column(&image).iter().sum()
            })
            .collect()
    };
    let spread = |v: &[f32]| {
        v.iter().cloned().fold(f32::MIN, f32::max) - v.iter().cloned().fold(f32::MAX, f32::min)
    };
    for ssaa in [1, 4] {
        let distance = inks(LineFilter::Distance, ssaa);
        let bilinear = inks(LineFilter::Bilinear, ssaa);
        assert!(
            spread(&distance) < 0.03,
            "{ssaa}×: distance ink {distance:?}"
        );
        assert!(
            spread(&bilinear) > 0.1,
            "{ssaa}×: bilinear ink {bilinear:?}"
        );
        let mean = distance.iter().sum::<f32>() / 8.0;
        assert!(
            (mean - px_per_texel).abs() < 0.03,
            "{ssaa}×: distance width {mean} px against {px_per_texel}"
        );
    }
}
