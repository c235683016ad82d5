//! The node hierarchy (glTF 2.0 spec §3.5 "Nodes and Hierarchy"): each
//! node's local matrix (`matrix`, or T·R·S), world matrices by walking from
//! the roots, and `mirrored` for a negative determinant. Every node is
//! used, whether or not a scene lists it; a node with two parents or a cycle
//! is an error, found without recursion so no input can hang or overflow.

use glam::{Mat4, Quat, Vec3};
use serde_json::Value;

use crate::json::Fields;
use crate::{Node, SceneError};

fn local(f: Fields<'_>, node: &Value, at: &str) -> Result<Mat4, SceneError> {
    if let Some(m) = f.opt_floats::<16>(node, "matrix", at)? {
        return Ok(Mat4::from_cols_array(&m));
    }
    let t = f
        .opt_floats::<3>(node, "translation", at)?
        .unwrap_or([0.0; 3]);
    let r = f
        .opt_floats::<4>(node, "rotation", at)?
        .unwrap_or([0.0, 0.0, 0.0, 1.0]);
    let s = f.opt_floats::<3>(node, "scale", at)?.unwrap_or([1.0; 3]);
    let q = Quat::from_array(r);
    let q = if q.length_squared() > 0.0 {
        q.normalize()
    } else {
        Quat::IDENTITY
    };
    Ok(Mat4::from_scale_rotation_translation(
        Vec3::from(s),
        q,
        Vec3::from(t),
    ))
}

/// Reads every node with its world matrix.
pub(crate) fn read_nodes(f: Fields<'_>, doc: &Value) -> Result<Vec<Node>, SceneError> {
    let list = f.list(doc, "nodes", "")?;
    let meshes = f.list(doc, "meshes", "")?.len();
    let skins = f.list(doc, "skins", "")?.len();
    let mut parent: Vec<Option<usize>> = vec![None; list.len()];
    let mut children: Vec<Vec<usize>> = Vec::with_capacity(list.len());
    let mut nodes = Vec::with_capacity(list.len());
    for (i, n) in list.iter().enumerate() {
        let at = format!("/nodes/{i}");
        let mut kids = Vec::new();
        for (k, c) in f.list(n, "children", &at)?.iter().enumerate() {
            let cat = format!("{at}/children/{k}");
            let c = c
                .as_u64()
                .filter(|&c| (c as u128) < list.len() as u128)
                .ok_or_else(|| {
                    f.invalid(
                        cat.clone(),
                        format!(
                            "{c} is not a node index (the file has {} nodes)",
                            list.len()
                        ),
                    )
                })? as usize;
            if let Some(p) = parent[c] {
                return Err(f.invalid(
                    cat,
                    format!("node {c} is already a child of node {p}; a node has one parent"),
                ));
            }
            if c == i {
                return Err(f.invalid(cat, "a node cannot be its own child"));
            }
            parent[c] = Some(i);
            kids.push(c);
        }
        children.push(kids);
        nodes.push(Node {
            index: i,
            name: f.opt_str(n, "name", &at)?.map(str::to_string),
            mesh: f.opt_index(n, "mesh", &at, meshes, "mesh")?,
            skin: f.opt_index(n, "skin", &at, skins, "skin")?,
            world: local(f, n, &at)?,
            mirrored: false,
        });
    }
    let mut done = vec![false; list.len()];
    let mut stack: Vec<(usize, Mat4)> = (0..list.len())
        .filter(|&i| parent[i].is_none())
        .map(|i| (i, Mat4::IDENTITY))
        .collect();
    while let Some((i, parent_world)) = stack.pop() {
        done[i] = true;
        let world = parent_world * nodes[i].world;
        nodes[i].world = world;
        nodes[i].mirrored = world.determinant() < 0.0;
        stack.extend(children[i].iter().map(|&c| (c, world)));
    }
    if let Some(i) = done.iter().position(|d| !d) {
        return Err(f.invalid(
            format!("/nodes/{i}"),
            "node is part of a cycle in the hierarchy",
        ));
    }
    Ok(nodes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn fields() -> Fields<'static> {
        Fields::for_tests("t.gltf")
    }

    #[test]
    fn world_matrices_compose_and_flag_mirroring() {
        let doc = json!({"nodes": [
            {"children": [1], "translation": [1.0, 0.0, 0.0]},
            {"scale": [-1.0, 1.0, 1.0], "translation": [0.0, 2.0, 0.0]}
        ]});
        let nodes = read_nodes(fields(), &doc).unwrap();
        assert_eq!(nodes[1].world.w_axis.truncate(), Vec3::new(1.0, 2.0, 0.0));
        assert!(nodes[1].mirrored && !nodes[0].mirrored);
    }

    #[test]
    fn cycles_are_errors_not_hangs() {
        let doc = json!({"nodes": [{"children": [1]}, {"children": [0]}]});
        let e = read_nodes(fields(), &doc).unwrap_err().to_string();
        assert!(e.contains("cycle"), "{e}");
        let doc = json!({"nodes": [{"children": [2]}, {"children": [2]}, {}]});
        assert!(read_nodes(fields(), &doc).is_err());
    }
}
