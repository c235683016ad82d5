//! `LINE_DIAGONAL`, the texture rule: ink texels of the line texture that
//! are not on a horizontal or vertical run (`cel_ink::off_axis_texels`:
//! corner-only contacts, or no run of `cel_ink::MIN_RUN` texels either
//! way). They show as square steps when magnified (CONVENTIONS.md §6).

use cel_ink::{off_axis_texels, Runs, MIN_RUN};
use cel_report::{Field, Finding, Location, LocationKind, Shape};

use super::rules;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "texels",
        Shape::Count,
        "ink texels off any horizontal or vertical run",
    ),
    Field::new(
        "minRun",
        Shape::Count,
        "the shortest run that counts as a line",
    )
    .unit("texels"),
];

/// The finding for a mask, if any texel is off-axis. `pointer` names the
/// texture in the glTF (empty for a plain image file).
pub fn check(runs: &Runs, pointer: &str) -> Option<Finding> {
    let texels = off_axis_texels(runs);
    let [x, y] = *texels.first()?;
    let mut location = Location::new(LocationKind::Texel, runs.width as u64 * runs.height as u64);
    for [tx, ty] in &texels {
        location.add_texel(*tx, *ty);
    }
    Some(
        rules::finding(
            rules::DIAGONAL,
            format!(
                "{} ink texel(s) are not on a horizontal or vertical run, first at texel ({x}, {y}): \
                 they will show as square steps when magnified",
                texels.len()
            ),
        )
        .at_pointer(pointer)
        .with_location(location)
        .with_values(serde_json::json!({ "texels": texels.len(), "minRun": MIN_RUN }))
        .with_hint(
            "draw only horizontal and vertical texel lines; make curves and diagonals by \
             mapping a straight texel row onto them in the UV layout (`celkit lines strip`)",
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::LineMask;

    #[test]
    fn a_staircase_is_one_error_at_the_texture_and_straight_lines_are_none() {
        let mut clean = LineMask::filled(16, 16, 1.0);
        for x in 2..14 {
            clean.set(x, 4, 0.0);
        }
        assert!(check(&clean.runs(), "").is_none());
        let mut stairs = clean.clone();
        for i in 0..4 {
            stairs.set(12 + i % 2, 8 + i, 0.0);
        }
        let finding = check(&stairs.runs(), "/textures/2").unwrap();
        assert_eq!(finding.code, "LINE_DIAGONAL");
        assert_eq!(finding.severity, cel_report::Severity::Error);
        assert_eq!(finding.pointer, "/textures/2");
        assert_eq!(finding.location.unwrap().count, 4);
    }
}
