//! The light a model stores for itself (`extras.celkit.light`): each
//! character of the technique has its own light vector (CONVENTIONS.md §5).

/// A light stored in the model, read by [`crate::Scene::load`] from
/// `extras.celkit.light` on the default scene or on one of its root nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredLight {
    /// Direction towards the light in world space (glTF's, +Y up), as
    /// stored: finite and not zero, not normalized.
    pub direction: [f32; 3],
    /// Linear RGB colour; white when the file gives none.
    pub color: [f32; 3],
    /// JSON pointer of the `light` object it was read from.
    pub pointer: String,
}
