//! celkit profiles: the authoring conventions of CONVENTIONS.md as data (which
//! vertex-colour channel holds which control, the ilm layout, where the line
//! mask lives, the constants of every formula), and the formulas themselves.
//!
//! Lint, lines and preview all call the functions in [`formulas`], and read
//! vertex colours through [`VertexColor`], so a model that lints clean
//! renders the way the lint assumed.
//!
//! ```
//! let profile = cel_profile::Profile::builtin("ggxrd").unwrap();
//! // Standard R and neutral ilm.G put the terminator at N·L = 0.
//! assert!(profile.is_lit(1.0, 0.01, 0.5));
//! assert!(!profile.is_lit(1.0, -0.01, 0.5));
//! ```

pub mod formulas;
mod load;
mod model;
mod vertex_color;

pub use load::ProfileError;
pub use model::*;
pub use vertex_color::{VertexColor, MISSING_COLOR};
