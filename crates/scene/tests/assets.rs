//! Loading the shared third-party models: every colour accessor format with
//! its known values, and the gltfpack-compressed avatar (meshopt,
//! quantization, WebP, GLB).

use std::path::Path;

use cel_scene::{ComponentType, Dimensions, Scene};
use cel_testassets::assets_or_skip;

fn close(a: [f32; 4], b: [f32; 4]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-4)
}

#[test]
fn every_colour_accessor_format_decodes_to_its_known_values() {
    let dir = assets_or_skip!("every_colour_accessor_format_decodes_to_its_known_values");
    let dir = dir.join("models/AssetGenerator_Mesh_PrimitiveVertexColor");
    // Values from the .bin files: green, red, yellow, blue; alpha 0.2 (51/255,
    // 13107/65535) in the VEC4 files, 1.0 for VEC3.
    let cases = [
        (0, ComponentType::F32, Dimensions::Vec3, 1.0),
        (1, ComponentType::U8, Dimensions::Vec3, 1.0),
        (2, ComponentType::U16, Dimensions::Vec3, 1.0),
        (3, ComponentType::F32, Dimensions::Vec4, 0.2),
        (4, ComponentType::U8, Dimensions::Vec4, 0.2),
        (5, ComponentType::U16, Dimensions::Vec4, 0.2),
    ];
    for (n, component, dimensions, alpha) in cases {
        let path = dir.join(format!("Mesh_PrimitiveVertexColor_0{n}.gltf"));
        let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let prim = &scene.meshes[0].primitives[0];
        let color = prim.color0().expect("COLOR_0");
        assert_eq!(color.format.component, component, "{n}");
        assert_eq!(color.format.dimensions, dimensions, "{n}");
        assert_eq!(
            color.format.normalized,
            component != ComponentType::F32,
            "{n}"
        );
        assert!(color.format.is_valid_color());
        assert_eq!(color.pointer, "/meshes/0/primitives/0/attributes/COLOR_0");
        let expected = [
            [0.0, 1.0, 0.0, alpha],
            [1.0, 0.0, 0.0, alpha],
            [1.0, 1.0, 0.0, alpha],
            [0.0, 0.0, 1.0, alpha],
        ];
        assert_eq!(color.values.len(), 4, "{n}");
        for (got, want) in color.values.iter().zip(expected) {
            assert!(close(*got, want), "file {n}: {got:?} != {want:?}");
        }
    }
}

#[test]
fn meshopt_quantized_webp_avatar_loads_inside_its_bounds() {
    let dir = assets_or_skip!("meshopt_quantized_webp_avatar_loads_inside_its_bounds");
    let path = dir.join("models/VALID_Avatar_Hispanic_F_2_Casual/Hispanic_F_2_Casual.glb");
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    // Assets README: 58,724 triangles in 7 primitives, 7 skins, morph targets.
    assert_eq!(scene.triangle_count(), 58_724);
    assert_eq!(scene.primitives().count(), 7);
    assert_eq!(scene.skins.len(), 7);
    assert!(scene.binary);
    assert!(scene
        .extensions_required
        .iter()
        .any(|e| e == "EXT_meshopt_compression"));
    for prim in scene.primitives() {
        assert!(prim.morph_targets > 0 || prim.vertex_count() > 0);
        let info = prim
            .attributes
            .iter()
            .find(|a| a.name == "POSITION")
            .unwrap();
        assert_eq!(info.format.component, ComponentType::I16);
        let acc = &scene.document["accessors"][info.accessor];
        // min/max are in stored units; normalized shorts decode as c / 32767.
        let scale = if info.format.normalized { 32767.0 } else { 1.0 };
        let bound = |key: &str, k: usize| acc[key][k].as_f64().unwrap() as f32 / scale;
        for p in &prim.positions {
            for k in 0..3 {
                assert!(p[k].is_finite());
                assert!(
                    p[k] >= bound("min", k) - 1e-6 && p[k] <= bound("max", k) + 1e-6,
                    "{p:?}"
                );
            }
        }
        // Octahedral-filtered normals come out unit length (±1 step of 8 bits).
        for n in prim.normals.as_ref().unwrap() {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((len - 1.0).abs() < 0.03, "{n:?}");
        }
        let tris = prim.triangles();
        assert_eq!(
            tris.len() * 3,
            prim.indices.as_ref().unwrap().len(),
            "no index out of range"
        );
    }
    // The WebP texture behind the EXT_texture_webp source decodes.
    let image = scene.decode_texture(0).unwrap_or_else(|e| panic!("{e}"));
    assert!(image.width() > 0);
}

#[test]
fn data_uri_and_glb_containers_give_the_same_mesh() {
    let dir = assets_or_skip!("data_uri_and_glb_containers_give_the_same_mesh");
    let box_dir = dir.join("models/Box");
    let load = |p: &str| Scene::load(&box_dir.join(p)).unwrap_or_else(|e| panic!("{e}"));
    let glb = load("glTF-Binary/Box.glb");
    let embedded = load("glTF-Embedded/Box.gltf");
    let external = load("glTF/Box.gltf");
    for other in [&embedded, &external] {
        assert_eq!(
            glb.meshes[0].primitives[0].positions,
            other.meshes[0].primitives[0].positions
        );
        assert_eq!(
            glb.meshes[0].primitives[0].indices,
            other.meshes[0].primitives[0].indices
        );
    }
    assert_eq!(glb.triangle_count(), 12);
    assert!(glb.binary && !embedded.binary);
    // Box's root node rotates Y-up to Z-up... the world matrix is applied, not identity.
    let mesh_node = glb.instances_of(0).next().unwrap();
    assert_ne!(mesh_node.world, glam::Mat4::IDENTITY);
    assert!(Path::new(&glb.path).is_file());
}

#[test]
fn negative_scale_nodes_are_flagged_mirrored() {
    let dir = assets_or_skip!("negative_scale_nodes_are_flagged_mirrored");
    let scene =
        Scene::load(&dir.join("models/NegativeScaleTest/glTF-Binary/NegativeScaleTest.glb"))
            .unwrap_or_else(|e| panic!("{e}"));
    assert!(scene.nodes.iter().any(|n| n.mirrored));
    assert!(scene.nodes.iter().any(|n| !n.mirrored && n.mesh.is_some()));
}
