//! The one finding type that every celkit checker emits (the vertex-colour
//! lint, the texture check, the UV-layout check), the filters a user applies
//! to findings, and the renderers that print them as human text, JSON in the
//! shape of the Khronos glTF-Validator report, SARIF 2.1.0, or one
//! self-contained HTML page (with pictures, when the caller has them); and
//! the reader that turns that JSON back into reports.
//!
//! ```
//! use cel_report::{Finding, Report, Severity};
//! let mut report = Report::new("model.gltf");
//! report.push(
//!     Finding::new("COLOR_NO_ALPHA", Severity::Error, "COLOR_0 is VEC3")
//!         .at_pointer("/meshes/0/primitives/0/attributes/COLOR_0"),
//! );
//! assert_eq!(report.counts().errors, 1);
//! ```

mod describe;
mod filter;
mod finding;
pub mod html;
mod names;
mod read;
pub mod render;
mod rules;
mod schema;
mod shape;
mod table;
mod values;

pub use describe::{count_words, mesh_of, number, object_words, places_table, subject_words};
pub use filter::{FilterError, FilterOptions};
pub use finding::{Counts, Finding, Location, LocationKind, Report, Sample, Severity, IO_ERROR};
pub use names::Names;
pub use read::{reports_from_json, reports_from_value, ReadError};
pub use rules::{finding, rule, Rule, RulesDoc, REPOSITORY, RULES_DOC};
pub use schema::{report_schema, schema_id, SCHEMA_VERSION};
pub use shape::{field_rows, fields_markdown, fields_schema, Field, Shape};
pub use table::Table;
pub use values::{blocks_text, key_words, value_blocks, ValueBlock};
