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

pub mod burial;
pub mod corners;
pub mod fix;
mod rules;
mod scan;
pub mod stats;
mod table;
mod texture_islands;
pub mod topology;
pub mod units;
mod view;

pub use stats::INFO;
pub use table::{rule, Check, PrimitiveCheck, SceneCheck, SceneOutcome, RULES};
pub use view::PrimitiveView;

use cel_profile::Profile;
use cel_report::{Finding, Report};
use cel_scene::{Primitive, Scene};

use burial::{Surroundings, World};
use units::Unit;

/// Runs every per-primitive rule on one primitive built in code (its own
/// surroundings, where it is stored): its findings (in rule-table order)
/// and its statistics object for `Report.info`.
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
    // Before the rules run side by side: the pass is parallel itself, and a
    // rule waiting for another to build it would hold a thread idle.
    view.prepare_edges();
    // Rules are independent; collecting keeps the rule-table order.
    let (mut findings, stats) = rayon::join(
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
/// order) and runs the scene rules, into one report named `uri`.
/// Primitives that share their vertex accessors are linted once, together
/// ([`units`]).
pub fn lint_scene(scene: &Scene, profile: &Profile, uri: &str) -> Report {
    use rayon::prelude::*;
    let units = units::units(scene.primitives());
    let world = World::of_scene(scene);
    let (results, scene_outcomes) = rayon::join(
        || -> Vec<_> {
            units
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
    report.names =
        cel_report::Names::new(scene.object_names(), profile.vertex_color.control_letters());
    let mut primitive_stats = Vec::new();
    for (findings, stats) in results {
        report.findings.extend(findings);
        primitive_stats.extend(stats);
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

#[cfg(test)]
mod tests {
    use super::*;
    use cel_scene::{AccessorFormat, AttributeInfo, ComponentType, Dimensions};

    /// Two primitives over one 8-vertex accessor (as VRM exports write a
    /// mesh's submeshes): the first uses vertices 0–2, the second 4–6.
    fn shared_pair() -> Vec<Primitive> {
        let mut base = rules::testing::clean_grid(1);
        let extra: Vec<[f32; 3]> = (0..4).map(|i| [2.0 + i as f32, 0.0, 0.0]).collect();
        base.positions.extend(extra);
        base.normals.as_mut().unwrap().extend([[0.0, 0.0, 1.0]; 4]);
        let colors = &mut base.colors[0].values;
        colors.extend([colors[0]; 4]);
        colors[1][0] = 1.5; // out of range, on a vertex only the first uses
        let format = AccessorFormat {
            component: ComponentType::F32,
            normalized: false,
            dimensions: Dimensions::Vec4,
        };
        let attribute = |name: &str, accessor| AttributeInfo {
            name: name.into(),
            accessor,
            format,
            count: 8,
            pointer: String::new(),
        };
        base.attributes = vec![attribute("POSITION", 0), attribute("COLOR_0", 1)];
        let mut first = base.clone();
        first.indices = Some(vec![0, 1, 2]);
        let mut second = base;
        second.index = 1;
        second.pointer = "/meshes/0/primitives/1".into();
        second.indices = Some(vec![4, 5, 6]);
        vec![first, second]
    }

    #[test]
    fn a_shared_accessor_gives_one_finding_naming_both_primitives_over_the_vertices_used() {
        let prims = shared_pair();
        let units = units::units(prims.iter());
        assert_eq!(units.len(), 1);
        let world = World::of_primitive(&units[0].prim);
        let surroundings = Surroundings {
            world: &world,
            instances: None,
        };
        let profile = Profile::ggxrd();
        let (findings, stats) = lint_unit(&units[0], &profile, surroundings);
        let range: Vec<_> = findings
            .iter()
            .filter(|f| f.code == "COLOR_RANGE")
            .collect();
        assert_eq!(range.len(), 1);
        let f = range[0];
        let location = f.location.as_ref().unwrap();
        // Six of the eight vertices are used; the finding's place is
        // accessor vertex 1.
        assert_eq!((location.count, location.total), (1, 6));
        assert_eq!(location.first[0].index, Some(1));
        let shared = &f.values.as_ref().unwrap()["sharedBy"];
        assert_eq!(
            shared,
            &serde_json::json!(["/meshes/0/primitives/0", "/meshes/0/primitives/1"])
        );
        assert!(
            f.message.contains("shared by 2 primitives"),
            "{}",
            f.message
        );
        // One statistics entry per primitive, over its own three vertices.
        assert_eq!(stats.len(), 2);
        assert_eq!(stats[1]["vertices"], 3);
    }

    #[test]
    fn a_large_mesh_gives_the_same_findings_and_statistics_for_any_thread_count() {
        // 400×400 quads (many buckets and chunks of every pass), split along
        // two columns, with thin dips, steps in A and an open rim.
        let size = 400;
        let mut prim = rules::testing::clean_grid(size);
        rules::testing::split_column(&mut prim, size, 97);
        rules::testing::split_column(&mut prim, size, 250);
        for (i, c) in prim.colors[0].values.iter_mut().enumerate() {
            match i % 997 {
                0 => c[3] = 0.03,
                1 => (c[1], c[3]) = (0.0, 0.1),
                2 => c[3] = 1.0,
                _ => {}
            }
        }
        let profile = Profile::ggxrd();
        let lint = || {
            let (findings, stats) = lint_primitive(&prim, &profile);
            serde_json::to_string(&(findings, stats)).unwrap()
        };
        let reference = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(lint);
        for code in ["OUTLINE_SUBPIXEL", "THICKNESS_JUMP", "OUTLINE_OPEN_BORDER"] {
            assert!(reference.contains(code), "{code} fires");
        }
        for threads in [2, 3, 4] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            assert!(pool.install(lint) == reference, "{threads} threads");
        }
    }

    #[test]
    fn a_primitive_is_judged_on_the_vertices_its_indices_reference() {
        let prims = shared_pair();
        let (findings, stats) = lint_primitive(&prims[1], &Profile::ggxrd());
        // Vertex 1 (out of range) is not the second primitive's.
        assert!(findings.iter().all(|f| f.code != "COLOR_RANGE"));
        assert_eq!(stats["vertices"], 3);
        let (findings, _) = lint_primitive(&prims[0], &Profile::ggxrd());
        let range = findings.iter().find(|f| f.code == "COLOR_RANGE").unwrap();
        assert_eq!(range.location.as_ref().unwrap().total, 3);
    }
}
