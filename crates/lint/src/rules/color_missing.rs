//! `COLOR_MISSING`: a triangle primitive without `COLOR_0`, so the shader
//! reads glTF's default white for every control.

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};

use super::{finding, SHARED_BY};
use crate::PrimitiveView;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "vertices",
        Shape::Count,
        "vertices of the primitive, all reading white",
    ),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    if !view.is_triangles() || view.color.is_some() {
        return None;
    }
    let standard: Vec<String> = profile
        .vertex_color
        .controls()
        .iter()
        .map(|(_, c)| format!("{} {}", c.channel.letter(), c.standard))
        .collect();
    Some(
        finding(
            "COLOR_MISSING",
            format!(
                "{} has no COLOR_0: every vertex reads white (A = 1, the thickest outline; B = 1, the hull pushed fully back)",
                view.prim.pointer
            ),
        )
        .at_pointer(view.prim.attribute_pointer("COLOR_0"))
        .with_values(serde_json::json!({ "vertices": view.len() }))
        .with_hint(format!(
            "paint and export COLOR_0 (VEC4), starting from the standard values {}",
            standard.join(", ")
        )),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn a_mesh_without_colours_gives_it_and_a_painted_twin_does_not() {
        let mut prim = clean_grid(4);
        assert!(run(super::check, &prim).is_none());
        prim.colors.clear();
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.pointer, "/meshes/0/primitives/0/attributes/COLOR_0");
    }

    #[test]
    fn lines_need_no_colours() {
        let mut prim = clean_grid(2);
        prim.colors.clear();
        prim.mode = cel_scene::Mode::Lines;
        assert!(run(super::check, &prim).is_none());
    }
}
