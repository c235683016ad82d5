//! Motomura line textures, the UV strips that carry them, and the check of
//! a UV layout against its line texture (CONVENTIONS.md §6).
//!
//! - [`generate`] paints a [`TextureSpec`] (horizontal and vertical texel
//!   lines only) into a [`LineMask`]; `cel_ink::off_axis_texels` on its
//!   [`LineMask::runs`] is its checker.
//! - [`strip::build_strip`] carries a texel row onto a curve with the fewest
//!   segments within a tolerance; [`patch::build_patch`] maps a rectangle's
//!   border onto a closed curve with a constrained Delaunay interior.
//! - [`check_scene`] checks the UV layout of every primitive of a scene
//!   against its line texture, and the texture itself, by the rules of
//!   [`RULES`]; [`check::check_primitive`] does it for one primitive.
//!
//! ```
//! let spec = cel_lines::TextureSpec::from_json(
//!     r#"{ "size": [16, 16], "rects": [ { "min": [2, 2], "max": [14, 14], "width": 2 } ] }"#,
//!     "spec.json",
//! ).unwrap();
//! let mask = cel_lines::generate(&spec).unwrap();
//! assert!(cel_ink::off_axis_texels(&mask.runs()).is_empty());
//! ```

pub mod adaptive;
pub mod check;
pub mod curve;
pub mod curves_file;
mod error;
mod generate;
mod mask;
pub mod overlay;
pub mod patch;
mod spec;
pub mod strip;

pub use check::{check_scene, MaskOptions, SceneCheck, INFO, RULES};
pub use error::LinesError;
pub use generate::generate;
pub use mask::{encode_png, LineMask};
pub use spec::{Fill, Rect, Segment, TextureSpec, MAX_SIZE};
