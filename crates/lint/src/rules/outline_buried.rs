//! `OUTLINE_BURIED`: vertices whose outline B hides in some target view,
//! because the hull pushed `B·z_max` away from the eye falls behind a nearer
//! surface of the model itself (CONVENTIONS.md §4). That is what B is for
//! on an overlap line; the finding says where it happens, so a B that hides
//! more than meant stands out, and which B would keep the line. The method
//! (contour vertices, one ray each per target view into the placed model)
//! is [`crate::burial`]'s.

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};

use super::{f, finding, num, SHARED_BY};
use crate::burial::buried_vertices;
use crate::PrimitiveView;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "maxZOffsetValue",
        Shape::Number,
        "the largest z-offset (B) on a buried vertex",
    ),
    Field::new(
        "keepsLineBelow",
        Shape::Number,
        "a z-offset below this keeps the line in every target view",
    ),
    Field::new(
        "zMax",
        Shape::Number,
        "the push of B = 1 (profile `outline.z_max`)",
    )
    .unit("m"),
    Field::new("views", Shape::Count, "target views looked from"),
    SHARED_BY,
];

/// The rule.
pub fn check(view: &PrimitiveView, profile: &Profile) -> Option<Finding> {
    view.painted()?;
    if !view.is_triangles() {
        return None;
    }
    let surroundings = view.surroundings.as_ref()?;
    let (buried, views) = buried_vertices(view, surroundings, profile);
    if buried.is_empty() {
        return None;
    }
    let z_offset = profile.vertex_color.outline_z_offset;
    let b = z_offset.channel.letter();
    let worst_b = buried
        .iter()
        .map(|v| view.control(v.vertex as usize, z_offset))
        .fold(0.0f32, f32::max);
    let keeps = buried
        .iter()
        .map(|v| v.keeps_below)
        .fold(f32::INFINITY, f32::min)
        .max(0.0);
    let most_views = buried.iter().map(|v| v.views).max().unwrap_or(0);
    let location = view.vertex_location(buried.iter().map(|v| v.vertex).collect());
    Some(
        finding(
            "OUTLINE_BURIED",
            format!(
                "on {} of {} vertices the z-offset ({b} up to {}) pushes the outline behind the model's own nearer surface, so the line vanishes there (in up to {most_views} of {views} target views)",
                location.count,
                location.total,
                num(worst_b),
            ),
        )
        .at_pointer(&view.color?.pointer)
        .with_values(serde_json::json!({
            "maxZOffsetValue": f(worst_b),
            "keepsLineBelow": f(keeps),
            "zMax": f(profile.outline.z_max),
            "views": views,
        }))
        .with_location(location)
        .with_hint(format!(
            "where the line should show, lower {b} there (below {} keeps it in every target view); where it is an overlap line meant to vanish, this is {b} doing its job",
            num(keeps)
        )),
    )
}

#[cfg(test)]
mod tests {
    use crate::rules::testing::{run, set_b, sphere, sphere_before_wall};

    #[test]
    fn a_lone_sphere_keeps_its_outline_at_any_b() {
        let mut ball = sphere(0.03, [0.0, 0.0, 0.0], 32, 16);
        set_b(&mut ball, 1.0);
        let f = run(super::check, &ball);
        assert!(f.is_none(), "{f:#?}");
    }

    #[test]
    fn a_sphere_5_mm_before_a_wall_loses_its_overlap_line_to_b() {
        // The sphere's outline ring stands 5 mm in front of the wall (its
        // back half sunk in it, like a nose on a cheek).
        for b in [0.5, 1.0] {
            let scene = sphere_before_wall(0.005, b);
            let f = run(super::check, &scene).unwrap_or_else(|| panic!("B {b}"));
            assert!(f.message.contains("vanishes"), "{}", f.message);
            assert!(!f.hint.as_deref().unwrap().contains("= 0"));
            let keeps = f.values.as_ref().unwrap()["keepsLineBelow"]
                .as_f64()
                .unwrap();
            assert!(keeps < b as f64, "{keeps}");
            // Where the overlap is: the sphere's rim over the wall, never
            // its front cap.
            for s in &f.location.unwrap().first {
                let z = s.position.unwrap()[2];
                assert!(z < 0.005 + 0.03 * 0.5, "{z}");
            }
        }
    }

    #[test]
    fn its_clean_twins_without_b_or_with_the_wall_farther_back_than_the_push() {
        assert!(run(super::check, &sphere_before_wall(0.005, 0.0)).is_none());
        // 5 cm in front of the wall: B = 1 pushes 1 cm, the line stays.
        assert!(run(super::check, &sphere_before_wall(0.08, 1.0)).is_none());
    }
}
