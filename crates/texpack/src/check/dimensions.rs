//! Rule `TEX_NOT_POWER_OF_TWO`: width and height should be powers of two,
//! for full mipmap chains and block compression without an import rescale.

use cel_report::{Field, Finding, Shape};

use super::{codes, rules, CheckInput};

/// The keys of the rule's `values`.
pub(crate) const VALUES: &[Field] = &[
    Field::new("width", Shape::Count, "the texture's width").unit("texels"),
    Field::new("height", Shape::Count, "the texture's height").unit("texels"),
];

/// The finding, if either side of the texture is not a power of two.
pub fn check(input: &CheckInput) -> Option<Finding> {
    let raster = &input.decoded.raster;
    sides(raster.width(), raster.height())
}

fn sides(width: u32, height: u32) -> Option<Finding> {
    if width.is_power_of_two() && height.is_power_of_two() {
        return None;
    }
    let up = |v: u32| v.checked_next_power_of_two().unwrap_or(v);
    Some(
        rules::finding(
            codes::NOT_POWER_OF_TWO,
            format!("the texture is {width}×{height}; a side that is not a power of two"),
        )
        .with_values(serde_json::json!({ "width": width, "height": height }))
        .with_hint(format!(
            "resize the canvas to {}×{} (or the next power of two down) before painting",
            up(width),
            up(height)
        )),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powers_of_two_pass_and_others_do_not() {
        assert!(sides(256, 1024).is_none());
        assert!(sides(1, 1).is_none());
        assert!(sides(300, 256).is_some());
        let f = sides(256, 100).unwrap();
        assert_eq!(f.code, codes::NOT_POWER_OF_TWO);
        assert!(f.hint.unwrap().contains("256×128"));
    }
}
