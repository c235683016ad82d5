//! Vertex-colour convention and outline-geometry lint rules for cel-shaded glTF assets.
