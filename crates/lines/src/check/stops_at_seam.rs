//! `LINE_STOPS_AT_SEAM`: a line that ends just short of a UV seam
//! ([`super::seam_edges`]) instead of running on across it. A line run
//! (a row of a horizontal line, a column of a vertical one, of the ink this
//! primitive samples) ends where the next texel along it is paper; from
//! that end, [`REACH`] texels further along the run's direction, a side of
//! a seam is crossed: the line stops at the seam on this side, and on the
//! model it breaks there (or fades, when it stops exactly on the seam: the
//! filter reads half paper). A line drawn on across the seam into the
//! gutter ends beyond it and is fine; a seam along the line's own row
//! crosses nothing. Line ends are counted once per line and direction.

use std::collections::BTreeSet;

use cel_ink::Orientation;
use cel_report::{Field, Finding, Location, LocationKind, Sample, Shape};

use super::seam_edges::{seam_edges, SeamSide};
use super::{rules, UvLayout};

/// How far before a seam a line end counts as stopping at it, texels.
pub const REACH: f64 = 2.0;

/// Slack for an end exactly on the seam, texels.
const EPS: f64 = 1e-6;

/// A line end: the texel boundary where the ink stops, the direction the
/// run was going (a unit axis), the last ink texel.
#[derive(Debug, Clone, Copy)]
struct End {
    at: [f64; 2],
    direction: [f64; 2],
    texel: [u32; 2],
}

/// Where the ray from `end` along its direction meets `side`, as the
/// distance from the end, if within [0, REACH]. A side parallel to the ray
/// (a seam along the line's own row) never meets it.
fn meets(end: &End, side: &SeamSide) -> Option<f64> {
    let [a, b] = side.texel;
    // The axis across the ray, and the one along it.
    let (across, along) = if end.direction[0] != 0.0 {
        (1, 0)
    } else {
        (0, 1)
    };
    let (da, db) = (a[across] - end.at[across], b[across] - end.at[across]);
    if da * db > 0.0 || da == db {
        return None;
    }
    let s = da / (da - db);
    let hit = a[along] + s * (b[along] - a[along]);
    let distance = (hit - end.at[along]) * end.direction[along];
    (-EPS..=REACH + EPS).contains(&distance).then_some(distance)
}

/// The ends of the runs through the ink texels this primitive samples.
fn line_ends(layout: &UvLayout) -> Vec<End> {
    let runs = layout.runs;
    let texels: BTreeSet<[u32; 2]> = layout
        .triangles
        .iter()
        .flat_map(|t| t.near.iter().copied())
        .collect();
    let ink = |x: i64, y: i64| {
        (0..runs.width as i64).contains(&x)
            && (0..runs.height as i64).contains(&y)
            && runs.is_ink(x as u32, y as u32)
    };
    let mut ends = Vec::new();
    for [x, y] in texels {
        let (fx, fy, ix, iy) = (x as f64, y as f64, x as i64, y as i64);
        match runs.orientation(x, y) {
            Some((Orientation::Horizontal, _)) => {
                if !ink(ix + 1, iy) {
                    ends.push(End {
                        at: [fx + 1.0, fy + 0.5],
                        direction: [1.0, 0.0],
                        texel: [x, y],
                    });
                }
                if !ink(ix - 1, iy) {
                    ends.push(End {
                        at: [fx, fy + 0.5],
                        direction: [-1.0, 0.0],
                        texel: [x, y],
                    });
                }
            }
            Some((Orientation::Vertical, _)) => {
                if !ink(ix, iy + 1) {
                    ends.push(End {
                        at: [fx + 0.5, fy + 1.0],
                        direction: [0.0, 1.0],
                        texel: [x, y],
                    });
                }
                if !ink(ix, iy - 1) {
                    ends.push(End {
                        at: [fx + 0.5, fy],
                        direction: [0.0, -1.0],
                        texel: [x, y],
                    });
                }
            }
            _ => {}
        }
    }
    ends
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "lineEnds",
        Shape::Count,
        "line ends that stop short of a UV seam",
    ),
    Field::new(
        "reachTexels",
        Shape::Count,
        "how near the seam an end must come",
    )
    .unit("texels"),
];

/// Runs the rule.
pub fn check(layout: &UvLayout) -> Option<Finding> {
    let seams = seam_edges(layout)?;
    if seams.seams.is_empty() {
        return None;
    }
    let sides: Vec<&SeamSide> = seams.seams.iter().flatten().collect();
    // (line, direction) → (end, side, distance), the nearest seam of the first run end.
    let mut stopped: std::collections::BTreeMap<(u32, [i8; 2]), (End, &SeamSide, f64)> =
        Default::default();
    for end in line_ends(layout) {
        let nearest = sides
            .iter()
            .filter_map(|side| Some((*side, meets(&end, side)?)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some((side, distance)) = nearest else {
            continue;
        };
        let line = layout
            .runs
            .line_at(end.texel[0], end.texel[1])
            .unwrap_or(u32::MAX);
        let key = (line, end.direction.map(|d| d as i8));
        stopped.entry(key).or_insert((end, side, distance));
    }
    let (first_end, first_side, first_distance) = *stopped.values().next()?;
    let mut location = Location::new(LocationKind::Triangle, layout.triangles.len() as u64);
    for (end, side, _) in stopped.values() {
        location.add(Sample {
            index: Some(side.triangle as u64),
            position: layout
                .triangles
                .iter()
                .find(|t| t.index == side.triangle)
                .map(|t| t.centroid()),
            texel: Some(end.texel),
        });
    }
    Some(
        rules::finding(
            rules::STOPS_AT_SEAM,
            format!(
                "{} line end(s) stop within {REACH} texels of a UV seam instead of continuing \
                 across it (first: the line at texel {:?} stops {first_distance:.1} texels \
                 before the seam of triangle {}): the line breaks there on the model",
                location.count, first_end.texel, first_side.triangle
            ),
        )
        .at_pointer(&layout.pointer)
        .with_values(serde_json::json!({ "lineEnds": location.count, "reachTexels": REACH }))
        .with_location(location)
        .with_hint(
            "draw the line on across the seam: past the island's edge into the gutter on both \
             sides, on the texels where the two sides of the seam meet",
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::super::testmesh;
    use super::super::*;

    fn run(p: &cel_scene::Primitive) -> Vec<Finding> {
        testmesh::run(p, |l: &UvLayout| super::check(l).into_iter().collect())
    }

    /// A strip along the test mask's line (ink columns 8..56 of rows
    /// 30..32) from column 4 to a seam at column `seam`, where it goes on
    /// on the model but jumps in UV to rows with no ink (39..43): the seam's
    /// side on the line's rows is the vertical edge at `seam`.
    fn seamed(seam: f32) -> cel_scene::Primitive {
        let (mut positions, mut uvs, mut indices) = (Vec::new(), Vec::new(), Vec::new());
        let mut part = |columns: &[f32], rows: [f32; 2]| {
            for (k, &x) in columns.iter().enumerate() {
                let base = positions.len() as u32;
                positions.extend([[x / 64.0, 0.02, 0.0], [x / 64.0, -0.02, 0.0]]);
                uvs.extend([[x / 64.0, rows[0] / 64.0], [x / 64.0, rows[1] / 64.0]]);
                if k > 0 {
                    let (l0, r0, l1, r1) = (base - 2, base - 1, base, base + 1);
                    indices.extend([r0, r1, l0, l0, r1, l1]);
                }
            }
        };
        part(&[4.0, 20.0, 36.0, seam], [29.0, 33.0]);
        part(&[seam, seam + 8.0], [39.0, 43.0]);
        let mut p = cel_scene::Primitive::from_positions(positions);
        p.texcoords = vec![uvs];
        p.indices = Some(indices);
        p
    }

    #[test]
    fn a_line_ending_just_before_a_seam_is_found_and_one_crossing_it_is_not() {
        // The line ends at column 56; a seam two texels on, at 57.5, catches it.
        let f = run(&seamed(57.5));
        assert_eq!(f.len(), 1, "{f:?}");
        assert_eq!(f[0].code, "LINE_STOPS_AT_SEAM");
        assert!(f[0].message.contains("1.5 texels"), "{}", f[0].message);
        // Exactly on the seam: the filter reads half paper there.
        assert_eq!(run(&seamed(56.0)).len(), 1);
        // The clean twins: the seam over the line (it continues across) and far past its end.
        assert!(run(&seamed(40.0)).is_empty());
        assert!(run(&seamed(58.5)).is_empty());
    }
}
