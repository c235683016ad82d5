//! Which way a model's face points. glTF 2.0 names +Z the front of an
//! asset; VRM 0.x (the `VRM` extension of UniVRM's exports) keeps Unity's
//! forward, so its characters face −Z in glTF coordinates; VRM 1.0
//! (`VRMC_vrm`) changed that to +Z.

use crate::Scene;

/// The direction a model's face looks, in the file's coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Facing {
    /// +Z: glTF's convention (and VRM 1.0's).
    #[default]
    PlusZ,
    /// −Z: a VRM 0.x model.
    MinusZ,
}

impl Facing {
    /// How `info` names it.
    pub fn describe(self) -> &'static str {
        match self {
            Facing::PlusZ => "+Z (glTF)",
            Facing::MinusZ => "-Z (VRM 0.x)",
        }
    }
}

impl Scene {
    /// Where the model's face looks: −Z for a file with the VRM 0.x
    /// extension (`VRM`, in `extensionsUsed` or the document's
    /// `extensions`), else +Z.
    ///
    /// ```
    /// let path = std::path::Path::new("m.gltf");
    /// let vrm0 = serde_json::json!({"asset": {"version": "2.0"}, "extensionsUsed": ["VRM"],
    ///                               "extensions": {"VRM": {"specVersion": "0.0"}}});
    /// let scene = cel_scene::Scene::from_document(path, false, vrm0, None).unwrap();
    /// assert_eq!(scene.facing(), cel_scene::Facing::MinusZ);
    /// ```
    pub fn facing(&self) -> Facing {
        let declared = self.extensions_used.iter().any(|e| e == "VRM");
        let present = self.document.pointer("/extensions/VRM").is_some();
        if declared || present {
            Facing::MinusZ
        } else {
            Facing::PlusZ
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(document: serde_json::Value) -> Scene {
        Scene::from_document(std::path::Path::new("m.gltf"), false, document, None).unwrap()
    }

    #[test]
    fn gltf_and_vrm_1_face_plus_z_and_vrm_0_minus_z() {
        let plain = serde_json::json!({"asset": {"version": "2.0"}});
        assert_eq!(scene(plain).facing(), Facing::PlusZ);
        let vrm1 = serde_json::json!({"asset": {"version": "2.0"}, "extensionsUsed": ["VRMC_vrm"],
                                      "extensions": {"VRMC_vrm": {"specVersion": "1.0"}}});
        assert_eq!(scene(vrm1).facing(), Facing::PlusZ);
        let vrm0 = serde_json::json!({"asset": {"version": "2.0"}, "extensions": {"VRM": {}}});
        assert_eq!(scene(vrm0).facing(), Facing::MinusZ);
    }
}
