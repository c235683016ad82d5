//! `LINE_NO_TEXCOORD`: a primitive whose material has a line texture but
//! not the UV set that samples it; its layout cannot be checked.

use cel_report::Finding;
use cel_scene::Primitive;

use super::rules;

/// The finding, if `primitive` has no `TEXCOORD_{texcoord}`.
pub fn check(primitive: &Primitive, texcoord: usize) -> Option<Finding> {
    if primitive.texcoord(texcoord).is_some() {
        return None;
    }
    Some(
        rules::finding(
            rules::NO_TEXCOORD,
            format!("the primitive has no TEXCOORD_{texcoord} to sample its line texture with"),
        )
        .at_pointer(primitive.pointer.clone()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_missing_uv_set_is_a_finding() {
        let mut p = Primitive::from_positions(vec![[0.0; 3]; 3]);
        p.texcoords = vec![vec![[0.0; 2]; 3]];
        assert!(check(&p, 0).is_none());
        let f = check(&p, 1).unwrap();
        assert_eq!(f.code, "LINE_NO_TEXCOORD");
        assert!(f.message.contains("TEXCOORD_1"), "{}", f.message);
        assert_eq!(f.pointer, p.pointer);
    }
}
