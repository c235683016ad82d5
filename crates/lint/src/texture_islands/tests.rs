//! Atlases built in code: quads mapped onto rectangles of one image,
//! written as glTF with a real PNG (its header gives the size), then
//! analysed. The clean twin of every bleed is the same layout with gutters.

use cel_profile::Profile;
use cel_sampling::Wrap;
use cel_scene::{NewAsset, NewMaterial, NewMesh, NewTexture, Scene};

use super::analyse;

/// A quad: its primitive, its rectangle on the model (x0, y0, x1, y1 at
/// z = 0, metres) and its rectangle in the texture (texels).
#[derive(Clone, Copy)]
pub(crate) struct Quad {
    primitive: usize,
    world: [f32; 4],
    texels: [f32; 4],
}

pub(crate) fn quad(primitive: usize, world: [f32; 4], texels: [f32; 4]) -> Quad {
    Quad {
        primitive,
        world,
        texels,
    }
}

/// Writes the quads (one mesh per primitive number) sampling a `size`² PNG
/// as their base colour, and loads the scene back.
pub(crate) fn atlas(quads: &[Quad], size: u32) -> (tempfile::TempDir, Scene) {
    let dir = tempfile::tempdir().unwrap();
    let pixels = vec![128u8; (size * size * 3) as usize];
    let png = cel_sampling::encode_png(
        &cel_sampling::PngImage {
            width: size,
            height: size,
            color: cel_sampling::PngColor::Rgb,
            depth: cel_sampling::PngDepth::Eight,
            samples: &pixels,
        },
        cel_sampling::Compression::Fast,
    )
    .unwrap();
    std::fs::write(dir.path().join("atlas.png"), png).unwrap();
    let count = quads.iter().map(|q| q.primitive + 1).max().unwrap_or(0);
    let meshes = (0..count)
        .map(|m| {
            let mut mesh = NewMesh {
                name: format!("m{m}"),
                material: Some(0),
                positions: Vec::new(),
                normals: None,
                texcoords: vec![Vec::new()],
                color: None,
                outline_normals: None,
                indices: Vec::new(),
            };
            for q in quads.iter().filter(|q| q.primitive == m) {
                let base = mesh.positions.len() as u32;
                let [x0, y0, x1, y1] = q.world;
                let [u0, v0, u1, v1] = q.texels.map(|t| t / size as f32);
                mesh.positions
                    .extend([[x0, y0, 0.0], [x1, y0, 0.0], [x1, y1, 0.0], [x0, y1, 0.0]]);
                mesh.texcoords[0].extend([[u0, v1], [u1, v1], [u1, v0], [u0, v0]]);
                mesh.indices
                    .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
            }
            mesh
        })
        .collect();
    let asset = NewAsset {
        generator: "test".into(),
        meshes,
        materials: vec![NewMaterial {
            name: "atlas".into(),
            base_color_factor: [1.0; 4],
            base_color: Some(NewTexture {
                uri: "atlas.png".into(),
                texcoord: 0,
                nearest: false,
            }),
            ilm: None,
            sss: None,
            lines: None,
            outline_color: None,
            double_sided: false,
        }],
    };
    let path = dir.path().join("atlas.gltf");
    cel_scene::write_new_asset(&asset, &path).unwrap();
    let scene = Scene::load(&path).unwrap();
    (dir, scene)
}

/// (primitive pointer, bleeding triangle indices) of the analysis.
fn bleeding(scene: &Scene) -> Vec<(String, Vec<usize>)> {
    analyse(scene, &Profile::ggxrd())
        .bleeds
        .into_iter()
        .map(|b| (b.primitive, b.bleeding.iter().map(|t| t.index).collect()))
        .collect()
}

/// Two 1 m quads side by side on the model, at texel columns `a` and `b` of a 32² atlas.
fn two_islands(a: [f32; 2], b: [f32; 2]) -> (tempfile::TempDir, Scene) {
    atlas(
        &[
            quad(0, [0.0, 0.0, 1.0, 1.0], [a[0], 4.0, a[1], 28.0]),
            quad(1, [2.0, 0.0, 3.0, 1.0], [b[0], 4.0, b[1], 28.0]),
        ],
        32,
    )
}

#[test]
fn islands_without_a_gutter_bleed_into_each_other_and_with_one_do_not() {
    // Touching in the texture, apart on the model: both borders show the other.
    let (_d, touching) = two_islands([4.0, 16.0], [16.0, 28.0]);
    let found = bleeding(&touching);
    assert_eq!(found.len(), 2, "{found:?}");
    assert_eq!(found[0].0, "/meshes/0/primitives/0");
    assert_eq!(found[1].0, "/meshes/1/primitives/0");
    // One texel apart, both still read the texel between them.
    let (_d, one) = two_islands([4.0, 15.0], [16.0, 28.0]);
    assert_eq!(bleeding(&one).len(), 2);
    // Two texels apart, each reads its own half of the gutter.
    let (_d, two) = two_islands([4.0, 15.0], [17.0, 28.0]);
    assert_eq!(bleeding(&two), Vec::new());
}

#[test]
fn a_repeating_sampler_reads_the_opposite_edge() {
    // One island on the left edge, one on the right: they meet across the edge.
    let (_d, mut scene) = two_islands([0.0, 8.0], [20.0, 32.0]);
    let analysis = analyse(&scene, &Profile::ggxrd());
    assert_eq!(analysis.bleeds.len(), 2);
    // The right-hand island reaches the left-hand one's texels across the edge.
    let right = &analysis.bleeds[1].bleeding;
    assert!(right.iter().any(|t| t.bleed.across_edge), "{right:?}");
    assert!(right.iter().all(|t| t.bleed.level == 0), "{right:?}");
    // Clamped, the texture's edge is no seam.
    scene.textures[0].wrap_s = Wrap::Clamp;
    assert_eq!(bleeding(&scene), Vec::new());
    // A one-texel gutter at each edge is enough at level 0.
    let (_d, padded) = two_islands([1.0, 8.0], [20.0, 31.0]);
    assert_eq!(bleeding(&padded), Vec::new());
}

#[test]
fn stacked_and_continuous_islands_are_one() {
    // Mirrored halves sharing texels, and a quad split over two primitives
    // whose halves meet on the model and in the texture.
    let (_d, scene) = atlas(
        &[
            quad(0, [0.0, 0.0, 1.0, 1.0], [4.0, 4.0, 12.0, 12.0]),
            quad(0, [-1.0, 0.0, 0.0, 1.0], [4.0, 4.0, 12.0, 12.0]),
            quad(1, [2.0, 0.0, 3.0, 1.0], [16.0, 4.0, 22.0, 12.0]),
            quad(2, [3.0, 0.0, 4.0, 1.0], [22.0, 4.0, 28.0, 12.0]),
        ],
        32,
    );
    assert_eq!(bleeding(&scene), Vec::new());
}

#[test]
fn islands_of_one_primitive_bleed_into_each_other() {
    let (_d, scene) = atlas(
        &[
            quad(0, [0.0, 0.0, 1.0, 1.0], [4.0, 4.0, 12.0, 12.0]),
            quad(0, [2.0, 0.0, 3.0, 1.0], [12.0, 4.0, 20.0, 12.0]),
        ],
        32,
    );
    let found = bleeding(&scene);
    assert_eq!(
        found,
        vec![("/meshes/0/primitives/0".to_string(), vec![0, 1, 2, 3])]
    );
}

#[test]
fn mipmaps_need_wider_gutters_where_the_texture_is_minified() {
    // Two texels apart: clean without mipmaps, and with them while the quads
    // are large on screen at the farthest target distance (8 m).
    let gap = |world: f32| {
        atlas(
            &[
                quad(0, [0.0, 0.0, world, world], [4.0, 4.0, 15.0, 28.0]),
                quad(
                    1,
                    [2.0 * world, 0.0, 3.0 * world, world],
                    [17.0, 4.0, 28.0, 28.0],
                ),
            ],
            32,
        )
    };
    let (_d, mut small) = gap(0.01);
    assert_eq!(bleeding(&small), Vec::new());
    small.textures[0].mipmaps = true;
    let analysis = analyse(&small, &Profile::ggxrd());
    assert_eq!(analysis.bleeds.len(), 2);
    // 24 texels over 1 cm is about 9.5 texels a pixel at 8 m, so level 4 is
    // read; the 2-texel gutter holds at level 1 and is crossed at level 2.
    let t = &analysis.bleeds[0].bleeding[0];
    assert_eq!((t.reads_level, t.bleed.level), (4, 2), "{t:?}");
    let (_d, mut large) = gap(1.0);
    large.textures[0].mipmaps = true;
    assert_eq!(bleeding(&large), Vec::new());
}

#[test]
fn an_unreadable_image_is_named_and_not_checked() {
    let (dir, scene) = two_islands([4.0, 16.0], [16.0, 28.0]);
    std::fs::write(dir.path().join("atlas.png"), b"not a png").unwrap();
    let analysis = analyse(&scene, &Profile::ggxrd());
    assert!(analysis.bleeds.is_empty());
    assert_eq!(analysis.not_checked.len(), 1);
    assert!(
        analysis.not_checked[0].contains("/textures/0"),
        "{:?}",
        analysis.not_checked
    );
}

#[test]
fn uvs_repeating_the_texture_thousands_of_times_are_not_scanned() {
    // Found by fuzzing: a 490 KB GLB whose UVs tiled its texture took 18 s.
    // Two quads each spanning 200 × 200 copies of a 32² texture (a texture
    // period a side is all the scan looks at, so a triangle counts 34² places).
    let wide = |p: usize, x: f32| quad(p, [x, 0.0, x + 1.0, 1.0], [0.0, 0.0, 6400.0, 6400.0]);
    let (_d, scene) = atlas(&[wide(0, 0.0), wide(1, 2.0)], 32);
    let analysis = analyse(&scene, &Profile::ggxrd());
    assert!(
        analysis.not_checked.is_empty(),
        "{:?}",
        analysis.not_checked
    );
    // Within the bound: 4 triangles of 34² places. Far more of them are not.
    let many: Vec<Quad> = (0..2000).map(|i| wide(0, 2.0 * i as f32)).collect();
    let (_d, scene) = atlas(&many, 32);
    let analysis = analyse(&scene, &Profile::ggxrd());
    assert!(analysis.bleeds.is_empty());
    assert_eq!(analysis.not_checked.len(), 1, "{:?}", analysis.not_checked);
    assert!(
        analysis.not_checked[0].contains("texel places"),
        "{:?}",
        analysis.not_checked
    );
}
