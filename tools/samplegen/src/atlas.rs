//! The texture atlas layout shared by every sample texture, and the line
//! texture spec (`lines.json`, the format `celkit lines texture` reads): the
//! Motomura lines of CONVENTIONS.md §6, horizontal and vertical texel runs
//! only, placed on texel rows and columns that the lattices of
//! [`crate::body`] put mesh edges on.
//!
//! Atlas, 256² texels (x right, y down, as glTF UVs):
//!
//! | texels x, y, w, h     | piece |
//! |-----------------------|-------|
//! | 0, 0, 128, 128        | head |
//! | 128, 0, 128, 96       | hair cap |
//! | 128, 96, 8·11, 32     | hair strands, 8 texels each (5 bangs, 6 back) |
//! | 216, 96, 16, 32 (×2)  | fists, left then right |
//! | 248, 96, 8, 32        | the hair tuft (strand slot 15) |
//! | 0, 128, 128, 128      | torso; the neck and collar rows use the middle 64 texels |
//! | 128, 128, 64, 128     | left arm; 192, 128 the right arm |

use serde_json::{json, Value};

use crate::grid::Region;

/// Head region.
pub const HEAD: Region = Region::new(0.0, 0.0, 128.0, 128.0);
/// Hair cap region.
pub const HAIR: Region = Region::new(128.0, 0.0, 128.0, 96.0);
/// Torso region.
pub const TORSO: Region = Region::new(0.0, 128.0, 128.0, 128.0);
/// Number of strands over the forehead.
pub const BANGS: usize = 5;
/// Number of strands down the back.
pub const BACK_STRANDS: usize = 6;

/// Strand slot of the hair tuft (the atlas's last 8 texels of the strand row).
pub const TUFT_SLOT: usize = 15;

/// Width of every texture line, texels (Motomura: texture lines have one width).
pub const LINE_WIDTH: f32 = 2.0;
/// Head texel row of the cheek lines.
pub const CHEEK_ROW: f32 = 72.0;
/// Head texel column ranges of the cheek lines (the face's front is x = 64),
/// each two 4-texel lattice columns wide.
pub const CHEEKS: [[f32; 2]; 2] = [[44.0, 52.0], [76.0, 84.0]];
/// Torso texel row of the collar's hard rim.
pub const COLLAR_RIM: f32 = 32.0;
/// Width of the torso region the neck and collar rows are unwrapped onto.
pub const NECK_SPAN: f32 = 64.0;
/// Torso rows down to which the narrow span holds, and where the full width
/// is reached.
pub const NECK_SPAN_ROWS: [f32; 2] = [40.0, 48.0];

/// Width of the torso region that torso row `row` is unwrapped onto: the
/// narrow neck span, widening linearly to the full region below the collar.
pub fn torso_span(row: f32) -> f32 {
    let [narrow, full] = NECK_SPAN_ROWS;
    let f = ((row - narrow) / (full - narrow)).clamp(0.0, 1.0);
    NECK_SPAN + (TORSO.w - NECK_SPAN) * f
}

/// The neck and collar part of the torso region.
pub fn neck_region() -> Region {
    Region::new(
        TORSO.x + (TORSO.w - NECK_SPAN) * 0.5,
        TORSO.y,
        NECK_SPAN,
        TORSO.h,
    )
}

/// Torso texel row of the collar stitch line, just under the rim.
pub const COLLAR_LINE_ROW: f32 = 34.0;
/// Torso texel rows of the belt's top and bottom lines.
pub const BELT_ROWS: [f32; 2] = [84.0, 92.0];
/// Torso texels of the chest pocket rectangle: min x, min y, max x, max y.
pub const POCKET: [f32; 4] = [68.0, 60.0, 80.0, 76.0];
/// Arm texel row of the cuff line, below the cuff's top rim.
pub const CUFF_LINE_ROW: f32 = 106.0;

/// Region of strand slot `k`.
pub fn strand_region(k: usize) -> Region {
    Region::new(128.0 + 8.0 * k as f32, 96.0, 8.0, 32.0)
}

/// Arm region for `side` +1 (left) or −1 (right).
pub fn arm_region(side: f32) -> Region {
    Region::new(if side > 0.0 { 128.0 } else { 192.0 }, 128.0, 64.0, 128.0)
}

/// Fist region for `side` +1 (left) or −1 (right).
pub fn hand_region(side: f32) -> Region {
    Region::new(if side > 0.0 { 216.0 } else { 232.0 }, 96.0, 16.0, 32.0)
}

/// Every cell of the atlas, one per UV island.
pub fn cells() -> Vec<Region> {
    let mut cells = vec![HEAD, HAIR, TORSO, arm_region(1.0), arm_region(-1.0)];
    cells.extend((0..BANGS + BACK_STRANDS).map(strand_region));
    cells.push(strand_region(TUFT_SLOT));
    cells.extend([hand_region(1.0), hand_region(-1.0)]);
    cells
}

/// Torso lattice rows that line edges need (both sides of every line).
pub fn torso_line_rows() -> Vec<f32> {
    let [_, y0, _, y1] = POCKET;
    let mut rows = vec![COLLAR_LINE_ROW, COLLAR_LINE_ROW + LINE_WIDTH];
    for y in BELT_ROWS {
        rows.extend([y, y + LINE_WIDTH]);
    }
    rows.extend([y0, y0 + LINE_WIDTH, y1 - LINE_WIDTH, y1]);
    rows
}

/// Torso lattice columns that the pocket's vertical sides need.
pub fn torso_line_columns() -> Vec<f32> {
    let [x0, _, x1, _] = POCKET;
    vec![x0, x0 + LINE_WIDTH, x1 - LINE_WIDTH, x1]
}

/// Texel coordinates as the integers the spec format uses.
fn texel(p: [f32; 2]) -> [u32; 2] {
    p.map(|v| v as u32)
}

fn segment(from: [f32; 2], to: [f32; 2]) -> Value {
    json!({ "from": texel(from), "to": texel(to), "width": LINE_WIDTH as u32 })
}

/// A line round a lathed piece at atlas row `y`, over the whole width of its
/// cell: across the island and on into the gutter on both sides, so that
/// both sides of the UV seam at the back (the island's left and right
/// edges, one place on the model) read ink and the line runs on unbroken.
fn ring(region: Region, y: f32) -> Value {
    segment([region.x, y], [region.x + region.w, y])
}

/// The line-texture spec: every line in atlas texels.
pub fn line_spec() -> Value {
    let torso_row = |y: f32| TORSO.y + y;
    let mut segments = vec![
        // Cheek lines, one per cheek, across two head lattice columns.
        segment([CHEEKS[0][0], CHEEK_ROW], [CHEEKS[0][1], CHEEK_ROW]),
        segment([CHEEKS[1][0], CHEEK_ROW], [CHEEKS[1][1], CHEEK_ROW]),
        // Collar stitch, round the torso.
        ring(neck_region(), torso_row(COLLAR_LINE_ROW)),
    ];
    for y in BELT_ROWS {
        segments.push(ring(TORSO, torso_row(y)));
    }
    for side in [1.0, -1.0] {
        let r = arm_region(side);
        segments.push(ring(r, r.y + CUFF_LINE_ROW));
    }
    let [x0, y0, x1, y1] = POCKET;
    json!({
        "size": [crate::grid::ATLAS, crate::grid::ATLAS],
        "paper": 1.0,
        "ink": 0.0,
        "segments": segments,
        "rects": [ {
            "min": texel([x0, torso_row(y0)]),
            "max": texel([x1, torso_row(y1)]),
            "width": LINE_WIDTH as u32,
        } ],
    })
}

/// The lines for the README: name, texels, where on the mesh.
pub fn line_notes() -> Vec<[String; 3]> {
    let w = LINE_WIDTH;
    let t = TORSO.y;
    let [x0, y0, x1, y1] = POCKET;
    let (left, right) = (arm_region(1.0), arm_region(-1.0));
    vec![
        [
            "cheek lines".into(),
            format!(
                "x {}..{} and {}..{}, y {CHEEK_ROW}..{}",
                CHEEKS[0][0],
                CHEEKS[0][1],
                CHEEKS[1][0],
                CHEEKS[1][1],
                CHEEK_ROW + w
            ),
            "head: a short stroke across each cheek, between two rings and two columns of edges".into(),
        ],
        [
            "collar stitch".into(),
            format!(
                "x {}..{}, y {}..{}",
                neck_region().x,
                neck_region().x + NECK_SPAN,
                t + COLLAR_LINE_ROW,
                t + COLLAR_LINE_ROW + w
            ),
            "torso: the ring just under the collar's hard rim (the neck and collar rows are unwrapped onto the middle 64 texels)".into(),
        ],
        [
            "belt".into(),
            format!(
                "x {}..{}, y {}..{} and {}..{}",
                TORSO.x,
                TORSO.x + TORSO.w,
                t + BELT_ROWS[0],
                t + BELT_ROWS[0] + w,
                t + BELT_ROWS[1],
                t + BELT_ROWS[1] + w
            ),
            "torso: the belt's top and bottom rings".into(),
        ],
        [
            "chest pocket".into(),
            format!("rect min ({x0}, {}) max ({x1}, {})", t + y0, t + y1),
            "torso: a rectangle on the left chest; extra rings and columns of edges frame all four sides".into(),
        ],
        [
            "cuffs".into(),
            format!(
                "x {}..{} and {}..{}, y {}..{}",
                left.x,
                left.x + left.w,
                right.x,
                right.x + right.w,
                left.y + CUFF_LINE_ROW,
                left.y + CUFF_LINE_ROW + w
            ),
            "arms: a ring on each cuff band, below its top rim".into(),
        ],
    ]
}

/// Renders a line spec to one value per texel (row-major), by the rules of
/// the spec format: a horizontal segment from (x0, y) to (x1, y) of width w
/// inks columns x0..x1−1 of rows y..y+w−1 (vertical: axes swapped); a rect is
/// the border of min..max (max exclusive) drawn inward with its width.
pub fn render_lines(spec: &Value) -> Vec<f32> {
    let size = ATLAS_USIZE;
    let paper = spec["paper"].as_f64().unwrap_or(1.0) as f32;
    let ink = spec["ink"].as_f64().unwrap_or(0.0) as f32;
    let mut texels = vec![paper; size * size];
    let mut fill = |x0: usize, y0: usize, x1: usize, y1: usize, value: f32| {
        for y in y0..y1.min(size) {
            for x in x0..x1.min(size) {
                texels[y * size + x] = value;
            }
        }
    };
    let num = |v: &Value| v.as_f64().unwrap_or(0.0) as usize;
    for s in spec["segments"].as_array().into_iter().flatten() {
        let (from, to, w) = (&s["from"], &s["to"], num(&s["width"]));
        let value = s["ink"].as_f64().map_or(ink, |v| v as f32);
        let (fx, fy, tx, ty) = (num(&from[0]), num(&from[1]), num(&to[0]), num(&to[1]));
        if fy == ty {
            fill(fx.min(tx), fy, fx.max(tx), fy + w, value);
        } else {
            fill(fx, fy.min(ty), fx + w, fy.max(ty), value);
        }
    }
    for r in spec["rects"].as_array().into_iter().flatten() {
        let (min, max, w) = (&r["min"], &r["max"], num(&r["width"]));
        let value = r["ink"].as_f64().map_or(ink, |v| v as f32);
        let (x0, y0, x1, y1) = (num(&min[0]), num(&min[1]), num(&max[0]), num(&max[1]));
        fill(x0, y0, x1, y0 + w, value);
        fill(x0, y1 - w, x1, y1, value);
        fill(x0, y0, x0 + w, y1, value);
        fill(x1 - w, y0, x1, y1, value);
    }
    texels
}

const ATLAS_USIZE: usize = crate::grid::ATLAS as usize;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn horizontal_segment_inks_columns_x0_to_x1_minus_one_of_rows_y_to_y_plus_w() {
        let spec = json!({ "paper": 1.0, "ink": 0.0,
            "segments": [ { "from": [10, 20], "to": [14, 20], "width": 2 } ] });
        let t = render_lines(&spec);
        let at = |x: usize, y: usize| t[y * ATLAS_USIZE + x];
        for y in 20..22 {
            for x in 10..14 {
                assert_eq!(at(x, y), 0.0);
            }
            assert_eq!(at(9, y), 1.0);
            assert_eq!(at(14, y), 1.0);
        }
        assert_eq!(at(10, 19), 1.0);
        assert_eq!(at(10, 22), 1.0);
        assert_eq!(t.iter().filter(|&&v| v == 0.0).count(), 8);
    }

    #[test]
    fn rect_border_is_drawn_inward() {
        let spec = json!({ "rects": [ { "min": [0, 0], "max": [6, 5], "width": 2 } ] });
        let t = render_lines(&spec);
        let inked = t.iter().filter(|&&v| v == 0.0).count();
        assert_eq!(inked, 6 * 5 - 2); // only the 2×1 inside stays paper
        assert_eq!(t[2 * ATLAS_USIZE + 2], 1.0);
        assert_eq!(t[2 * ATLAS_USIZE + 3], 1.0);
    }

    #[test]
    fn cells_tile_the_atlas_without_overlap() {
        let cells = cells();
        let area: f32 = cells.iter().map(|c| c.w * c.h).sum();
        assert_eq!(area, 256.0 * 256.0);
        for (i, a) in cells.iter().enumerate() {
            assert!(a.x >= 0.0 && a.y >= 0.0 && a.x + a.w <= 256.0 && a.y + a.h <= 256.0);
            for b in &cells[i + 1..] {
                let apart =
                    a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y;
                assert!(apart, "{a:?} overlaps {b:?}");
            }
        }
    }

    #[test]
    fn every_island_keeps_its_gutter_inside_its_cell() {
        // Each triangle lies in one cell, at least a gutter from its edges:
        // neighbouring islands are two gutters apart, none touches the texture's edge.
        let g = crate::grid::GUTTER;
        let cells = cells();
        let profile = cel_profile::Profile::ggxrd();
        for data in crate::character::clean_pieces(&profile) {
            for tri in data.surface.triangles() {
                let texels = tri.map(|v| data.surface.uvs[v].map(|c| c * 256.0));
                let inside = |c: &Region| {
                    texels.iter().all(|[x, y]| {
                        (c.x + g..=c.x + c.w - g).contains(x)
                            && (c.y + g..=c.y + c.h - g).contains(y)
                    })
                };
                assert!(
                    cells.iter().any(inside),
                    "{}: triangle {tri:?} at {texels:?} is in no cell's island",
                    data.piece.name()
                );
            }
        }
    }

    #[test]
    fn sample_spec_has_only_axis_aligned_segments_inside_the_texture() {
        let spec = line_spec();
        for s in spec["segments"].as_array().unwrap() {
            let (f, t) = (&s["from"], &s["to"]);
            assert!(f[0] == t[0] || f[1] == t[1], "{s}");
            for v in [&f[0], &f[1], &t[0], &t[1]] {
                assert!((0.0..=256.0).contains(&v.as_f64().unwrap()));
            }
        }
    }
}
