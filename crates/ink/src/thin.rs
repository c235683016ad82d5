//! Lines thinner than one texel. Texels touched by a line (darker than
//! [`crate::PAPER_FROM`]) are grouped into 8-connected components; a
//! component in which no texel reaches full ink ([`crate::FULL_INK_UP_TO`])
//! was drawn narrower than a texel (an anti-aliased hairline) and fades and
//! breaks up under bilinear filtering. Every texel of such a component is
//! flagged.

use crate::{label_components, FULL_INK_UP_TO, PAPER_FROM};

/// One flag per texel of the `width × height` mask `values`, row-major:
/// true for the texels of lines that never reach full ink.
///
/// ```
/// // A pale line (0.6) on row 0 and a full-ink one on row 2.
/// let values = [0.6, 0.6, 1.0, 1.0, 0.0, 0.0];
/// assert_eq!(cel_ink::thin_lines(&values, 2, 3), vec![true, true, false, false, false, false]);
/// ```
pub fn thin_lines(values: &[f32], width: u32, height: u32) -> Vec<bool> {
    let touched: Vec<bool> = values.iter().map(|&v| v < PAPER_FROM).collect();
    let components = label_components(&touched, width, height);
    let mut darkest = vec![f32::MAX; components.count as usize];
    for (&label, &v) in components.labels.iter().zip(values) {
        if label != u32::MAX {
            let d = &mut darkest[label as usize];
            *d = d.min(v);
        }
    }
    components
        .labels
        .iter()
        .map(|&label| label != u32::MAX && darkest[label as usize] > FULL_INK_UP_TO)
        .collect()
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
        assert_eq!(thin_lines(&v, 4, 3).iter().filter(|&&t| t).count(), 4);
        // The same line at full ink with a grey fringe is fine.
        for x in 0..4 {
            v[4 + x] = 0.0;
            v[x] = 0.7;
        }
        assert!(!thin_lines(&v, 4, 3).contains(&true));
    }
}
