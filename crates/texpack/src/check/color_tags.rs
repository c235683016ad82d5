//! Rule `TEX_COLOR_TAG`: a data texture should carry no PNG colour-space
//! chunk that makes an importer treat its channels as sRGB colour: `sRGB`,
//! `iCCP`, or `gAMA` with a gamma other than 1 (PNG spec §11.3.3).

use cel_report::{Field, Finding, Shape};

use super::{codes, rules, CheckInput};
use crate::ColorTags;

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new("srgb", Shape::Bool, "the file has an `sRGB` chunk"),
    Field::new(
        "iccp",
        Shape::Bool,
        "the file has an `iCCP` chunk (an embedded ICC profile)",
    ),
    Field::new(
        "gamma",
        Shape::OrNull(&Shape::Number),
        "the gamma of its `gAMA` chunk (null: none)",
    ),
];

/// The finding, if the file carries any such chunk.
pub fn check(input: &CheckInput) -> Option<Finding> {
    tagged(&input.decoded.tags)
}

fn tagged(tags: &ColorTags) -> Option<Finding> {
    let mut found = Vec::new();
    if tags.srgb {
        found.push("sRGB".to_string());
    }
    if tags.icc {
        found.push("iCCP (an ICC profile)".to_string());
    }
    if let Some(g) = tags.gamma {
        if (g - 1.0).abs() > 1e-3 {
            found.push(format!("gAMA {g:.5}"));
        }
    }
    if found.is_empty() {
        return None;
    }
    Some(
        rules::finding(
            codes::COLOR_TAG,
            format!(
                "the PNG carries {}: tools that honour it read this data texture as sRGB colour",
                found.join(", ")
            ),
        )
        .with_values(serde_json::json!({
            "srgb": tags.srgb, "iccp": tags.icc, "gamma": tags.gamma,
        }))
        .with_hint("re-save without colour chunks, e.g. by packing it again with celkit pack"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_tag_is_found_and_linear_gamma_is_fine() {
        assert!(tagged(&ColorTags::default()).is_none());
        let linear = ColorTags {
            gamma: Some(1.0),
            ..ColorTags::default()
        };
        assert!(tagged(&linear).is_none());
        for tags in [
            ColorTags {
                srgb: true,
                ..ColorTags::default()
            },
            ColorTags {
                icc: true,
                ..ColorTags::default()
            },
            ColorTags {
                gamma: Some(0.45455),
                ..ColorTags::default()
            },
        ] {
            assert_eq!(tagged(&tags).unwrap().code, codes::COLOR_TAG);
        }
    }
}
