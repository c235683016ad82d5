//! The rule table of `celkit lines check`: codes, default severities, what
//! each finds, and the rule that looks for it.

use cel_ink::Runs;
use cel_report::{Finding, Rule, Severity};
use cel_scene::Primitive;

use super::{
    degenerate, diagonal, flipped, minification, no_texcoord, oblique, seam, stops_at_seam, width,
    UvLayout,
};

/// Ink texels off any horizontal or vertical run (the code `celkit texcheck`
/// gives ink that touches only at corners).
pub const DIAGONAL: &str = "LINE_DIAGONAL";
/// Triangles under a line with no edge along it.
pub const OBLIQUE: &str = "LINE_OBLIQUE_TOPOLOGY";
/// A line's width on the model.
pub const WIDTH: &str = "LINE_WIDTH";
/// A UV seam through a line.
pub const SEAM: &str = "LINE_SEAM_CUT";
/// A line that stops just short of a UV seam.
pub const STOPS_AT_SEAM: &str = "LINE_STOPS_AT_SEAM";
/// Texels under a pixel at the target view.
pub const MINIFIED: &str = "LINE_MINIFIED";
/// UV triangles under a line wound against their island.
pub const FLIPPED: &str = "LINE_UV_FLIPPED";
/// Zero-area UV or world triangles under a line.
pub const DEGENERATE: &str = "LINE_UV_DEGENERATE";

/// A primitive with a line texture but without the UV set that samples it.
pub const NO_TEXCOORD: &str = "LINE_NO_TEXCOORD";

/// What a rule of the layout check looks at. The texture rules run once per
/// line texture; per primitive, the primitive rules run first, and only a
/// primitive they find nothing on has its UV layout checked.
#[derive(Debug, Clone, Copy)]
pub enum LinesCheck {
    /// Once per line texture: its ink analysis and the pointer naming it
    /// (empty for a plain image file).
    Texture(fn(&Runs, &str) -> Option<Finding>),
    /// Once per primitive, given `n` of the `TEXCOORD_n` that samples the
    /// line texture: a finding means its layout cannot be checked.
    Primitive(fn(&Primitive, usize) -> Option<Finding>),
    /// Once per primitive's UV layout, at most one finding.
    Layout(fn(&UvLayout) -> Option<Finding>),
    /// Once per primitive's UV layout, one finding per line on it.
    LayoutPerLine(fn(&UvLayout) -> Vec<Finding>),
}

/// A finding of `code` at its default severity.
pub(crate) fn finding(code: &str, message: impl Into<String>) -> Finding {
    cel_report::finding(RULES, code, message)
}

/// Every rule of the layout check, in the order they run.
pub const RULES: &[Rule<LinesCheck>] = &[
    Rule {
        code: DIAGONAL,
        default_severity: Severity::Error,
        summary: "ink texels that are not on a horizontal or vertical run",
        explanation: "A single texel, or texels touching only at corners, shows its square shape \
                      when magnified. Draw only horizontal and vertical texel lines; curves and \
                      diagonals come from the UV layout.",
        values: diagonal::VALUES,
        check: LinesCheck::Texture(diagonal::check),
    },
    Rule {
        code: OBLIQUE,
        default_severity: Severity::Warning,
        summary: "triangles a texel line crosses with no edge along the line",
        explanation: "On Motomura's method the topology follows the drawn lines: every triangle \
                      under a line has an edge along it in UV space (within 15°). Unrelated \
                      topology is the mark of a plain line texture; the line will not bend with the mesh.",
        values: oblique::VALUES,
        check: LinesCheck::Layout(oblique::check),
    },
    Rule {
        code: WIDTH,
        default_severity: Severity::Info,
        summary: "each line's width on the model: min, max and variation, in world units and pixels",
        explanation: "Line weight comes from the UV layout: a line is thicker where its texels \
                      cover more surface. Check that the weights match the drawing.",
        values: width::VALUES,
        check: LinesCheck::LayoutPerLine(width::check),
    },
    Rule {
        code: SEAM,
        default_severity: Severity::Warning,
        summary: "UV seams that cut a line",
        explanation: "Where a line crosses a UV seam and the two sides' UV edges pass over \
                      different ink, bilinear filtering on each side reads different texels and \
                      the line breaks or jumps. Sides over the same ink (a seam moved along the \
                      line's own row) are fine. Move the seam off the line or make the line \
                      continue across it in the texture.",
        values: seam::VALUES,
        check: LinesCheck::Layout(seam::check),
    },
    Rule {
        code: STOPS_AT_SEAM,
        default_severity: Severity::Warning,
        summary: "lines that stop within two texels of a UV seam instead of continuing across it",
        explanation: "A line that runs round a part (a belt, a cuff, a collar) meets the UV seam \
                      where the part is cut open. If the ink stops short of the seam on its side \
                      (to keep the seam edge off the ink), the model shows a gap there as wide \
                      as the two stops together; stopping exactly on the seam fades the line, \
                      since the filter reads half paper. Draw the line on across the seam, past \
                      the island's edge into the gutter on both sides, so both sides of the seam \
                      read the same ink.",
        values: stops_at_seam::VALUES,
        check: LinesCheck::Layout(stops_at_seam::check),
    },
    Rule {
        code: MINIFIED,
        default_severity: Severity::Warning,
        summary: "texels under a line that cover less than one pixel at the target view",
        explanation: "Bilinear anti-aliasing of texel lines holds while one texel covers at least \
                      about one pixel; below that the line flickers under sub-pixel motion. Give \
                      the line more surface per texel, or use mip-aware or analytic line sampling.",
        values: minification::VALUES,
        check: LinesCheck::Layout(minification::check),
    },
    Rule {
        code: FLIPPED,
        default_severity: Severity::Error,
        summary: "UV triangles under a line wound against the rest of their UV island (folded)",
        explanation: "A folded UV triangle maps the line mirrored and overlapping its neighbours: \
                      the line doubles or vanishes there.",
        values: flipped::VALUES,
        check: LinesCheck::Layout(flipped::check),
    },
    Rule {
        code: DEGENERATE,
        default_severity: Severity::Error,
        summary: "triangles under a line with zero area in UV or on the model",
        explanation: "A zero-area UV triangle smears one texel over a face; a zero-area face \
                      hides the line. Both break the line's weight.",
        values: degenerate::VALUES,
        check: LinesCheck::Layout(degenerate::check),
    },
    Rule {
        code: NO_TEXCOORD,
        default_severity: Severity::Error,
        summary: "a primitive whose material has a line texture but no UV set to sample it",
        explanation: "The line mask is sampled with TEXCOORD_n (the profile's `lines.texcoord`, or \
                      --texcoord). Without it the lines cannot appear; add the UV set or point the \
                      check at the one that carries the lines.",
        values: &[],
        check: LinesCheck::Primitive(no_texcoord::check),
    },
];
