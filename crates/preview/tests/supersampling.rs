//! Supersampling filters each texture once: a frame of N×N pixels at 4×4
//! samples each and the frame of 4N×4N pixels at one sample each, box-
//! downsampled in linear light, shade the same sample positions, so with
//! per-sample texture footprints they agree (a footprint of a whole pixel
//! at every sample would blur textures and lines a second time). Checked
//! for mip-mapped colour textures and for the area line filter, on a scene
//! made here and on real models.

use std::path::Path;

use cel_preview::{render, Image, LineFilter, Model, OutlineMode, RenderOptions};
use cel_profile::Profile;
use cel_sampling::{linear_to_srgb, srgb_to_linear};
use cel_scene::{new_asset_document, NewAsset, NewMaterial, NewMesh, NewTexture, Scene};
use cel_testassets::assets_or_skip;

/// Most levels (of 255) a channel may differ by on the pixels that agree.
const LEVELS: u8 = 2;
/// Share of pixels that must agree.
const AGREEING: f64 = 0.999;

/// `image` (sides a multiple of `factor`) box-filtered down by `factor` in
/// linear light, colour weighted by alpha, as the renderer's resolve does.
fn downsample(image: &Image, factor: u32) -> Image {
    let (w, h) = (image.width / factor, image.height / factor);
    let mut rgba = Vec::with_capacity((w * h * 4) as usize);
    for y in 0..h {
        for x in 0..w {
            let mut acc = [0.0f32; 4];
            for sy in 0..factor {
                for sx in 0..factor {
                    let p = image.pixel(x * factor + sx, y * factor + sy);
                    let alpha = p[3] as f32 / 255.0;
                    for c in 0..3 {
                        acc[c] += srgb_to_linear(p[c] as f32 / 255.0) * alpha;
                    }
                    acc[3] += alpha;
                }
            }
            let alpha = acc[3] / (factor * factor) as f32;
            for c in &acc[..3] {
                let linear = if acc[3] > 0.0 { c / acc[3] } else { 0.0 };
                rgba.push((linear_to_srgb(linear) * 255.0).round() as u8);
            }
            rgba.push((alpha * 255.0).round() as u8);
        }
    }
    Image {
        width: w,
        height: h,
        rgba,
    }
}

/// How two frames compare: the share of pixels where some channel differs
/// by more than [`LEVELS`], and the largest difference.
struct Agreement {
    disagreeing: f64,
    worst: u8,
}

/// Renders `model` at `size`² with 16 samples per pixel and at `(4·size)²`
/// with one, and compares the first with the second box-downsampled.
fn agreement(model: &Model, profile: &Profile, options: &RenderOptions, size: u32) -> Agreement {
    let at = |side: u32, ssaa: u32| {
        let o = RenderOptions {
            width: side,
            height: side,
            ssaa,
            ..options.clone()
        };
        render(model, profile, &o).unwrap()
    };
    let supersampled = at(size, 16);
    let reference = downsample(&at(4 * size, 1), 4);
    let mut over = 0usize;
    let mut worst = 0u8;
    for (a, b) in supersampled
        .rgba
        .chunks_exact(4)
        .zip(reference.rgba.chunks_exact(4))
    {
        let d = (0..4).map(|c| a[c].abs_diff(b[c])).max().unwrap();
        worst = worst.max(d);
        over += (d > LEVELS) as usize;
    }
    Agreement {
        disagreeing: over as f64 / (size * size) as f64,
        worst,
    }
}

fn assert_agrees(what: &str, a: &Agreement) {
    assert!(
        a.disagreeing <= 1.0 - AGREEING,
        "{what}: {:.3} % of pixels differ by more than {LEVELS} levels (worst {}) between 16× and 1× at 4× the size",
        a.disagreeing * 100.0,
        a.worst
    );
}

/// A 256² texture written as a PNG into `dir`, from texel colours.
fn png(dir: &Path, name: &str, texel: impl Fn(u32, u32) -> [u8; 4]) -> NewTexture {
    let image = image::RgbaImage::from_fn(256, 256, |x, y| image::Rgba(texel(x, y)));
    image.save(dir.join(name)).unwrap();
    NewTexture {
        uri: name.into(),
        ..NewTexture::default()
    }
}

/// A floor seen at a grazing angle, its UVs repeating 6 times, so texels
/// range from magnified near the eye to minified many times far away:
/// the base colour is fine noise sampled through mipmaps (the sampler's
/// `minFilter` LINEAR_MIPMAP_LINEAR), the ilm's alpha a grid of one-texel
/// Motomura lines every 8 texels (no mipmaps, for the area filter).
fn grazing_floor(dir: &Path) -> Model {
    let noise = |x: u32, y: u32| {
        let h =
            (x.wrapping_mul(73_856_093) ^ y.wrapping_mul(19_349_663)).wrapping_mul(2_654_435_761);
        [(h >> 24) as u8, (h >> 16) as u8, (h >> 8) as u8, 255]
    };
    let lines = |x: u32, y: u32| {
        let ink = x % 8 == 3 || y % 8 == 5;
        [0, 128, 0, if ink { 0 } else { 255 }]
    };
    let material = NewMaterial {
        base_color_factor: [1.0; 4],
        base_color: Some(png(dir, "noise.png", noise)),
        ilm: Some(png(dir, "lines.png", lines)),
        ..NewMaterial::default()
    };
    let floor = NewMesh {
        material: Some(0),
        positions: vec![
            [-2.0, 0.0, -2.0],
            [2.0, 0.0, -2.0],
            [2.0, 0.0, 2.0],
            [-2.0, 0.0, 2.0],
        ],
        normals: Some(vec![[0.0, 1.0, 0.0]; 4]),
        texcoords: vec![vec![[0.0, 0.0], [6.0, 0.0], [6.0, 6.0], [0.0, 6.0]]],
        indices: vec![0, 2, 1, 0, 3, 2],
        ..NewMesh::default()
    };
    let asset = NewAsset {
        meshes: vec![floor],
        materials: vec![material],
        ..NewAsset::default()
    };
    let (mut document, bin) = new_asset_document(&asset);
    // Mipmaps for the base colour only (its own sampler): the line mask is
    // filtered by the line filter.
    let base = &document["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"];
    let base = base.as_u64().unwrap() as usize;
    let samplers = document["samplers"].as_array_mut().unwrap();
    samplers.push(serde_json::json!({ "magFilter": 9729, "minFilter": 9987 }));
    document["textures"][base]["sampler"] = (samplers.len() - 1).into();
    let scene = Scene::from_document(&dir.join("floor.gltf"), false, document, Some(bin)).unwrap();
    let model = Model::from_scene(&scene, &Profile::ggxrd()).unwrap();
    let material = &model.materials[0];
    assert!(material.has_mipmaps() && material.ilm.as_ref().is_some_and(|i| i.mips.is_none()));
    model
}

/// [`agreement`] on the grazing floor, 64² pixels, no outline.
fn floor_agreement(line_filter: LineFilter, light_colour: [f32; 3]) -> Agreement {
    let dir = tempfile::tempdir().unwrap();
    let floor = grazing_floor(dir.path());
    let mut options = RenderOptions {
        outline: OutlineMode::None,
        line_filter,
        ..RenderOptions::default()
    };
    options.camera.pitch_deg = 12.0;
    options.camera.distance = Some(2.5);
    options.lighting.colour = light_colour;
    agreement(&floor, &Profile::ggxrd(), &options, 64)
}

#[test]
fn mipmapped_textures_at_16x_agree_with_4x_the_size_at_1x() {
    let a = floor_agreement(LineFilter::Bilinear, [1.0; 3]);
    assert_agrees("mipmapped floor", &a);
}

#[test]
fn the_area_line_filter_at_16x_agrees_with_4x_the_size_at_1x() {
    let a = floor_agreement(LineFilter::Area, [1.0; 3]);
    assert_agrees("area-filtered lines on the floor", &a);
    // Under a light brighter than the target holds, each sample is clamped
    // before the mean, as a frame four times the size is pixel by pixel.
    let a = floor_agreement(LineFilter::Area, [2.5; 3]);
    assert_agrees("area-filtered lines on the floor in a bright light", &a);
}

#[test]
fn real_models_at_16x_agree_with_4x_the_size_at_1x() {
    let assets = assets_or_skip!("real_models_at_16x_agree_with_4x_the_size_at_1x");
    let profile = Profile::ggxrd();
    let samples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../samples");
    let cases = [
        // The gltfpack avatar: one mip-mapped base colour.
        (
            assets.join("models/VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb"),
            LineFilter::Bilinear,
        ),
        // The sample character's Motomura lines through the area filter.
        (samples.join("character.gltf"), LineFilter::Area),
    ];
    for (path, line_filter) in cases {
        let scene = Scene::load(&path).unwrap();
        let model = Model::from_scene(&scene, &profile).unwrap();
        let textured = match line_filter {
            LineFilter::Area => model.materials.iter().any(|m| m.ilm.is_some()),
            _ => model.materials.iter().any(|m| m.has_mipmaps()),
        };
        assert!(
            textured,
            "{}: nothing for the filter to filter",
            path.display()
        );
        let options = RenderOptions {
            line_filter,
            ..RenderOptions::default()
        };
        let a = agreement(&model, &profile, &options, 128);
        assert_agrees(&path.display().to_string(), &a);
    }
}
