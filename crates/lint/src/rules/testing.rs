//! Meshes built in code for the rule tests: a clean, painted, smooth quad
//! grid that every rule passes, and helpers to seed one mistake into it.

use cel_profile::{Profile, VertexColor};
use cel_report::Finding;
use cel_scene::{AccessorFormat, ColorSet, ComponentType, Dimensions, Primitive};

/// A `size`×`size` grid of quads on the XY plane (one vertex per grid point,
/// normals +Z), with A tapering gently from 0.4 to 0.6 so it is painted.
pub fn clean_grid(size: usize) -> Primitive {
    let layout = Profile::ggxrd().vertex_color;
    let standard = VertexColor::standard(&layout);
    let n = size + 1;
    let mut positions = Vec::new();
    let mut colors = Vec::new();
    for y in 0..n {
        for x in 0..n {
            positions.push([x as f32 / size as f32, y as f32 / size as f32, 0.0]);
            let a = 0.4 + 0.2 * x as f32 / size as f32;
            let painted = VertexColor {
                outline_thickness: a,
                ..standard
            };
            colors.push(painted.to_rgba(&layout));
        }
    }
    let mut indices = Vec::new();
    for y in 0..size {
        for x in 0..size {
            let i = (y * n + x) as u32;
            let n = n as u32;
            indices.extend([i, i + 1, i + n + 1, i, i + n + 1, i + n]);
        }
    }
    let mut prim = Primitive::from_positions(positions);
    prim.normals = Some(vec![[0.0, 0.0, 1.0]; prim.positions.len()]);
    prim.indices = Some(indices);
    set_colors(&mut prim, colors, ComponentType::F32, Dimensions::Vec4);
    prim
}

/// Replaces `COLOR_0`.
pub fn set_colors(
    prim: &mut Primitive,
    values: Vec<[f32; 4]>,
    component: ComponentType,
    dimensions: Dimensions,
) {
    prim.colors = vec![ColorSet {
        set: 0,
        values,
        format: AccessorFormat {
            component,
            normalized: component != ComponentType::F32,
            dimensions,
        },
        pointer: prim.attribute_pointer("COLOR_0"),
        accessor: 0,
    }];
}

/// Splits the grid along the column `x = column`: the vertices of that column
/// are duplicated and the triangles right of it use the copies (a UV seam).
/// Returns the indices of the copies.
pub fn split_column(prim: &mut Primitive, size: usize, column: usize) -> Vec<u32> {
    let n = size + 1;
    let mut copies = Vec::new();
    let mut copy_of = std::collections::HashMap::new();
    for y in 0..n {
        let original = (y * n + column) as u32;
        let copy = prim.positions.len() as u32;
        prim.positions.push(prim.positions[original as usize]);
        if let Some(normals) = &mut prim.normals {
            normals.push(normals[original as usize]);
        }
        for c in &mut prim.colors {
            c.values.push(c.values[original as usize]);
        }
        copy_of.insert(original, copy);
        copies.push(copy);
    }
    let indices = prim.indices.as_mut().unwrap();
    for tri in indices.chunks_exact_mut(3) {
        let right = tri
            .iter()
            .all(|&v| (v as usize % n) >= column && (v as usize) < n * n);
        if right {
            for v in tri.iter_mut() {
                if let Some(&c) = copy_of.get(v) {
                    *v = c;
                }
            }
        }
    }
    copies
}

/// Runs one rule on `prim` under ggxrd.
pub fn run(check: crate::PrimitiveCheck, prim: &Primitive) -> Option<Finding> {
    run_with(check, prim, &Profile::ggxrd())
}

/// Runs one rule on `prim` under `profile`.
pub fn run_with(
    check: crate::PrimitiveCheck,
    prim: &Primitive,
    profile: &Profile,
) -> Option<Finding> {
    check(&crate::PrimitiveView::new(prim, profile), profile)
}

/// The codes every rule finds on `prim` under ggxrd.
pub fn codes(prim: &Primitive) -> Vec<String> {
    let (findings, _) = crate::lint_primitive(prim, &Profile::ggxrd());
    findings.into_iter().map(|f| f.code).collect()
}

#[test]
fn the_clean_grid_passes_every_rule() {
    assert_eq!(codes(&clean_grid(8)), Vec::<String>::new());
    let mut seamed = clean_grid(8);
    split_column(&mut seamed, 8, 4);
    assert_eq!(codes(&seamed), Vec::<String>::new());
}
