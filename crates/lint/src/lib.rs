//! Vertex-colour convention and outline-geometry lint rules for cel-shaded
//! glTF assets (CONVENTIONS.md §1 and §4), and the bakes that fix what they find.
//!
//! [`lint_scene`] runs every rule of [`RULES`] on every triangle primitive
//! and returns one [`cel_report::Report`] with one finding per accessor per
//! rule, plus per-primitive channel statistics in `Report.info`.
//! [`lint_primitive`] does the same for one primitive built in code.
//!
//! ```
//! use cel_scene::{ColorSet, AccessorFormat, ComponentType, Dimensions, Primitive};
//! let mut prim = Primitive::from_positions(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
//! prim.normals = Some(vec![[0.0, 0.0, 1.0]; 3]);
//! prim.colors.push(ColorSet {
//!     set: 0,
//!     values: vec![[1.0, 0.5, 0.0, 1.0]; 3],
//!     format: AccessorFormat { component: ComponentType::F32, normalized: false, dimensions: Dimensions::Vec3 },
//!     pointer: prim.attribute_pointer("COLOR_0"),
//!     accessor: 0,
//! });
//! let profile = cel_profile::Profile::ggxrd();
//! let (findings, _stats) = cel_lint::lint_primitive(&prim, &profile);
//! assert!(findings.iter().any(|f| f.code == "COLOR_NO_ALPHA"));
//! ```

pub mod corners;
pub mod fix;
mod rules;
mod scan;
pub mod stats;
mod table;
mod view;

pub use table::{rule, Check, RULES};
pub use view::PrimitiveView;

use cel_profile::Profile;
use cel_report::{Finding, Report};
use cel_scene::{Primitive, Scene};

/// Runs every rule on one primitive: its findings (in rule-table order) and
/// its statistics object for `Report.info`.
pub fn lint_primitive(prim: &Primitive, profile: &Profile) -> (Vec<Finding>, serde_json::Value) {
    use rayon::prelude::*;
    let view = PrimitiveView::new(prim, profile);
    // Rules are independent; collecting keeps the rule-table order.
    let (findings, stats) = rayon::join(
        || -> Vec<Finding> {
            RULES
                .par_iter()
                .map(|rule| (rule.check)(&view, profile))
                .collect::<Vec<_>>()
                .into_iter()
                .flatten()
                .collect()
        },
        || stats::primitive_stats(&view, profile),
    );
    (findings, stats)
}

/// Lints every primitive of `scene` (in parallel, output in document order)
/// into one report named `uri`.
pub fn lint_scene(scene: &Scene, profile: &Profile, uri: &str) -> Report {
    use rayon::prelude::*;
    let prims: Vec<&Primitive> = scene.primitives().collect();
    let results: Vec<_> = prims
        .par_iter()
        .map(|p| lint_primitive(p, profile))
        .collect();
    let mut report = Report::new(uri);
    let mut primitive_stats = Vec::new();
    for (findings, stats) in results {
        report.findings.extend(findings);
        primitive_stats.push(stats);
    }
    report.sort();
    report
        .info
        .insert("profile".into(), serde_json::json!(profile.name));
    report.info.insert(
        "primitives".into(),
        serde_json::Value::Array(primitive_stats),
    );
    if !scene.notes.is_empty() {
        report
            .info
            .insert("loaderNotes".into(), serde_json::json!(scene.notes));
    }
    report
}
