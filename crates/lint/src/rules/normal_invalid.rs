//! `NORMAL_INVALID`: a triangle primitive that draws an outline somewhere
//! (A > 0, or no `COLOR_0` so A reads 1) but has no `NORMAL`, or has
//! zero-length or non-finite normals: the hull has no direction to expand in
//! and the toon threshold N·L is undefined.

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};

use super::{finding, SHARED_BY};
use crate::view::usable_normal as usable;
use crate::PrimitiveView;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "missing",
        Shape::Bool,
        "the primitive has no `NORMAL` (then the other keys are left out)",
    )
    .optional(),
    Field::new(
        "nonFinite",
        Shape::Count,
        "normals with a NaN or infinite component",
    )
    .optional(),
    Field::new("zeroLength", Shape::Count, "normals of zero length").optional(),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, _profile: &Profile) -> Option<Finding> {
    if !view.is_triangles() || view.triangles.is_empty() {
        return None;
    }
    if !view.any_outline() {
        return None;
    }
    let pointer = view.prim.attribute_pointer("NORMAL");
    let Some(normals) = &view.prim.normals else {
        return Some(
            finding(
                "NORMAL_INVALID",
                format!(
                    "{} has no NORMAL, but draws an outline: the hull cannot expand and the toon shading has no N·L",
                    view.prim.pointer
                ),
            )
            .at_pointer(pointer)
            .with_values(serde_json::json!({ "missing": true }))
            .with_hint("export normals with the mesh (keep the authored ones; never let the tool recompute them silently)"),
        );
    };
    let bad: Vec<u32> = normals
        .iter()
        .enumerate()
        .filter(|(i, n)| *i < view.len() && !usable(n))
        .map(|(i, _)| i as u32)
        .collect();
    if bad.is_empty() {
        return None;
    }
    let non_finite = bad
        .iter()
        .filter(|&&i| normals[i as usize].iter().any(|c| !c.is_finite()))
        .count();
    let location = view.vertex_location(bad);
    Some(
        finding(
            "NORMAL_INVALID",
            format!(
                "{} of {} normals are zero-length or non-finite ({} non-finite)",
                location.count, location.total, non_finite
            ),
        )
        .at_pointer(pointer)
        .with_values(serde_json::json!({ "nonFinite": non_finite, "zeroLength": location.count as usize - non_finite }))
        .with_location(location)
        .with_hint("fix the degenerate faces and re-export; set those normals by hand if they are authored"),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn missing_zero_and_nan_normals_give_it_good_normals_do_not() {
        let mut prim = clean_grid(2);
        assert!(run(super::check, &prim).is_none());
        prim.normals.as_mut().unwrap()[1] = [0.0; 3];
        prim.normals.as_mut().unwrap()[3] = [f32::NAN, 0.0, 1.0];
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.location.unwrap().count, 2);
        assert_eq!(f.values.unwrap()["nonFinite"], 1);
        prim.normals = None;
        assert!(run(super::check, &prim).is_some());
        // A mesh that draws no outline anywhere does not need normals for one.
        for v in &mut prim.colors[0].values {
            v[3] = 0.0;
        }
        assert!(run(super::check, &prim).is_none());
    }
}
