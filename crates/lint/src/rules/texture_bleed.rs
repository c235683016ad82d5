//! `TEXTURE_BLEED`: UV islands whose filter footprint reaches texels of
//! another island (the analysis is `crate::texture_islands`). One finding
//! per primitive and UV set, over every image it samples: the bleeding
//! triangles, the textures, the islands met, the lowest mip level where it
//! happens and the gutter the highest level read needs.

use cel_profile::Profile;
use cel_report::{Field, Location, LocationKind, Sample, Shape};
use cel_scene::Scene;

use super::finding;
use crate::texture_islands::{analyse, PrimitiveBleed};
use crate::SceneOutcome;

fn report(b: &PrimitiveBleed) -> Option<cel_report::Finding> {
    let first = b.bleeding.first()?;
    let mut location = Location::new(LocationKind::Triangle, b.triangles as u64);
    for t in &b.bleeding {
        location.add(Sample {
            index: Some(t.index as u64),
            position: Some(t.centroid),
            texel: Some(t.bleed.texel),
        });
    }
    let lowest = b.bleeding.iter().map(|t| t.bleed.level).min().unwrap_or(0);
    let highest = b.bleeding.iter().map(|t| t.reads_level).max().unwrap_or(0);
    let gutter = 2u64 << highest.min(30);
    let across = b.bleeding.iter().any(|t| t.bleed.across_edge);
    let level = if lowest == 0 {
        "at mip level 0, whatever the distance".to_string()
    } else {
        format!("from mip level {lowest}")
    };
    let edge = if across {
        ", some across the texture's edge (the sampler wraps)"
    } else {
        ""
    };
    let hint = if across {
        format!("leave a gutter of at least {gutter} texels round every island, the texture's edge included, and pad each island's colours (and lines) into it")
    } else {
        format!("leave a gutter of at least {gutter} texels between islands and pad each island's colours (and lines) into it")
    };
    Some(
        finding(
            "TEXTURE_BLEED",
            format!(
                "{} of {} triangles read texels of another UV island of {} ({level}{edge}; \
                 first: triangle {} at texel {:?}): the border shows the other island's colour \
                 as a stripe along the seam (islands met: {})",
                location.count,
                b.triangles,
                b.textures.join(", "),
                first.index,
                first.bleed.texel,
                b.meets.join(", "),
            ),
        )
        .at_pointer(format!(
            "{}/attributes/TEXCOORD_{}",
            b.primitive, b.texcoord
        ))
        .with_values(serde_json::json!({
            "textures": b.textures,
            "meets": b.meets,
            "mipLevel": lowest,
            "gutterTexels": gutter,
            "acrossEdge": across,
        }))
        .with_location(location)
        .with_hint(hint),
    )
}

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new(
        "textures",
        Shape::List(&Shape::Text),
        "the textures it bleeds in (`/textures/N`, or a sidecar file), sorted",
    ),
    Field::new(
        "meets",
        Shape::List(&Shape::Text),
        "the primitives whose islands it meets, sorted (its own pointer for two islands of itself)",
    ),
    Field::new(
        "mipLevel",
        Shape::Count,
        "the lowest mip level where it bleeds",
    ),
    Field::new(
        "gutterTexels",
        Shape::Count,
        "the gutter the highest level read needs",
    )
    .unit("texels"),
    Field::new(
        "acrossEdge",
        Shape::Bool,
        "some bleed wraps across the texture's edge (REPEAT)",
    ),
];

/// Runs the rule over `scene`.
pub(crate) fn check(scene: &Scene, profile: &Profile) -> SceneOutcome {
    let analysis = analyse(scene, profile);
    SceneOutcome {
        findings: analysis.bleeds.iter().filter_map(report).collect(),
        not_checked: analysis.not_checked,
    }
}

#[cfg(test)]
mod tests {
    use crate::texture_islands::tests::{atlas, quad};

    #[test]
    fn one_finding_per_uv_set_naming_the_gutter_and_the_islands_met() {
        let profile = cel_profile::Profile::ggxrd();
        // Two islands touching in a 32² atlas, one of them on its left edge.
        let (_d, scene) = atlas(
            &[
                quad(0, [0.0, 0.0, 1.0, 1.0], [0.0, 4.0, 16.0, 28.0]),
                quad(1, [2.0, 0.0, 3.0, 1.0], [16.0, 4.0, 30.0, 28.0]),
            ],
            32,
        );
        let outcome = super::check(&scene, &profile);
        let pointers: Vec<_> = outcome
            .findings
            .iter()
            .map(|f| f.pointer.as_str())
            .collect();
        assert_eq!(
            pointers,
            [
                "/meshes/0/primitives/0/attributes/TEXCOORD_0",
                "/meshes/1/primitives/0/attributes/TEXCOORD_0"
            ]
        );
        let f = &outcome.findings[0];
        assert_eq!(f.code, "TEXTURE_BLEED");
        assert_eq!(f.location.as_ref().unwrap().total, 2);
        assert_eq!(
            f.values.as_ref().unwrap()["meets"][0],
            "/meshes/1/primitives/0"
        );
        assert_eq!(f.values.as_ref().unwrap()["gutterTexels"], 2);
        assert!(f.message.contains("/textures/0"), "{}", f.message);
        assert!(f
            .hint
            .as_deref()
            .unwrap()
            .contains("gutter of at least 2 texels"));
        // The clean twin: a two-texel gutter between them, one at each edge.
        let (_d, padded) = atlas(
            &[
                quad(0, [0.0, 0.0, 1.0, 1.0], [1.0, 4.0, 15.0, 28.0]),
                quad(1, [2.0, 0.0, 3.0, 1.0], [17.0, 4.0, 31.0, 28.0]),
            ],
            32,
        );
        assert_eq!(
            super::check(&padded, &profile),
            crate::SceneOutcome::default()
        );
    }
}
