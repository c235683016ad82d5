//! Compiler-style text: `file: severity[CODE]: message`, then the pointer,
//! where it is in words (mesh and primitive by name, how many of how many
//! vertices) with the first places as a small table, the values as labelled
//! lines and tables (channels named with their controls), and the hint.

use std::fmt::Write;

use crate::{
    blocks_text, count_words, places_table, subject_words, value_blocks, Finding, Location,
    LocationKind, Names, Report, Severity,
};

/// Indent of the lines under a `   = ` line.
const INDENT: &str = "       ";

const RESET: &str = "\x1b[0m";

fn colour(severity: Severity) -> &'static str {
    match severity {
        Severity::Error => "\x1b[1;31m",
        Severity::Warning => "\x1b[1;33m",
        Severity::Info => "\x1b[1;36m",
        Severity::Hint => "\x1b[1;32m",
    }
}

/// Renders every report as human text; `color` adds ANSI colours. The
/// reports of unreadable inputs are left out: their error goes to stderr.
pub fn human(reports: &[Report], color: bool) -> String {
    let mut out = String::new();
    for report in reports.iter().filter(|r| r.read_error().is_none()) {
        for f in &report.findings {
            let (on, off) = if color {
                (colour(f.severity), RESET)
            } else {
                ("", "")
            };
            let _ = writeln!(
                out,
                "{}: {on}{}[{}]{off}: {}",
                report.uri,
                f.severity.name(),
                f.code,
                f.message
            );
            if !f.pointer.is_empty() {
                let _ = writeln!(out, "  --> {}", f.pointer);
            }
            out.push_str(&where_text(f, &report.names));
            if let Some(values) = &f.values {
                let blocks = value_blocks(values, &report.names);
                if !blocks.is_empty() {
                    let _ = writeln!(out, "   = values:");
                    out.push_str(&blocks_text(&blocks, INDENT));
                }
            }
            if let Some(hint) = &f.hint {
                let _ = writeln!(out, "   = hint: {hint}");
            }
        }
        let c = report.counts();
        let _ = writeln!(
            out,
            "{}: {} error(s), {} warning(s), {} info(s), {} hint(s)",
            report.uri, c.errors, c.warnings, c.infos, c.hints
        );
    }
    out
}

/// `   = where: mesh “head” (mesh 0), primitive 0, COLOR_0: 38 of 1155
/// vertices`, then the first places as a table.
fn where_text(finding: &Finding, names: &Names) -> String {
    let subject = subject_words(&finding.pointer, names);
    let count = finding.location.as_ref().map(count_words);
    let words = match (subject.is_empty(), count) {
        (true, None) => return String::new(),
        (true, Some(count)) => count,
        (false, None) => subject,
        (false, Some(count)) => format!("{subject}: {count}"),
    };
    let mut text = format!("   = where: {words}\n");
    if let Some(table) = finding.location.as_ref().and_then(places_table) {
        text.push_str(&table.to_text(INDENT));
    }
    text
}

/// "3 of 120 vertices, first at #4 (0.1, 0.2, 0.3), #9 …" (SARIF's one-line form)
pub(crate) fn describe(location: &Location) -> String {
    let noun = match location.kind {
        LocationKind::Vertex => "vertices",
        LocationKind::Triangle => "triangles",
        LocationKind::Texel => "texels",
        LocationKind::Edge => "edges",
    };
    let places: Vec<String> = location
        .first
        .iter()
        .map(|s| {
            let mut text = String::new();
            if let Some(i) = s.index {
                let _ = write!(text, "#{i}");
            }
            if let Some([x, y, z]) = s.position {
                let _ = write!(text, " ({x:.4}, {y:.4}, {z:.4})");
            }
            if let Some([x, y]) = s.texel {
                let _ = write!(text, " texel ({x}, {y})");
            }
            text.trim().to_string()
        })
        .collect();
    let more = if location.count as usize > places.len() {
        ", …"
    } else {
        ""
    };
    format!(
        "{} of {} {noun}, first at {}{more}",
        location.count,
        location.total,
        places.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Finding;

    #[test]
    fn human_text_names_file_code_pointer_and_hint() {
        let mut r = Report::new("m.gltf");
        let mut loc = Location::new(LocationKind::Vertex, 10);
        loc.add_vertex(3, [1.0, 2.0, 3.0]);
        r.push(
            Finding::new("X_CODE", Severity::Error, "broken")
                .at_pointer("/meshes/0")
                .with_location(loc)
                .with_hint("fix it"),
        );
        let text = human(&[r], false);
        assert!(text.contains("m.gltf: error[X_CODE]: broken"), "{text}");
        assert!(text.contains("--> /meshes/0"));
        assert!(
            text.contains("   = where: mesh 0: 1 of 10 vertices\n       vertex  x  y  z\n       3       1  2  3\n"),
            "{text}"
        );
        assert!(text.contains("hint: fix it"));
        assert!(!text.contains('\x1b'));
    }

    #[test]
    fn unreadable_inputs_are_left_to_stderr() {
        let text = human(&[Report::unreadable("gone.gltf", "gone")], false);
        assert_eq!(text, "");
    }

    #[test]
    fn places_and_values_are_said_in_words_and_tables() {
        let mut r = Report::new("m.gltf");
        r.names = Names::new(
            [("/meshes/2".to_string(), "bangs".to_string())].into(),
            [('A', "outline_thickness")],
        );
        let mut loc = Location::new(LocationKind::Vertex, 405);
        for i in 0..10 {
            loc.add_vertex(i, [0.5, -0.0255, 0.75]);
        }
        r.push(
            Finding::new("CONTROL_SEAM", Severity::Error, "seam")
                .at_pointer("/meshes/2/primitives/0/attributes/COLOR_0")
                .with_location(loc)
                .with_values(serde_json::json!({"channels": {"A": {"corners": 25, "maxDifference": 0.1490196}}, "tolerance": 0.02})),
        );
        let text = human(&[r], false);
        assert!(
            text.contains("where: mesh \u{201c}bangs\u{201d} (mesh 2), primitive 0, COLOR_0: 10 of 405 vertices\n       the first 8 of 10:\n"),
            "{text}"
        );
        assert!(
            text.contains("       0       0.5  −0.0255  0.75\n"),
            "{text}"
        );
        assert!(
            text.contains("   = values:\n       channel                corners  max difference\n       A (outline thickness)       25           0.149\n       tolerance: 0.02\n"),
            "{text}"
        );
        assert!(!text.contains('{'), "no raw JSON: {text}");
    }

    #[test]
    fn vertex_and_texel_of_one_place_are_spaced() {
        let mut loc = Location::new(LocationKind::Vertex, 1);
        loc.add(crate::Sample {
            index: Some(2),
            position: Some([0.0, 0.0, 0.0]),
            texel: Some([16, 64]),
        });
        assert!(
            describe(&loc).contains("#2 (0.0000, 0.0000, 0.0000) texel (16, 64)"),
            "{}",
            describe(&loc)
        );
    }
}
