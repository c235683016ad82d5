//! The line-texture generator: paints the checked boxes of a
//! [`TextureSpec`] into a [`LineMask`], texel-exact (no filtering, so every
//! value is exactly paper or an ink value). Its checker is
//! `cel_ink::off_axis_texels`.

use crate::{LineMask, LinesError, TextureSpec};

/// Renders `spec`, refusing diagonals, zero widths and lines outside the texture.
///
/// ```
/// let spec = cel_lines::TextureSpec::from_json(
///     r#"{ "size": [8, 8], "segments": [ { "from": [1, 2], "to": [7, 2], "width": 2 } ] }"#,
///     "spec.json",
/// ).unwrap();
/// let mask = cel_lines::generate(&spec).unwrap();
/// assert_eq!(mask.get(1, 2), 0.0);
/// assert_eq!(mask.get(6, 3), 0.0);
/// assert_eq!(mask.get(7, 2), 1.0);
/// assert_eq!(mask.get(1, 4), 1.0);
/// ```
pub fn generate(spec: &TextureSpec) -> Result<LineMask, LinesError> {
    let fills = spec.fills()?;
    let mut mask = LineMask::filled(spec.size[0], spec.size[1], spec.paper);
    for fill in fills {
        for y in fill.y0..fill.y1 {
            for x in fill.x0..fill.x1 {
                mask.set(x, y, fill.ink);
            }
        }
    }
    Ok(mask)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(json: &str) -> TextureSpec {
        TextureSpec::from_json(json, "t.json").unwrap()
    }

    fn ink_texels(mask: &LineMask) -> Vec<(u32, u32, f32)> {
        let mut out = Vec::new();
        for y in 0..mask.height {
            for x in 0..mask.width {
                if mask.get(x, y) != 1.0 {
                    out.push((x, y, mask.get(x, y)));
                }
            }
        }
        out
    }

    #[test]
    fn issue_example_is_texel_exact() {
        let mask = generate(&spec(
            r#"{ "size": [256, 256], "paper": 1.0, "ink": 0.0,
              "segments": [ { "from": [16, 64], "to": [240, 64], "width": 2 },
                            { "from": [80, 8],  "to": [80, 120], "width": 3, "ink": 0.25 } ],
              "rects": [ { "min": [32, 140], "max": [96, 200], "width": 2 } ] }"#,
        ))
        .unwrap();
        let mut expected = std::collections::BTreeMap::new();
        for y in 64..66 {
            for x in 16..240 {
                expected.insert((x, y), 0.0);
            }
        }
        for y in 8..120 {
            for x in 80..83 {
                expected.insert((x, y), 0.25);
            }
        }
        for y in 140..200 {
            for x in 32..96 {
                if !(34..94).contains(&x) || !(142..198).contains(&y) {
                    expected.insert((x, y), 0.0);
                }
            }
        }
        let got: std::collections::BTreeMap<_, _> = ink_texels(&mask)
            .into_iter()
            .map(|(x, y, v)| ((x, y), v))
            .collect();
        assert_eq!(got, expected);
        assert!(mask
            .values
            .iter()
            .all(|&v| v == 1.0 || v == 0.0 || v == 0.25));
    }

    #[test]
    fn reversed_ends_draw_the_same_texels() {
        let a = generate(&spec(
            r#"{ "size": [8, 8], "segments": [ { "from": [6, 1], "to": [2, 1], "width": 1 } ] }"#,
        ))
        .unwrap();
        let b = generate(&spec(
            r#"{ "size": [8, 8], "segments": [ { "from": [2, 1], "to": [6, 1], "width": 1 } ] }"#,
        ))
        .unwrap();
        assert_eq!(a, b);
        assert_eq!(ink_texels(&a).len(), 4);
    }

    fn error(json: &str) -> String {
        generate(&spec(json)).unwrap_err().to_string()
    }

    #[test]
    fn every_spec_error_is_refused_with_its_place() {
        let e = error(
            r#"{ "size": [8, 8], "segments": [ { "from": [0, 0], "to": [5, 5], "width": 1 } ] }"#,
        );
        assert!(
            e.starts_with("segments[0]") && e.contains("diagonal") && e.contains("UV layout"),
            "{e}"
        );
        let e = error(
            r#"{ "size": [8, 8], "segments": [ { "from": [0, 0], "to": [5, 0], "width": 0 } ] }"#,
        );
        assert!(
            e.starts_with("segments[0].width") && e.contains("at least 1"),
            "{e}"
        );
        let e = error(
            r#"{ "size": [8, 8], "segments": [ { "from": [0, 7], "to": [5, 7], "width": 2 } ] }"#,
        );
        assert!(e.contains("outside the 8×8 texture"), "{e}");
        let e = error(
            r#"{ "size": [8, 8], "segments": [ { "from": [-1, 2], "to": [5, 2], "width": 1 } ] }"#,
        );
        assert!(e.contains("outside"), "{e}");
        let e = error(
            r#"{ "size": [8, 8], "segments": [ { "from": [3, 3], "to": [3, 3], "width": 1 } ] }"#,
        );
        assert!(e.contains("zero length"), "{e}");
        let e = error(
            r#"{ "size": [8, 8], "rects": [ { "min": [0, 0], "max": [9, 4], "width": 1 } ] }"#,
        );
        assert!(e.starts_with("rects[0]") && e.contains("outside"), "{e}");
        let e = error(
            r#"{ "size": [8, 8], "rects": [ { "min": [0, 0], "max": [4, 4], "width": 0 } ] }"#,
        );
        assert!(e.starts_with("rects[0].width"), "{e}");
        let e = error(
            r#"{ "size": [8, 8], "rects": [ { "min": [0, 0], "max": [4, 4], "width": 3 } ] }"#,
        );
        assert!(e.contains("half the box"), "{e}");
        let e = error(
            r#"{ "size": [8, 8], "rects": [ { "min": [4, 0], "max": [2, 4], "width": 1 } ] }"#,
        );
        assert!(e.contains("below max"), "{e}");
        let e = error(r#"{ "size": [0, 8] }"#);
        assert!(e.starts_with("size"), "{e}");
        let e = error(r#"{ "size": [8, 8], "ink": 1.5 }"#);
        assert!(e.starts_with("ink"), "{e}");
        let e = error(
            r#"{ "size": [8, 8], "segments": [ { "from": [0, 0], "to": [5, 0], "width": 1, "ink": -1 } ] }"#,
        );
        assert!(e.starts_with("segments[0].ink"), "{e}");
        let e = TextureSpec::from_json(r#"{ "size": [8, 8], "segmnts": [] }"#, "t.json")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("t.json") && e.contains("segmnts"), "{e}");
    }
}
