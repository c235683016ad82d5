//! Rule `LINE_THIN`: a line thinner than one texel. Texels touched by a line
//! (darker than paper) are grouped into 8-connected components by flood
//! fill; a component in which no texel reaches full ink was drawn narrower
//! than a texel (an anti-aliased hairline) and fades and breaks up under
//! bilinear filtering. Every texel of such a component is reported.

use cel_report::Finding;

use super::lines::{finding, FULL_INK_UP_TO, PAPER_FROM};
use super::{codes, texel_location, Marks};

/// The finding, if any thin component exists.
pub fn check(
    ch: char,
    values: &[f32],
    width: u32,
    height: u32,
    marks: &mut Marks,
) -> Option<Finding> {
    let (w, h) = (width as usize, height as usize);
    let touched: Vec<bool> = values.iter().map(|&v| v < PAPER_FROM).collect();
    let mut seen = vec![false; values.len()];
    let mut hit = vec![false; values.len()];
    let mut stack = Vec::new();
    let mut component = Vec::new();
    for start in 0..values.len() {
        if !touched[start] || seen[start] {
            continue;
        }
        seen[start] = true;
        stack.push(start);
        component.clear();
        let mut darkest = f32::MAX;
        while let Some(i) = stack.pop() {
            component.push(i);
            darkest = darkest.min(values[i]);
            let (x, y) = (i % w, i / w);
            for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
                for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                    let j = ny * w + nx;
                    if touched[j] && !seen[j] {
                        seen[j] = true;
                        stack.push(j);
                    }
                }
            }
        }
        if darkest > FULL_INK_UP_TO {
            for &i in &component {
                hit[i] = true;
            }
        }
    }
    let location = texel_location(&hit, width);
    if location.count == 0 {
        return None;
    }
    marks.set_where(&hit, Marks::THIN);
    Some(finding(
        codes::LINE_THIN,
        ch,
        "belong to lines that never reach full ink (thinner than one texel)",
        location,
        "draw lines at least one full-ink texel wide, aligned to texel rows or columns",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pale_hairline_is_thin_and_a_full_ink_line_with_soft_edges_is_not() {
        // Row 1 is a pale line (0.6): never full ink.
        let mut v = vec![1.0; 12];
        for x in 0..4 {
            v[4 + x] = 0.6;
        }
        let f = check('a', &v, 4, 3, &mut Marks::new(4, 3)).unwrap();
        assert_eq!(f.location.unwrap().count, 4);
        // The same line at full ink with a grey fringe is fine.
        for x in 0..4 {
            v[4 + x] = 0.0;
            v[x] = 0.7;
        }
        assert!(check('a', &v, 4, 3, &mut Marks::new(4, 3)).is_none());
    }
}
