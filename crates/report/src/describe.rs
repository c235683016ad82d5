//! A finding's place in words, for people: which mesh, primitive and
//! attribute its pointer names (by name where the report knows it), how many
//! of how many vertices, triangles, edges or texels, and the first places as
//! a small table. The human and HTML renderers say places this way.

use crate::{Location, LocationKind, Names, Table};

/// A number as people read it in a report: integers as integers, others
/// with three decimals (more for small numbers, so 0.0107 keeps three
/// significant digits), trailing zeros dropped; `−` for negatives.
///
/// ```
/// use cel_report::number;
/// assert_eq!(number(1155.0), "1155");
/// assert_eq!(number(1.2606226), "1.261");
/// assert_eq!(number(0.5), "0.5");
/// assert_eq!(number(-0.0586), "−0.0586");
/// assert_eq!(number(0.010727), "0.0107");
/// assert_eq!(number(f64::NAN), "NaN");
/// ```
pub fn number(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}").replace('-', "−");
    }
    if value == value.trunc() && value.abs() < 1e15 {
        return format!("{}", value as i64).replace('-', "−");
    }
    let magnitude = value.abs();
    let decimals = if magnitude >= 0.1 {
        3
    } else {
        (2 - magnitude.log10().floor() as i32).clamp(3, 9) as usize
    };
    let text = format!("{value:.decimals$}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    match text {
        "-0" | "0" => "0".to_string(),
        t => t.replace('-', "−"),
    }
}

/// The glTF object a pointer names: its kind and index, as pointer segments.
fn segments(pointer: &str) -> Vec<&str> {
    pointer.split('/').skip(1).collect()
}

/// The mesh index a pointer lies under (`/meshes/3/…` → 3).
///
/// ```
/// assert_eq!(cel_report::mesh_of("/meshes/3/primitives/0/attributes/COLOR_0"), Some(3));
/// assert_eq!(cel_report::mesh_of("/materials/0"), None);
/// ```
pub fn mesh_of(pointer: &str) -> Option<usize> {
    match segments(pointer)[..] {
        ["meshes", m, ..] => m.parse().ok(),
        _ => None,
    }
}

/// `mesh "head" (mesh 0)`, or `mesh 0` without a name.
pub fn object_words(kind: &str, index: &str, pointer: &str, names: &Names) -> String {
    match names.object(pointer) {
        Some(name) => format!("{kind} \u{201c}{name}\u{201d} ({kind} {index})"),
        None => format!("{kind} {index}"),
    }
}

/// What a pointer names, in words: `mesh “head” (mesh 0), primitive 0,
/// COLOR_0`; `material “skin” (material 0)`; the pointer itself when it
/// names something else, and an empty string for an empty pointer.
///
/// ```
/// let mut names = cel_report::Names::default();
/// names.objects.insert("/meshes/0".into(), "head".into());
/// assert_eq!(
///     cel_report::subject_words("/meshes/0/primitives/1/attributes/COLOR_0", &names),
///     "mesh \u{201c}head\u{201d} (mesh 0), primitive 1, COLOR_0"
/// );
/// assert_eq!(cel_report::subject_words("/materials/2", &names), "material 2");
/// ```
pub fn subject_words(pointer: &str, names: &Names) -> String {
    let parts = segments(pointer);
    let kind = |plural: &str| match plural {
        "meshes" => Some("mesh"),
        "materials" => Some("material"),
        "textures" => Some("texture"),
        "images" => Some("image"),
        "nodes" => Some("node"),
        "accessors" => Some("accessor"),
        _ => None,
    };
    let (Some(plural), Some(index)) = (parts.first(), parts.get(1)) else {
        return pointer.to_string();
    };
    let Some(kind) = kind(plural) else {
        return pointer.to_string();
    };
    let mut words = object_words(kind, index, &format!("/{plural}/{index}"), names);
    match parts[2..] {
        [] => {}
        ["primitives", p] => words.push_str(&format!(", primitive {p}")),
        ["primitives", p, "attributes", attribute] => {
            words.push_str(&format!(", primitive {p}, {attribute}"))
        }
        ["primitives", p, ref rest @ ..] => {
            words.push_str(&format!(", primitive {p}, {}", rest.join("/")))
        }
        ref rest => words.push_str(&format!(", {}", rest.join("/"))),
    }
    words
}

/// The noun of a location's places, plural.
fn noun(kind: LocationKind) -> &'static str {
    match kind {
        LocationKind::Vertex => "vertices",
        LocationKind::Triangle => "triangles",
        LocationKind::Texel => "texels",
        LocationKind::Edge => "edges",
    }
}

/// `38 of 1155 vertices`.
pub fn count_words(location: &Location) -> String {
    format!(
        "{} of {} {}",
        location.count,
        location.total,
        noun(location.kind)
    )
}

/// The first places of a location as a table: index, model position and
/// texel, with the columns the places have. Titled `the first N` when the
/// location holds more places than it lists.
pub fn places_table(location: &Location) -> Option<Table> {
    let first = &location.first;
    if first.is_empty() {
        return None;
    }
    let index = match location.kind {
        LocationKind::Vertex => "vertex",
        LocationKind::Triangle => "triangle",
        LocationKind::Texel => "texel",
        LocationKind::Edge => "edge from vertex",
    };
    let has_index = first.iter().any(|s| s.index.is_some());
    let has_position = first.iter().any(|s| s.position.is_some());
    let has_texel = first.iter().any(|s| s.texel.is_some());
    let mut columns = Vec::new();
    if has_index {
        columns.push(index);
    }
    if has_position {
        columns.extend(["x", "y", "z"]);
    }
    if has_texel {
        columns.extend(["texel x", "texel y"]);
    }
    let mut table = Table::new(columns);
    for sample in first {
        let mut row = Vec::new();
        if has_index {
            row.push(sample.index.map(|i| i.to_string()).unwrap_or_default());
        }
        if has_position {
            match sample.position {
                Some(p) => row.extend(p.map(|c| number(f64::from(c)))),
                None => row.extend([String::new(), String::new(), String::new()]),
            }
        }
        if has_texel {
            match sample.texel {
                Some([x, y]) => row.extend([x.to_string(), y.to_string()]),
                None => row.extend([String::new(), String::new()]),
            }
        }
        table.push(row);
    }
    if location.count as usize > first.len() {
        table.title = Some(format!("the first {} of {}:", first.len(), location.count));
    }
    Some(table)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_three_significant_digits_when_small() {
        assert_eq!(number(0.000_000_807_6), "0.000000808");
        assert_eq!(number(0.1490196), "0.149");
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(-0.0004), "−0.0004");
        assert_eq!(number(86.33198), "86.332");
    }

    #[test]
    fn places_list_positions_and_texels_under_their_headings() {
        let mut location = Location::new(LocationKind::Triangle, 2112);
        location.add(crate::Sample {
            index: Some(1142),
            position: Some([-0.0649, 0.6302, 0.075]),
            texel: Some([45, 72]),
        });
        location.count = 4;
        let table = places_table(&location).unwrap();
        assert_eq!(
            table.columns,
            ["triangle", "x", "y", "z", "texel x", "texel y"]
        );
        assert_eq!(
            table.rows[0],
            ["1142", "−0.0649", "0.63", "0.075", "45", "72"]
        );
        assert_eq!(table.title.as_deref(), Some("the first 1 of 4:"));
        assert_eq!(count_words(&location), "4 of 2112 triangles");
    }

    #[test]
    fn pointers_read_as_words_with_names() {
        let mut names = Names::default();
        names.objects.insert("/materials/1".into(), "hair".into());
        assert_eq!(
            subject_words("/materials/1", &names),
            "material \u{201c}hair\u{201d} (material 1)"
        );
        assert_eq!(
            subject_words("/meshes/4/primitives/0/indices", &names),
            "mesh 4, primitive 0, indices"
        );
        assert_eq!(subject_words("", &names), "");
        assert_eq!(subject_words("/extensions/X", &names), "/extensions/X");
    }
}
