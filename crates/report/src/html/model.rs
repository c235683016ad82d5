//! One model's section: its counts, what checked it, the turntable, the
//! table of meshes, then the findings grouped by mesh (each mesh with its
//! `COLOR_0` charts) and by severity, then the debug views with legends.

use super::card::card;
use super::charts::{colour_charts, primitive_stats, PrimitiveStats};
use super::escape::escape;
use super::{count_badges, figure, legend, ModelPage, SEVERITIES};
use crate::{mesh_of, subject_words, Counts, Finding, Names, Severity};

/// What a group of findings is about.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
enum Group {
    /// A mesh, by index.
    Mesh(usize),
    /// A texture or other part of the file, by its words.
    Part(String),
}

/// A finding on the page: its checker's index and its own.
type Placed = (usize, usize);

/// The group a finding of `check` belongs to.
fn group_of(model: &ModelPage, check: usize, finding: &Finding) -> Group {
    if let Some(mesh) = mesh_of(&finding.pointer) {
        return Group::Mesh(mesh);
    }
    let report = &*model.checks[check].report;
    let subject = subject_words(&finding.pointer, &report.names);
    match (subject.is_empty(), report.uri == model.uri) {
        (true, true) => Group::Part("the whole file".into()),
        (true, false) => Group::Part(format!("texture {}", report.uri)),
        (false, _) => Group::Part(subject),
    }
}

/// The names of the first report that names `pointer`.
fn name_of<'a>(model: &'a ModelPage, pointer: &str) -> Option<&'a str> {
    model
        .checks
        .iter()
        .find_map(|c| c.report.names.object(pointer))
}

/// Names for channel labels: the first report's that has any.
fn channel_names<'a>(model: &'a ModelPage) -> &'a Names {
    model
        .checks
        .iter()
        .map(|c| &c.report.names)
        .find(|n| !n.channels.is_empty())
        .unwrap_or_else(|| &model.checks[0].report.names)
}

fn add(counts: &mut Counts, severity: Severity) {
    match severity {
        Severity::Error => counts.errors += 1,
        Severity::Warning => counts.warnings += 1,
        Severity::Info => counts.infos += 1,
        Severity::Hint => counts.hints += 1,
    }
}

/// The section of one model, its element ids starting with `id`.
pub(super) fn section(model: &ModelPage, id: &str) -> String {
    let mut html = format!(
        "<section class=\"model\" id=\"{id}\">\n<h2>{}</h2>\n<p class=\"counts\">{}</p>\n",
        escape(&model.uri),
        count_badges(&model.counts())
    );
    if let Some(error) = &model.error {
        html.push_str(&format!(
            "<p class=\"error\">Could not be checked: {}</p>\n</section>\n",
            escape(error)
        ));
        return html;
    }
    html.push_str(&checked_by(model));
    if !model.notes.is_empty() {
        html.push_str("<ul class=\"notes\">");
        for note in &model.notes {
            html.push_str(&format!("<li>{}</li>", escape(note)));
        }
        html.push_str("</ul>\n");
    }
    if let Some(turntable) = &model.turntable {
        html.push_str(&figure(turntable, "turntable"));
        html.push('\n');
    }
    let stats = primitive_stats(model.checks.iter().map(|c| &*c.report));
    let mut groups: Vec<(Group, Vec<Placed>)> = Vec::new();
    for mesh in stats.iter().filter_map(|p| mesh_of(&p.pointer)) {
        if !groups.iter().any(|(g, _)| *g == Group::Mesh(mesh)) {
            groups.push((Group::Mesh(mesh), Vec::new()));
        }
    }
    for (c, check) in model.checks.iter().enumerate() {
        for (f, finding) in check.report.findings.iter().enumerate() {
            let group = group_of(model, c, finding);
            match groups.iter_mut().find(|(g, _)| *g == group) {
                Some((_, members)) => members.push((c, f)),
                None => groups.push((group, vec![(c, f)])),
            }
        }
    }
    groups.sort_by(|a, b| a.0.cmp(&b.0));
    if !groups.is_empty() {
        html.push_str(&contents(model, id, &groups, &stats));
    }
    if !model.picture_legends.is_empty() {
        html.push_str("<div class=\"reading\"><h3>Reading the pictures</h3>");
        for l in &model.picture_legends {
            html.push_str(&format!(
                "<p class=\"legend-title\">{}</p>{}",
                escape(&l.title),
                legend(l)
            ));
        }
        html.push_str("</div>\n");
    }
    for (i, (group, members)) in groups.iter().enumerate() {
        html.push_str(&group_section(
            model,
            &group_id(id, i),
            group,
            members,
            &stats,
        ));
    }
    if !model.views.is_empty() {
        html.push_str(&format!(
            "<section class=\"views\" id=\"{id}-views\"><h3>Debug views</h3><div class=\"gallery\">"
        ));
        for view in &model.views {
            let wide = if view.pictures.len() > 1 { " wide" } else { "" };
            html.push_str(&format!("<div class=\"view{wide}\"><div class=\"shots\">"));
            for picture in &view.pictures {
                html.push_str(&figure(picture, "debug"));
            }
            html.push_str(&format!(
                "</div><p class=\"legend-title\">{}</p>{}</div>",
                escape(&view.legend.title),
                legend(&view.legend)
            ));
        }
        html.push_str("</div></section>\n");
    }
    html.push_str("</section>\n");
    html
}

/// `Checked by lint, lines check and texcheck (textures/ilm.png).`
fn checked_by(model: &ModelPage) -> String {
    let parts: Vec<String> = model
        .checks
        .iter()
        .map(|c| {
            if c.report.uri == model.uri {
                escape(&c.checker)
            } else {
                format!("{} of {}", escape(&c.checker), escape(&c.report.uri))
            }
        })
        .collect();
    if parts.is_empty() {
        return String::new();
    }
    format!(
        "<p class=\"checked\">Checked by {}.</p>\n",
        parts.join(", ")
    )
}

/// The heading of a group.
fn group_title(model: &ModelPage, group: &Group) -> String {
    match group {
        Group::Mesh(m) => match name_of(model, &format!("/meshes/{m}")) {
            Some(name) => format!("Mesh {m} · {name}"),
            None => format!("Mesh {m}"),
        },
        Group::Part(words) => {
            let mut title = words.clone();
            if let Some(first) = title.get(..1) {
                title.replace_range(..1, &first.to_uppercase());
            }
            title
        }
    }
}

fn group_id(id: &str, index: usize) -> String {
    format!("{id}-g{index}")
}

/// Vertices and triangles of a mesh's primitives.
fn mesh_size(stats: &[PrimitiveStats], mesh: usize) -> (usize, u64, u64) {
    let of_mesh: Vec<&PrimitiveStats> = stats
        .iter()
        .filter(|p| mesh_of(&p.pointer) == Some(mesh))
        .collect();
    (
        of_mesh.len(),
        of_mesh.iter().filter_map(|p| p.vertices).sum(),
        of_mesh.iter().filter_map(|p| p.triangles).sum(),
    )
}

/// The table of groups: one row per mesh (and other part), with counts.
fn contents(
    model: &ModelPage,
    id: &str,
    groups: &[(Group, Vec<Placed>)],
    stats: &[PrimitiveStats],
) -> String {
    let mut html = String::from(
        "<table class=\"contents\"><thead><tr><th>part</th><th>vertices</th><th>triangles</th><th>findings</th></tr></thead><tbody>",
    );
    for (i, (group, members)) in groups.iter().enumerate() {
        let mut counts = Counts::default();
        for &(c, f) in members {
            add(&mut counts, model.checks[c].report.findings[f].severity);
        }
        let (vertices, triangles) = match group {
            Group::Mesh(m) => {
                let (prims, v, t) = mesh_size(stats, *m);
                if prims > 0 {
                    (v.to_string(), t.to_string())
                } else {
                    (String::new(), String::new())
                }
            }
            Group::Part(_) => (String::new(), String::new()),
        };
        html.push_str(&format!(
            "<tr><td><a href=\"#{}\">{}</a></td><td class=\"n\">{vertices}</td><td class=\"n\">{triangles}</td><td>{}</td></tr>",
            group_id(id, i),
            escape(&group_title(model, group)),
            count_badges(&counts)
        ));
    }
    html.push_str("</tbody></table>\n");
    html
}

/// One group (element id `id`): its heading, its `COLOR_0` charts (for a
/// mesh), then its findings by severity.
fn group_section(
    model: &ModelPage,
    id: &str,
    group: &Group,
    members: &[Placed],
    stats: &[PrimitiveStats],
) -> String {
    let mut html = format!(
        "<section class=\"group\" id=\"{id}\"><h3>{}</h3>",
        escape(&group_title(model, group))
    );
    if let Group::Mesh(m) = group {
        let names = channel_names(model);
        for p in stats.iter().filter(|p| mesh_of(&p.pointer) == Some(*m)) {
            let primitive = p.pointer.rsplit('/').next().unwrap_or("");
            let size = format!(
                "primitive {primitive}: {} vertices, {} triangles",
                p.vertices.unwrap_or(0),
                p.triangles.unwrap_or(0)
            );
            match &p.color {
                Some(color) => html.push_str(&format!(
                    "<details class=\"colours\"><summary>{} · COLOR_0 histograms</summary>{}</details>",
                    escape(&size),
                    colour_charts(color, names)
                )),
                None => html.push_str(&format!(
                    "<p class=\"size\">{} · no COLOR_0</p>",
                    escape(&size)
                )),
            }
        }
    }
    if members.is_empty() {
        html.push_str("<p class=\"clean\">No findings.</p>");
    }
    for severity in SEVERITIES {
        let mut of_level: Vec<Placed> = members
            .iter()
            .copied()
            .filter(|&(c, f)| model.checks[c].report.findings[f].severity == severity)
            .collect();
        if of_level.is_empty() {
            continue;
        }
        of_level.sort_by(|&(ca, fa), &(cb, fb)| {
            let a = &model.checks[ca].report.findings[fa];
            let b = &model.checks[cb].report.findings[fb];
            a.code.cmp(&b.code).then((ca, fa).cmp(&(cb, fb)))
        });
        let title = match severity {
            Severity::Error => "Errors",
            Severity::Warning => "Warnings",
            Severity::Info => "Infos",
            Severity::Hint => "Hints",
        };
        html.push_str(&format!(
            "<div class=\"sev-group\" data-severity=\"{}\"><h4>{title} ({})</h4>",
            severity.name(),
            of_level.len()
        ));
        for (c, f) in of_level {
            html.push_str(&card(&model.checks[c], f, &format!("{id}-c{c}-f{f}")));
        }
        html.push_str("</div>");
    }
    html.push_str("</section>\n");
    html
}
