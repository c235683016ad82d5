//! `extras.celkit.light`: the light a model stores for itself,
//! `{ "direction": [x, y, z], "color": [r, g, b] }` (direction towards the
//! light in world space, not zero; colour linear, optional, white by
//! default). It is read from the default scene (`scene`, else the first
//! of `scenes`) and, failing that, from that scene's root nodes in order
//! (without `scenes`, the nodes no node lists as a child); the first found
//! is the model's light, and a note names any other root node's light left
//! unused.

use serde_json::Value;

use crate::json::Fields;
use crate::{SceneError, StoredLight};

/// Reads one `light` object at pointer `at`.
fn read_one(f: Fields<'_>, light: &Value, at: &str) -> Result<StoredLight, SceneError> {
    if !light.is_object() {
        return Err(f.invalid(
            at,
            "must be an object with `direction` and optional `color`",
        ));
    }
    let direction = f
        .opt_floats::<3>(light, "direction", at)?
        .ok_or_else(|| f.invalid(format!("{at}/direction"), "required field is missing"))?;
    if !direction.iter().all(|c| c.is_finite()) || direction.iter().all(|&c| c == 0.0) {
        return Err(f.invalid(
            format!("{at}/direction"),
            format!("{direction:?} must be finite and not zero"),
        ));
    }
    let color = f.opt_floats::<3>(light, "color", at)?.unwrap_or([1.0; 3]);
    if !color.iter().all(|c| c.is_finite() && *c >= 0.0) {
        return Err(f.invalid(
            format!("{at}/color"),
            format!("{color:?} must be finite and not negative"),
        ));
    }
    Ok(StoredLight {
        direction,
        color,
        pointer: at.to_string(),
    })
}

/// The default scene (`scene`, else the first of `scenes`) and its index,
/// if the document has one. An index that names no scene gives none: the
/// light reader checks only lights.
fn default_scene(doc: &Value) -> Option<(usize, &Value)> {
    let scenes = doc.get("scenes")?.as_array()?;
    let index = match doc.get("scene") {
        None => 0,
        Some(v) => usize::try_from(v.as_u64()?).ok()?,
    };
    Some((index, scenes.get(index)?))
}

/// The root nodes of the default scene, in its order (entries that name no
/// node skipped); without a scene, the nodes no node lists as a child.
fn root_nodes(doc: &Value, nodes: &[Value]) -> Vec<usize> {
    let index = |v: &Value| v.as_u64().and_then(|n| usize::try_from(n).ok());
    if let Some((_, scene)) = default_scene(doc) {
        let listed = scene.get("nodes").and_then(Value::as_array);
        return listed
            .into_iter()
            .flatten()
            .filter_map(index)
            .filter(|&n| n < nodes.len())
            .collect();
    }
    let children: Vec<usize> = nodes
        .iter()
        .flat_map(|n| {
            n.get("children")
                .and_then(Value::as_array)
                .into_iter()
                .flatten()
        })
        .filter_map(index)
        .collect();
    (0..nodes.len()).filter(|i| !children.contains(i)).collect()
}

/// The model's stored light, if any (see the module comment).
pub(crate) fn read_light(
    f: Fields<'_>,
    doc: &Value,
    notes: &mut Vec<String>,
) -> Result<Option<StoredLight>, SceneError> {
    if let Some((index, scene)) = default_scene(doc) {
        if let Some(light) = scene.pointer("/extras/celkit/light") {
            let at = format!("/scenes/{index}/extras/celkit/light");
            return read_one(f, light, &at).map(Some);
        }
    }
    let nodes = f.list(doc, "nodes", "")?;
    let mut found: Option<StoredLight> = None;
    for i in root_nodes(doc, nodes) {
        let Some(light) = nodes[i].pointer("/extras/celkit/light") else {
            continue;
        };
        let at = format!("/nodes/{i}/extras/celkit/light");
        let light = read_one(f, light, &at)?;
        match &found {
            None => found = Some(light),
            Some(used) => notes.push(format!(
                "{}: another root node's light; {} is the one used",
                light.pointer, used.pointer
            )),
        }
    }
    Ok(found)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;
    use std::path::Path;

    fn read(doc: Value) -> (Result<Option<StoredLight>, SceneError>, Vec<String>) {
        let mut notes = Vec::new();
        let meter = cel_limits::MemoryBudget::default().meter();
        let f = Fields {
            path: Path::new("m.gltf"),
            meter: &meter,
        };
        (read_light(f, &doc, &mut notes), notes)
    }

    fn light(direction: [f32; 3]) -> Value {
        json!({ "celkit": { "light": { "direction": direction } } })
    }

    #[test]
    fn the_scene_comes_before_its_root_nodes_and_colour_defaults_to_white() {
        let doc = json!({
            "scene": 1,
            "scenes": [{ "nodes": [0] }, { "nodes": [1, 0], "extras": light([0.0, 1.0, 0.0]) }],
            "nodes": [{ "extras": light([1.0, 0.0, 0.0]) }, {}]
        });
        let (got, notes) = read(doc);
        let got = got.unwrap().unwrap();
        assert_eq!(got.direction, [0.0, 1.0, 0.0]);
        assert_eq!(got.color, [1.0; 3]);
        assert_eq!(got.pointer, "/scenes/1/extras/celkit/light");
        assert!(notes.is_empty());
    }

    #[test]
    fn the_first_root_node_with_a_light_is_used_and_the_others_noted() {
        let mut lit = light([0.0, 0.0, 2.0]);
        lit["celkit"]["light"]["color"] = json!([1.0, 0.9, 0.8]);
        let doc = json!({
            "scenes": [{ "nodes": [2, 0, 1] }],
            "nodes": [{ "extras": light([1.0, 0.0, 0.0]) }, {}, { "children": [3], "extras": lit }, { "extras": light([0.0, -1.0, 0.0]) }]
        });
        let (got, notes) = read(doc);
        let got = got.unwrap().unwrap();
        assert_eq!(got.pointer, "/nodes/2/extras/celkit/light");
        assert_eq!(
            (got.direction, got.color),
            ([0.0, 0.0, 2.0], [1.0, 0.9, 0.8])
        );
        // Node 3 is a child, not a root: only node 0 is noted.
        assert_eq!(notes.len(), 1, "{notes:?}");
        assert!(notes[0].starts_with("/nodes/0/extras/celkit/light: another root node's light"));
        // Without scenes, the roots are the nodes nobody lists as a child.
        let doc = json!({ "nodes": [{ "children": [1] }, { "extras": light([1.0, 0.0, 0.0]) }] });
        assert_eq!(read(doc).0.unwrap(), None);
        let doc =
            json!({ "nodes": [{ "children": [1] }, {}, { "extras": light([1.0, 0.0, 0.0]) }] });
        assert_eq!(
            read(doc).0.unwrap().unwrap().pointer,
            "/nodes/2/extras/celkit/light"
        );
    }

    #[test]
    fn a_bad_light_is_an_error_naming_its_pointer() {
        let cases = [
            (json!("up"), "/scenes/0/extras/celkit/light: must be an object"),
            (json!({}), "/scenes/0/extras/celkit/light/direction: required field"),
            (json!({ "direction": [0, 0, 0] }), "/scenes/0/extras/celkit/light/direction: [0.0, 0.0, 0.0] must be finite and not zero"),
            (json!({ "direction": [0, 1] }), "/scenes/0/extras/celkit/light/direction: must be an array of 3 numbers"),
            (json!({ "direction": [0, 1, 0], "color": [1, -1, 1] }), "/scenes/0/extras/celkit/light/color"),
        ];
        for (value, want) in cases {
            let doc = json!({ "scenes": [{ "extras": { "celkit": { "light": value } } }] });
            let e = read(doc).0.unwrap_err().to_string();
            assert!(e.starts_with(&format!("m.gltf: {want}")), "{e}");
        }
    }
}
