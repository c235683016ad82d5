//! The texture check (`celkit texcheck`): every rule over a decoded texture
//! and its preset, giving one [`Report`] of findings (one per rule per
//! channel, with texel places) and the [`Marks`] an overlay paints. One rule
//! per file; `rules.rs` holds the rule table, this module runs it in order.

mod color_tags;
mod dimensions;
mod line_diagonal;
mod line_isolated;
mod line_thin;
mod lines;
mod missing_channel;
mod overlay;
mod range;
mod rules;
mod shadow_share;
#[cfg(test)]
mod testing;

use cel_ink::InkMap;
use cel_profile::Profile;
use cel_report::{Field, Location, LocationKind, Report, Shape};

use crate::preset::{Preset, Role, Slot, Source};
use crate::{Decoded, Plane};

pub use overlay::{overlay_legend, render_overlay, texture_overlay, PALETTE};
pub use rules::{codes, TexCheck, RULES};
pub use shadow_share::ShadowShares;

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

/// One channel of the texture as the channel rules see it, with the
/// analyses that several rules share.
#[derive(Debug, Clone)]
pub struct ChannelView<'a> {
    /// The output channel: `r`, `g`, `b` or `a`.
    pub ch: char,
    /// The preset's slot for it.
    pub slot: &'a Slot,
    /// Its samples; `None` when the file has no such channel.
    pub plane: Option<Plane>,
    /// The samples as numbers in [0, 1] (empty without a plane).
    pub values: Vec<f32>,
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// How many channels the file has.
    pub channels: usize,
    /// The profile whose shade formula judges a shadow threshold.
    pub profile: &'a Profile,
    /// The line ink, for a channel whose slot holds lines.
    pub ink: Option<InkMap>,
    /// Permanent shadow and always-lit texels, for a shadow-threshold channel.
    pub shadow: Option<ShadowShares>,
}

impl<'a> ChannelView<'a> {
    /// The view of channel `ch` (its samples in `plane`, if the file has
    /// them) of a file with `channels` channels.
    pub fn new(
        ch: char,
        slot: &'a Slot,
        plane: Option<Plane>,
        channels: usize,
        profile: &'a Profile,
    ) -> Self {
        // A grey file answers R, G and B with its one channel; that is what
        // an engine samples too, so the checks run on it as it is.
        let values = plane.as_ref().map(Plane::normalized).unwrap_or_default();
        let (width, height) = plane.as_ref().map_or((0, 0), |p| (p.width, p.height));
        let ink = (plane.is_some() && slot.role == Role::Lines)
            .then(|| InkMap::from_values(&values, width, height));
        let shadow = (plane.is_some() && slot.role == Role::ShadowThreshold)
            .then(|| ShadowShares::measure(ch, &values, profile));
        ChannelView {
            ch,
            slot,
            plane,
            values,
            width,
            height,
            channels,
            profile,
            ink,
            shadow,
        }
    }
}

/// The `channel` key of a channel rule's `values`.
pub(crate) const CHANNEL_KEY: Field = Field::new(
    "channel",
    Shape::OneOf(&["r", "g", "b", "a"]),
    "the channel of the texture",
);

/// The `slot` key of a channel rule's `values`.
pub(crate) const SLOT_KEY: Field = Field::new(
    "slot",
    Shape::Text,
    "the preset's name for what the channel holds",
);

/// The keys of a texture check report's `info`.
pub const INFO: &[Field] = &[
    Field::new("width", Shape::Count, "the texture's width").unit("texels"),
    Field::new("height", Shape::Count, "the texture's height").unit("texels"),
    Field::new("preset", Shape::Text, "the preset's name"),
    Field::new("bitDepth", Shape::Count, "bits per sample, 8 or 16"),
    Field::new("channels", Shape::Count, "channels in the file"),
    Field::new(
        "shadowThreshold",
        Shape::Object(shadow_share::SHARES),
        "the shares of the preset's shadow-threshold channel (left out without one)",
    )
    .optional(),
];

/// Runs every texture rule of [`RULES`]: the texture rules, then channel by
/// channel the channel rules. The report holds the findings in that order,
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
    for rule in RULES {
        if let TexCheck::Texture(check) = rule.check {
            report.findings.extend(check(&input));
        }
    }
    let sources = [Source::R, Source::G, Source::B, Source::A];
    for ((ch, slot), source) in input.preset.slots().into_iter().zip(sources) {
        let view = ChannelView::new(
            ch,
            slot,
            raster.plane(source),
            raster.channel_count(),
            input.profile,
        );
        if let Some(shares) = &view.shadow {
            report
                .info
                .insert("shadowThreshold".into(), shares.stats.clone());
        }
        for rule in RULES {
            if let TexCheck::Channel(check) = rule.check {
                report.findings.extend(check(&view, &mut marks));
            }
        }
    }
    (report, marks)
}
