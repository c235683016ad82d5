//! `OUTLINE_NORMAL_SPLIT`: the checker of the outline-normal bake. A baked
//! `_OUTLINE_NORMAL` must be usable (finite, non-zero) and shared by every
//! coincident corner, else the hull still cracks where it was meant to close.

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};

use super::{f, finding, num, split_corners, SHARED_BY};
use crate::view::usable_normal as usable;
use crate::PrimitiveView;

/// Coincident outline normals may differ by this much (degrees), for float noise.
const SAME_DIRECTION_DEG: f32 = 0.5;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "unusable",
        Shape::Count,
        "zero or non-finite `_OUTLINE_NORMAL` vectors",
    ),
    Field::new(
        "splitCorners",
        Shape::Count,
        "coincident corners whose outline normals differ",
    ),
    Field::new(
        "maxAngleDeg",
        Shape::Number,
        "the widest angle between the outline normals of one corner",
    )
    .unit("°"),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, _profile: &Profile) -> Option<Finding> {
    let normals = view.prim.outline_normals.as_ref()?;
    if normals.len() != view.len() {
        return None;
    }
    let mut vertices: Vec<u32> = (0..view.len() as u32)
        .filter(|&i| !usable(&normals[i as usize]))
        .collect();
    let unusable = vertices.len();
    let spread = split_corners(view, normals, SAME_DIRECTION_DEG, |_| true);
    let (split, worst) = (spread.groups, spread.worst_deg);
    vertices.extend(spread.vertices);
    if vertices.is_empty() {
        return None;
    }
    Some(
        finding(
            "OUTLINE_NORMAL_SPLIT",
            format!(
                "_OUTLINE_NORMAL is unusable on {unusable} vertices and differs at {split} split corner(s) (up to {}°): the hull still cracks",
                num(worst)
            ),
        )
        .at_pointer(view.prim.attribute_pointer("_OUTLINE_NORMAL"))
        .with_values(serde_json::json!({ "unusable": unusable, "splitCorners": split, "maxAngleDeg": f(worst) }))
        .with_location(view.corner_location(vertices))
        .with_hint("re-bake with `celkit bake outline-normals IN -o OUT`"),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run, split_column};

    #[test]
    fn split_or_zero_outline_normals_give_it_shared_ones_do_not() {
        let mut prim = clean_grid(4);
        let copies = split_column(&mut prim, 4, 2);
        prim.outline_normals = Some(vec![[0.0, 0.0, 1.0]; prim.positions.len()]);
        assert!(run(super::check, &prim).is_none());
        prim.outline_normals.as_mut().unwrap()[copies[0] as usize] = [1.0, 0.0, 0.0];
        prim.outline_normals.as_mut().unwrap()[0] = [0.0; 3];
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.values.as_ref().unwrap()["splitCorners"], 1);
        assert_eq!(f.values.unwrap()["unusable"], 1);
    }
}
