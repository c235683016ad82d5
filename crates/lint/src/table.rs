//! The rule table: every code the lint emits, its default severity, what
//! it means, and the rule that looks for it. `celkit lint --explain CODE`
//! prints an entry; `docs/RULES.md` is generated from this table.

use cel_profile::Profile;
use cel_report::{Finding, Rule, Severity};
use cel_scene::Scene;

use crate::rules::{
    always_shadow, color_format, color_missing, color_no_alpha, color_range, color_srgb_suspect,
    color_unpainted, control_seam, hull_crack, no_outline, normal_invalid, outline_buried,
    outline_normal_split, outline_open_border, outline_subpixel, texture_bleed, thickness_jump,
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
        explanation: "Without vertex colours a glTF renderer reads white (CONVENTIONS §1): \
            R = 1 (standard shadow), G = 1 (outline fixed on screen), B = 1 (hull pushed \
            back by the whole `z_max`, so overlap lines vanish) and A = 1 (the thickest \
            outline everywhere). The preview renders the same white, so it shows what the \
            engine will. Paint `COLOR_0` with the standard values of the profile (ggxrd: \
            R 1, G 0.5, B 0, A 0.5) and export it.",
        values: color_missing::VALUES,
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
        values: color_format::VALUES,
        check: Check::Primitive(color_format::check),
    },
    Rule {
        code: "COLOR_NO_ALPHA",
        default_severity: Severity::Error,
        summary: "`COLOR_0` is VEC3, so A reads as 1.0: the thickest outline everywhere.",
        explanation: "Readers fill a missing alpha with 1.0, and A is the outline thickness \
            (0.5 standard, 1 thickest, 0 none). Exporters often drop alpha unless asked \
            (Blender: export the colour attribute with alpha). Re-export `COLOR_0` as VEC4.",
        values: color_no_alpha::VALUES,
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
        values: color_range::VALUES,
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
        values: color_unpainted::VALUES,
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
        values: color_srgb_suspect::VALUES,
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
        values: control_seam::VALUES,
        check: Check::Primitive(control_seam::check),
    },
    Rule {
        code: "THICKNESS_JUMP",
        default_severity: Severity::Warning,
        summary: "Along a mesh edge, A changes faster per length than the profile's tolerance.",
        explanation: "A is painted to taper lines like a pen. A change of A faster than \
            `tolerances.thickness_jump` per unit of length makes the line weight pop instead \
            of taper. The unit is `tolerances.thickness_jump_per`: `target_pixel` (the \
            default: a pixel at the target view from the farthest target distance, the edge \
            seen square-on) or `world_unit`. Judged per length, the same painted gradient \
            gives the same verdict on a coarse and on a dense mesh. Spread the change of A \
            over a longer stretch of the line.",
        values: thickness_jump::VALUES,
        check: Check::Primitive(thickness_jump::check),
    },
    // ── Outline geometry, by the profile's formulas ──────────────────────────
    Rule {
        code: "OUTLINE_BURIED",
        default_severity: Severity::Warning,
        summary: "At a target view, B pushes the outline behind the model's own nearer \
            surface, so the line vanishes there while A asks for one.",
        explanation: "The hull is pushed `B·z_max` away from the eye. Its rim, beside the \
            model's contour, disappears where that puts it behind a surface of the same \
            model (hair over the forehead, the nose over the cheek): that is how B erases \
            an overlap line. The silhouette against the background or against a surface \
            farther back than the push stays at any B, so a lone convex shape is never \
            buried. Judged from every 45° around the model, level and from 30° above, at \
            each of the profile's target distances with the target field of view: the \
            contour vertices of each view (on a triangle facing the eye and one facing \
            away), the hull's outer edge there by the profile's width (within its optional pixel \
            clamp), and one ray from \
            the eye through it into the placed model (a BVH over every drawn triangle, \
            back faces culled): buried when the first surface lies behind the hull at \
            B = 0 but in front of it pushed by B. One ray per contour vertex per view, \
            nothing for a model without B. Where the line should show, lower B (the \
            finding gives the B that keeps it); where the overlap line is meant to \
            vanish, this is B at work.",
        values: outline_buried::VALUES,
        check: Check::Primitive(outline_buried::check),
    },
    Rule {
        code: "OUTLINE_SUBPIXEL",
        default_severity: Severity::Warning,
        summary: "At the profile's target view, a whole line run stays under the minimum \
            width in pixels, or a stretch of a wider line holds a low A that does not \
            taper to 0.",
        explanation: "At the target resolution and the farthest target camera distance, \
            the projected width of the hull (by A and G, within the profile's optional pixel \
            clamp `outline.min_px`/`outline.max_px`) below `target.min_outline_pixels` \
            flickers. A pen taper is not a fault: A falling to 0 passes through sub-pixel \
            widths on its way. So the rule looks at line runs (connected regions with \
            A > 0, welded across split corners) and reports a run that never reaches the \
            width, and thin vertices of a wider run that no path of thin vertices with \
            non-falling A links to an A = 0 vertex (a uniformly low A, a dip). The message \
            says which; the finding gives the camera distance where it starts. Raise A or \
            G there, or let the line taper to A = 0.",
        values: outline_subpixel::VALUES,
        check: Check::Primitive(outline_subpixel::check),
    },
    Rule {
        code: "OUTLINE_OPEN_BORDER",
        default_severity: Severity::Warning,
        summary: "Open border edges (used by one triangle, after welding split corners) \
            carry A > 0, but the inverted hull draws no line along an open border.",
        explanation: "The hull is the mesh itself, inflated, with front faces culled: \
            beyond an open border (a card, a plane, a single-sided hair strand, a cloth \
            edge) it has no back faces, so no outline shows there whatever A says. The \
            preview draws what the engine draws (no line). The finding gives the number \
            and total length of those edges and lists them (`values.edges`, vertex pairs), \
            which the preview's `findings` view paints. Close the border (a back face, a \
            rim) or set A = 0 along it.",
        values: outline_open_border::VALUES,
        check: Check::Primitive(outline_open_border::check),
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
        values: hull_crack::VALUES,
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
        values: normal_invalid::VALUES,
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
        values: texture_bleed::VALUES,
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
        values: outline_normal_split::VALUES,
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
        values: crate::rules::SHARE_VALUES,
        check: Check::Primitive(always_shadow::check),
    },
    Rule {
        code: "NO_OUTLINE",
        default_severity: Severity::Info,
        summary: "Share of the surface with A = 0 (no outline).",
        explanation: "A = 0 erases the outline (under the nose, in hair). The finding says \
            how much and where, so an accidental erase stands out.",
        values: crate::rules::SHARE_VALUES,
        check: Check::Primitive(no_outline::check),
    },
];

/// The entry for `code`, if it is a lint rule.
pub fn rule(code: &str) -> Option<&'static Rule<Check>> {
    cel_report::rule(RULES, code)
}
