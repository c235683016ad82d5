//! Rule `TEX_SHADOW_SHARE`: which shadow-threshold texels the profile's
//! shade formula (CONVENTIONS §5, `Profile::is_lit`) puts in shadow for every
//! light direction, or lights for every direction, with standard vertex
//! colour R = 1. Reported as shares of the texture (info), with texel places;
//! the shares also go into the report's `info.shadowThreshold`.

use cel_profile::Profile;
use cel_report::{Field, Finding, Shape};
use serde_json::{json, Value};

use super::{codes, first_texel, rules, texel_location, ChannelView, Marks};

/// The keys of the shares (the rule's `values`, and the report's
/// `info.shadowThreshold`).
pub const SHARES: &[Field] = &[
    super::CHANNEL_KEY,
    Field::new(
        "permanentShadowTexels",
        Shape::Count,
        "texels in shadow for every light direction",
    ),
    Field::new(
        "alwaysLitTexels",
        Shape::Count,
        "texels lit for every light direction",
    ),
    Field::new(
        "permanentShadowShare",
        Shape::Share,
        "their share of the texture, to four decimals",
    ),
    Field::new(
        "alwaysLitShare",
        Shape::Share,
        "their share of the texture, to four decimals",
    ),
];

/// Which texels of a shadow-threshold channel are in shadow for every
/// light, and which are lit for every light.
#[derive(Debug, Clone, PartialEq)]
pub struct ShadowShares {
    /// Permanent shadow, per texel.
    pub shadow: Vec<bool>,
    /// Always lit, per texel.
    pub lit: Vec<bool>,
    /// Counts and shares, as the report's `info.shadowThreshold`.
    pub stats: Value,
}

impl ShadowShares {
    /// The shares of channel `ch` (values in [0, 1]) under `profile`.
    pub fn measure(ch: char, values: &[f32], profile: &Profile) -> ShadowShares {
        let shadow: Vec<bool> = values
            .iter()
            .map(|&g| profile.is_permanent_shadow(1.0, g))
            .collect();
        let lit: Vec<bool> = values
            .iter()
            .map(|&g| profile.is_lit(1.0, -1.0, g))
            .collect();
        let n_shadow = shadow.iter().filter(|&&h| h).count();
        let n_lit = lit.iter().filter(|&&h| h).count();
        let stats = json!({
            "channel": ch.to_string(),
            "permanentShadowTexels": n_shadow,
            "alwaysLitTexels": n_lit,
            "permanentShadowShare": share(n_shadow, values.len()),
            "alwaysLitShare": share(n_lit, values.len()),
        });
        ShadowShares { shadow, lit, stats }
    }
}

/// `n` of `total`, rounded to four decimals.
fn share(n: usize, total: usize) -> f64 {
    (n as f64 / total.max(1) as f64 * 1e4).round() / 1e4
}

/// The finding, when the channel is a shadow threshold and any texel is either.
pub fn check(view: &ChannelView, marks: &mut Marks) -> Option<Finding> {
    let shares = view.shadow.as_ref()?;
    let n_shadow = shares.shadow.iter().filter(|&&h| h).count();
    let n_lit = shares.lit.iter().filter(|&&h| h).count();
    if n_shadow + n_lit == 0 {
        return None;
    }
    marks.set_where(&shares.shadow, Marks::PERMANENT_SHADOW);
    marks.set_where(&shares.lit, Marks::ALWAYS_LIT);
    let either: Vec<bool> = shares
        .shadow
        .iter()
        .zip(&shares.lit)
        .map(|(a, b)| *a || *b)
        .collect();
    let location = texel_location(&either, view.width);
    let total = view.values.len();
    Some(
        rules::finding(
            codes::SHADOW_SHARE,
            format!(
                "channel {} (shadow threshold): {:.2}% of texels in permanent shadow, {:.2}% always lit under profile `{}`, {}",
                view.ch.to_ascii_uppercase(),
                share(n_shadow, total) * 100.0,
                share(n_lit, total) * 100.0,
                view.profile.name,
                first_texel(&location)
            ),
        )
        .with_values(shares.stats.clone())
        .with_location(location),
    )
}

#[cfg(test)]
mod tests {
    use super::super::testing::threshold_view;
    use super::*;

    fn run(values: &[f32], profile: &Profile) -> (Option<Finding>, Value, Marks) {
        let view = threshold_view(values, profile);
        let mut marks = Marks::new(values.len() as u32, 1);
        let f = check(&view, &mut marks);
        (f, view.shadow.unwrap().stats, marks)
    }

    #[test]
    fn thresholds_follow_the_profile_formula() {
        let profile = Profile::ggxrd();
        // ggxrd: G < 0.25 permanent shadow, G ≥ 0.75 always lit.
        let (f, stats, marks) = run(&[0.1, 0.5, 0.5, 0.9], &profile);
        let f = f.unwrap();
        assert_eq!(f.code, "TEX_SHADOW_SHARE");
        assert_eq!(f.location.unwrap().count, 2);
        assert_eq!(stats["permanentShadowTexels"], 1);
        assert_eq!(stats["alwaysLitTexels"], 1);
        assert_eq!(
            marks.flags,
            vec![Marks::PERMANENT_SHADOW, 0, 0, Marks::ALWAYS_LIT]
        );
        let (none, _, _) = run(&[0.4, 0.6], &profile);
        assert!(none.is_none());
    }

    #[test]
    fn g_of_exactly_a_quarter_is_lit_by_a_head_on_light() {
        // t = 2·G under ggxrd with N·L = 1, lit at t ≥ 0.5: the boundary is lit.
        let (f, _, _) = run(&[0.25], &Profile::ggxrd());
        assert!(f.is_none());
    }

    #[test]
    fn multiplicative_profile_has_its_own_threshold() {
        let profile = Profile::builtin("ggxrd-multiplicative").unwrap();
        let (f, stats, _) = run(&[0.2], &profile);
        assert!(f.is_some());
        assert_eq!(stats["permanentShadowTexels"], 1);
    }
}
