//! The index of a batch: one row per model (thumbnail, name, counts),
//! worst first: unreadable models, then by errors, warnings, infos and
//! hints, most first; models that tie keep their input order.

use std::cmp::Reverse;

use super::escape::escape;
use super::{count_badges, img, ModelPage};

/// The index table; row `i` links to the section `#m{i}`.
pub(super) fn index(models: &[ModelPage]) -> String {
    let mut order: Vec<usize> = (0..models.len()).collect();
    order.sort_by_key(|&i| {
        let c = models[i].counts();
        (
            Reverse(models[i].error.is_some()),
            Reverse((c.errors, c.warnings, c.infos, c.hints)),
            i,
        )
    });
    let mut html = format!(
        "<section class=\"index\"><h2>{} models, worst first</h2><table class=\"index\"><thead><tr><th></th><th>model</th><th>findings</th></tr></thead><tbody>",
        models.len()
    );
    for i in order {
        let model = &models[i];
        let thumbnail = model
            .thumbnail
            .as_ref()
            .map(|t| img(t, "thumb"))
            .unwrap_or_default();
        let findings = match &model.error {
            Some(error) => format!(
                "<span class=\"badge sev-error\">unreadable</span> {}",
                escape(error)
            ),
            None => count_badges(&model.counts()),
        };
        html.push_str(&format!(
            "<tr><td>{thumbnail}</td><td><a href=\"#m{i}\">{}</a></td><td>{findings}</td></tr>",
            escape(&model.uri)
        ));
    }
    html.push_str("</tbody></table></section>\n");
    html
}
