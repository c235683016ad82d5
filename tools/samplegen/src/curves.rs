//! `curves.json`: example curves for `celkit lines strip`, one of each kind
//! it builds: a 3-D polyline with a surface normal (`up`), a flat cubic
//! Bézier, a flat Bézier chain (an S-curve), and closed patches (an ellipse
//! and a closed Bézier) that carry the border of a rectangle of texel lines.
//! Every strip samples a line that `lines.json` really draws: `row` is the
//! line's first ink row, `thickness` its ink rows, `columns` the texel range
//! mapped along the curve. The format is documented in samples/README.md.

use serde_json::{json, Value};

use crate::atlas;

/// The example curves.
pub fn curves() -> Value {
    let collar = (atlas::TORSO.y + atlas::COLLAR_LINE_ROW) as u32;
    let cuff = (atlas::arm_region(1.0).y + atlas::CUFF_LINE_ROW) as u32;
    let thickness = atlas::LINE_WIDTH as u32;
    let [x0, y0, x1, y1] = atlas::POCKET;
    let rect = json!({
        "min": [x0 as u32, (atlas::TORSO.y + y0) as u32],
        "max": [x1 as u32, (atlas::TORSO.y + y1) as u32],
        "width": thickness,
    });
    json!({
        "texture_size": [crate::grid::ATLAS, crate::grid::ATLAS],
        "tolerance": { "pixels": 0.5 },
        "curves": [
            {
                "name": "sleeve_seam",
                "row": cuff,
                "thickness": thickness,
                "columns": [129.0, 191.0],
                "polyline": [
                    [0.19, 0.43, 0.0], [0.205, 0.36, 0.01], [0.225, 0.28, 0.02],
                    [0.245, 0.2, 0.025], [0.26, 0.12, 0.03]
                ],
                "up": [0.96, 0.28, 0.0],
                "width": [[0.0, 0.0], [0.1, 0.004], [0.85, 0.004], [1.0, 0.0]]
            },
            {
                "name": "brow",
                "row": atlas::CHEEK_ROW as u32,
                "thickness": thickness,
                "columns": atlas::CHEEKS[0],
                "bezier": [[-0.04, 0.0], [-0.015, 0.012], [0.015, 0.012], [0.04, 0.0]],
                "width": [[0.0, 0.0005], [0.5, 0.002], [1.0, 0.0005]]
            },
            {
                "name": "s_curve",
                "row": collar,
                "thickness": thickness,
                "columns": [33.0, 95.0],
                "bezier": [
                    [0.0, 0.0], [0.05, 0.05], [0.1, 0.05], [0.15, 0.0],
                    [0.2, -0.05], [0.25, -0.05], [0.3, 0.0]
                ],
                "width": 0.003
            }
        ],
        "patches": [
            {
                "name": "muscle_bulge",
                "rect": rect,
                "ellipse": { "center": [0.0, 0.0], "radii": [0.05, 0.03], "rotation_deg": 20.0 },
                "width": 0.003
            },
            {
                "name": "pocket_flap",
                "rect": rect,
                "bezier": [
                    [0.0, 0.03], [0.022, 0.03], [0.04, 0.0165], [0.04, 0.0],
                    [0.04, -0.019], [0.022, -0.035], [0.0, -0.035],
                    [-0.022, -0.035], [-0.04, -0.019], [-0.04, 0.0],
                    [-0.04, 0.0165], [-0.022, 0.03], [0.0, 0.03]
                ],
                "width": 0.002
            }
        ]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_strip_samples_ink_that_the_line_spec_draws() {
        let spec = atlas::line_spec();
        let texels = atlas::render_lines(&spec);
        let size = crate::grid::ATLAS as usize;
        let file = curves();
        for c in file["curves"].as_array().unwrap() {
            let row = c["row"].as_u64().unwrap() as usize;
            let rows = row..row + c["thickness"].as_u64().unwrap() as usize;
            let cols = &c["columns"];
            let (x0, x1) = (
                cols[0].as_f64().unwrap() as usize,
                cols[1].as_f64().unwrap() as usize,
            );
            for y in rows {
                for x in x0..x1 {
                    assert_eq!(texels[y * size + x], 0.0, "{}: texel ({x}, {y})", c["name"]);
                }
            }
            assert_eq!(
                texels[(row - 1) * size + x0],
                1.0,
                "{}: paper above",
                c["name"]
            );
        }
        for p in file["patches"].as_array().unwrap() {
            assert!(
                spec["rects"].as_array().unwrap().contains(&p["rect"]),
                "{}",
                p["name"]
            );
            if let Some(points) = p["bezier"].as_array() {
                assert_eq!(points.len() % 3, 1, "{}: 3n + 1 points", p["name"]);
                assert_eq!(points.first(), points.last(), "{}: closed", p["name"]);
            }
        }
    }
}
