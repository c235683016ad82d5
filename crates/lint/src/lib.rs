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

pub mod burial;
pub mod corners;
pub mod fix;
mod rules;
pub mod stats;
mod table;
pub mod topology;
pub mod units;
mod view;

pub use table::{rule, Check, RULES};
pub use view::PrimitiveView;

use cel_profile::Profile;
use cel_report::{Finding, Report};
use cel_scene::{Primitive, Scene};

use burial::{Surroundings, World};
use units::Unit;

/// Runs every rule on one primitive built in code (its own surroundings,
/// where it is stored): its findings (in rule-table order) and its
/// statistics object for `Report.info`.
pub fn lint_primitive(prim: &Primitive, profile: &Profile) -> (Vec<Finding>, serde_json::Value) {
    let unit = Unit::single(prim);
    let world = World::of_primitive(&unit.prim);
    let surroundings = Surroundings {
        world: &world,
        instances: None,
    };
    let (findings, mut stats) = lint_unit(&unit, profile, surroundings);
    (findings, stats.remove(0))
}

/// Runs every rule on one unit of vertex data: its findings, each naming
/// every primitive of a shared accessor, and one statistics object per member.
fn lint_unit(
    unit: &Unit,
    profile: &Profile,
    surroundings: Surroundings,
) -> (Vec<Finding>, Vec<serde_json::Value>) {
    use rayon::prelude::*;
    let view =
        PrimitiveView::new(&unit.prim, profile).in_context(Some(surroundings), unit.sources());
    // Rules are independent; collecting keeps the rule-table order.
    let (mut findings, stats) = rayon::join(
        || -> Vec<Finding> {
            RULES
                .par_iter()
                .map(|rule| (rule.check)(&view, profile))
                .collect::<Vec<_>>()
                .into_iter()
                .flatten()
                .collect()
        },
        || {
            if unit.is_shared() {
                // Each member's statistics over the vertices it references.
                unit.members
                    .iter()
                    .map(|m| {
                        let own = Unit::single(m);
                        let v = PrimitiveView::new(&own.prim, profile);
                        stats::primitive_stats(&v, profile)
                    })
                    .collect()
            } else {
                vec![stats::primitive_stats(&view, profile)]
            }
        },
    );
    if unit.is_shared() {
        let pointers: Vec<&str> = unit.members.iter().map(|m| m.pointer.as_str()).collect();
        for f in &mut findings {
            name_every_member(f, &pointers);
        }
    }
    (findings, stats)
}

/// Adds the primitives sharing a finding's accessor to its message and values.
fn name_every_member(finding: &mut Finding, pointers: &[&str]) {
    finding.message.push_str(&format!(
        " (one accessor shared by {} primitives: {})",
        pointers.len(),
        pointers.join(", ")
    ));
    let shared = serde_json::json!(pointers);
    match &mut finding.values {
        Some(serde_json::Value::Object(map)) => {
            map.insert("sharedBy".into(), shared);
        }
        _ => finding.values = Some(serde_json::json!({ "sharedBy": shared })),
    }
}

/// Lints every primitive of `scene` (in parallel, output in document
/// order) into one report named `uri`. Primitives that share their vertex
/// accessors are linted once, together ([`units`]).
pub fn lint_scene(scene: &Scene, profile: &Profile, uri: &str) -> Report {
    use rayon::prelude::*;
    let units = units::units(scene.primitives());
    let world = World::of_scene(scene);
    let results: Vec<_> = units
        .par_iter()
        .map(|unit| {
            let instances = scene
                .mesh_instances()
                .filter(|i| i.mesh.index == unit.members[0].mesh)
                .collect();
            let surroundings = Surroundings {
                world: &world,
                instances: Some(instances),
            };
            lint_unit(unit, profile, surroundings)
        })
        .collect();
    let mut report = Report::new(uri);
    let mut primitive_stats = Vec::new();
    for (findings, stats) in results {
        report.findings.extend(findings);
        primitive_stats.extend(stats);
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
