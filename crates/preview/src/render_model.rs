//! A model ready to render: the flattened geometry, one shading material
//! per glTF material (plus glTF's default material), and optional finding
//! marks. Building it is the only step that reads texture files, and it
//! decodes each image once.

use std::path::Path;

use cel_profile::Profile;
use cel_report::Report;
use cel_scene::{Facing, Scene};

use crate::findings::FindingMarks;
use crate::geometry::Geometry;
use crate::materials::ShadingMaterial;
use crate::texture_cache::TextureCache;
use crate::PreviewError;

/// Geometry, materials and marks.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Model {
    /// World-space triangles.
    pub geometry: Geometry,
    /// Index i is glTF material i.
    pub materials: Vec<ShadingMaterial>,
    /// For primitives without a material.
    pub default_material: ShadingMaterial,
    /// Findings to paint in the `findings` debug view.
    pub marks: Option<FindingMarks>,
    /// Where the model's face looks: the camera's `front` view faces it.
    pub facing: Facing,
}

impl Model {
    /// Flattens `scene` and decodes its textures.
    pub fn from_scene(scene: &Scene, profile: &Profile) -> Result<Model, PreviewError> {
        let geometry = Geometry::from_scene(scene, profile)?;
        let mut cache = TextureCache::default();
        let materials = scene
            .materials
            .iter()
            .map(|m| ShadingMaterial::from_scene(scene, &mut cache, m, profile.lines.texcoord))
            .collect::<Result<_, _>>()?;
        Ok(Model {
            geometry,
            materials,
            facing: scene.facing(),
            ..Model::default()
        })
    }

    /// A model of geometry built in code, every item on the default material.
    pub fn from_geometry(geometry: Geometry) -> Model {
        Model {
            geometry,
            ..Model::default()
        }
    }

    /// The shading material of draw item `item`.
    pub fn material(&self, item: usize) -> &ShadingMaterial {
        self.geometry
            .items
            .get(item)
            .and_then(|i| i.material)
            .and_then(|m| self.materials.get(m))
            .unwrap_or(&self.default_material)
    }

    /// Reads a lint report file, picks the report of the model file `model`
    /// (a file holds one report per linted input), and marks its findings.
    pub fn load_findings(
        &mut self,
        report: &Path,
        model: &Path,
    ) -> Result<&FindingMarks, PreviewError> {
        let marks = FindingMarks::from_file(report, model, &self.geometry, &self.item_materials())?;
        Ok(self.marks.insert(marks))
    }

    /// Marks the findings of lint reports on the model.
    pub fn mark_findings(&mut self, reports: &[Report]) -> &FindingMarks {
        let marks = FindingMarks::from_reports(reports, &self.geometry, &self.item_materials());
        self.marks.insert(marks)
    }

    /// The glTF material of each draw item (`None` for the default material).
    pub fn item_materials(&self) -> Vec<Option<usize>> {
        self.geometry.items.iter().map(|i| i.material).collect()
    }
}
