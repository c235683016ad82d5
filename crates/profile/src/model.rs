//! The profile data model. Field names are the JSON keys; every struct denies
//! unknown keys, so a typo in a studio's profile is an error naming the key.

use serde::{Deserialize, Serialize};

/// One RGBA channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Channel {
    /// Red, index 0.
    R,
    /// Green, index 1.
    G,
    /// Blue, index 2.
    B,
    /// Alpha, index 3.
    A,
}

impl Channel {
    /// All four, in order.
    pub const ALL: [Channel; 4] = [Channel::R, Channel::G, Channel::B, Channel::A];

    /// Index into an `[f32; 4]`.
    pub fn index(self) -> usize {
        match self {
            Channel::R => 0,
            Channel::G => 1,
            Channel::B => 2,
            Channel::A => 3,
        }
    }

    /// Upper-case letter, as messages print it.
    pub fn letter(self) -> char {
        ['R', 'G', 'B', 'A'][self.index()]
    }

    /// Parses `r`, `G`, … .
    pub fn parse(text: &str) -> Option<Channel> {
        match text.trim().to_ascii_lowercase().as_str() {
            "r" => Some(Channel::R),
            "g" => Some(Channel::G),
            "b" => Some(Channel::B),
            "a" => Some(Channel::A),
            _ => None,
        }
    }
}

/// Where one vertex-colour control lives and its standard value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Control {
    /// The `COLOR_0` channel that holds it.
    pub channel: Channel,
    /// The value an unpainted vertex should carry.
    pub standard: f32,
}

impl Control {
    /// This control's value in a `COLOR_0` RGBA.
    pub fn read(self, rgba: [f32; 4]) -> f32 {
        rgba[self.channel.index()]
    }
}

/// The four vertex-colour controls (CONVENTIONS.md §1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VertexColorLayout {
    /// Shadow-threshold offset (R by default; 1 standard, 0 always shadow).
    pub shadow_offset: Control,
    /// How the outline width follows camera distance (G).
    pub outline_distance: Control,
    /// Depth offset of the hull (B).
    pub outline_z_offset: Control,
    /// Outline thickness (A; 0.5 standard, 1 thickest, 0 none).
    pub outline_thickness: Control,
}

impl VertexColorLayout {
    /// The controls with their names, in R, G, B, A order of the default layout.
    pub fn controls(&self) -> [(&'static str, Control); 4] {
        [
            ("shadow_offset", self.shadow_offset),
            ("outline_distance", self.outline_distance),
            ("outline_z_offset", self.outline_z_offset),
            ("outline_thickness", self.outline_thickness),
        ]
    }

    /// Each control's channel letter with the control's name (`('R', "shadow_offset")`).
    pub fn control_letters(&self) -> [(char, &'static str); 4] {
        self.controls()
            .map(|(name, control)| (control.channel.letter(), name))
    }
}

/// The ilm texture's channel layout (CONVENTIONS.md §2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IlmLayout {
    /// Specular intensity.
    pub specular_intensity: Channel,
    /// Shadow threshold bias.
    pub shadow_threshold: Channel,
    /// Specular ease.
    pub specular_ease: Channel,
    /// Motomura inner lines (1 paper, 0 ink).
    pub lines: Channel,
}

/// Which texture carries the line mask.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LineTexture {
    /// The material's ilm texture (the Xrd default).
    Ilm,
    /// A separate texture: a glTF texture index in the material extras key
    /// `celkit.lineTexture`, as later titles moved the mask to its own texture.
    Separate,
}

/// Where the line mask lives.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinesLayout {
    /// Which texture.
    pub texture: LineTexture,
    /// Which channel of it.
    pub channel: Channel,
    /// Which `TEXCOORD_n` set samples it.
    pub texcoord: u32,
}

/// The shade formulas of CONVENTIONS.md §5 and §7.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ShadeFormula {
    /// The default (profile `ggxrd`):
    /// `t = 0.5·(N·L + R) + R·k_g·(ilm.G − 0.5)`, lit when `t ≥ 0.5` and
    /// R > 0. Every painted value of R moves the terminator.
    Additive,
    /// The earlier default (profile `ggxrd-scaled`):
    /// `t = R·(0.5·(N·L+1) + k_g·(ilm.G − 0.5))`, lit when `t ≥ 0.5`; any
    /// R below 0.5 is permanent shadow at neutral ilm.G.
    Scaled,
    /// `N·L · 2·ilm.G · R ≥ 0.5`, with `ilm.G < 0.25` permanent shadow.
    Multiplicative,
}

/// Shading constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shade {
    /// Which formula.
    pub formula: ShadeFormula,
    /// Weight of ilm.G in the additive formula.
    pub k_g: f32,
    /// Specular exponent.
    pub shininess: f32,
}

/// Outline constants (CONVENTIONS.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Outline {
    /// `W`: the base width in world units at `d_ref` and `fov_ref`, for A = 0.5.
    pub width: f32,
    /// Reference view depth, world units.
    pub d_ref: f32,
    /// Reference vertical field of view, degrees.
    pub fov_ref_deg: f32,
    /// Hull depth offset for B = 1, world units.
    pub z_max: f32,
    /// Optional: the narrowest an outline may be on screen, in pixels of
    /// the frame it is drawn in (the preview's output, the lint's
    /// `target.resolution`); a thinner one is widened to it. A = 0 stays
    /// no line. Off when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_px: Option<f32>,
    /// Optional: the widest an outline may be on screen, in pixels, as
    /// `min_px`; a wider one is narrowed to it. Off when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_px: Option<f32>,
}

impl Outline {
    /// True when `min_px` or `max_px` is set: widths are then not linear in A.
    pub fn has_pixel_clamp(&self) -> bool {
        self.min_px.is_some() || self.max_px.is_some()
    }
}

/// The view that pixel-size checks assume.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Target {
    /// Render target `[width, height]` in pixels.
    pub resolution: [u32; 2],
    /// Vertical field of view, degrees.
    pub fov_deg: f32,
    /// Camera distances the game uses, world units, nearest first.
    pub distances: Vec<f32>,
    /// Narrowest outline, in pixels at `resolution`, that does not flicker
    /// (the `OUTLINE_SUBPIXEL` limit). Optional in profile files; 1 by default.
    #[serde(default = "default_min_outline_pixels")]
    pub min_outline_pixels: f32,
}

fn default_min_outline_pixels() -> f32 {
    1.0
}

/// A unit of length on the model for per-length tolerances.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LengthUnit {
    /// One pixel at the profile's target view (`target.resolution`,
    /// `target.fov_deg`) from the farthest target distance, where a mesh
    /// edge is shortest on screen: the same painted gradient gives the same
    /// verdict at any tessellation and any model size on screen.
    #[default]
    TargetPixel,
    /// One world unit (a metre in glTF).
    WorldUnit,
}

/// Tolerances of the checks.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerances {
    /// Coincident corners: distance, as a fraction of the mesh's bounding-box diagonal.
    pub seam_position: f32,
    /// Coincident corners may differ on a control by this much.
    pub seam_value: f32,
    /// Largest change of A per unit of edge length before the line weight
    /// pops (`THICKNESS_JUMP`); the unit is `thickness_jump_per`.
    pub thickness_jump: f32,
    /// What `thickness_jump` is measured per. Optional in profile files;
    /// a pixel of the target view by default.
    #[serde(default)]
    pub thickness_jump_per: LengthUnit,
    /// Normals of coincident corners further apart than this crack the hull, degrees.
    pub hull_crack_angle_deg: f32,
}

/// A whole profile.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Profile {
    /// Profile name.
    pub name: String,
    /// What the profile is for.
    #[serde(default)]
    pub description: String,
    /// Vertex-colour controls.
    pub vertex_color: VertexColorLayout,
    /// ilm channel layout.
    pub ilm: IlmLayout,
    /// Line mask location.
    pub lines: LinesLayout,
    /// Shading constants.
    pub shade: Shade,
    /// Outline constants.
    pub outline: Outline,
    /// Target view.
    pub target: Target,
    /// Check tolerances.
    pub tolerances: Tolerances,
}
