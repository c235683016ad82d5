//! Where the depth push B actually hides the outline (CONVENTIONS.md §4):
//! the hull's rim is drawn beside the model's contour, over whatever lies
//! behind it; pushed `B·z_max` away from the eye along its view ray, it
//! disappears where that pushes it behind a nearer surface of the model
//! (the forehead behind the bangs, the cheek behind the nose). Against the
//! background, or a surface farther back than the push, the line stays.
//!
//! The method, per target view (every 45° around the model's vertical axis,
//! level and from 30° above, at each of the profile's target distances from
//! the centre of the model's bounds, with the target field of view):
//!
//! 1. the contour: vertices (welded across split corners) that belong to a
//!    triangle facing the eye and to one facing away. Only their hull forms
//!    the rim; elsewhere the model's own front covers the hull at any B;
//! 2. for each contour vertex with A > 0 and B > 0, the hull's outer edge
//!    `h = p + n·w` (`n` the hull direction, `w` the profile's outline width
//!    at the vertex's view depth), exactly as the hull draws it;
//! 3. one ray from the eye through `h` into the placed model (a BVH over
//!    every drawn triangle, back faces culled as the engine culls them):
//!    the line is buried by B when the first surface lies behind `h` (so at
//!    B = 0 the line shows) but closer than `h` pushed by `B·z_max`.
//!
//! So a lone convex shape is never buried: the ray through its rim meets
//! nothing. The cost is one facing test per triangle per view and one ray
//! per contour vertex per view, and nothing at all for a model that paints
//! no B; the BVH is built once per scene, on the first query.

pub mod bvh;

use std::sync::OnceLock;

use cel_profile::{Profile, VertexColor};
use cel_scene::{MeshInstance, Placement, Primitive, Scene};
use glam::{Mat3, Mat4, Vec3};

use crate::PrimitiveView;
use bvh::{Bvh, Occluder};

/// The drawn model in world space, as the burial test sees it. Nothing is
/// placed or built until a primitive has a vertex B could bury.
#[derive(Debug)]
pub struct World<'a> {
    source: Source<'a>,
    built: OnceLock<Built>,
}

#[derive(Debug, Clone, Copy)]
enum Source<'a> {
    Scene(&'a Scene),
    Primitive(&'a Primitive),
}

#[derive(Debug)]
struct Built {
    bvh: Bvh,
    centre: Vec3,
    radius: f32,
}

impl<'a> World<'a> {
    /// Every triangle every mesh instance of `scene` draws.
    pub fn of_scene(scene: &'a Scene) -> World<'a> {
        World {
            source: Source::Scene(scene),
            built: OnceLock::new(),
        }
    }

    /// One primitive where it is stored, single-sided (a primitive built in code).
    pub fn of_primitive(prim: &'a Primitive) -> World<'a> {
        World {
            source: Source::Primitive(prim),
            built: OnceLock::new(),
        }
    }

    fn built(&self) -> &Built {
        self.built.get_or_init(|| {
            let mut occluders = Vec::new();
            match self.source {
                Source::Scene(scene) => {
                    for instance in scene.mesh_instances() {
                        for prim in &instance.mesh.primitives {
                            let double_sided = prim
                                .material
                                .and_then(|m| scene.materials.get(m))
                                .is_some_and(|m| m.double_sided);
                            let placed = place(&instance, prim);
                            push_triangles(&mut occluders, &placed, prim, double_sided);
                        }
                    }
                }
                Source::Primitive(prim) => {
                    push_triangles(&mut occluders, &Placed::identity(prim), prim, false)
                }
            }
            let (lo, hi) = occluders.iter().flat_map(|o| o.corners).fold(
                (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
                |(a, b), c| (a.min(c), b.max(c)),
            );
            let (centre, radius) = if lo.x <= hi.x {
                ((lo + hi) * 0.5, (hi - lo).length() * 0.5)
            } else {
                (Vec3::ZERO, 0.0)
            };
            Built {
                bvh: Bvh::build(occluders),
                centre,
                radius,
            }
        })
    }

    /// The target views: eye positions with their viewing direction.
    fn views(&self, profile: &Profile) -> Vec<(Vec3, Vec3)> {
        let built = self.built();
        let distances: Vec<f32> = if profile.target.distances.is_empty() {
            vec![profile.outline.d_ref]
        } else {
            profile.target.distances.clone()
        };
        let mut views = Vec::new();
        for &distance in &distances {
            // The eye stays outside the model whatever the target distance.
            let distance = distance.max(1.2 * built.radius);
            for pitch in PITCHES_DEG {
                for k in 0..YAWS {
                    let yaw = (k as f32 * 360.0 / YAWS as f32).to_radians();
                    let pitch = pitch.to_radians();
                    let towards_eye = Vec3::new(
                        yaw.sin() * pitch.cos(),
                        pitch.sin(),
                        yaw.cos() * pitch.cos(),
                    );
                    views.push((built.centre + towards_eye * distance, -towards_eye));
                }
            }
        }
        views
    }
}

/// Directions around the vertical axis, evenly spaced.
const YAWS: usize = 8;
/// Elevations of the eye, degrees.
const PITCHES_DEG: [f32; 2] = [0.0, 30.0];

/// One instance of a primitive's vertices in world space.
#[derive(Debug, Clone)]
pub struct Placed {
    /// World positions.
    pub positions: Vec<Vec3>,
    /// World hull directions (`_OUTLINE_NORMAL`, else `NORMAL`), unit length or zero.
    pub directions: Vec<Vec3>,
    /// Winding is flipped (a mirroring matrix or skin).
    pub mirrored: bool,
}

impl Placed {
    fn identity(prim: &Primitive) -> Placed {
        Placed::rigid(prim, Mat4::IDENTITY, false)
    }

    fn rigid(prim: &Primitive, world: Mat4, mirrored: bool) -> Placed {
        let normal_matrix = Mat3::from_mat4(world).inverse().transpose();
        let hull = prim.outline_normals.as_ref().or(prim.normals.as_ref());
        Placed {
            positions: prim
                .positions
                .iter()
                .map(|p| world.transform_point3(Vec3::from(*p)))
                .collect(),
            directions: (0..prim.positions.len())
                .map(|i| {
                    let n = hull.and_then(|h| h.get(i)).copied().unwrap_or([0.0; 3]);
                    (normal_matrix * Vec3::from(n)).normalize_or_zero()
                })
                .collect(),
            mirrored,
        }
    }
}

/// Where `instance` draws `prim`.
fn place(instance: &MeshInstance, prim: &Primitive) -> Placed {
    match instance.place(prim) {
        // The posed copy is in world space, its winding already flipped where it mirrors.
        Placement::Posed(posed) => Placed::identity(&posed),
        Placement::Rigid { world, mirrored } => Placed::rigid(prim, world, mirrored),
    }
}

fn push_triangles(out: &mut Vec<Occluder>, placed: &Placed, prim: &Primitive, double_sided: bool) {
    for [a, b, c] in prim.triangles() {
        let [a, b, c] = [a, b, c].map(|v| placed.positions[v as usize]);
        if ![a, b, c].iter().all(|p| p.is_finite()) {
            continue;
        }
        out.push(Occluder {
            corners: if placed.mirrored {
                [a, c, b]
            } else {
                [a, b, c]
            },
            double_sided,
        });
    }
}

/// What the burial rule needs besides the primitive: the drawn model and
/// where the primitive's vertices are drawn in it.
#[derive(Debug, Clone)]
pub struct Surroundings<'a> {
    /// The whole drawn model.
    pub world: &'a World<'a>,
    /// The instances that draw the primitive (none for a mesh no node
    /// draws); `None` for a primitive built in code, drawn where it is stored.
    pub instances: Option<Vec<MeshInstance<'a>>>,
}

/// One buried vertex: the most B that would keep its line in every view
/// that buries it, and how many views bury it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Buried {
    /// The vertex (of the view's primitive).
    pub vertex: u32,
    /// The largest B under which the line shows in those views.
    pub keeps_below: f32,
    /// How many target views bury it.
    pub views: u32,
}

/// Every vertex of `view` whose line B hides in some target view.
pub fn buried_vertices(
    view: &PrimitiveView,
    surroundings: &Surroundings,
    profile: &Profile,
) -> (Vec<Buried>, usize) {
    let vc = &profile.vertex_color;
    let candidate: Vec<bool> = (0..view.len())
        .map(|i| {
            view.control(i, vc.outline_thickness) > crate::view::ZERO
                && profile.outline_z_offset(view.control(i, vc.outline_z_offset)) > 0.0
        })
        .collect();
    let candidates: Vec<usize> = (0..view.len()).filter(|&v| candidate[v]).collect();
    if candidates.is_empty() {
        return (Vec::new(), 0);
    }
    let views = surroundings.world.views(profile);
    let placements: Vec<Placed> = match &surroundings.instances {
        None => vec![Placed::identity(view.prim)],
        Some(instances) => instances.iter().map(|i| place(i, view.prim)).collect(),
    };
    if placements.is_empty() {
        return (Vec::new(), 0);
    }
    let weld = &view.topology().weld;
    let bvh = &surroundings.world.built().bvh;
    let fov = profile.target.fov_deg.to_radians();
    let height = profile.target.resolution[1] as f32;
    let mut found: Vec<Option<Buried>> = vec![None; view.len()];
    for placed in &placements {
        for &(eye, forward) in &views {
            let contour = contour(view, placed, weld, eye);
            for &v in candidates
                .iter()
                .filter(|&&v| contour[weld[v] as usize] == FRONT | BACK)
            {
                let c = VertexColor::from_rgba(view.rgba(v), vc);
                let p = placed.positions[v];
                let depth = (p - eye).dot(forward);
                if depth <= 0.0 {
                    continue;
                }
                let w = profile.outline_width_world_on_viewport(
                    c.outline_thickness,
                    c.outline_distance,
                    depth,
                    fov,
                    height,
                );
                let h = p + placed.directions[v] * w;
                let to_h = h - eye;
                let reach = to_h.length();
                let push = profile.outline_z_offset(c.outline_z_offset);
                let slack = 1e-5 * reach + 1e-7;
                let Some(hit) = bvh.first_hit(eye, to_h / reach, reach + push) else {
                    continue;
                };
                if hit > reach + slack && hit < reach + push - slack {
                    let keeps = (hit - reach) / profile.outline.z_max;
                    let entry = found[v].get_or_insert(Buried {
                        vertex: v as u32,
                        keeps_below: f32::INFINITY,
                        views: 0,
                    });
                    entry.keeps_below = entry.keeps_below.min(keeps);
                    entry.views += 1;
                }
            }
        }
    }
    (
        found.into_iter().flatten().collect(),
        views.len() * placements.len(),
    )
}

const FRONT: u8 = 1;
const BACK: u8 = 2;

/// For each welded vertex, whether it belongs to a triangle facing the eye
/// (`FRONT`) and to one facing away (`BACK`).
fn contour(view: &PrimitiveView, placed: &Placed, weld: &[u32], eye: Vec3) -> Vec<u8> {
    let mut facing = vec![0u8; view.len()];
    for t in view.triangles.iter() {
        let [a, b, c] = t.map(|v| placed.positions[v as usize]);
        let mut normal = (b - a).cross(c - a);
        if normal == Vec3::ZERO {
            continue; // degenerate (a pole's fan): faces nowhere
        }
        if placed.mirrored {
            normal = -normal;
        }
        let side = if normal.dot(eye - a) > 0.0 {
            FRONT
        } else {
            BACK
        };
        for &v in t {
            facing[weld[v as usize] as usize] |= side;
        }
    }
    facing
}
