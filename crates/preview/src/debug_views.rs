//! Debug views: one quantity painted on the model instead of the toon
//! colour. Scalars use a blue → cyan → green → yellow → red heat ramp over
//! [0, 1]; vectors map [−1, 1] to [0, 1] per axis (world space).
//!
//! | name | shows |
//! |------|-------|
//! | `vc-r` … `vc-a` | one `COLOR_0` channel (heat) |
//! | `ilm-r` … `ilm-a` | one ilm channel (heat) |
//! | `normals` | shading normals |
//! | `outline-normals` | hull directions (`_OUTLINE_NORMAL`, else normals) |
//! | `outline-width` | hull width in pixels at this view, heat over 0..[`OUTLINE_WIDTH_SCALE_PX`] |
//! | `lit` | the lit/shadow mask (white lit, dark blue shadow) |
//! | `findings` | the lint's findings painted on a grey model |

use cel_profile::Channel;

/// Pixel width that maps to the top of the heat ramp in `outline-width`.
pub const OUTLINE_WIDTH_SCALE_PX: f32 = 8.0;

/// Lit surface in the `lit` view (linear RGB).
pub const LIT_COLOUR: [f32; 3] = [0.95, 0.95, 0.92];
/// Surface in shadow in the `lit` view (linear RGB).
pub const SHADOW_COLOUR: [f32; 3] = [0.03, 0.05, 0.25];

/// One debug view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DebugView {
    /// A `COLOR_0` channel.
    VertexColor(Channel),
    /// An ilm channel.
    Ilm(Channel),
    /// Shading normals.
    Normals,
    /// Outline (hull) normals.
    OutlineNormals,
    /// Hull width in pixels.
    OutlineWidth,
    /// Lit/shadow mask.
    LitMask,
    /// Findings painted on the model.
    Findings,
}

impl DebugView {
    /// Every view, in the order `--debug all` writes them.
    pub const ALL: [DebugView; 13] = [
        DebugView::VertexColor(Channel::R),
        DebugView::VertexColor(Channel::G),
        DebugView::VertexColor(Channel::B),
        DebugView::VertexColor(Channel::A),
        DebugView::Ilm(Channel::R),
        DebugView::Ilm(Channel::G),
        DebugView::Ilm(Channel::B),
        DebugView::Ilm(Channel::A),
        DebugView::Normals,
        DebugView::OutlineNormals,
        DebugView::OutlineWidth,
        DebugView::LitMask,
        DebugView::Findings,
    ];

    /// The view's name, as `--debug` takes it.
    pub fn name(self) -> String {
        match self {
            DebugView::VertexColor(c) => format!("vc-{}", c.letter().to_ascii_lowercase()),
            DebugView::Ilm(c) => format!("ilm-{}", c.letter().to_ascii_lowercase()),
            DebugView::Normals => "normals".into(),
            DebugView::OutlineNormals => "outline-normals".into(),
            DebugView::OutlineWidth => "outline-width".into(),
            DebugView::LitMask => "lit".into(),
            DebugView::Findings => "findings".into(),
        }
    }

    /// Parses a name of [`DebugView::name`].
    pub fn parse(text: &str) -> Option<DebugView> {
        DebugView::ALL.into_iter().find(|v| v.name() == text)
    }
}

/// The stops of the heat ramp, low to high, linear RGB.
pub const HEAT_STOPS: [[f32; 3]; 5] = [
    [0.02, 0.02, 0.5],
    [0.0, 0.6, 0.9],
    [0.1, 0.8, 0.1],
    [0.95, 0.85, 0.0],
    [0.9, 0.05, 0.02],
];

/// The heat ramp at `t` in [0, 1] (clamped), linear RGB.
pub fn heat(t: f32) -> [f32; 3] {
    const STOPS: [[f32; 3]; 5] = HEAT_STOPS;
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f32;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f32;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    [0, 1, 2].map(|c| a[c] + (b[c] - a[c]) * f)
}

/// A unit vector as a colour.
pub fn vector_colour(v: glam::Vec3) -> [f32; 3] {
    [v.x, v.y, v.z].map(|c| (c * 0.5 + 0.5).clamp(0.0, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for v in DebugView::ALL {
            assert_eq!(DebugView::parse(&v.name()), Some(v));
        }
        assert_eq!(DebugView::parse("vc-x"), None);
    }

    #[test]
    fn heat_ends_are_blue_and_red() {
        assert!(heat(0.0)[2] > heat(0.0)[0]);
        assert!(heat(1.0)[0] > heat(1.0)[2]);
        assert_eq!(heat(f32::NAN), heat(0.0));
    }
}
