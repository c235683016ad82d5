//! samples/README.md, rendered from `README.template.md` with the figures
//! measured on the generated data and the seeded-mistake table built from
//! [`crate::mistakes::MISTAKES`], so the document cannot drift from the files.

use cel_profile::Profile;

use crate::body::Piece;
use crate::character::{ColorFormat, PieceData};
use crate::check::measure;
use crate::paint::a_floor;
use crate::textures::{decode, encode, Textures, AMBIENT};

const TEMPLATE: &str = include_str!("README.template.md");

fn format_name(format: ColorFormat) -> &'static str {
    match format {
        ColorFormat::Float => "VEC4 float",
        ColorFormat::Byte => "VEC4 unsigned byte normalized",
        ColorFormat::FloatRgb => "VEC3 float",
        ColorFormat::Missing => "none",
    }
}

/// Worst difference, in 8-bit levels, between sss.png and the SSS derived
/// back from the shadow design.
pub fn sss_round_trip_error(t: &Textures) -> i32 {
    let ambient = AMBIENT.map(decode);
    (0..t.sss.len())
        .map(|i| {
            let derived = decode(t.shadow_design[i]) / (decode(t.base[i]) * ambient[i % 3]);
            (encode(derived) as i32 - t.sss[i] as i32).abs()
        })
        .max()
        .unwrap_or(0)
}

/// The README text for the clean pieces.
pub fn render(clean: &[PieceData], profile: &Profile, textures: &Textures) -> String {
    let material = ["skin", "hair", "cloth"];
    let figures: Vec<_> = clean.iter().map(|d| measure(d, profile)).collect();
    let pieces: Vec<String> = clean
        .iter()
        .map(|d| {
            format!(
                "| {} | {} | {} | {} | {} | {} | {} |",
                d.piece.mesh(),
                d.piece.name(),
                material[d.piece.material()],
                d.surface.positions.len(),
                d.surface.indices.len() / 3,
                format_name(d.format),
                if d.outline.is_some() { "yes" } else { "no" },
            )
        })
        .collect();
    let triangles: usize = clean.iter().map(|d| d.surface.indices.len() / 3).sum();
    let max_jump = figures.iter().map(|f| f.max_jump).fold(0.0, f32::max);
    let b_of = |p: Piece| figures[p.mesh()].max_b;
    let mistakes: Vec<String> = crate::mistakes::MISTAKES
        .iter()
        .map(|m| {
            format!(
                "| {} | {} | {} | {} |",
                m.code,
                m.checker.command(),
                m.pointer(),
                m.what
            )
        })
        .collect();
    let lines: Vec<String> = crate::atlas::line_notes()
        .iter()
        .map(|[a, b, c]| format!("| {a} | {b} | {c} |"))
        .collect();
    let g = profile.vertex_color.outline_distance.standard;
    TEMPLATE
        .replace("{{TRIANGLES}}", &triangles.to_string())
        .replace("{{MESHES}}", &clean.len().to_string())
        .replace("{{GUTTER}}", &crate::grid::GUTTER.to_string())
        .replace("{{PIECES}}", &pieces.join("\n"))
        .replace("{{A_FLOOR}}", &format!("{:.2}", a_floor(profile, g)))
        .replace("{{MAX_JUMP}}", &format!("{max_jump:.3}"))
        .replace(
            "{{JUMP_TOLERANCE}}",
            &format!("{}", profile.tolerances.thickness_jump),
        )
        .replace("{{B_NOSE}}", &format!("{:.3}", b_of(Piece::Head)))
        .replace("{{SSS_ERROR}}", &sss_round_trip_error(textures).to_string())
        .replace("{{LINES}}", &lines.join("\n"))
        .replace("{{MISTAKES}}", &mistakes.join("\n"))
}
