//! Vertex-colour convention and outline-geometry lint rules for cel-shaded
//! glTF assets (CONVENTIONS.md §1 and §4), and the bakes that fix what they find.
//!
//! [`lint_scene`] runs every rule of [`RULES`] on every triangle primitive
//! (and the scene rules once over the whole scene: texture footprints) and
//! returns one [`cel_report::Report`] with one finding per accessor per
//! rule, plus per-primitive channel statistics in `Report.info`.
//! [`lint_primitive`] runs the per-primitive rules on one primitive built
//! in code.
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
pub mod stats;
mod table;
mod texture_islands;
mod view;

pub use table::{rule, Check, PrimitiveCheck, SceneCheck, SceneOutcome, RULES};
pub use view::PrimitiveView;

use cel_profile::Profile;
use cel_report::{Finding, Report};
use cel_scene::{Primitive, Scene};

/// Runs every per-primitive rule on one primitive: its findings (in
/// rule-table order) and its statistics object for `Report.info`.
pub fn lint_primitive(prim: &Primitive, profile: &Profile) -> (Vec<Finding>, serde_json::Value) {
    use rayon::prelude::*;
    let view = PrimitiveView::new(prim, profile);
    // Rules are independent; collecting keeps the rule-table order.
    let (findings, stats) = rayon::join(
        || -> Vec<Finding> {
            RULES
                .par_iter()
                .map(|rule| match rule.check {
                    Check::Primitive(check) => check(&view, profile),
                    Check::Scene(_) => None,
                })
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
/// and runs the scene rules, into one report named `uri`.
pub fn lint_scene(scene: &Scene, profile: &Profile, uri: &str) -> Report {
    use rayon::prelude::*;
    let prims: Vec<&Primitive> = scene.primitives().collect();
    let (results, scene_outcomes) = rayon::join(
        || -> Vec<_> {
            prims
                .par_iter()
                .map(|p| lint_primitive(p, profile))
                .collect()
        },
        || -> Vec<SceneOutcome> {
            RULES
                .iter()
                .filter_map(|rule| match rule.check {
                    Check::Scene(check) => Some(check(scene, profile)),
                    Check::Primitive(_) => None,
                })
                .collect()
        },
    );
    let mut report = Report::new(uri);
    let mut primitive_stats = Vec::new();
    for (findings, stats) in results {
        report.findings.extend(findings);
        primitive_stats.push(stats);
    }
    let mut not_checked = Vec::new();
    for outcome in scene_outcomes {
        report.findings.extend(outcome.findings);
        not_checked.extend(outcome.not_checked);
    }
    report.sort();
    if !not_checked.is_empty() {
        report
            .info
            .insert("notChecked".into(), serde_json::json!(not_checked));
    }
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
