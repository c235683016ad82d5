//! The checker of line textures (the generator's twin): finds ink texels
//! that are not part of a horizontal or vertical run. Motomura's
//! observation (CONVENTIONS.md §6): a single texel, or texels touching only
//! at their corners (a diagonal staircase), shows its square shape when
//! magnified; runs along a row or column, smoothed by bilinear filtering, do not.
//!
//! A texel is flagged when it touches an ink texel only at a corner (the
//! diagonal neighbour is ink, both texels between are paper), or when
//! neither its horizontal nor its vertical run reaches [`MIN_RUN`] texels
//! (an isolated texel or a short staircase step).

use cel_report::{Finding, Location, LocationKind, Severity};

use crate::runs::Runs;

/// Shortest run that counts as a straight line.
pub const MIN_RUN: u32 = 3;

/// The ink texels of `runs` that do not lie on a straight run, in row order.
pub fn non_axis_texels(runs: &Runs) -> Vec<[u32; 2]> {
    let mut out = Vec::new();
    let ink = |x: i64, y: i64| {
        x >= 0
            && y >= 0
            && x < runs.width as i64
            && y < runs.height as i64
            && runs.is_ink(x as u32, y as u32)
    };
    for y in 0..runs.height {
        for x in 0..runs.width {
            if !runs.is_ink(x, y) {
                continue;
            }
            let i = y as usize * runs.width as usize + x as usize;
            let short = runs.h_run[i] < MIN_RUN && runs.v_run[i] < MIN_RUN;
            let (xi, yi) = (x as i64, y as i64);
            let corner = [(-1, -1), (1, -1), (-1, 1), (1, 1)]
                .iter()
                .any(|&(dx, dy)| ink(xi + dx, yi + dy) && !ink(xi + dx, yi) && !ink(xi, yi + dy));
            if short || corner {
                out.push([x, y]);
            }
        }
    }
    out
}

/// The `LINE_TEXEL_DIAGONAL` finding for a mask, if any texel is off-axis.
/// `pointer` names the texture in the glTF (empty for a plain image file).
pub fn diagonal_finding(runs: &Runs, pointer: &str) -> Option<Finding> {
    let texels = non_axis_texels(runs);
    if texels.is_empty() {
        return None;
    }
    let mut location = Location::new(LocationKind::Texel, runs.width as u64 * runs.height as u64);
    for [x, y] in &texels {
        location.add_texel(*x, *y);
    }
    let [x, y] = texels[0];
    Some(
        Finding::new(
            crate::check::rules::DIAGONAL,
            Severity::Error,
            format!(
                "{} ink texel(s) are not on a horizontal or vertical run, first at texel ({x}, {y}): \
                 they will show as square steps when magnified",
                texels.len()
            ),
        )
        .at_pointer(pointer)
        .with_location(location)
        .with_values(serde_json::json!({ "texels": texels.len(), "min_run": MIN_RUN }))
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
    fn staircase_is_flagged_and_straight_lines_are_not() {
        let mut clean = LineMask::filled(16, 16, 1.0);
        for x in 2..14 {
            clean.set(x, 4, 0.0);
        }
        for y in 6..14 {
            clean.set(8, y, 0.0);
            clean.set(9, y, 0.0);
        }
        assert!(non_axis_texels(&Runs::analyse(&clean)).is_empty());
        assert!(diagonal_finding(&Runs::analyse(&clean), "").is_none());

        let mut stairs = clean.clone();
        for i in 0..4 {
            stairs.set(12 + i % 2, 8 + i, 0.0);
        }
        stairs.set(0, 15, 0.0); // a lone texel
        let texels = non_axis_texels(&Runs::analyse(&stairs));
        assert!(
            texels.contains(&[12, 8]) && texels.contains(&[13, 9]),
            "{texels:?}"
        );
        assert!(texels.contains(&[0, 15]));
        assert!(!texels.contains(&[5, 4]));
        let finding = diagonal_finding(&Runs::analyse(&stairs), "/textures/2").unwrap();
        assert_eq!(finding.code, "LINE_TEXEL_DIAGONAL");
        assert_eq!(finding.pointer, "/textures/2");
        assert_eq!(finding.location.unwrap().count, texels.len() as u64);
    }
}
