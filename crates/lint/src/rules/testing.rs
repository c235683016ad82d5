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

/// Runs one rule on `prim` under ggxrd, the primitive drawn where it is
/// stored and alone in the world.
pub fn run(check: crate::PrimitiveCheck, prim: &Primitive) -> Option<Finding> {
    run_with(check, prim, &Profile::ggxrd())
}

/// Runs one rule on `prim` under `profile`, the primitive drawn where it is
/// stored and alone in the world.
pub fn run_with(
    check: crate::PrimitiveCheck,
    prim: &Primitive,
    profile: &Profile,
) -> Option<Finding> {
    let world = crate::burial::World::of_primitive(prim);
    let surroundings = crate::burial::Surroundings {
        world: &world,
        instances: None,
    };
    let view = crate::PrimitiveView::new(prim, profile).in_context(Some(surroundings), None);
    check(&view, profile)
}

/// A UV sphere of `radius` around `centre`, poles on ±Y, painted with the
/// standard controls, radial normals, the seam column duplicated (a UV seam).
pub fn sphere(radius: f32, centre: [f32; 3], segments: usize, rings: usize) -> Primitive {
    let layout = Profile::ggxrd().vertex_color;
    let standard = VertexColor::standard(&layout).to_rgba(&layout);
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    for ring in 0..=rings {
        let polar = std::f32::consts::PI * ring as f32 / rings as f32;
        for seg in 0..=segments {
            let azimuth = std::f32::consts::TAU * seg as f32 / segments as f32;
            let n = [
                polar.sin() * azimuth.sin(),
                polar.cos(),
                polar.sin() * azimuth.cos(),
            ];
            normals.push(n);
            positions.push([0, 1, 2].map(|k| centre[k] + radius * n[k]));
        }
    }
    let row = segments as u32 + 1;
    let mut indices = Vec::new();
    for ring in 0..rings as u32 {
        for seg in 0..segments as u32 {
            let (a, b) = (ring * row + seg, (ring + 1) * row + seg);
            indices.extend([a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    let mut prim = Primitive::from_positions(positions);
    prim.normals = Some(normals);
    prim.indices = Some(indices);
    let colors = vec![standard; prim.positions.len()];
    set_colors(&mut prim, colors, ComponentType::F32, Dimensions::Vec4);
    prim
}

/// Sets the outline z-offset (B) of every vertex.
pub fn set_b(prim: &mut Primitive, b: f32) {
    let layout = Profile::ggxrd().vertex_color;
    for c in &mut prim.colors[0].values {
        c[layout.outline_z_offset.channel.index()] = b;
    }
}

/// One primitive: a 3 cm sphere painted with `b`, its centre `gap` in front
/// of a 20 cm wall at z = 0 that faces it (+Z) and carries B = 0.
pub fn sphere_before_wall(gap: f32, b: f32) -> Primitive {
    let mut prim = sphere(0.03, [0.0, 0.0, gap], 48, 24);
    set_b(&mut prim, b);
    let wall = clean_grid(8);
    let first = prim.positions.len() as u32;
    for (p, c) in wall.positions.iter().zip(&wall.colors[0].values) {
        prim.positions
            .push([0.2 * p[0] - 0.1, 0.2 * p[1] - 0.1, 0.0]);
        prim.normals.as_mut().unwrap().push([0.0, 0.0, 1.0]);
        prim.colors[0].values.push(*c);
    }
    let indices = prim.indices.as_mut().unwrap();
    indices.extend(wall.indices.unwrap().iter().map(|i| first + i));
    prim
}

/// The codes every rule finds on `prim` under ggxrd.
pub fn codes(prim: &Primitive) -> Vec<String> {
    let (findings, _) = crate::lint_primitive(prim, &Profile::ggxrd());
    findings.into_iter().map(|f| f.code).collect()
}

/// Sets A = 0 on the rim of a grid from [`clean_grid`]: the open border
/// promises no line.
pub fn no_line_on_the_rim(prim: &mut Primitive) {
    let layout = Profile::ggxrd().vertex_color;
    for (p, c) in prim.positions.iter().zip(&mut prim.colors[0].values) {
        if p[0] == 0.0 || p[0] == 1.0 || p[1] == 0.0 || p[1] == 1.0 {
            c[layout.outline_thickness.channel.index()] = 0.0;
        }
    }
}

/// A cube `size` wide around the origin as exporters write it: four
/// vertices per face with the face's normal (split at every hard edge),
/// A painted from 0.45 to 0.55 by height.
pub fn cube(size: f32) -> Primitive {
    let layout = Profile::ggxrd().vertex_color;
    let standard = VertexColor::standard(&layout);
    let h = size / 2.0;
    let (mut positions, mut normals, mut colors, mut indices) = (vec![], vec![], vec![], vec![]);
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let mut n = [0.0; 3];
            n[axis] = sign;
            // Two tangents with u × v = n, so the face winds counter-clockwise from outside.
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let first = positions.len() as u32;
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let mut p = [0.0; 3];
                p[axis] = sign * h;
                p[u] = a * h * sign;
                p[v] = b * h;
                positions.push(p);
                normals.push(n);
                let painted = VertexColor {
                    outline_thickness: 0.5 + 0.1 * p[1] / size,
                    ..standard
                };
                colors.push(painted.to_rgba(&layout));
            }
            indices.extend([first, first + 1, first + 2, first, first + 2, first + 3]);
        }
    }
    let mut prim = Primitive::from_positions(positions);
    prim.normals = Some(normals);
    prim.indices = Some(indices);
    set_colors(&mut prim, colors, ComponentType::F32, Dimensions::Vec4);
    prim
}

#[test]
fn the_clean_grid_passes_every_rule() {
    // NO_OUTLINE, an info, says how much of it the rim without a line is.
    let mut grid = clean_grid(8);
    no_line_on_the_rim(&mut grid);
    assert_eq!(codes(&grid), ["NO_OUTLINE"]);
    let mut seamed = clean_grid(8);
    no_line_on_the_rim(&mut seamed);
    split_column(&mut seamed, 8, 4);
    assert_eq!(codes(&seamed), ["NO_OUTLINE"]);
}

#[test]
fn the_cube_is_closed_and_faces_outwards() {
    let cube = cube(1.0);
    for t in cube.triangles() {
        let [a, b, c] = t.map(|v| cube.positions[v as usize]);
        let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        let centre = [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0);
        assert!(n.iter().zip(centre).map(|(n, c)| n * c).sum::<f32>() > 0.0);
    }
}
