//! `COLOR_NO_ALPHA`: a VEC3 `COLOR_0`, which readers extend with A = 1.0,
//! the thickest outline everywhere (glTF 2.0 §3.7.2.1; CONVENTIONS.md §1).

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};
use cel_scene::Dimensions;

use super::{finding, SHARED_BY};
use crate::PrimitiveView;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "format",
        Shape::Text,
        "the stored format of `COLOR_0` (`VEC3 FLOAT`, …)",
    ),
    Field::new(
        "readAs",
        Shape::Number,
        "what readers give the missing alpha",
    ),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    let color = view.color?;
    if !color.format.is_valid_color() || color.format.dimensions != Dimensions::Vec3 {
        return None;
    }
    let thickness = profile.vertex_color.outline_thickness;
    Some(
        finding(
            "COLOR_NO_ALPHA",
            format!(
                "COLOR_0 is {} without alpha: {} (outline thickness) reads 1.0, the thickest outline on all {} vertices",
                color.format.describe(),
                thickness.channel.letter(),
                view.len()
            ),
        )
        .at_pointer(&color.pointer)
        .with_values(serde_json::json!({ "format": color.format.describe(), "readAs": 1.0 }))
        .with_hint(format!(
            "export COLOR_0 as VEC4 with the thickness painted in {} (standard {})",
            thickness.channel.letter(),
            thickness.standard
        )),
    )
}

#[cfg(test)]
mod tests {
    use cel_scene::Dimensions;

    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn vec3_gives_it_vec4_does_not() {
        let mut prim = clean_grid(2);
        assert!(run(super::check, &prim).is_none());
        prim.colors[0].format.dimensions = Dimensions::Vec3;
        let f = run(super::check, &prim).expect("finding");
        assert_eq!(f.severity, cel_report::Severity::Error);
        assert_eq!(f.pointer, "/meshes/0/primitives/0/attributes/COLOR_0");
    }
}
