//! What `samples/README.md` says about the bundled samples, read from its
//! tables so tests follow the samples when they are regenerated: the seeded
//! mistakes (code, pointer) and the mesh names.

use super::samples_dir;

fn readme() -> String {
    std::fs::read_to_string(samples_dir().join("README.md")).expect("samples/README.md")
}

/// The rows of the table that starts with a `| first |` heading after
/// `section`, as their cells.
fn table(section: &str, first: &str) -> Vec<Vec<String>> {
    let text = readme();
    let part = text.split(section).nth(1).expect("the README section");
    part.lines()
        .skip_while(|l| !l.starts_with(&format!("| {first}")))
        .skip(2) // header and rule
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.split('|')
                .map(|c| c.trim().to_string())
                .filter(|c| !c.is_empty())
                .collect()
        })
        .collect()
}

/// The `| code | command | pointer | what |` table under "## Seeded mistakes": (code, pointer).
pub fn seeded_mistakes() -> Vec<(String, String)> {
    let rows: Vec<(String, String)> = table("## Seeded mistakes", "code")
        .into_iter()
        .map(|cells| (cells[0].clone(), cells[2].clone()))
        .collect();
    assert!(rows.len() >= 5, "the seeded-mistakes table: {rows:?}");
    rows
}

/// The name of mesh `index`, from the character's mesh table.
pub fn mesh_name(index: usize) -> String {
    table("## The character", "mesh")
        .into_iter()
        .find(|cells| cells[0] == index.to_string())
        .map(|cells| cells[1].clone())
        .unwrap_or_else(|| panic!("mesh {index} in the samples README's mesh table"))
}

/// The mesh index a pointer lies under (`/meshes/3/…` → 3).
pub fn mesh_of(pointer: &str) -> Option<usize> {
    pointer
        .strip_prefix("/meshes/")?
        .split('/')
        .next()?
        .parse()
        .ok()
}
