//! `COLOR_FORMAT`: a `COLOR_0` accessor type or component type glTF 2.0 does
//! not allow (glTF 2.0 §3.7.2.1: VEC3/VEC4 of FLOAT, or of normalized
//! UNSIGNED_BYTE / UNSIGNED_SHORT).

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};

use super::{finding, SHARED_BY};
use crate::PrimitiveView;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "format",
        Shape::Text,
        "the stored format of `COLOR_0` (`VEC2 FLOAT`, …)",
    ),
    Field::new("accessor", Shape::Count, "index of the `COLOR_0` accessor"),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, _profile: &Profile) -> Option<Finding> {
    let color = view.color?;
    if color.format.is_valid_color() {
        return None;
    }
    Some(
        finding(
            "COLOR_FORMAT",
            format!(
                "COLOR_0 is {}, which glTF does not allow for colours",
                color.format.describe()
            ),
        )
        .at_pointer(&color.pointer)
        .with_values(serde_json::json!({
            "format": color.format.describe(),
            "accessor": color.accessor,
        }))
        .with_hint("re-export COLOR_0 as VEC4 FLOAT or VEC4 UNSIGNED_BYTE normalized"),
    )
}

#[cfg(test)]
mod tests {
    use cel_scene::{ComponentType, Dimensions};

    use crate::rules::testing::{clean_grid, run};

    #[test]
    fn vec2_and_unnormalized_bytes_give_it_valid_formats_do_not() {
        let mut prim = clean_grid(2);
        assert!(run(super::check, &prim).is_none());
        prim.colors[0].format.dimensions = Dimensions::Vec2;
        let f = run(super::check, &prim).expect("VEC2");
        assert!(f.message.contains("VEC2 FLOAT"), "{}", f.message);
        let mut prim = clean_grid(2);
        prim.colors[0].format.component = ComponentType::U8;
        prim.colors[0].format.normalized = false;
        assert!(run(super::check, &prim).is_some());
        prim.colors[0].format.normalized = true;
        assert!(run(super::check, &prim).is_none());
    }
}
