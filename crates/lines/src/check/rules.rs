//! The rule table of `celkit lines check`: codes, default severities, and
//! what each finds.

use cel_report::{RuleInfo, Severity};

/// Ink texels off any horizontal or vertical run.
pub const DIAGONAL: &str = "LINE_TEXEL_DIAGONAL";
/// Triangles under a line with no edge along it.
pub const OBLIQUE: &str = "LINE_OBLIQUE_TOPOLOGY";
/// A line's width on the model.
pub const WIDTH: &str = "LINE_WIDTH";
/// A UV seam through a line.
pub const SEAM: &str = "LINE_SEAM_CUT";
/// Texels under a pixel at the target view.
pub const MINIFIED: &str = "LINE_MINIFIED";
/// UV triangles under a line wound against their island.
pub const FLIPPED: &str = "LINE_UV_FLIPPED";
/// Zero-area UV or world triangles under a line.
pub const DEGENERATE: &str = "LINE_UV_DEGENERATE";

/// A primitive with a line texture but without the UV set that samples it.
pub const NO_TEXCOORD: &str = "LINE_NO_TEXCOORD";

/// Every rule of the layout check.
pub const RULES: &[RuleInfo] = &[
    RuleInfo {
        code: DIAGONAL,
        default_severity: Severity::Error,
        summary: "ink texels that are not on a horizontal or vertical run",
        explanation: "A single texel, or texels touching only at corners, shows its square shape \
                      when magnified. Draw only horizontal and vertical texel lines; curves and \
                      diagonals come from the UV layout.",
    },
    RuleInfo {
        code: OBLIQUE,
        default_severity: Severity::Warning,
        summary: "triangles a texel line crosses with no edge along the line",
        explanation: "On Motomura's method the topology follows the drawn lines: every triangle \
                      under a line has an edge along it in UV space (within 15°). Unrelated \
                      topology is the mark of a plain line texture; the line will not bend with the mesh.",
    },
    RuleInfo {
        code: WIDTH,
        default_severity: Severity::Info,
        summary: "each line's width on the model: min, max and variation, in world units and pixels",
        explanation: "Line weight comes from the UV layout: a line is thicker where its texels \
                      cover more surface. Check that the weights match the drawing.",
    },
    RuleInfo {
        code: SEAM,
        default_severity: Severity::Warning,
        summary: "UV seams that cut a line",
        explanation: "Where a line crosses a UV seam and the two sides' UV edges pass over \
                      different ink, bilinear filtering on each side reads different texels and \
                      the line breaks or jumps. Sides over the same ink (a seam moved along the \
                      line's own row) are fine. Move the seam off the line or make the line \
                      continue across it in the texture.",
    },
    RuleInfo {
        code: MINIFIED,
        default_severity: Severity::Warning,
        summary: "texels under a line that cover less than one pixel at the target view",
        explanation: "Bilinear anti-aliasing of texel lines holds while one texel covers at least \
                      about one pixel; below that the line flickers under sub-pixel motion. Give \
                      the line more surface per texel, or use mip-aware or analytic line sampling.",
    },
    RuleInfo {
        code: FLIPPED,
        default_severity: Severity::Error,
        summary: "UV triangles under a line wound against the rest of their UV island (folded)",
        explanation: "A folded UV triangle maps the line mirrored and overlapping its neighbours: \
                      the line doubles or vanishes there.",
    },
    RuleInfo {
        code: DEGENERATE,
        default_severity: Severity::Error,
        summary: "triangles under a line with zero area in UV or on the model",
        explanation: "A zero-area UV triangle smears one texel over a face; a zero-area face \
                      hides the line. Both break the line's weight.",
    },
    RuleInfo {
        code: NO_TEXCOORD,
        default_severity: Severity::Error,
        summary: "a primitive whose material has a line texture but no UV set to sample it",
        explanation: "The line mask is sampled with TEXCOORD_n (the profile's `lines.texcoord`, or \
                      --texcoord). Without it the lines cannot appear; add the UV set or point the \
                      check at the one that carries the lines.",
    },
];
