//! UV layouts under Motomura lines (CONVENTIONS §6): what `lines check`
//! (`cel_lines::check`) reports and what the render shows.
//!
//! - **Diagonal ink**: a 45° line painted as a chain of texels, against the
//!   same line made the Motomura way, a straight texel row on a square
//!   turned 45° (its mesh rows along the line); magnified 4 px per texel.
//! - **A line ending at a seam**: a ring line round a tube that stops one
//!   texel short of the UV seam on both sides, against one drawn on across
//!   it into the gutter; seen from behind, where the seam is.
//! - **A UV fold**: a square whose middle third's UVs run backwards, over a
//!   texture with one vertical line that all three thirds' UVs cover.
//! - **A flipped island**: two squares, the second's UVs mirrored, each its
//!   own island, over a line a quarter of the way across.
//!
//! The ink a pixel shows is read against the same frame with paper and
//! with ink everywhere, so shading cancels out.

mod diagonal;
mod line_frame;
mod places;
mod seam;

pub use diagonal::{diagonal, DiagonalReading, DIAGONAL_TEXELS};
pub use line_frame::{filter_name, line_frame, LineFrame, Mask};
pub use places::{flipped_island, fold, PlacesReading};
pub use seam::{seam, SeamReading};

/// The camera distance at which the square `[-1, 1]²` fills a 30° frame.
fn filling() -> f32 {
    1.0 / 15f32.to_radians().tan()
}
