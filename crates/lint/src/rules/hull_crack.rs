//! `HULL_CRACK`: coincident corners whose shading normals differ by more than
//! `tolerances.hull_crack_angle_deg`, where the outline is drawn (A > 0) and
//! the primitive has no `_OUTLINE_NORMAL`: the inverted hull expands along
//! the split normals and cracks open at that hard edge (CONVENTIONS.md §4).

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};

use super::{f, finding, num, split_corners, SHARED_BY};
use crate::PrimitiveView;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "corners",
        Shape::Count,
        "split corners whose shading normals differ by more than the limit",
    ),
    Field::new(
        "maxAngleDeg",
        Shape::Number,
        "the widest angle between the normals of one corner",
    )
    .unit("°"),
    Field::new(
        "limitDeg",
        Shape::Number,
        "the limit (profile `tolerances.hull_crack_angle_deg`)",
    )
    .unit("°"),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    if !view.is_triangles() || view.prim.outline_normals.is_some() {
        return None;
    }
    let normals = view.prim.normals.as_ref()?;
    if normals.len() != view.len() {
        return None;
    }
    let limit = profile.tolerances.hull_crack_angle_deg;
    let split = split_corners(view, normals, limit, |group| {
        group.iter().any(|&i| view.has_outline(i as usize, profile))
    });
    if split.vertices.is_empty() {
        return None;
    }
    let (corners, worst) = (split.groups, split.worst_deg);
    Some(
        finding(
            "HULL_CRACK",
            format!(
                "{corners} split corner(s) have shading normals up to {}° apart where the outline is drawn, and there is no _OUTLINE_NORMAL: the hull cracks open at these hard edges",
                num(worst)
            ),
        )
        .at_pointer(view.prim.attribute_pointer("NORMAL"))
        .with_values(serde_json::json!({ "corners": corners, "maxAngleDeg": f(worst), "limitDeg": f(limit) }))
        .with_location(view.corner_location(split.vertices))
        .with_hint("bake averaged outline normals: `celkit bake outline-normals IN -o OUT` (shading normals stay as they are)"),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run, split_column};
    use std::f32::consts::FRAC_1_SQRT_2;

    #[test]
    fn a_hard_edge_gives_it_and_the_smooth_or_baked_twin_does_not() {
        let mut prim = clean_grid(4);
        let copies = split_column(&mut prim, 4, 2);
        assert!(run(super::check, &prim).is_none());
        let normals = prim.normals.as_mut().unwrap();
        for &c in &copies {
            normals[c as usize] = [0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2];
        }
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.pointer, "/meshes/0/primitives/0/attributes/NORMAL");
        assert_eq!(f.values.as_ref().unwrap()["corners"], 5);
        let mut baked = prim.clone();
        baked.outline_normals = Some(vec![[0.0, 0.0, 1.0]; baked.positions.len()]);
        assert!(run(super::check, &baked).is_none());
        // No outline drawn there: no crack to see.
        for v in &mut prim.colors[0].values {
            v[3] = 0.0;
        }
        assert!(run(super::check, &prim).is_none());
    }
}
