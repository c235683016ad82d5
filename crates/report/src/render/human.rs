//! Compiler-style text: `file: severity[CODE]: message`, then the pointer,
//! the places, and the hint, one per indented line.

use std::fmt::Write;

use crate::{Location, LocationKind, Report, Severity};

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
            if let Some(location) = &f.location {
                let _ = writeln!(out, "   = {}", describe(location));
            }
            if let Some(values) = &f.values {
                let _ = writeln!(out, "   = values: {values}");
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

/// "3 of 120 vertices, first at #4 (0.1, 0.2, 0.3), #9 …"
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
            text.contains("1 of 10 vertices, first at #3 (1.0000, 2.0000, 3.0000)"),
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
