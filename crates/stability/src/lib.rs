//! The stability scenes of docs/ACCURACY.md: scenes generated in code at
//! the inputs where a method of celkit is known to fail, each rendered
//! through `cel-preview` (and checked by `cel-lint` or `cel-lines` where
//! the page says what those report) and measured. The crate's tests assert
//! every measured value, so a regression or a fix changes a number there;
//! `cel-bench accuracy` renders the same scenes larger for the page's
//! pictures and tables.
//!
//! Each module is one input family: [`hard_edges`] (split normals before
//! and after the outline-normal bake), [`open_borders`] (cards, strands,
//! thin plates), [`thin_parts`] (few-sided strands and plates at grazing
//! angles against the width formula), [`uv_layouts`] (folds, flipped
//! islands, diagonal ink, lines ending at a seam) and [`z_offset`] (the B
//! sweep). [`measure`] reads a frame as outline ink.

pub mod hard_edges;
pub mod measure;
pub mod open_borders;
pub mod shapes;
pub mod thin_parts;
pub mod uv_layouts;
pub mod z_offset;
