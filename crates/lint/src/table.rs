//! The rule table: every code the lint emits, its default severity, what
//! it means, and the rule that looks for it. `celkit lint --explain CODE`
//! prints an entry; `docs/RULES.md` is generated from this table.

use cel_profile::Profile;
use cel_report::{Finding, Rule, Severity};
use cel_scene::Scene;

use crate::rules::{
    always_shadow, color_format, color_missing, color_no_alpha, color_range, color_srgb_suspect,
    color_unpainted, control_seam, hull_crack, no_outline, normal_invalid, outline_buried,
    outline_normal_split, outline_subpixel, texture_bleed, thickness_jump,
};
use crate::PrimitiveView;

/// A per-primitive rule's check: a prepared primitive and the profile in,
/// at most one finding out (one finding per accessor per rule).
pub type PrimitiveCheck = fn(&PrimitiveView, &Profile) -> Option<Finding>;

/// A scene rule's check: rules that look at several primitives at once
/// (a texture atlas shared by materials). At most one finding per
/// accessor; [`SceneOutcome::not_checked`] says what could not be looked at.
pub type SceneCheck = fn(&Scene, &Profile) -> SceneOutcome;

/// What a scene rule gives.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneOutcome {
    /// The findings, at most one per accessor.
    pub findings: Vec<Finding>,
    /// What the rule could not check and why (an image whose header does
    /// not read), for the report's `info.notChecked`.
    pub not_checked: Vec<String>,
}

/// What a lint rule looks at.
#[derive(Debug, Clone, Copy)]
pub enum Check {
    /// Each triangle primitive on its own ([`crate::lint_primitive`]).
    Primitive(PrimitiveCheck),
    /// The whole scene, once ([`crate::lint_scene`]).
    Scene(SceneCheck),
}

/// Every lint rule, in the order the lint runs them.
pub const RULES: &[Rule<Check>] = &[
    // ── Is there vertex-colour data, in a form glTF allows? ─────────────────
    Rule {
        code: "COLOR_MISSING",
        default_severity: Severity::Error,
        summary: "A triangle primitive has no `COLOR_0`.",
        explanation: "Without vertex colours a shader reads white: R = 1 (standard shadow), \
            G = 1 (outline fixed on screen), B = 1 (hull pushed back as far as it goes) and \
            A = 1 (the thickest outline everywhere). Paint `COLOR_0` with the standard \
            values of the profile (ggxrd: R 1, G 0.5, B 0, A 0.5) and export it.",
        check: Check::Primitive(color_missing::check),
    },
    Rule {
        code: "COLOR_FORMAT",
        default_severity: Severity::Error,
        summary: "`COLOR_0` has a type or component type that glTF does not allow.",
        explanation: "glTF 2.0 allows `COLOR_n` as VEC3 or VEC4 of FLOAT, or of normalized \
            UNSIGNED_BYTE / UNSIGNED_SHORT. Anything else (VEC2, non-normalized integers, \
            signed types) is invalid and engines read it differently. Re-export as VEC4 \
            FLOAT or VEC4 normalized UNSIGNED_BYTE.",
        check: Check::Primitive(color_format::check),
    },
    Rule {
        code: "COLOR_NO_ALPHA",
        default_severity: Severity::Error,
        summary: "`COLOR_0` is VEC3, so A reads as 1.0: the thickest outline everywhere.",
        explanation: "Readers fill a missing alpha with 1.0, and A is the outline thickness \
            (0.5 standard, 1 thickest, 0 none). Exporters often drop alpha unless asked \
            (Blender: export the colour attribute with alpha). Re-export `COLOR_0` as VEC4.",
        check: Check::Primitive(color_no_alpha::check),
    },
    Rule {
        code: "COLOR_RANGE",
        default_severity: Severity::Error,
        summary: "Float `COLOR_0` values outside [0, 1], NaN or infinity.",
        explanation: "Every channel is control data in [0, 1]. Values outside are clamped \
            or wrapped differently by every engine, and NaN poisons the vertex shader. \
            Clamp the painted values to [0, 1] in the DCC tool, or look for a broken \
            conversion in the export.",
        check: Check::Primitive(color_range::check),
    },
    // ── Does the data look painted, and painted as data? ────────────────────
    Rule {
        code: "COLOR_UNPAINTED",
        default_severity: Severity::Warning,
        summary: "Every vertex carries the same RGBA.",
        explanation: "A mesh whose every vertex has one colour was usually never painted, \
            or the exporter wrote its default (white: thickest outline, no controls). \
            Paint the controls (at least the standard values and the taper of A), or \
            ignore this rule for props that really use one value.",
        check: Check::Primitive(color_unpainted::check),
    },
    Rule {
        code: "COLOR_SRGB_SUSPECT",
        default_severity: Severity::Warning,
        summary: "A channel clusters on the sRGB-decoded images of conventional values \
            (0.5 reads 0.214).",
        explanation: "Vertex colours in glTF are linear numbers. An exporter that treats \
            the control data as sRGB colour converts 0.25 / 0.5 / 0.75 into 0.051 / 0.214 / \
            0.522: outlines get thinner, the shadow threshold moves. The finding names the \
            channels. Fix the export setting, or repair the file with \
            `celkit bake fix-srgb IN -o OUT --channels …`.",
        check: Check::Primitive(color_srgb_suspect::check),
    },
    // ── Seams and edges ──────────────────────────────────────────────────────
    Rule {
        code: "CONTROL_SEAM",
        default_severity: Severity::Error,
        summary: "Coincident corners (split by a UV seam or a hard edge) disagree on a \
            control channel.",
        explanation: "Exporters split a vertex along UV seams and hard edges. If the copies \
            differ on G, B or A the outline tears open at the seam (error); if they differ \
            on R the shadow jumps there (warning when only R differs). Weld the vertex \
            colours across the seam in the DCC tool. Position tolerance: \
            `tolerances.seam_position` × the mesh's bounding-box diagonal; value \
            tolerance: `tolerances.seam_value`.",
        check: Check::Primitive(control_seam::check),
    },
    Rule {
        code: "THICKNESS_JUMP",
        default_severity: Severity::Warning,
        summary: "Across a mesh edge, A changes by more than the profile's tolerance.",
        explanation: "A is painted to taper lines like a pen. A jump larger than \
            `tolerances.thickness_jump` along one edge makes the line weight pop instead of \
            taper. Smooth the A gradient over more edges.",
        check: Check::Primitive(thickness_jump::check),
    },
    // ── Outline geometry, by the profile's formulas ──────────────────────────
    Rule {
        code: "OUTLINE_BURIED",
        default_severity: Severity::Warning,
        summary: "B pushes the hull deeper than its width can show while A > 0.",
        explanation: "The hull moves `B·z_max` away from the eye. Where that exceeds the \
            outline width (`W·2A·…` of the profile, within its optional pixel clamp) at one \
            of the profile's target camera distances, the line disappears into the neighbouring surface there, although A \
            asks for one. Erase the line with A = 0, or lower B.",
        check: Check::Primitive(outline_buried::check),
    },
    Rule {
        code: "OUTLINE_SUBPIXEL",
        default_severity: Severity::Warning,
        summary: "At the profile's target view, the outline is under the minimum width in \
            pixels over part of the mesh.",
        explanation: "At the target resolution and the farthest target camera distance, the \
            projected width of the hull (by A and G, within the profile's optional pixel \
            clamp `outline.min_px`/`outline.max_px`) falls below \
            `target.min_outline_pixels`; such lines flicker. The finding gives the camera \
            distance where that starts. Raise A or G there, or set A = 0 to drop the line.",
        check: Check::Primitive(outline_subpixel::check),
    },
    Rule {
        code: "HULL_CRACK",
        default_severity: Severity::Warning,
        summary: "Coincident corners with split shading normals, where A > 0 and the mesh \
            has no `_OUTLINE_NORMAL`.",
        explanation: "The inverted hull expands along the normal. At a hard edge the split \
            copies move apart and the hull cracks open. Bake an averaged outline normal \
            with `celkit bake outline-normals IN -o OUT` (the shading normals stay \
            untouched). Angle: `tolerances.hull_crack_angle_deg`.",
        check: Check::Primitive(hull_crack::check),
    },
    Rule {
        code: "NORMAL_INVALID",
        default_severity: Severity::Error,
        summary: "Missing, zero-length or non-finite normals on a primitive that needs \
            outlines.",
        explanation: "The hull expands along the normal (or `_OUTLINE_NORMAL`), and the \
            toon shading thresholds N·L. Export normals; never let the exporter write \
            zero or NaN normals for degenerate faces.",
        check: Check::Primitive(normal_invalid::check),
    },
    // ── Textures, over every primitive that samples them ────────────────────
    Rule {
        code: "TEXTURE_BLEED",
        default_severity: Severity::Warning,
        summary: "A UV island's filter footprint reaches texels of another island, directly \
            or across the texture's edge.",
        explanation: "Bilinear filtering reads the texels within one texel of a sample, and \
            each mip level averages blocks of texels, so the texels just outside a UV \
            island show at its border. Where those texels belong to another island (an \
            atlas without gutters, or, under a REPEAT sampler, an island at the texture's \
            edge reading the opposite edge), the border shows the other island's colour: a \
            one-texel stripe along a UV seam, a line that breaks there. Checked for the \
            base, ilm, SSS and line textures over the islands of every primitive that \
            samples the same image, with each sampler's filters: every mip level the \
            sampler uses for the triangle at the profile's farthest target distance \
            (`minFilter` with mipmaps, or none). Islands that share the same texels \
            (stacked or mirrored UVs) are one island. Leave a gutter between islands (at \
            least 2 texels at level 0, 2^(L+1) where mip level L is used) and pad each \
            island's colours into it; keep islands off the texture's edge under REPEAT.",
        check: Check::Scene(texture_bleed::check),
    },
    Rule {
        code: "OUTLINE_NORMAL_SPLIT",
        default_severity: Severity::Warning,
        summary: "`_OUTLINE_NORMAL` is zero-length, non-finite, or differs between \
            coincident corners.",
        explanation: "The outline normal exists to keep the hull closed: coincident corners \
            must share one direction. A baked outline normal that differs across a split \
            corner cracks the hull just like split shading normals. Re-bake with \
            `celkit bake outline-normals`.",
        check: Check::Primitive(outline_normal_split::check),
    },
    // ── Where the controls switch things off ─────────────────────────────────
    Rule {
        code: "ALWAYS_SHADOW",
        default_severity: Severity::Info,
        summary: "Share of the surface that no light direction can light (by R, with \
            neutral ilm.G).",
        explanation: "R is the shadow offset; by the profile's shade formula, low R \
            (0 always) keeps a vertex in shadow whatever the light. This is how \
            self-occlusion is hand-painted; the finding says how much and where, so an \
            accident stands out.",
        check: Check::Primitive(always_shadow::check),
    },
    Rule {
        code: "NO_OUTLINE",
        default_severity: Severity::Info,
        summary: "Share of the surface with A = 0 (no outline).",
        explanation: "A = 0 erases the outline (under the nose, in hair). The finding says \
            how much and where, so an accidental erase stands out.",
        check: Check::Primitive(no_outline::check),
    },
];

/// The entry for `code`, if it is a lint rule.
pub fn rule(code: &str) -> Option<&'static Rule<Check>> {
    cel_report::rule(RULES, code)
}
