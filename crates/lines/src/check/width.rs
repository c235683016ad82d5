//! `LINE_WIDTH`: each line's width on the model. For every triangle with
//! ink centres of a line inside it, the line's thickness in texels (the
//! run across its direction) times the model distance between neighbouring
//! texel rows (or columns) on the triangle, from its UV-to-model Jacobian, is the width
//! there. One finding per line: min, max and variation `(max − min) / max`,
//! in world units and in pixels at the profile's target view (nearest and
//! farthest target distance, via `cel_profile::formulas::world_to_pixels`).
//! Junction texels (box corners, crossings) have no single direction across
//! and are left out.

use std::collections::BTreeMap;

use cel_profile::formulas::world_to_pixels;
use cel_report::{Field, Finding, Shape};

use super::footprint::TriangleInk;
use super::{rules, UvLayout};
use cel_ink::Orientation;

struct LineWidths<'a> {
    first_texel: [u32; 2],
    samples: Vec<(&'a TriangleInk, [u32; 2], f64)>,
}

/// The width of line `line` where triangle `t` carries it, and a texel of it there.
fn width_in(t: &TriangleInk, layout: &UvLayout, line: u32) -> Option<([u32; 2], f64)> {
    let (lx, ly) = t.texel_spacing()?;
    let mut h = Vec::new();
    let mut v = Vec::new();
    let mut texel = None;
    for &[x, y] in &t.inside {
        if layout.runs.line_at(x, y) != Some(line) {
            continue;
        }
        match layout.runs.orientation(x, y)? {
            (Orientation::Horizontal, th) => h.push(th),
            (Orientation::Vertical, th) => v.push(th),
            (Orientation::Junction, _) => continue,
        }
        texel.get_or_insert([x, y]);
    }
    let (thick, step) = if h.len() >= v.len() { (h, ly) } else { (v, lx) };
    let mut thick = thick;
    thick.sort_unstable();
    let median = *thick.get(thick.len() / 2)?;
    Some((texel?, median as f64 * step))
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "line",
        Shape::Count,
        "the line's index in the texture's ink analysis",
    ),
    Field::new(
        "texel",
        Shape::Tuple(2, &Shape::Count),
        "its first texel `[x, y]`",
    ),
    Field::new(
        "worldMin",
        Shape::Number,
        "its narrowest width on the model",
    )
    .unit("m"),
    Field::new("worldMax", Shape::Number, "its widest width on the model").unit("m"),
    Field::new("variation", Shape::Number, "(max − min) / max"),
    Field::new(
        "pixels",
        Shape::List(&Shape::Object(&[
            Field::new("distance", Shape::Number, "the camera distance").unit("m"),
            Field::new("min", Shape::Number, "the narrowest width on screen there").unit("px"),
            Field::new("max", Shape::Number, "the widest width on screen there").unit("px"),
        ])),
        "its width at the target view from the nearest and the farthest target distance",
    ),
];

/// Runs the rule: one finding per line that lies on the primitive.
pub fn check(layout: &UvLayout) -> Vec<Finding> {
    let mut lines: BTreeMap<u32, LineWidths> = BTreeMap::new();
    for t in &layout.triangles {
        let mut seen: Vec<u32> = t
            .inside
            .iter()
            .filter_map(|&[x, y]| layout.runs.line_at(x, y))
            .collect();
        seen.sort_unstable();
        seen.dedup();
        for line in seen {
            if let Some((texel, w)) = width_in(t, layout, line) {
                let entry = lines.entry(line).or_insert(LineWidths {
                    first_texel: texel,
                    samples: Vec::new(),
                });
                entry.first_texel = entry.first_texel.min(texel);
                entry.samples.push((t, texel, w));
            }
        }
    }
    let target = &layout.profile.target;
    let fov = target.fov_deg.to_radians();
    let height = target.resolution[1] as f32;
    let near = target
        .distances
        .iter()
        .copied()
        .fold(f32::INFINITY, f32::min);
    let far = target.distances.iter().copied().fold(0.0, f32::max);
    let mut out = Vec::new();
    for (line, widths) in lines {
        let min = widths
            .samples
            .iter()
            .map(|s| s.2)
            .fold(f64::INFINITY, f64::min);
        let max = widths.samples.iter().map(|s| s.2).fold(0.0, f64::max);
        let variation = if max > 0.0 { (max - min) / max } else { 0.0 };
        let px = |w: f64, d: f32| world_to_pixels(w as f32, d, fov, height) as f64;
        let [x, y] = widths.first_texel;
        out.push(
            rules::finding(rules::WIDTH,
                format!(
                    "line at texel ({x}, {y}): width on the model {min:.4}–{max:.4} (variation {:.0}%), \
                     {:.2}–{:.2} px at {near} and {:.2}–{:.2} px at {far} (target view)",
                    variation * 100.0,
                    px(min, near),
                    px(max, near),
                    px(min, far),
                    px(max, far)
                ),
            )
            .at_pointer(&layout.pointer)
            .with_location(layout.location(widths.samples.iter().map(|s| (s.0, s.1))))
            .with_values(serde_json::json!({
                "line": line,
                "texel": [x, y],
                "worldMin": min,
                "worldMax": max,
                "variation": variation,
                "pixels": [
                    { "distance": near, "min": px(min, near), "max": px(max, near) },
                    { "distance": far, "min": px(min, far), "max": px(max, far) },
                ],
            })),
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::testmesh;
    use super::super::*;

    fn widths(p: &cel_scene::Primitive) -> Vec<Finding> {
        testmesh::run(p, |l: &UvLayout| super::check(l).into_iter().collect())
    }

    #[test]
    fn width_follows_the_uv_allocation() {
        // 0.01 world units per texel across, 2 ink rows: 0.02 everywhere.
        let f = widths(&testmesh::strip(8, 1.0, 0.01));
        assert_eq!(f.len(), 1);
        let v = f[0].values.as_ref().unwrap();
        assert!((v["worldMin"].as_f64().unwrap() - 0.02).abs() < 1e-6, "{v}");
        assert!(v["variation"].as_f64().unwrap() < 1e-3);
        // Widen the far half of the strip: the variation shows it.
        let mut tapered = testmesh::strip(8, 1.0, 0.01);
        for p in tapered.positions.iter_mut().filter(|p| p[0] > 0.5) {
            p[1] *= 2.0;
        }
        let f = widths(&tapered);
        let v = f[0].values.as_ref().unwrap();
        assert!((v["worldMax"].as_f64().unwrap() - 0.04).abs() < 1e-6, "{v}");
        assert!(v["variation"].as_f64().unwrap() > 0.4);
        // No line on the mesh, no finding.
        let mut off = testmesh::strip(8, 1.0, 0.01);
        for uv in &mut off.texcoords[0] {
            uv[1] += 0.3;
        }
        assert!(widths(&off).is_empty());
    }

    #[test]
    fn regression_patch_corners_and_shear_do_not_inflate_the_width() {
        // A box border on an ellipse: constant weight 0.01. Corner texels (both runs
        // long) once counted as 60 texels thick, and sheared band cells once
        // reported |∂P/∂y| instead of the row spacing.
        use crate::patch::{build_patch, ClosedShape, RectTarget};
        use crate::strip::Tolerance;
        let spec = crate::TextureSpec::from_json(
            r#"{ "size": [64, 64], "rects": [ { "min": [8, 8], "max": [56, 48], "width": 2 } ] }"#,
            "t",
        )
        .unwrap();
        let runs = crate::generate(&spec).unwrap().runs();
        let rect = RectTarget {
            texture: [64, 64],
            min: [8, 8],
            max: [56, 48],
            thickness: 2,
            margin: 1,
        };
        let shape = ClosedShape::Ellipse {
            center: [0.0, 0.0],
            radii: [1.0, 0.6],
            rotation: 0.0,
        };
        let patch = build_patch(
            &shape,
            &rect,
            0.01,
            Tolerance {
                chord: 1e-3,
                width: 1.0,
            },
            "p",
        )
        .unwrap();
        let p = patch.mesh.to_primitive();
        let profile = Profile::ggxrd();
        let layout = UvLayout::new(&p, 0, &runs, &profile).unwrap();
        let f = super::check(&layout);
        assert_eq!(f.len(), 1);
        let v = f[0].values.as_ref().unwrap();
        let (min, max) = (
            v["worldMin"].as_f64().unwrap(),
            v["worldMax"].as_f64().unwrap(),
        );
        assert!(
            (min - 0.01).abs() < 5e-4 && (max - 0.01).abs() < 5e-4,
            "{v}"
        );
    }
}
