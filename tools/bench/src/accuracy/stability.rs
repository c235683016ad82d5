//! The stability scenes of `cel-stability` for docs/ACCURACY.md: each
//! family measured at the size its test measures it (so the page and the
//! tests read the same numbers), written to `stability.csv`, and rendered
//! at twice that size for the pictures (`stability_*.png`, several frames
//! side by side), with the B sweep and the plate's tilt as charts.

use std::path::Path;

use anyhow::{Context, Result};
use cel_preview::{Image, LineFilter};
use cel_stability::{hard_edges, open_borders, thin_parts, uv_layouts, z_offset};

use super::frames::Spread;
use super::{write_csv, Row};
use crate::chart::scatter::{draw, Scatter};

/// The size the tests measure at; pictures are twice it.
const SIZE: u32 = 128;

/// A row of `stability.csv` (its names may not hold the CSV's commas).
fn row(scene: &str, setting: impl ToString, method: &str, metric: &str, value: f64) -> Row {
    Row {
        scene: scene.into(),
        setting: setting.to_string().replace(',', ";"),
        method: method.replace(',', ";"),
        metric: metric.into(),
        value: Spread::of(&[value]),
        ms: Spread::of(&[0.0]),
        bytes: 0,
        label: String::new(),
    }
}

fn write_png(out: &Path, name: &str, frames: &[Image], columns: u32) -> Result<()> {
    let sheet = Image::sheet(frames, columns, [255, 255, 255, 255]);
    let path = out.join(format!("stability_{name}.png"));
    std::fs::write(&path, sheet.to_png()?).with_context(|| format!("{}", path.display()))
}

/// `image` with `pixels` painted red: where a line is missing.
fn marked(image: &Image, pixels: &[[u32; 2]]) -> Image {
    let mut out = image.clone();
    for [x, y] in pixels {
        let i = ((y * out.width + x) * 4) as usize;
        out.rgba[i..i + 4].copy_from_slice(&[230, 30, 30, 255]);
    }
    out
}

fn hard_edge_rows(out: &Path, rows: &mut Vec<Row>) -> Result<()> {
    let mut pictures = Vec::new();
    for side in hard_edges::Side::ALL {
        let r = hard_edges::measure(side, SIZE);
        let s = side.name();
        for (method, gaps, width) in [
            ("split normals", r.gaps_split, r.width_split_px),
            ("baked", r.gaps_baked, r.width_baked_px),
        ] {
            rows.push(row("hard_edges", s, method, "gap_pixels", gaps as f64));
            rows.push(row("hard_edges", s, method, "width_px", width as f64));
        }
        rows.push(row("hard_edges", s, "band", "pixels", r.band_px as f64));
        rows.push(row(
            "hard_edges",
            s,
            "formula",
            "width_px",
            r.formula_px as f64,
        ));
        let big = hard_edges::measure(side, 2 * SIZE);
        let band = big.split.band(2.0 * hard_edges::BAND_PX);
        let gaps = |f: &cel_stability::measure::InkFrame| -> Vec<[u32; 2]> {
            band.iter()
                .copied()
                .filter(|[x, y]| f.ink[(y * f.width() + x) as usize] < 0.5)
                .collect()
        };
        pictures.push(marked(&big.split.picture, &gaps(&big.split)));
        pictures.push(marked(&big.baked.picture, &gaps(&big.baked)));
    }
    write_png(out, "hard_edges", &pictures, 4)
}

fn open_border_rows(out: &Path, rows: &mut Vec<Row>) -> Result<()> {
    let mut pictures = Vec::new();
    for case in open_borders::Case::ALL {
        let r = open_borders::measure(case, SIZE);
        let c = case.name();
        rows.push(row("open_borders", c, "hull", "line_px", r.line_px as f64));
        rows.push(row("open_borders", c, "hull", "fill", r.fill as f64));
        rows.push(row(
            "open_borders",
            c,
            "formula",
            "line_px",
            r.formula_px as f64,
        ));
        let (edges, length) = r.open_border.unwrap_or((0, 0.0));
        rows.push(row("open_borders", c, "lint", "border_edges", edges as f64));
        rows.push(row("open_borders", c, "lint", "border_length", length));
        pictures.push(open_borders::measure(case, 2 * SIZE).frame.picture);
    }
    write_png(out, "open_borders", &pictures, 6)
}

fn thin_part_rows(out: &Path, rows: &mut Vec<Row>) -> Result<()> {
    let mut pictures = Vec::new();
    for sides in [3u32, 4, 6, 12] {
        let edge_on = std::f32::consts::PI / sides as f32;
        for (turn, name) in [(0.0, "vertex to the side"), (edge_on, "edge to the side")] {
            let r = thin_parts::prism_line(sides, turn, SIZE);
            let setting = format!("{sides} sides, {name}");
            rows.push(row(
                "prism",
                &setting,
                "hull",
                "width_px",
                r.measured_px as f64,
            ));
            rows.push(row(
                "prism",
                &setting,
                "geometry",
                "width_px",
                r.predicted_px as f64,
            ));
            rows.push(row(
                "prism",
                &setting,
                "formula",
                "width_px",
                r.formula_px as f64,
            ));
        }
        let r = thin_parts::prism_line(sides, edge_on, 2 * SIZE);
        pictures.push(r.frame.picture);
    }
    for tilt in [0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0] {
        let r = thin_parts::tilted_plate(tilt, SIZE);
        rows.push(row("plate", tilt, "hull", "width_px", r.top_px as f64));
        rows.push(row(
            "plate",
            tilt,
            "geometry",
            "width_px",
            r.predicted_px as f64,
        ));
        rows.push(row(
            "plate",
            tilt,
            "formula",
            "width_px",
            r.formula_px as f64,
        ));
        if [0.0, 45.0, 89.0].contains(&tilt) {
            pictures.push(thin_parts::tilted_plate(tilt, 2 * SIZE).frame.picture);
        }
    }
    write_png(out, "thin_parts", &pictures, 7)
}

fn uv_layout_rows(out: &Path, rows: &mut Vec<Row>) -> Result<()> {
    let mut pictures = Vec::new();
    let first_count = |check: &[(String, Option<u64>)]| -> String {
        check
            .iter()
            .map(|(code, n)| format!("{code} {}", n.unwrap_or(0)))
            .collect::<Vec<_>>()
            .join(" ")
    };
    for (painted, filter) in [
        (true, LineFilter::Nearest),
        (true, LineFilter::Bilinear),
        (true, LineFilter::Distance),
        (false, LineFilter::Bilinear),
        (false, LineFilter::Distance),
    ] {
        let r = uv_layouts::diagonal(painted, filter, SIZE);
        let check = first_count(&r.check);
        let method = if check.is_empty() {
            "no finding"
        } else {
            &check
        };
        rows.push(row(
            "diagonal",
            &r.name,
            method,
            "width_variation",
            r.width_variation as f64,
        ));
        rows.push(row(
            "diagonal",
            &r.name,
            method,
            "width_px",
            r.width_px as f64,
        ));
        rows.push(row(
            "diagonal",
            &r.name,
            method,
            "staircase_px",
            r.staircase_px as f64,
        ));
        pictures.push(
            uv_layouts::diagonal(painted, filter, 2 * SIZE)
                .frame
                .picture,
        );
    }
    for stops in [true, false] {
        let r = uv_layouts::seam(stops, SIZE);
        let setting = if stops {
            "stops a texel short"
        } else {
            "drawn across"
        };
        let check = first_count(&r.check);
        let method = if check.is_empty() {
            "no finding"
        } else {
            &check
        };
        rows.push(row("seam", setting, method, "gap_px", r.gap_px as f64));
        rows.push(row(
            "seam",
            setting,
            method,
            "two_texels_px",
            r.two_texels_px as f64,
        ));
        pictures.push(uv_layouts::seam(stops, 2 * SIZE).frame.picture);
    }
    for (name, reading, big) in [
        (
            "folded",
            uv_layouts::fold(true, 64),
            uv_layouts::fold(true, 2 * SIZE),
        ),
        (
            "flat",
            uv_layouts::fold(false, 64),
            uv_layouts::fold(false, 2 * SIZE),
        ),
        (
            "mirrored island",
            uv_layouts::flipped_island(true, 64),
            uv_layouts::flipped_island(true, 2 * SIZE),
        ),
    ] {
        let check = first_count(&reading.check);
        let method = if check.is_empty() {
            "no finding"
        } else {
            &check
        };
        rows.push(row(
            "places",
            name,
            method,
            "lines_seen",
            reading.lines_seen as f64,
        ));
        for (k, p) in reading.positions.iter().enumerate() {
            rows.push(row(
                "places",
                name,
                method,
                &format!("line_{k}_at"),
                *p as f64,
            ));
        }
        pictures.push(big.frame.picture);
    }
    write_png(out, "uv_layouts", &pictures, 5)
}

fn z_offset_rows(out: &Path, rows: &mut Vec<Row>) -> Result<()> {
    let mut pictures = Vec::new();
    for k in 0..=20 {
        let b = k as f32 * 0.05;
        let r = z_offset::measure(b, 96);
        for (method, value) in [
            ("over the wall", r.overlap_px),
            ("over the wall, geometry", r.predicted_overlap_px),
            ("silhouette", r.silhouette_px),
            ("formula", r.formula_px),
        ] {
            rows.push(row(
                "z_offset",
                format!("{b:.2}"),
                method,
                "width_px",
                value as f64,
            ));
        }
        if [0, 6, 8, 9, 10, 20].contains(&k) {
            pictures.push(z_offset::measure(b, 2 * SIZE).frame.picture);
        }
    }
    write_png(out, "z_offset", &pictures, 6)
}

fn chart(out: &Path, scene: &str, title: &str, x: &str) -> Result<()> {
    draw(
        &out.join("stability.csv"),
        Scatter {
            title,
            x: ("setting", x),
            y: ("value", "line width, px"),
            y_spread: None,
            x_spread: None,
            series: "method",
            label: None,
            filter: &[("scene", scene), ("metric", "width_px")],
            log_x: false,
            log_y: false,
            join: true,
            categories: None,
        },
        &out.join(format!("stability_chart_{scene}")),
    )?;
    Ok(())
}

/// Measures and draws every stability family into `out`.
pub fn run(out: &Path) -> Result<()> {
    let mut rows = Vec::new();
    hard_edge_rows(out, &mut rows)?;
    open_border_rows(out, &mut rows)?;
    thin_part_rows(out, &mut rows)?;
    uv_layout_rows(out, &mut rows)?;
    z_offset_rows(out, &mut rows)?;
    write_csv(&out.join("stability.csv"), &rows)?;
    chart(
        out,
        "z_offset",
        "B sweep: a ball 8 mm across 1 mm before a wall (z_max 1 cm), 96² frame",
        "B",
    )?;
    chart(
        out,
        "plate",
        "a plate 2 cm thick, baked: the line above its rim against tilt, 128² frame",
        "tilt from face-on, degrees",
    )?;
    Ok(())
}
