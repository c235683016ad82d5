//! `curves.json`: example curves for `celkit lines strip`, one of each kind
//! the strip builder takes (a 3-D polyline with an up direction, a flat cubic
//! Bézier, a closed ellipse patch). The format is documented in
//! samples/README.md. Each curve names the texels it carries: `texels.u` is
//! the column range mapped along the curve, `texels.v` the row range mapped
//! across it (the ink rows of a line plus a paper row on each side); `width`
//! is the strip's world width, a number or `[fraction of length, width]`
//! pairs, so a line can taper to an end.

use serde_json::{json, Value};

use crate::atlas;

/// The example curves.
pub fn curves() -> Value {
    let collar = atlas::TORSO.y + atlas::COLLAR_LINE_ROW;
    let cuff = atlas::arm_region(1.0).y + atlas::CUFF_LINE_ROW;
    let cheek = atlas::CHEEK_ROW;
    let w = atlas::LINE_WIDTH;
    let [x0, y0, x1, y1] = atlas::POCKET;
    let pocket_top = atlas::TORSO.y + y0;
    json!({
        "texture_size": [crate::grid::ATLAS, crate::grid::ATLAS],
        "tolerance": { "chord": 0.0005, "width": 0.0002, "units": "world" },
        "curves": [
            {
                "name": "sleeve_seam",
                "kind": "polyline",
                "points": [
                    [0.19, 0.43, 0.0], [0.205, 0.36, 0.01], [0.225, 0.28, 0.02],
                    [0.245, 0.2, 0.025], [0.26, 0.12, 0.03]
                ],
                "up": [1.0, 0.3, 0.0],
                "texels": { "u": [128, 192], "v": [cuff - 1.0, cuff + w + 1.0] },
                "width": [[0.0, 0.0], [0.1, 0.004], [0.85, 0.004], [1.0, 0.0]]
            },
            {
                "name": "brow",
                "kind": "bezier",
                "points": [[-0.04, 0.0], [-0.015, 0.012], [0.015, 0.012], [0.04, 0.0]],
                "texels": { "u": [40, 48], "v": [cheek - 1.0, cheek + w + 1.0] },
                "width": 0.002
            },
            {
                "name": "collar_ring",
                "kind": "ellipse",
                "closed": true,
                "centre": [0.0, 0.5, -0.005],
                "axes": [[0.056, 0.0, 0.0], [0.0, 0.0, 0.051]],
                "up": [0.0, 1.0, 0.0],
                "texels": { "u": [0, 128], "v": [collar - 1.0, collar + w + 1.0] },
                "width": 0.003
            },
            {
                "name": "shoulder_bulge",
                "kind": "ellipse",
                "closed": true,
                "centre": [0.2, 0.4, 0.02],
                "axes": [[0.0, 0.05, 0.0], [0.0, 0.0, 0.035]],
                "up": [1.0, 0.0, 0.0],
                "rect": { "min": [x0, pocket_top], "max": [x1, atlas::TORSO.y + y1] },
                "width": 0.003
            }
        ]
    })
}
