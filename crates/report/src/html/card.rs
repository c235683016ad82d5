//! One finding as a card: its picture, severity, code and checker, the
//! message, where it is in words, the values as small tables, the hint, the
//! rule's explanation one click away, and the places with the pointer.

use super::escape::{escape, with_code};
use super::{figure, Checked};
use crate::{
    count_words, places_table, subject_words, value_blocks, Finding, Names, Table, ValueBlock,
};

/// A table as HTML: its title as caption, headings, rows.
fn table_html(table: &Table, class: &str) -> String {
    let mut html = format!("<table class=\"{class}\">");
    if let Some(title) = &table.title {
        html.push_str(&format!(
            "<caption>{}</caption>",
            escape(title.trim_end_matches(':'))
        ));
    }
    html.push_str("<thead><tr>");
    for c in &table.columns {
        html.push_str(&format!("<th>{}</th>", escape(c)));
    }
    html.push_str("</tr></thead><tbody>");
    for row in &table.rows {
        html.push_str("<tr>");
        for (i, cell) in row.iter().enumerate() {
            let class = if i == 0 { "" } else { " class=\"n\"" };
            html.push_str(&format!("<td{class}>{}</td>", escape(cell)));
        }
        html.push_str("</tr>");
    }
    html.push_str("</tbody></table>");
    html
}

/// The values: labelled pairs in one two-column table, each table after it.
fn values_html(values: &serde_json::Value, names: &Names) -> String {
    let blocks = value_blocks(values, names);
    let mut pairs = String::new();
    let mut tables = String::new();
    for block in &blocks {
        match block {
            ValueBlock::Pair { label, value } => pairs.push_str(&format!(
                "<tr><th>{}</th><td class=\"n\">{}</td></tr>",
                escape(label),
                escape(value)
            )),
            ValueBlock::Table(table) => tables.push_str(&table_html(table, "values")),
        }
    }
    let mut html = String::new();
    if !tables.is_empty() || !pairs.is_empty() {
        html.push_str("<div class=\"value-tables\">");
        html.push_str(&tables);
        if !pairs.is_empty() {
            html.push_str(&format!(
                "<table class=\"values pairs\"><tbody>{pairs}</tbody></table>"
            ));
        }
        html.push_str("</div>");
    }
    html
}

/// `mesh “head” (mesh 0), primitive 0, COLOR_0: 38 of 1155 vertices`.
fn where_words(finding: &Finding, names: &Names, uri: &str) -> String {
    let subject = subject_words(&finding.pointer, names);
    let subject = if subject.is_empty() {
        uri.to_string()
    } else {
        subject
    };
    match &finding.location {
        Some(location) => format!("{subject}: {}", count_words(location)),
        None => subject,
    }
}

/// The card of finding `index` of `check`, element id `id`.
pub(super) fn card(check: &Checked, index: usize, id: &str) -> String {
    let report = &*check.report;
    let finding = &report.findings[index];
    let severity = finding.severity.name();
    let picture = check.pictures.get(index).and_then(Option::as_ref);
    let mut html = format!(
        "<article class=\"finding sev-{severity}{}\" id=\"{id}\" data-severity=\"{severity}\" data-rule=\"{}\" data-pointer=\"{}\">",
        if picture.is_some() { "" } else { " no-picture" },
        escape(&finding.code),
        escape(&finding.pointer)
    );
    if let Some(picture) = picture {
        html.push_str(&figure(picture, "where"));
    }
    html.push_str("<div class=\"text\">");
    html.push_str(&format!(
        "<h5><span class=\"badge sev-{severity}\">{severity}</span> <code>{}</code> <span class=\"checker\">{}</span></h5>",
        escape(&finding.code),
        escape(&check.checker)
    ));
    html.push_str(&format!(
        "<p class=\"message\">{}</p>",
        with_code(&finding.message)
    ));
    html.push_str(&format!(
        "<p class=\"place\">{}</p>",
        escape(&where_words(finding, &report.names, &report.uri))
    ));
    if let Some(values) = &finding.values {
        html.push_str(&values_html(values, &report.names));
    }
    if let Some(hint) = &finding.hint {
        html.push_str(&format!(
            "<p class=\"hint\"><strong>Fix:</strong> {}</p>",
            with_code(hint)
        ));
    }
    if let Some(rule) = check.rules.iter().find(|r| r.code == finding.code) {
        html.push_str(&format!(
            "<details class=\"rule\"><summary>What {} means</summary><p><strong>{}.</strong> {}</p></details>",
            escape(rule.code),
            with_code(&capitalised(rule.summary)),
            with_code(rule.explanation)
        ));
    }
    let places = finding.location.as_ref().and_then(places_table);
    if places.is_some() || !finding.pointer.is_empty() {
        html.push_str("<details class=\"places\"><summary>Places and pointer</summary>");
        if let Some(table) = places {
            html.push_str(&table_html(&table, "places"));
        }
        if !finding.pointer.is_empty() {
            html.push_str(&format!(
                "<p class=\"pointer\"><code>{}</code></p>",
                escape(&finding.pointer)
            ));
        }
        html.push_str("</details>");
    }
    html.push_str("</div></article>\n");
    html
}

/// `a side that…` → `A side that…`.
fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}
