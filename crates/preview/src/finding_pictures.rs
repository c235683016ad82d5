//! Pictures of where findings are, for the HTML report. The `findings`
//! view is rendered once from each side (front, back, left, right), with a
//! depth probe of each; every finding then takes the side that sees most of
//! its places and a square of that view cropped to them and scaled, with a
//! ring round each listed place it shows. A finding whose places cover too
//! few pixels there for a crop (a fist, a tuft of hair), or that no side
//! sees, gets a close-up instead: a camera framed on its places. Findings
//! are placed by [`FindingPlaces`]; one that concerns most of a primitive
//! (half its vertices or more, or no listed place) is pictured as the whole
//! primitive. Views, probes and close-ups are made in parallel; the result
//! does not depend on the thread count.

use cel_profile::Profile;
use cel_report::Finding;
use glam::{Vec2, Vec3};
use rayon::prelude::*;

use crate::camera::{Focus, View};
use crate::debug_views::DebugView;
use crate::findings::FindingPlaces;
use crate::frame::{bounding_sphere, render};
use crate::image_out::Image;
use crate::options::RenderOptions;
use crate::probe::DepthProbe;
use crate::render_model::Model;
use crate::PreviewError;

/// A side the findings view is rendered from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Side {
    /// Its name on the page (`front`, `left side`).
    pub name: &'static str,
    /// Yaw about +Y from the front, degrees.
    pub yaw_deg: f32,
}

/// The four sides, in the order a tie is broken.
pub const SIDES: [Side; 4] = [
    Side {
        name: "front",
        yaw_deg: 0.0,
    },
    Side {
        name: "back",
        yaw_deg: 180.0,
    },
    Side {
        name: "left side",
        yaw_deg: 90.0,
    },
    Side {
        name: "right side",
        yaw_deg: 270.0,
    },
];

/// How the pictures are made.
#[derive(Debug, Clone, PartialEq)]
pub struct PictureOptions {
    /// What every frame starts from: the size of the four side views,
    /// supersampling, light, background (the camera's yaw and focus and the
    /// debug view are set here).
    pub render: RenderOptions,
    /// Side of a finding's square picture, pixels.
    pub size: u32,
}

impl Default for PictureOptions {
    fn default() -> Self {
        PictureOptions {
            render: RenderOptions {
                width: 800,
                height: 800,
                ..RenderOptions::default()
            },
            size: 280,
        }
    }
}

/// The picture of one finding.
#[derive(Debug, Clone, PartialEq)]
pub struct FindingPicture {
    /// The square picture.
    pub image: Image,
    /// Where it was taken from: a side's name, or `close-up from the …`.
    pub view: String,
    /// How many of the sought vertices it shows.
    pub shown: usize,
    /// How many vertices were sought: the listed places, or every vertex
    /// of the primitive for a finding about most of it.
    pub sought: usize,
    /// The finding concerns the whole primitive (no rings are drawn).
    pub whole: bool,
}

impl FindingPicture {
    /// One line for a caption: `back · 8 of 8 listed places shown`.
    pub fn caption(&self) -> String {
        let what = if self.whole {
            format!(
                "{} of the primitive's {} vertices in view",
                self.shown, self.sought
            )
        } else {
            format!(
                "{} of {} listed places shown, ringed",
                self.shown, self.sought
            )
        };
        format!("{} · {what}", self.view)
    }
}

/// The four side views and the picture of each finding.
#[derive(Debug, Clone, PartialEq)]
pub struct Pictures {
    /// The `findings` view from each of [`SIDES`], in that order.
    pub sides: Vec<Image>,
    /// The picture of each finding, `None` where its pointer names no
    /// drawn primitive.
    pub findings: Vec<Option<FindingPicture>>,
}

/// The vertices a finding's picture looks for.
struct Region {
    vertices: Vec<u32>,
    whole: bool,
}

impl Region {
    fn of(model: &Model, materials: &[Option<usize>], finding: &Finding) -> Option<Region> {
        let places = FindingPlaces::of(&model.geometry, materials, finding)?;
        let most = finding
            .location
            .as_ref()
            .is_none_or(|l| l.total > 0 && l.count * 2 >= l.total);
        if places.vertices.is_empty() || most {
            let vertices = places.item_vertices(&model.geometry);
            return (!vertices.is_empty()).then_some(Region {
                vertices,
                whole: true,
            });
        }
        Some(Region {
            vertices: places.vertices,
            whole: false,
        })
    }
}

/// What one side sees of a region.
struct Sight {
    side: usize,
    seen: Vec<u32>,
}

/// How a finding's picture is taken.
enum Shot {
    /// Cropped from side view `side`: the square `(x, y, side length)`.
    Crop {
        side: usize,
        square: (i64, i64, u32),
        seen: Vec<u32>,
    },
    /// A close-up: the camera's yaw and pitch, and the sphere it frames.
    CloseUp {
        view: String,
        yaw_deg: f32,
        pitch_deg: f32,
        focus: Focus,
    },
}

impl Shot {
    /// What a close-up's frame depends on (its camera), as bits; `None`
    /// for a crop.
    fn camera_key(&self) -> Option<[u32; 6]> {
        match self {
            Shot::Crop { .. } => None,
            Shot::CloseUp {
                yaw_deg,
                pitch_deg,
                focus,
                ..
            } => Some([
                yaw_deg.to_bits(),
                pitch_deg.to_bits(),
                focus.centre.x.to_bits(),
                focus.centre.y.to_bits(),
                focus.centre.z.to_bits(),
                focus.radius.to_bits(),
            ]),
        }
    }
}

/// Pixels a region must span in a side view to be cropped rather than
/// shot close up, as a share of the picture size.
const CROP_MIN_SHARE: f32 = 0.45;

/// The radius of the rings round listed places in a picture of `size` pixels.
fn ring_radius(size: u32) -> f32 {
    0.022 * size as f32 + 3.0
}

/// What taking any finding's picture needs: the model, the options every
/// frame starts from, the side views with their probes.
struct Photographer<'a> {
    model: &'a Model,
    profile: &'a Profile,
    /// The `findings` view at the side views' size.
    base: RenderOptions,
    /// The side views and their probes, in the order of [`SIDES`].
    sides: Vec<(Image, DepthProbe)>,
    /// Picture side, pixels.
    size: u32,
    /// The model's bounding radius.
    radius: f32,
}

/// The four side views and every finding's picture, of `model` with its
/// marks as they are (mark the findings first: [`Model::mark_findings`]).
pub fn finding_pictures(
    model: &Model,
    profile: &Profile,
    findings: &[&Finding],
    options: &PictureOptions,
) -> Result<Pictures, PreviewError> {
    let base = RenderOptions {
        debug: Some(DebugView::Findings),
        ..options.render.clone()
    };
    let sides: Vec<(Image, DepthProbe)> = SIDES
        .par_iter()
        .map(|side| {
            let mut o = base.clone();
            o.camera.view = View::Front;
            o.camera.yaw_deg = side.yaw_deg;
            o.camera.focus = None;
            let (image, probe) = rayon::join(
                || render(model, profile, &o),
                || DepthProbe::new(model, profile, &o),
            );
            Ok((image?, probe?))
        })
        .collect::<Result<_, PreviewError>>()?;
    let photographer = Photographer {
        model,
        profile,
        base,
        sides,
        size: options.size,
        radius: bounding_sphere(model).map_or(1.0, |(_, r)| r),
    };
    let materials = model.item_materials();
    let shots: Vec<Option<(Region, Shot)>> = findings
        .par_iter()
        .map(|finding| {
            Region::of(model, &materials, finding).map(|region| {
                let shot = photographer.choose(&region);
                (region, shot)
            })
        })
        .collect();
    // Findings about one place often take the same close-up: each camera
    // is rendered once.
    let mut cameras: Vec<[u32; 6]> = shots
        .iter()
        .flatten()
        .filter_map(|(_, shot)| shot.camera_key())
        .collect();
    cameras.sort_unstable();
    cameras.dedup();
    let close_ups: Vec<(Image, DepthProbe)> = cameras
        .par_iter()
        .map(|key| {
            let shot = shots
                .iter()
                .flatten()
                .map(|(_, shot)| shot)
                .find(|shot| shot.camera_key() == Some(*key))
                .expect("a shot of this camera");
            photographer.close_up(shot)
        })
        .collect::<Result<_, PreviewError>>()?;
    let close_up = |shot: &Shot| {
        let key = shot.camera_key()?;
        cameras
            .binary_search(&key)
            .ok()
            .map(|k| (&close_ups[k].0, &close_ups[k].1))
    };
    let pictures = shots
        .par_iter()
        .map(|shot| {
            shot.as_ref()
                .map(|(region, shot)| photographer.take(region, shot, close_up(shot)))
        })
        .collect();
    Ok(Pictures {
        sides: photographer
            .sides
            .into_iter()
            .map(|(image, _)| image)
            .collect(),
        findings: pictures,
    })
}

impl Photographer<'_> {
    /// How far in front of a place a surface may be and the place still be seen.
    fn tolerance(&self) -> f32 {
        self.radius * 0.01
    }

    /// The vertices of `vertices` that `probe` sees.
    fn seen_by(&self, probe: &DepthProbe, vertices: &[u32]) -> Vec<u32> {
        let positions = &self.model.geometry.positions;
        vertices
            .iter()
            .copied()
            .filter(|&v| probe.sees(positions[v as usize], self.tolerance()))
            .collect()
    }

    /// Where `vertices` land in `probe`'s frame, in pixels.
    fn pixels(&self, probe: &DepthProbe, vertices: &[u32]) -> Vec<Vec2> {
        let positions = &self.model.geometry.positions;
        vertices
            .iter()
            .filter_map(|&v| probe.project(positions[v as usize]).map(|(p, _)| p))
            .collect()
    }

    /// The sphere a close-up of `vertices` frames.
    fn focus_on(&self, vertices: &[u32]) -> Focus {
        let positions = &self.model.geometry.positions;
        let points: Vec<Vec3> = vertices.iter().map(|&v| positions[v as usize]).collect();
        let lo = points.iter().fold(Vec3::INFINITY, |a, p| a.min(*p));
        let hi = points.iter().fold(Vec3::NEG_INFINITY, |a, p| a.max(*p));
        let centre = (lo + hi) * 0.5;
        let reach = points
            .iter()
            .map(|p| p.distance(centre))
            .fold(0.0f32, f32::max);
        Focus {
            centre,
            radius: (reach * 1.6).max(self.radius * 0.06),
        }
    }

    /// The side that sees most of the region, and the crop or close-up it takes.
    fn choose(&self, region: &Region) -> Shot {
        let best = self
            .sides
            .iter()
            .enumerate()
            .map(|(side, (_, probe))| Sight {
                side,
                seen: self.seen_by(probe, &region.vertices),
            })
            .fold(None::<Sight>, |best, s| match best {
                Some(b) if b.seen.len() >= s.seen.len() => Some(b),
                _ => Some(s),
            })
            .expect("four sides");
        if best.seen.is_empty() {
            // No side sees it: look along the region's mean normal.
            let normal: Vec3 = region
                .vertices
                .iter()
                .map(|&v| self.model.geometry.normals[v as usize])
                .sum::<Vec3>()
                .normalize_or(Vec3::Z);
            // The frame turns the named views with the model's facing; a
            // direction in the model's own space turns back.
            let facing = match self.model.facing {
                cel_scene::Facing::MinusZ => 180.0,
                _ => 0.0,
            };
            return Shot::CloseUp {
                view: "close-up along the surface".into(),
                yaw_deg: normal.x.atan2(normal.z).to_degrees() - facing,
                pitch_deg: normal.y.clamp(-0.9, 0.9).asin().to_degrees(),
                focus: self.focus_on(&region.vertices),
            };
        }
        let probe = &self.sides[best.side].1;
        let pixels = self.pixels(probe, &best.seen);
        let lo = pixels.iter().fold(Vec2::INFINITY, |a, p| a.min(*p));
        let hi = pixels.iter().fold(Vec2::NEG_INFINITY, |a, p| a.max(*p));
        let span = (hi - lo).max_element();
        if span < CROP_MIN_SHARE * self.size as f32 {
            return Shot::CloseUp {
                view: format!("close-up from the {}", SIDES[best.side].name),
                yaw_deg: SIDES[best.side].yaw_deg,
                pitch_deg: 0.0,
                focus: self.focus_on(&best.seen),
            };
        }
        let side_px = (span * 1.35 + 24.0).min(probe.width.min(probe.height) as f32);
        let centre = (lo + hi) * 0.5;
        Shot::Crop {
            side: best.side,
            square: (
                (centre.x - side_px * 0.5).round() as i64,
                (centre.y - side_px * 0.5).round() as i64,
                side_px.round() as u32,
            ),
            seen: best.seen,
        }
    }

    /// The close-up frame of `shot` (a [`Shot::CloseUp`]) and its probe.
    fn close_up(&self, shot: &Shot) -> Result<(Image, DepthProbe), PreviewError> {
        let Shot::CloseUp {
            yaw_deg,
            pitch_deg,
            focus,
            ..
        } = shot
        else {
            unreachable!("a close-up")
        };
        let mut o = self.base.clone();
        o.width = self.size;
        o.height = self.size;
        o.camera.view = View::Front;
        o.camera.yaw_deg = *yaw_deg;
        o.camera.pitch_deg = *pitch_deg;
        o.camera.focus = Some(*focus);
        let (image, probe) = rayon::join(
            || render(self.model, self.profile, &o),
            || DepthProbe::new(self.model, self.profile, &o),
        );
        Ok((image?, probe?))
    }

    /// Takes the picture: crops the side view, or copies the close-up
    /// `close_up` ([`Photographer::close_up`] of the shot); rings round the
    /// places it shows unless the finding is about the whole primitive.
    fn take(
        &self,
        region: &Region,
        shot: &Shot,
        close_up: Option<(&Image, &DepthProbe)>,
    ) -> FindingPicture {
        let size = self.size;
        let (image, view, seen) = match shot {
            Shot::Crop { side, square, seen } => {
                let (image, probe) = &self.sides[*side];
                let rings = if region.whole {
                    Vec::new()
                } else {
                    self.pixels(probe, seen)
                };
                let picture = crop_with_rings(image, *square, &rings, size);
                (picture, SIDES[*side].name.to_string(), seen.clone())
            }
            Shot::CloseUp { view, .. } => {
                let (image, probe) = close_up.expect("the close-up of the shot");
                let mut image = image.clone();
                let seen = self.seen_by(probe, &region.vertices);
                if !region.whole {
                    for p in self.pixels(probe, &seen) {
                        image.ring(p.x, p.y, ring_radius(size));
                    }
                }
                (image, view.clone(), seen)
            }
        };
        FindingPicture {
            image,
            view,
            shown: seen.len(),
            sought: region.vertices.len(),
            whole: region.whole,
        }
    }
}

/// The square `(x, y, side)` of `image` (moved inside it where it would
/// leave it), scaled to `size`×`size`, with a ring round each of `rings`
/// (pixels of `image`).
fn crop_with_rings(image: &Image, square: (i64, i64, u32), rings: &[Vec2], size: u32) -> Image {
    let (x, y, side) = square;
    let mut picture = image.crop_square(x, y, side, size);
    // Where crop_square moved the square to, so the rings land right.
    let side = side.clamp(1, image.width.min(image.height));
    let x = x.clamp(0, i64::from(image.width - side)) as f32;
    let y = y.clamp(0, i64::from(image.height - side)) as f32;
    let scale = size as f32 / side as f32;
    for p in rings {
        picture.ring((p.x - x) * scale, (p.y - y) * scale, ring_radius(size));
    }
    picture
}

/// A square of `image` round `points` (pixels of `image`), scaled to
/// `size`×`size`, with a ring round each point: the picture of a texture
/// finding on a texture's overlay. The whole image (its top-left square)
/// without points.
pub fn picture_around(image: &Image, points: &[Vec2], size: u32) -> Image {
    let full = image.width.min(image.height);
    if points.is_empty() {
        return crop_with_rings(image, (0, 0, full), &[], size);
    }
    let lo = points.iter().fold(Vec2::INFINITY, |a, p| a.min(*p));
    let hi = points.iter().fold(Vec2::NEG_INFINITY, |a, p| a.max(*p));
    let side = ((hi - lo).max_element() * 1.5 + 48.0).min(full as f32);
    let centre = (lo + hi) * 0.5;
    let square = (
        (centre.x - side * 0.5).round() as i64,
        (centre.y - side * 0.5).round() as i64,
        side.round() as u32,
    );
    crop_with_rings(image, square, points, size)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cel_report::{Location, LocationKind, Severity};

    /// A sphere, and a finding on the vertices of its back half near the equator.
    fn sphere_and_findings() -> (Model, Vec<Finding>) {
        let profile = Profile::ggxrd();
        let mut sphere = crate::shapes::uv_sphere(32, 16, 1.0);
        sphere.pointer = "/meshes/0/primitives/0".into();
        let mut back = Location::new(LocationKind::Vertex, sphere.positions.len() as u64);
        for (i, p) in sphere.positions.iter().enumerate() {
            if p[2] < -0.9 && back.first.len() < 6 {
                back.add_vertex(i, *p);
            }
        }
        let pointer = "/meshes/0/primitives/0/attributes/COLOR_0";
        let findings = vec![
            Finding::new("BACK", Severity::Error, "on the back")
                .at_pointer(pointer)
                .with_location(back),
            Finding::new("ALL", Severity::Warning, "everywhere").at_pointer(pointer),
            Finding::new("TEXTURE", Severity::Warning, "on a texture"),
        ];
        let mut model = Model::from_geometry(crate::geometry::Geometry::from_primitives(
            &[sphere],
            &profile,
        ));
        let mut report = cel_report::Report::new("m.gltf");
        report.findings = findings.clone();
        model.mark_findings(&[report]);
        (model, findings)
    }

    #[test]
    fn each_finding_is_pictured_from_the_side_that_sees_it() {
        let (model, findings) = sphere_and_findings();
        let options = PictureOptions {
            render: RenderOptions {
                width: 160,
                height: 160,
                ssaa: 1,
                ..RenderOptions::default()
            },
            size: 64,
        };
        let refs: Vec<&Finding> = findings.iter().collect();
        let pictures = finding_pictures(&model, &Profile::ggxrd(), &refs, &options).unwrap();
        assert_eq!(pictures.sides.len(), 4);
        let back = pictures.findings[0].as_ref().expect("a picture");
        assert!(back.view.ends_with("back"), "{}", back.view);
        assert_eq!((back.shown, back.sought, back.whole), (6, 6, false));
        assert_eq!((back.image.width, back.image.height), (64, 64));
        // Rings were drawn: white pixels, which the findings view never paints.
        let white = back
            .image
            .rgba
            .chunks(4)
            .filter(|p| p[..3] == [255; 3])
            .count();
        assert!(white > 20, "{white}");
        let all = pictures.findings[1].as_ref().expect("a picture");
        assert!(all.whole && all.sought == model.geometry.positions.len());
        assert!(
            all.caption().contains("of the primitive's"),
            "{}",
            all.caption()
        );
        assert!(
            pictures.findings[2].is_none(),
            "nothing to picture on the model"
        );
        // The same bytes again.
        let again = finding_pictures(&model, &Profile::ggxrd(), &refs, &options).unwrap();
        assert_eq!(pictures, again);
    }
}
