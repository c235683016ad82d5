//! Thin plates and open borders (CONVENTIONS §4): what the hull draws and
//! what `OUTLINE_OPEN_BORDER` says. A card or a single-sided strand has no
//! back faces beyond its border, so its hull, the card moved along its
//! normal, draws nothing around it: seen from the front the moved copy
//! faces the eye and is culled; seen from behind, where the one-sided card
//! itself is culled, the copy faces away and fills the card's whole shape
//! with the outline colour. A double-sided card shows no line from either
//! side. A thin closed plate (a box 2 cm thick, its rims baked) keeps a
//! line all round.

use cel_preview::materials::ShadingMaterial;
use cel_preview::{Focus, Model};
use cel_profile::Profile;
use cel_scene::Primitive;
use glam::Vec3;

use crate::measure::{self, InkFrame};
use crate::shapes::{card, ribbon, split_box, Controls};

/// Camera distance from the centre of the part (a card is 1 across).
const DISTANCE: f32 = 3.5;

/// One part seen from one side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Case {
    /// A one-sided card seen from its front.
    CardFront,
    /// The same card seen from behind.
    CardBack,
    /// A double-sided card seen from its front.
    DoubleSidedFront,
    /// The double-sided card seen from behind.
    DoubleSidedBack,
    /// A single-sided strand (a bent ribbon 8 cm wide) from its front.
    Strand,
    /// A closed plate 2 cm thick with baked outline normals, from its front.
    ThinPlate,
}

impl Case {
    /// Every case, in the page's order.
    pub const ALL: [Case; 6] = [
        Case::CardFront,
        Case::CardBack,
        Case::DoubleSidedFront,
        Case::DoubleSidedBack,
        Case::Strand,
        Case::ThinPlate,
    ];

    /// Its name on the page.
    pub fn name(self) -> &'static str {
        match self {
            Case::CardFront => "card, front",
            Case::CardBack => "card, from behind",
            Case::DoubleSidedFront => "double-sided card, front",
            Case::DoubleSidedBack => "double-sided card, from behind",
            Case::Strand => "single-sided strand",
            Case::ThinPlate => "plate 2 cm thick (baked)",
        }
    }

    fn part(self, profile: &Profile) -> Primitive {
        let c = Controls::ON_SCREEN;
        match self {
            Case::Strand => ribbon(1.0, 0.08, 1.2, c),
            Case::ThinPlate => {
                let mut plate =
                    split_box(Vec3::new(-0.5, -0.5, -0.02), Vec3::new(0.5, 0.5, 0.0), c);
                plate.outline_normals = Some(cel_lint::fix::outline_normals(&plate, profile));
                plate
            }
            _ => card(0.5, 4, c),
        }
    }

    fn double_sided(self) -> bool {
        matches!(self, Case::DoubleSidedFront | Case::DoubleSidedBack)
    }

    fn seen_from_behind(self) -> bool {
        matches!(self, Case::CardBack | Case::DoubleSidedBack)
    }
}

/// What one case draws and what the lint says of it.
pub struct Reading {
    /// The case.
    pub case: Case,
    /// The line outside the part: ink there over the silhouette's length, px.
    pub line_px: f32,
    /// The share of the part's own area the outline colour covers.
    pub fill: f32,
    /// The formula's width, px.
    pub formula_px: f32,
    /// `OUTLINE_OPEN_BORDER`'s border edges and their length, if it fires.
    pub open_border: Option<(u64, f64)>,
    /// Every lint code on the part.
    pub lint: Vec<String>,
    /// The frame.
    pub frame: InkFrame,
}

fn model_of(part: &Primitive, double_sided: bool, profile: &Profile) -> Model {
    let mut p = part.clone();
    p.material = Some(0);
    let material = ShadingMaterial {
        double_sided,
        ..ShadingMaterial::default()
    };
    measure::model(&[p], vec![material], profile)
}

/// `case` on a `size`² frame.
pub fn measure(case: Case, size: u32) -> Reading {
    let profile = measure::profile();
    let part = case.part(&profile);
    let model = model_of(&part, case.double_sided(), &profile);
    // The silhouette of the part whichever way it faces.
    let twin = model_of(&part, true, &profile);
    let mut options = measure::options(size, DISTANCE, 30.0);
    options.camera.focus = Some(Focus {
        centre: Vec3::ZERO,
        radius: 0.8,
    });
    if case.seen_from_behind() {
        options.camera.yaw_deg = 180.0;
    }
    let frame = InkFrame::render(&model, Some(&twin), &profile, &options);
    let (findings, _) = cel_lint::lint_primitive(&part, &profile);
    let open_border = findings
        .iter()
        .find(|f| f.code == "OUTLINE_OPEN_BORDER")
        .and_then(|f| f.values.as_ref())
        .map(|v| {
            (
                v["borderEdges"].as_u64().unwrap_or(0),
                v["borderLength"].as_f64().unwrap_or(0.0),
            )
        });
    Reading {
        case,
        line_px: (frame.total_ink() - frame.ink_inside()) / frame.silhouette_length(),
        fill: frame.ink_inside() / frame.covered(),
        formula_px: profile.outline_width_pixels(0.5, 1.0, DISTANCE, frame.camera.fov, size as f32),
        open_border,
        lint: findings.into_iter().map(|f| f.code).collect(),
        frame,
    }
}
