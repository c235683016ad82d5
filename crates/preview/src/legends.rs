//! What every colour of every debug view means, as legends for the HTML
//! report (`cel_report::html::Legend`), from the same constants the views
//! are painted with; colours as the PNG stores them (sRGB bytes).

use cel_profile::{Channel, Profile};
use cel_report::html::{Legend, LegendEntry, Swatch};
use cel_sampling::linear_to_srgb;

use crate::debug_views::{
    vector_colour, DebugView, HEAT_STOPS, LIT_COLOUR, OUTLINE_WIDTH_SCALE_PX, SHADOW_COLOUR,
};
use crate::findings::{finding_colour, Level};
use crate::materials::DEFAULT_OUTLINE;

/// Linear RGB as the sRGB bytes of the picture.
pub fn srgb8(linear: [f32; 3]) -> [u8; 3] {
    linear.map(|c| (linear_to_srgb(c.clamp(0.0, 1.0)) * 255.0).round() as u8)
}

fn colour(linear: [f32; 3], label: impl Into<String>) -> LegendEntry {
    LegendEntry {
        swatch: Swatch::Colour(srgb8(linear)),
        label: label.into(),
    }
}

fn heat_ramp(label: impl Into<String>) -> LegendEntry {
    LegendEntry {
        swatch: Swatch::Ramp(HEAT_STOPS.iter().map(|&c| srgb8(c)).collect()),
        label: label.into(),
    }
}

/// The colour of the inverted hull, in every view.
fn outline() -> LegendEntry {
    colour(
        [DEFAULT_OUTLINE[0], DEFAULT_OUTLINE[1], DEFAULT_OUTLINE[2]],
        "outline (inverted hull): the material's outline colour (this one by default)",
    )
}

/// The control a `COLOR_0` channel holds under `profile`, in words.
fn control_of(profile: &Profile, channel: Channel) -> String {
    profile
        .vertex_color
        .controls()
        .iter()
        .find(|(_, c)| c.channel == channel)
        .map(|(name, _)| name.replace('_', " "))
        .unwrap_or_else(|| "unused".into())
}

/// What an ilm channel holds under `profile`, in words.
fn ilm_role(profile: &Profile, channel: Channel) -> &'static str {
    let ilm = &profile.ilm;
    if channel == profile.lines.channel {
        "line mask (0 ink, 1 paper)"
    } else if channel == ilm.specular_intensity {
        "specular intensity"
    } else if channel == ilm.shadow_threshold {
        "shadow threshold (0.5 neutral)"
    } else if channel == ilm.specular_ease {
        "specular ease"
    } else {
        "unused"
    }
}

/// Level names, most serious first, with their mark levels.
const LEVELS: [(Level, &str); 4] = [(4, "error"), (3, "warning"), (2, "info"), (1, "hint")];

/// The legend of the `findings` view; `rings` adds the rings the finding
/// pictures draw round the listed places.
pub fn findings_legend(rings: bool) -> Legend {
    let mut entries = vec![
        colour(finding_colour(true, 0, false), "no finding, lit"),
        colour(finding_colour(false, 0, false), "no finding, in shadow"),
    ];
    for (level, name) in LEVELS {
        entries.push(colour(
            finding_colour(true, level, true),
            format!("{name}: a place the finding lists (its first 8)"),
        ));
        entries.push(colour(
            finding_colour(true, level, false),
            format!("{name}: the rest of the primitive it is on"),
        ));
    }
    if rings {
        entries.push(colour(
            [1.0; 3],
            "white ring: a listed place of this finding that the view shows",
        ));
    }
    entries.push(outline());
    Legend {
        title: "findings: each primitive in the colour of its worst finding".into(),
        entries,
    }
}

/// The legend of `view` under `profile`: every colour the view paints.
pub fn legend(view: DebugView, profile: &Profile) -> Legend {
    let axes = |what: &str| {
        let mut entries: Vec<LegendEntry> = [
            (glam::Vec3::X, "+X (the model's left)"),
            (-glam::Vec3::X, "−X"),
            (glam::Vec3::Y, "+Y (up)"),
            (-glam::Vec3::Y, "−Y"),
            (glam::Vec3::Z, "+Z (the model's front)"),
            (-glam::Vec3::Z, "−Z"),
        ]
        .into_iter()
        .map(|(v, label)| colour(vector_colour(v), format!("{what} towards {label}")))
        .collect();
        entries.push(outline());
        entries
    };
    let (title, entries) = match view {
        DebugView::VertexColor(c) => (
            format!("COLOR_0 {} ({})", c.letter(), control_of(profile, c)),
            vec![
                heat_ramp("0 → 1 (below 0 and above 1 show as the ends)"),
                outline(),
            ],
        ),
        DebugView::Ilm(c) => (
            format!("ilm {} ({})", c.letter(), ilm_role(profile, c)),
            vec![
                heat_ramp("0 → 1 (without an ilm texture: R 0, G 0.5, B 0, A 1)"),
                outline(),
            ],
        ),
        DebugView::Normals => ("shading normals, world space".into(), axes("facing")),
        DebugView::OutlineNormals => (
            "hull directions (_OUTLINE_NORMAL, else the normal)".into(),
            axes("pushed"),
        ),
        DebugView::OutlineWidth => (
            "outline width at this view".into(),
            vec![
                heat_ramp(format!("0 → {OUTLINE_WIDTH_SCALE_PX} px and wider")),
                outline(),
            ],
        ),
        DebugView::LitMask => (
            "lit test of the shade formula".into(),
            vec![
                colour(LIT_COLOUR, "lit"),
                colour(SHADOW_COLOUR, "in shadow"),
                outline(),
            ],
        ),
        DebugView::Findings => return findings_legend(false),
    };
    Legend { title, entries }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_view_has_a_legend_whose_colours_are_the_painted_ones() {
        let profile = Profile::ggxrd();
        for view in DebugView::ALL {
            let l = legend(view, &profile);
            assert!(!l.title.is_empty() && l.entries.len() >= 2, "{view:?}");
        }
        let a = legend(DebugView::VertexColor(Channel::A), &profile);
        assert_eq!(a.title, "COLOR_0 A (outline thickness)");
        let lit = legend(DebugView::LitMask, &profile);
        assert_eq!(lit.entries[0].swatch, Swatch::Colour(srgb8(LIT_COLOUR)));
        let findings = findings_legend(true);
        // Lit and shadow grey, two colours per level, the ring, the outline.
        assert_eq!(findings.entries.len(), 2 + 8 + 2);
        assert_eq!(
            findings.entries[2].swatch,
            Swatch::Colour(srgb8(crate::findings::level_colour(4)))
        );
    }
}
