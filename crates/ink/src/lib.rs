//! Ink analysis of Motomura line textures (CONVENTIONS.md §6: 1 is paper,
//! 0 is full ink): which texels are ink, the horizontal and vertical runs
//! and the lines (8-connected components) they form, and the faults that
//! show their square texels when magnified. One set of thresholds for every
//! checker that reads line ink.
//!
//! Its own crate because two feature crates run this analysis and may not
//! depend on each other: the texture check (`cel-texpack`, `celkit
//! texcheck`) on the line channel of a packed texture, and the UV-layout
//! check (`cel-lines`, `celkit lines check`) on the mask its layout is
//! measured against. The shared crates below them have other jobs:
//! `cel-sampling` answers what a texture shows at a UV (filters, wraps,
//! mips), `cel-profile` holds the conventions' formulas. This crate answers
//! which texels form lines; it has no dependencies and builds no findings
//! (each checker words its own).
//!
//! ```
//! use cel_ink::{off_axis_texels, InkMap, Runs};
//! // A 2-texel-thick horizontal line and one stray texel.
//! let mut values = vec![1.0; 8 * 6];
//! for x in 1..7 {
//!     values[2 * 8 + x] = 0.0;
//!     values[3 * 8 + x] = 0.0;
//! }
//! values[5 * 8 + 7] = 0.2;
//! let runs = Runs::analyse(InkMap::from_values(&values, 8, 6));
//! assert_eq!(runs.lines, 2);
//! assert_eq!(off_axis_texels(&runs), vec![[7, 5]]);
//! ```

mod components;
mod corners;
mod ink_map;
mod isolated;
mod off_axis;
mod runs;
mod thin;

pub use components::{label_components, Components};
pub use corners::corner_contacts;
pub use ink_map::InkMap;
pub use isolated::isolated_texels;
pub use off_axis::off_axis_texels;
pub use runs::{Orientation, Runs, ANALYSIS_BYTES_PER_TEXEL};
pub use thin::thin_lines;

/// A texel darker than this is ink: where bilinear filtering draws the line's edge.
pub const INK_BELOW: f32 = 0.5;
/// A texel darker than this is touched by a line (paper is at least this light).
pub const PAPER_FROM: f32 = 0.9;
/// A texel at most this light is full ink (a line at least about one texel wide covers it).
pub const FULL_INK_UP_TO: f32 = 0.1;
/// Shortest run, in texels, that counts as a straight line.
pub const MIN_RUN: u32 = 3;

/// True for a mask value that is ink (below [`INK_BELOW`]).
///
/// ```
/// assert!(cel_ink::is_ink(0.49) && !cel_ink::is_ink(0.5));
/// ```
pub fn is_ink(value: f32) -> bool {
    value < INK_BELOW
}
