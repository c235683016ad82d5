//! The texture check (`celkit texcheck`): every rule over a decoded texture
//! and its preset, giving one [`Report`] of findings (one per rule per
//! channel, with texel places) and the [`Marks`] an overlay paints. One rule
//! per file; this module holds the rule table and runs them in order.

mod color_tags;
mod dimensions;
mod line_diagonal;
mod line_isolated;
mod line_thin;
mod lines;
mod overlay;
mod range;
mod shadow_share;

use cel_profile::Profile;
use cel_report::{Location, LocationKind, Report, RuleInfo, Severity};

use crate::preset::{Preset, Role, Source};
use crate::{Decoded, Plane};

pub use overlay::{render_overlay, texture_overlay, PALETTE};

/// Rule codes of the texture check.
pub mod codes {
    /// Width or height not a power of two.
    pub const NOT_POWER_OF_TWO: &str = "TEX_NOT_POWER_OF_TWO";
    /// A PNG colour-space chunk on a data texture.
    pub const COLOR_TAG: &str = "TEX_COLOR_TAG";
    /// A channel the preset needs is not in the file.
    pub const MISSING_CHANNEL: &str = "TEX_MISSING_CHANNEL";
    /// Values outside the slot's expected range.
    pub const OUT_OF_RANGE: &str = "TEX_OUT_OF_RANGE";
    /// Shadow-threshold texels that are permanently shadowed or always lit.
    pub const SHADOW_SHARE: &str = "TEX_SHADOW_SHARE";
    /// Line ink connected only at a corner.
    pub const LINE_DIAGONAL: &str = "LINE_DIAGONAL";
    /// A line that never reaches full ink: thinner than one texel.
    pub const LINE_THIN: &str = "LINE_THIN";
    /// An ink texel with no ink around it.
    pub const LINE_ISOLATED: &str = "LINE_ISOLATED";
}

/// The rule table (`texcheck --explain`).
pub const RULES: &[RuleInfo] = &[
    RuleInfo {
        code: codes::NOT_POWER_OF_TWO,
        default_severity: Severity::Warning,
        summary: "width or height is not a power of two",
        explanation: "Mipmap chains and block compression want power-of-two sizes; some engines \
                      rescale other sizes on import, which blurs data and moves line texels.",
    },
    RuleInfo {
        code: codes::COLOR_TAG,
        default_severity: Severity::Warning,
        summary: "a data texture carries a colour-space tag (sRGB, iCCP or a gamma other than 1)",
        explanation: "Image tools and some engine importers read sRGB, iCCP and gAMA chunks and \
                      then treat the channels as sRGB colour, turning the standard 0.5 into \
                      about 0.214. Re-save without the chunk (celkit pack writes none).",
    },
    RuleInfo {
        code: codes::MISSING_CHANNEL,
        default_severity: Severity::Error,
        summary: "a channel the preset needs is not in the file",
        explanation: "An RGB file read as RGBA gives A = 1 everywhere: for the ilm that means no \
                      inner lines at all. Save the texture as RGBA.",
    },
    RuleInfo {
        code: codes::OUT_OF_RANGE,
        default_severity: Severity::Error,
        summary: "values outside the preset's expected range for the channel",
        explanation: "Each preset slot declares the range its values live in (an opaque alpha \
                      is exactly 1). Values outside it are usually the wrong map in the slot \
                      or a channel that was colour-converted.",
    },
    RuleInfo {
        code: codes::SHADOW_SHARE,
        default_severity: Severity::Info,
        summary: "share of shadow-threshold texels in permanent shadow or always lit",
        explanation: "Under the profile's shade formula (CONVENTIONS §5) a low ilm.G puts a \
                      texel in shadow for every light direction and a high one lights it for \
                      every direction. Both are legitimate paint, but large shares are worth \
                      knowing; the overlay shows where.",
    },
    RuleInfo {
        code: codes::LINE_DIAGONAL,
        default_severity: Severity::Warning,
        summary: "line ink whose texels touch only at a corner",
        explanation: "Motomura lines are horizontal and vertical texel runs; a diagonal staircase \
                      shows its square texels when magnified (CONVENTIONS §6). Draw the line \
                      straight in the texture and bend it with the UV layout instead.",
    },
    RuleInfo {
        code: codes::LINE_THIN,
        default_severity: Severity::Warning,
        summary: "a line that never reaches full ink: drawn thinner than one texel",
        explanation: "A line under one texel wide is stored as pale, anti-aliased texels. \
                      Bilinear filtering then fades and breaks it; a Motomura line is at least \
                      one full-ink texel wide and gets its weight from the UV layout.",
    },
    RuleInfo {
        code: codes::LINE_ISOLATED,
        default_severity: Severity::Warning,
        summary: "an ink texel with no ink among its eight neighbours",
        explanation: "A single texel shows its square shape when magnified and is usually a \
                      stray brush mark. Remove it, or extend it into a straight run.",
    },
];

/// Per-texel flags for the overlay, one byte per texel, row-major.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Marks {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// The flags, see the `Marks::*` constants.
    pub flags: Vec<u8>,
}

impl Marks {
    /// A value outside the slot's range.
    pub const OUT_OF_RANGE: u8 = 1;
    /// Permanent shadow.
    pub const PERMANENT_SHADOW: u8 = 2;
    /// Always lit.
    pub const ALWAYS_LIT: u8 = 4;
    /// Diagonal-only line contact.
    pub const DIAGONAL: u8 = 8;
    /// Thin line.
    pub const THIN: u8 = 16;
    /// Isolated ink texel.
    pub const ISOLATED: u8 = 32;
    /// An SSS value outside [0, 1] would be needed.
    pub const SSS_OUT_OF_RANGE: u8 = 64;

    /// No marks.
    pub fn new(width: u32, height: u32) -> Marks {
        Marks {
            width,
            height,
            flags: vec![0; width as usize * height as usize],
        }
    }

    /// Sets `flag` where `hit` is true.
    pub fn set_where(&mut self, hit: &[bool], flag: u8) {
        for (f, &h) in self.flags.iter_mut().zip(hit) {
            if h {
                *f |= flag;
            }
        }
    }

    /// How many texels carry `flag`.
    pub fn count(&self, flag: u8) -> usize {
        self.flags.iter().filter(|&&f| f & flag != 0).count()
    }
}

/// A location listing the texels where `hit` is true, in raster order.
pub fn texel_location(hit: &[bool], width: u32) -> Location {
    let mut location = Location::new(LocationKind::Texel, hit.len() as u64);
    for (i, _) in hit.iter().enumerate().filter(|(_, &h)| h) {
        location.add_texel(i as u32 % width, i as u32 / width);
    }
    location
}

/// The "first at (x, y)" of a location, for messages.
pub fn first_texel(location: &Location) -> String {
    match location.first.first().and_then(|s| s.texel) {
        Some([x, y]) => format!("first at texel ({x}, {y})"),
        None => String::new(),
    }
}

/// What the texture check looks at.
#[derive(Debug, Clone, Copy)]
pub struct CheckInput<'a> {
    /// The decoded texture.
    pub decoded: &'a Decoded,
    /// The schema it should follow.
    pub preset: &'a Preset,
    /// The profile whose shade formula judges the shadow threshold.
    pub profile: &'a Profile,
    /// The file as the user named it.
    pub uri: &'a str,
}

/// Runs every texture rule. The report holds the findings in rule order,
/// plus `info` statistics; the marks are for [`render_overlay`].
///
/// ```
/// use cel_texpack::{check_texture, CheckInput, Decoded, Preset, Raster};
/// let rgba = image::RgbaImage::from_pixel(4, 4, image::Rgba([0, 128, 0, 255]));
/// let decoded = Decoded { raster: Raster::new(rgba.into()), format: image::ImageFormat::Png, tags: Default::default() };
/// let preset = Preset::builtin("ggxrd-ilm").unwrap();
/// let profile = cel_profile::Profile::ggxrd();
/// let (report, _) = check_texture(CheckInput { decoded: &decoded, preset: &preset, profile: &profile, uri: "ilm.png" });
/// assert!(report.findings.is_empty());
/// ```
pub fn check_texture(input: CheckInput) -> (Report, Marks) {
    let raster = &input.decoded.raster;
    let (width, height) = (raster.width(), raster.height());
    let mut report = Report::new(input.uri);
    let mut marks = Marks::new(width, height);
    report.info.insert("width".into(), width.into());
    report.info.insert("height".into(), height.into());
    report
        .info
        .insert("preset".into(), input.preset.name.clone().into());
    report
        .info
        .insert("bitDepth".into(), raster.depth().bits().into());
    report
        .info
        .insert("channels".into(), raster.channel_count().into());

    report.findings.extend(dimensions::check(width, height));
    report
        .findings
        .extend(color_tags::check(&input.decoded.tags));

    let sources = [Source::R, Source::G, Source::B, Source::A];
    for (i, (ch, slot)) in input.preset.slots().into_iter().enumerate() {
        let plane: Plane = match raster.plane(sources[i]) {
            Some(p) => p,
            None => {
                if slot.constant.is_none() {
                    report.push(missing_channel(ch, &slot.name, raster.channel_count()));
                }
                continue;
            }
        };
        // A grey file answers R, G and B with its one channel; that is what
        // an engine samples too, so the checks run on it as it is.
        let values = plane.normalized();
        report
            .findings
            .extend(range::check(ch, slot, &plane, &values, &mut marks));
        match slot.role {
            Role::Data => {}
            Role::ShadowThreshold => {
                let (finding, stats) =
                    shadow_share::check(ch, &values, width, input.profile, &mut marks);
                report.findings.extend(finding);
                report.info.insert("shadowThreshold".into(), stats);
            }
            Role::Lines => {
                let ink = lines::ink(&values);
                report
                    .findings
                    .extend(line_diagonal::check(ch, &ink, width, height, &mut marks));
                report
                    .findings
                    .extend(line_thin::check(ch, &values, width, height, &mut marks));
                report
                    .findings
                    .extend(line_isolated::check(ch, &ink, width, height, &mut marks));
            }
        }
    }
    (report, marks)
}

fn missing_channel(ch: char, name: &str, channels: usize) -> cel_report::Finding {
    cel_report::Finding::new(
        codes::MISSING_CHANNEL,
        Severity::Error,
        format!(
            "the preset puts `{name}` in channel {}, but the file has {channels} channel(s) and no {}",
            ch.to_ascii_uppercase(),
            ch.to_ascii_uppercase()
        ),
    )
    .with_values(serde_json::json!({ "channel": ch.to_string(), "slot": name, "channels": channels }))
    .with_hint("save the texture as RGBA")
}
