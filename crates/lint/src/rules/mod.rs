//! The rules, one per file, each a function from a prepared primitive to at
//! most one finding (one finding per accessor per rule).

use cel_report::{Field, Finding, Shape};

use crate::scan::Flagged;
use crate::PrimitiveView;

pub(crate) mod always_shadow;
pub(crate) mod color_format;
pub(crate) mod color_missing;
pub(crate) mod color_no_alpha;
pub(crate) mod color_range;
pub(crate) mod color_srgb_suspect;
pub(crate) mod color_unpainted;
pub(crate) mod control_seam;
pub(crate) mod hull_crack;
pub(crate) mod no_outline;
pub(crate) mod normal_invalid;
pub(crate) mod outline_buried;
pub(crate) mod outline_normal_split;
pub(crate) mod outline_open_border;
pub(crate) mod outline_subpixel;
pub(crate) mod texture_bleed;
pub(crate) mod thickness_jump;

/// The key every lint finding gains when its accessor is shared by several
/// primitives (linted once, together).
pub(crate) const SHARED_BY: Field = Field::new(
    "sharedBy",
    Shape::List(&Shape::Text),
    "every primitive sharing the accessor, when more than one does",
)
.optional();

/// The keys of the `values` of the surface-share rules (`ALWAYS_SHADOW`, `NO_OUTLINE`).
pub(crate) const SHARE_VALUES: &[Field] = &[
    Field::new(
        "surfaceShare",
        Shape::Share,
        "the share of the primitive's surface (area-weighted) concerned",
    ),
    SHARED_BY,
];

/// A finding of `code` at its default severity.
fn finding(code: &str, message: impl Into<String>) -> Finding {
    cel_report::finding(crate::RULES, code, message)
}

/// An `f32` as the `f64` of its shortest decimal form, so JSON shows `0.02`, not `0.0199999995`.
fn f(v: f32) -> f64 {
    v.to_string().parse().unwrap_or(f64::NAN)
}

/// Remembers the last result of an expensive function of one `f32`:
/// painted controls come in runs of equal values, so this saves most calls
/// to the profile's formulas on large meshes.
struct Memo<F: Fn(f32) -> f32> {
    f: F,
    last: Option<(u32, f32)>,
}

impl<F: Fn(f32) -> f32> Memo<F> {
    fn new(f: F) -> Self {
        Memo { f, last: None }
    }

    fn get(&mut self, x: f32) -> f32 {
        match self.last {
            Some((bits, value)) if bits == x.to_bits() => value,
            _ => {
                let value = (self.f)(x);
                self.last = Some((x.to_bits(), value));
                value
            }
        }
    }
}

/// Formats a value for messages: three decimals, no trailing noise.
fn num(v: f32) -> String {
    format!("{:.3}", v)
}

/// The distance between two points.
fn distance(a: [f32; 3], b: [f32; 3]) -> f32 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The angle between two vectors in degrees (0 for a zero vector).
fn angle_deg(a: [f32; 3], b: [f32; 3]) -> f32 {
    let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let la = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let lb = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    if la == 0.0 || lb == 0.0 {
        return 0.0;
    }
    (dot / (la * lb)).clamp(-1.0, 1.0).acos().to_degrees()
}

/// The largest angle (degrees) between the first member's direction and any
/// other member's in `group`, as read from `dirs`.
fn group_spread_deg(group: &[u32], dirs: &[[f32; 3]]) -> f32 {
    let first = dirs[group[0] as usize];
    // Copies of the first direction (the usual case) all give the same
    // angle, which rounding keeps from being exactly 0: computed once.
    let mut to_copy = None;
    group[1..]
        .iter()
        .map(|&j| {
            let dir = dirs[j as usize];
            if dir == first {
                *to_copy.get_or_insert_with(|| angle_deg(first, dir))
            } else {
                angle_deg(first, dir)
            }
        })
        .fold(0.0, f32::max)
}

/// Coincident-corner groups whose directions spread wider than a limit.
#[derive(Debug, Default)]
struct SplitCorners {
    /// How many groups.
    groups: usize,
    /// The widest spread, degrees.
    worst_deg: f32,
    /// Every vertex of those groups.
    vertices: Vec<u32>,
}

/// The groups of `view` accepted by `consider` whose `dirs` spread more than `limit_deg`.
fn split_corners(
    view: &PrimitiveView,
    dirs: &[[f32; 3]],
    limit_deg: f32,
    consider: impl Fn(&[u32]) -> bool,
) -> SplitCorners {
    let mut out = SplitCorners::default();
    for group in view.corners.groups().filter(|g| consider(g)) {
        let spread = group_spread_deg(group, dirs);
        if spread > limit_deg {
            out.groups += 1;
            out.worst_deg = out.worst_deg.max(spread);
            out.vertices.extend_from_slice(group);
        }
    }
    out
}

/// An info finding giving the surface share `share` of the `flagged`
/// vertices, or `None` when there are none. `describe` gets the share in
/// percent, the count and the total and returns the message.
fn share_finding(
    view: &PrimitiveView,
    code: &str,
    flagged: &Flagged,
    share: f64,
    describe: impl Fn(f64, u64, u64) -> String,
) -> Option<Finding> {
    let pointer = &view.color?.pointer;
    if flagged.is_empty() {
        return None;
    }
    let location = view.flagged_location(flagged);
    Some(
        finding(
            code,
            describe(share * 100.0, location.count, location.total),
        )
        .at_pointer(pointer)
        .with_values(serde_json::json!({ "surfaceShare": share }))
        .with_location(location),
    )
}

#[cfg(test)]
pub(crate) mod testing;
