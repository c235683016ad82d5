//! The line-texture spec (`celkit lines texture SPEC.json`), in texel units,
//! and its checks. Only horizontal and vertical lines are accepted: on
//! Motomura's method, diagonals and curves come from the UV layout, never
//! from the texture (CONVENTIONS.md §6).

use serde::Deserialize;

use crate::LinesError;

/// The largest texture side the generator accepts.
pub const MAX_SIZE: u32 = 8192;

/// A horizontal or vertical segment. Horizontal from `(x0, y)` to `(x1, y)`
/// inks columns `x0..x1` (end exclusive) of rows `y..y+width`; vertical the same with axes swapped.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    /// Start texel.
    pub from: [i64; 2],
    /// End texel (exclusive along the segment).
    pub to: [i64; 2],
    /// Thickness in texels, drawn right of / below the segment.
    pub width: i64,
    /// Ink value for this segment (default: the spec's `ink`).
    #[serde(default)]
    pub ink: Option<f32>,
}

/// The border of the box `min..max` (max exclusive), drawn inward `width` texels.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rect {
    /// Top-left texel.
    pub min: [i64; 2],
    /// Bottom-right texel, exclusive.
    pub max: [i64; 2],
    /// Border thickness in texels.
    pub width: i64,
    /// Ink value for this rect (default: the spec's `ink`).
    #[serde(default)]
    pub ink: Option<f32>,
}

/// A whole line-texture spec.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TextureSpec {
    /// `[width, height]` in texels.
    pub size: [u32; 2],
    /// Value of the background (1 = no line).
    #[serde(default = "one")]
    pub paper: f32,
    /// Default ink value (0 = full line).
    #[serde(default)]
    pub ink: f32,
    /// Straight segments.
    #[serde(default)]
    pub segments: Vec<Segment>,
    /// Box borders.
    #[serde(default)]
    pub rects: Vec<Rect>,
}

fn one() -> f32 {
    1.0
}

/// A checked box of texels to fill: columns `x0..x1`, rows `y0..y1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fill {
    /// First column.
    pub x0: u32,
    /// Column after the last.
    pub x1: u32,
    /// First row.
    pub y0: u32,
    /// Row after the last.
    pub y1: u32,
    /// The ink value (the item's own or the spec's default).
    pub ink: f32,
}

fn unit(place: &str, value: f32) -> Result<f32, LinesError> {
    if value.is_finite() && (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(LinesError::spec(
            place,
            format!("{value} is not a value in [0, 1] (1 is paper, 0 full ink)"),
        ))
    }
}

impl TextureSpec {
    /// Parses a spec from JSON text; `origin` names the file in errors.
    pub fn from_json(text: &str, origin: &str) -> Result<Self, LinesError> {
        serde_json::from_str(text).map_err(|source| LinesError::Parse {
            origin: origin.to_string(),
            source,
        })
    }

    /// Checks every item and turns it into texel boxes, in drawing order
    /// (segments, then rects; later items draw over earlier ones).
    pub fn fills(&self) -> Result<Vec<Fill>, LinesError> {
        let [w, h] = self.size;
        if w == 0 || h == 0 || w > MAX_SIZE || h > MAX_SIZE {
            return Err(LinesError::spec(
                "size",
                format!("{w}×{h}: each side must be 1 to {MAX_SIZE} texels"),
            ));
        }
        unit("paper", self.paper)?;
        unit("ink", self.ink)?;
        let mut fills = Vec::new();
        for (i, s) in self.segments.iter().enumerate() {
            fills.push(self.segment_fill(i, s)?);
        }
        for (i, r) in self.rects.iter().enumerate() {
            fills.extend(self.rect_fills(i, r)?);
        }
        Ok(fills)
    }

    fn inside(&self, place: &str, x0: i64, x1: i64, y0: i64, y1: i64) -> Result<(), LinesError> {
        let [w, h] = self.size;
        if x0 < 0 || y0 < 0 || x1 > w as i64 || y1 > h as i64 {
            return Err(LinesError::spec(
                place,
                format!(
                    "covers columns {x0}..{x1} and rows {y0}..{y1}, outside the {w}×{h} texture"
                ),
            ));
        }
        Ok(())
    }

    fn segment_fill(&self, i: usize, s: &Segment) -> Result<Fill, LinesError> {
        let place = format!("segments[{i}]");
        let ink = unit(&format!("{place}.ink"), s.ink.unwrap_or(self.ink))?;
        if s.width <= 0 {
            return Err(LinesError::spec(
                format!("{place}.width"),
                format!("{}: a line needs a width of at least 1 texel", s.width),
            ));
        }
        let ([ax, ay], [bx, by]) = (s.from, s.to);
        if ax != bx && ay != by {
            return Err(LinesError::spec(
                place,
                format!(
                    "goes from ({ax}, {ay}) to ({bx}, {by}), which is diagonal. A Motomura line \
                     texture holds only horizontal and vertical lines: diagonals and curves come \
                     from the UV layout (map a straight texel row onto the curve, see `celkit lines \
                     strip`), never from the texture, because diagonal texel steps show their \
                     square shape when magnified"
                ),
            ));
        }
        if ax == bx && ay == by {
            return Err(LinesError::spec(
                place,
                format!("from and to are both ({ax}, {ay}): the segment has zero length"),
            ));
        }
        let (x0, x1, y0, y1) = if ay == by {
            (ax.min(bx), ax.max(bx), ay, ay + s.width)
        } else {
            (ax, ax + s.width, ay.min(by), ay.max(by))
        };
        self.inside(&place, x0, x1, y0, y1)?;
        Ok(Fill {
            x0: x0 as u32,
            x1: x1 as u32,
            y0: y0 as u32,
            y1: y1 as u32,
            ink,
        })
    }

    fn rect_fills(&self, i: usize, r: &Rect) -> Result<[Fill; 4], LinesError> {
        let place = format!("rects[{i}]");
        let ink = unit(&format!("{place}.ink"), r.ink.unwrap_or(self.ink))?;
        let ([x0, y0], [x1, y1], w) = (r.min, r.max, r.width);
        if w <= 0 {
            return Err(LinesError::spec(
                format!("{place}.width"),
                format!("{w}: a line needs a width of at least 1 texel"),
            ));
        }
        if x1 <= x0 || y1 <= y0 {
            return Err(LinesError::spec(
                &place,
                format!("min ({x0}, {y0}) must be below max ({x1}, {y1}) on both axes"),
            ));
        }
        if 2 * w > (x1 - x0).min(y1 - y0) {
            return Err(LinesError::spec(
                format!("{place}.width"),
                format!("{w} is more than half the box: the border would fill it"),
            ));
        }
        self.inside(&place, x0, x1, y0, y1)?;
        let f = |a: i64, b: i64, c: i64, d: i64| Fill {
            x0: a as u32,
            x1: b as u32,
            y0: c as u32,
            y1: d as u32,
            ink,
        };
        Ok([
            f(x0, x1, y0, y0 + w),
            f(x0, x1, y1 - w, y1),
            f(x0, x0 + w, y0, y1),
            f(x1 - w, x1, y0, y1),
        ])
    }
}
