//! The spellings of `celkit render`'s named flag values, as clap value
//! enums, and what each means in `cel_preview`'s options.

use cel_preview::{DebugView, LineFilter, OutlineMode, View};
use cel_profile::Channel;

/// `--outline`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OutlineFlag {
    /// Inverted hull, per-vertex control.
    Hull,
    /// Edge detection.
    Post,
    /// No outline.
    None,
}

impl From<OutlineFlag> for OutlineMode {
    fn from(flag: OutlineFlag) -> OutlineMode {
        match flag {
            OutlineFlag::Hull => OutlineMode::Hull,
            OutlineFlag::Post => OutlineMode::Post,
            OutlineFlag::None => OutlineMode::None,
        }
    }
}

/// `--line-filter`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LineFilterFlag {
    /// The nearest texel.
    Nearest,
    /// Bilinear.
    Bilinear,
    /// Minification-safe: the box filter over the pixel's footprint.
    Area,
    /// Trilinear over the line texture's mipmaps (where its sampler has them), as an engine does.
    Mip,
    /// The distance-field line: sharp when magnified, steady when minified.
    Distance,
}

impl From<LineFilterFlag> for LineFilter {
    fn from(flag: LineFilterFlag) -> LineFilter {
        match flag {
            LineFilterFlag::Nearest => LineFilter::Nearest,
            LineFilterFlag::Bilinear => LineFilter::Bilinear,
            LineFilterFlag::Area => LineFilter::Area,
            LineFilterFlag::Mip => LineFilter::Mip,
            LineFilterFlag::Distance => LineFilter::Distance,
        }
    }
}

/// `--view`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ViewFlag {
    /// Eye on +Z.
    Front,
    /// Eye on +X.
    Side,
    /// Eye on −Z.
    Back,
    /// Halfway between front and side (also spelled 3/4).
    #[value(alias = "3/4")]
    ThreeQuarter,
}

impl From<ViewFlag> for View {
    fn from(flag: ViewFlag) -> View {
        match flag {
            ViewFlag::Front => View::Front,
            ViewFlag::Side => View::Side,
            ViewFlag::Back => View::Back,
            ViewFlag::ThreeQuarter => View::ThreeQuarter,
        }
    }
}

/// `--debug`: one view by its name ([`DebugView::name`]), or all of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DebugFlag {
    /// `COLOR_0` R.
    VcR,
    /// `COLOR_0` G.
    VcG,
    /// `COLOR_0` B.
    VcB,
    /// `COLOR_0` A.
    VcA,
    /// ilm R.
    IlmR,
    /// ilm G.
    IlmG,
    /// ilm B.
    IlmB,
    /// ilm A.
    IlmA,
    /// Shading normals.
    Normals,
    /// Hull directions.
    OutlineNormals,
    /// Hull width in pixels.
    OutlineWidth,
    /// The lit/shadow mask.
    Lit,
    /// The findings painted on the model.
    Findings,
    /// Every view, as OUTPUT-<view>.png.
    All,
}

impl DebugFlag {
    /// The views the flag asks for, in the order they are written.
    pub fn views(self) -> Vec<DebugView> {
        use Channel::{A, B, G, R};
        let one = match self {
            DebugFlag::VcR => DebugView::VertexColor(R),
            DebugFlag::VcG => DebugView::VertexColor(G),
            DebugFlag::VcB => DebugView::VertexColor(B),
            DebugFlag::VcA => DebugView::VertexColor(A),
            DebugFlag::IlmR => DebugView::Ilm(R),
            DebugFlag::IlmG => DebugView::Ilm(G),
            DebugFlag::IlmB => DebugView::Ilm(B),
            DebugFlag::IlmA => DebugView::Ilm(A),
            DebugFlag::Normals => DebugView::Normals,
            DebugFlag::OutlineNormals => DebugView::OutlineNormals,
            DebugFlag::OutlineWidth => DebugView::OutlineWidth,
            DebugFlag::Lit => DebugView::LitMask,
            DebugFlag::Findings => DebugView::Findings,
            DebugFlag::All => return DebugView::ALL.to_vec(),
        };
        vec![one]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::ValueEnum;

    #[test]
    fn every_debug_view_is_spelled_as_its_name() {
        let mut named = Vec::new();
        for flag in DebugFlag::value_variants() {
            let spelling = flag.to_possible_value().expect("not hidden");
            if *flag == DebugFlag::All {
                assert_eq!(flag.views(), DebugView::ALL);
                continue;
            }
            let [view] = flag.views()[..] else {
                panic!("{flag:?} is one view");
            };
            assert_eq!(spelling.get_name(), view.name());
            named.push(view);
        }
        assert_eq!(named, DebugView::ALL);
    }

    #[test]
    fn three_quarter_is_also_spelled_3_4() {
        assert_eq!(ViewFlag::from_str("3/4", false), Ok(ViewFlag::ThreeQuarter));
        assert_eq!(
            ViewFlag::from_str("three-quarter", false),
            Ok(ViewFlag::ThreeQuarter)
        );
    }
}
