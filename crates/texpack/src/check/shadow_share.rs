//! Rule `TEX_SHADOW_SHARE`: which shadow-threshold texels the profile's
//! shade formula (CONVENTIONS §5, `Profile::is_lit`) puts in shadow for every
//! light direction, or lights for every direction, with standard vertex
//! colour R = 1. Reported as shares of the texture (info), with texel places.

use cel_profile::Profile;
use cel_report::{Finding, Severity};
use serde_json::{json, Value};

use super::{codes, first_texel, texel_location, Marks};

/// The finding (when any texel is either) and the statistics for the report's info.
pub fn check(
    ch: char,
    values: &[f32],
    width: u32,
    profile: &Profile,
    marks: &mut Marks,
) -> (Option<Finding>, Value) {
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
    let total = values.len().max(1) as f64;
    let share = |n: usize| (n as f64 / total * 1e4).round() / 1e4;
    let stats = json!({
        "channel": ch.to_string(),
        "permanentShadowTexels": n_shadow,
        "alwaysLitTexels": n_lit,
        "permanentShadowShare": share(n_shadow),
        "alwaysLitShare": share(n_lit),
    });
    if n_shadow + n_lit == 0 {
        return (None, stats);
    }
    marks.set_where(&shadow, Marks::PERMANENT_SHADOW);
    marks.set_where(&lit, Marks::ALWAYS_LIT);
    let either: Vec<bool> = shadow.iter().zip(&lit).map(|(a, b)| *a || *b).collect();
    let location = texel_location(&either, width);
    let finding = Finding::new(
        codes::SHADOW_SHARE,
        Severity::Info,
        format!(
            "channel {} (shadow threshold): {:.2}% of texels in permanent shadow, {:.2}% always lit under profile `{}`, {}",
            ch.to_ascii_uppercase(),
            share(n_shadow) * 100.0,
            share(n_lit) * 100.0,
            profile.name,
            first_texel(&location)
        ),
    )
    .with_values(stats.clone())
    .with_location(location);
    (Some(finding), stats)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thresholds_follow_the_profile_formula() {
        let profile = Profile::ggxrd();
        // ggxrd: G < 0.25 permanent shadow, G ≥ 0.75 always lit.
        let values = [0.1, 0.5, 0.5, 0.9];
        let mut marks = Marks::new(4, 1);
        let (f, stats) = check('g', &values, 4, &profile, &mut marks);
        let f = f.unwrap();
        assert_eq!(f.location.unwrap().count, 2);
        assert_eq!(stats["permanentShadowTexels"], 1);
        assert_eq!(stats["alwaysLitTexels"], 1);
        assert_eq!(
            marks.flags,
            vec![Marks::PERMANENT_SHADOW, 0, 0, Marks::ALWAYS_LIT]
        );
        let (none, _) = check('g', &[0.4, 0.6], 2, &profile, &mut Marks::new(2, 1));
        assert!(none.is_none());
    }

    #[test]
    fn g_of_exactly_a_quarter_is_lit_by_a_head_on_light() {
        // t = 2·G under ggxrd with N·L = 1, lit at t ≥ 0.5: the boundary is lit.
        let (f, _) = check('g', &[0.25], 1, &Profile::ggxrd(), &mut Marks::new(1, 1));
        assert!(f.is_none());
    }

    #[test]
    fn multiplicative_profile_has_its_own_threshold() {
        let profile = Profile::builtin("ggxrd-multiplicative").unwrap();
        let (f, stats) = check('g', &[0.2], 1, &profile, &mut Marks::new(1, 1));
        assert!(f.is_some());
        assert_eq!(stats["permanentShadowTexels"], 1);
    }
}
