//! Where a primitive stands in the world for the layout check: placed by
//! the first node that instances its mesh, posed by that node's skin when
//! it has one (as the renderer does), else moved by the node's world
//! matrix; unchanged when no node instances it. Widths and pixel sizes are
//! then in world units.

use cel_scene::{Primitive, Scene};

/// `primitive` of `scene` with its positions in world space.
pub fn place_in_world(scene: &Scene, primitive: &Primitive) -> Primitive {
    let node = scene.instances_of(primitive.mesh).next();
    let skin = node.and_then(|n| n.skin).and_then(|s| scene.skins.get(s));
    if let Some(posed) = skin.and_then(|s| s.pose(primitive, &scene.nodes)) {
        return posed;
    }
    let mut placed = primitive.clone();
    if let Some(node) = node {
        for p in &mut placed.positions {
            *p = node.world.transform_point3(glam::Vec3::from(*p)).to_array();
        }
    }
    placed
}
