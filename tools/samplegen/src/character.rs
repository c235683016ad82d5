//! Assembles the sample character: each piece's lattice, its angle-weighted
//! normals (and outline normals where it has hard edges), its painted vertex
//! colours, and the three materials that share the texture atlas, into the
//! [`NewAsset`] that `cel_scene::write_new_asset` writes.

use cel_profile::Profile;
use cel_scene::{NewAsset, NewColor, NewMaterial, NewMesh, NewTexture};

use crate::body::Piece;
use crate::grid::Surface;
use crate::normals::{outline_normals, shading_normals};
use crate::paint::paint;

/// How a piece stores `COLOR_0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorFormat {
    /// FLOAT VEC4.
    Float,
    /// UNSIGNED_BYTE normalized VEC4.
    Byte,
    /// FLOAT VEC3: no alpha.
    FloatRgb,
    /// No `COLOR_0` at all.
    Missing,
}

/// One piece, ready to write; [`crate::mistakes`] edits these.
#[derive(Debug, Clone)]
pub struct PieceData {
    /// Which piece.
    pub piece: Piece,
    /// Its lattice.
    pub surface: Surface,
    /// Shading normals.
    pub normals: Vec<[f32; 3]>,
    /// `_OUTLINE_NORMAL`, when written.
    pub outline: Option<Vec<[f32; 3]>>,
    /// Linear RGBA vertex colours.
    pub colors: Vec<[f32; 4]>,
    /// How `COLOR_0` is stored.
    pub format: ColorFormat,
}

/// The clean piece.
pub fn clean_piece(piece: Piece, profile: &Profile) -> PieceData {
    let surface = piece.surface();
    let normals = shading_normals(&surface)
        .into_iter()
        .map(|n| n.to_array())
        .collect();
    let outline = piece.has_hard_edges().then(|| {
        outline_normals(&surface)
            .into_iter()
            .map(|n| n.to_array())
            .collect()
    });
    let colors = surface
        .positions
        .iter()
        .zip(&surface.t)
        .map(|(&p, &t)| paint(piece, p, t, profile).to_rgba(&profile.vertex_color))
        .collect();
    // The head shows a float accessor; everything else the u8 most exporters write.
    let format = if piece == Piece::Head {
        ColorFormat::Float
    } else {
        ColorFormat::Byte
    };
    PieceData {
        piece,
        surface,
        normals,
        outline,
        colors,
        format,
    }
}

/// Every piece of the clean character, in mesh order.
pub fn clean_pieces(profile: &Profile) -> Vec<PieceData> {
    Piece::ALL
        .iter()
        .map(|&p| clean_piece(p, profile))
        .collect()
}

/// A float in [0, 1] as a normalized byte.
pub fn to_byte(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

fn color(data: &PieceData) -> Option<NewColor> {
    match data.format {
        ColorFormat::Float => Some(NewColor::F32(data.colors.clone())),
        ColorFormat::Byte => Some(NewColor::U8(
            data.colors.iter().map(|c| c.map(to_byte)).collect(),
        )),
        ColorFormat::FloatRgb => Some(NewColor::F32Vec3(
            data.colors.iter().map(|c| [c[0], c[1], c[2]]).collect(),
        )),
        ColorFormat::Missing => None,
    }
}

/// Texture file names, relative to the glTF files.
pub const BASE_URI: &str = "textures/base.png";
/// ilm texture.
pub const ILM_URI: &str = "textures/ilm.png";
/// SSS texture.
pub const SSS_URI: &str = "textures/sss.png";

fn material(name: &str, outline: [f32; 4]) -> NewMaterial {
    let texture = |uri: &str| {
        Some(NewTexture {
            uri: uri.into(),
            texcoord: 0,
            nearest: false,
        })
    };
    NewMaterial {
        name: name.into(),
        base_color_factor: [1.0; 4],
        base_color: texture(BASE_URI),
        ilm: texture(ILM_URI),
        sss: texture(SSS_URI),
        lines: None,
        outline_color: Some(outline),
        double_sided: false,
    }
}

/// The asset for a list of pieces.
pub fn asset(pieces: &[PieceData]) -> NewAsset {
    let meshes = pieces
        .iter()
        .map(|d| NewMesh {
            name: d.piece.name().into(),
            material: Some(d.piece.material()),
            positions: d.surface.positions.iter().map(|p| p.to_array()).collect(),
            normals: Some(d.normals.clone()),
            texcoords: vec![d.surface.uvs.clone()],
            color: color(d),
            outline_normals: d.outline.clone(),
            indices: d.surface.indices.clone(),
        })
        .collect();
    NewAsset {
        generator: "celkit samplegen".into(),
        meshes,
        materials: vec![
            material("skin", [0.25, 0.08, 0.06, 1.0]),
            material("hair", [0.18, 0.04, 0.04, 1.0]),
            material("cloth", [0.05, 0.05, 0.15, 1.0]),
        ],
    }
}
