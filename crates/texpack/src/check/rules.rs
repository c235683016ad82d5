//! The rule table of the texture check (`celkit texcheck --explain`): codes,
//! default severities, what each finds, and the rule that looks for it.

use cel_report::{Finding, Rule, Severity};

use super::{
    color_tags, dimensions, line_diagonal, line_isolated, line_thin, lines, missing_channel, range,
    shadow_share, ChannelView, CheckInput, Marks,
};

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
    /// Line ink connected only at a corner (the code `celkit lines check` gives the same fault).
    pub const LINE_DIAGONAL: &str = "LINE_DIAGONAL";
    /// A line that never reaches full ink: thinner than one texel.
    pub const LINE_THIN: &str = "LINE_THIN";
    /// An ink texel with no ink around it.
    pub const LINE_ISOLATED: &str = "LINE_ISOLATED";
}

/// What a texture rule looks at: the whole texture once, or each channel
/// the preset declares (in R, G, B, A order). Texture rules run first, then
/// the channel rules channel by channel, each in table order.
#[derive(Debug, Clone, Copy)]
pub enum TexCheck {
    /// Once per texture.
    Texture(fn(&CheckInput) -> Option<Finding>),
    /// Once per channel; marks the texels it finds for the overlay.
    Channel(fn(&ChannelView, &mut Marks) -> Option<Finding>),
}

/// A finding of `code` at its default severity.
pub(crate) fn finding(code: &str, message: impl Into<String>) -> Finding {
    cel_report::finding(RULES, code, message)
}

/// Every rule of the texture check, in the order they run.
pub const RULES: &[Rule<TexCheck>] = &[
    Rule {
        code: codes::NOT_POWER_OF_TWO,
        default_severity: Severity::Warning,
        summary: "width or height is not a power of two",
        explanation: "Mipmap chains and block compression want power-of-two sizes; some engines \
                      rescale other sizes on import, which blurs data and moves line texels.",
        values: dimensions::VALUES,

        check: TexCheck::Texture(dimensions::check),
    },
    Rule {
        code: codes::COLOR_TAG,
        default_severity: Severity::Warning,
        summary: "a data texture carries a colour-space tag (sRGB, iCCP or a gamma other than 1)",
        explanation: "Image tools and some engine importers read sRGB, iCCP and gAMA chunks and \
                      then treat the channels as sRGB colour, turning the standard 0.5 into \
                      about 0.214. Re-save without the chunk (celkit pack writes none).",
        values: color_tags::VALUES,

        check: TexCheck::Texture(color_tags::check),
    },
    Rule {
        code: codes::MISSING_CHANNEL,
        default_severity: Severity::Error,
        summary: "a channel the preset needs is not in the file",
        explanation: "An RGB file read as RGBA gives A = 1 everywhere: for the ilm that means no \
                      inner lines at all. Save the texture as RGBA.",
        values: missing_channel::VALUES,

        check: TexCheck::Channel(missing_channel::check),
    },
    Rule {
        code: codes::OUT_OF_RANGE,
        default_severity: Severity::Error,
        summary: "values outside the preset's expected range for the channel",
        explanation: "Each preset slot declares the range its values live in (an opaque alpha \
                      is exactly 1). Values outside it are usually the wrong map in the slot \
                      or a channel that was colour-converted.",
        values: range::VALUES,

        check: TexCheck::Channel(range::check),
    },
    Rule {
        code: codes::SHADOW_SHARE,
        default_severity: Severity::Info,
        summary: "share of shadow-threshold texels in permanent shadow or always lit",
        explanation: "Under the profile's shade formula (CONVENTIONS §5) a low ilm.G puts a \
                      texel in shadow for every light direction and a high one lights it for \
                      every direction. Both are legitimate paint, but large shares are worth \
                      knowing; the overlay shows where.",
        values: shadow_share::SHARES,

        check: TexCheck::Channel(shadow_share::check),
    },
    Rule {
        code: codes::LINE_DIAGONAL,
        default_severity: Severity::Warning,
        summary: "line ink whose texels touch only at a corner",
        explanation: "Motomura lines are horizontal and vertical texel runs; a diagonal staircase \
                      shows its square texels when magnified (CONVENTIONS §6). Draw the line \
                      straight in the texture and bend it with the UV layout instead.",
        values: lines::VALUES,

        check: TexCheck::Channel(line_diagonal::check),
    },
    Rule {
        code: codes::LINE_THIN,
        default_severity: Severity::Warning,
        summary: "a line that never reaches full ink: drawn thinner than one texel",
        explanation: "A line under one texel wide is stored as pale, anti-aliased texels. \
                      Bilinear filtering then fades and breaks it; a Motomura line is at least \
                      one full-ink texel wide and gets its weight from the UV layout.",
        values: lines::VALUES,

        check: TexCheck::Channel(line_thin::check),
    },
    Rule {
        code: codes::LINE_ISOLATED,
        default_severity: Severity::Warning,
        summary: "an ink texel with no ink among its eight neighbours",
        explanation: "A single texel shows its square shape when magnified and is usually a \
                      stray brush mark. Remove it, or extend it into a straight run.",
        values: lines::VALUES,

        check: TexCheck::Channel(line_isolated::check),
    },
];
