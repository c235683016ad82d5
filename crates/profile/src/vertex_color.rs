//! One vertex's `COLOR_0` read as the four controls of CONVENTIONS.md §1
//! under a profile's channel layout, the profile's standard values, and the
//! one decision of what a shader reads where a primitive's `COLOR_0` has no
//! alpha or is missing. Lint, lines, preview and the sample generator all go
//! through here, so they cannot disagree on which channel means what.

use crate::VertexColorLayout;

/// The four vertex-colour controls of one vertex, by meaning rather than by
/// channel.
///
/// ```
/// use cel_profile::{Profile, VertexColor};
/// let layout = Profile::ggxrd().vertex_color;
/// let standard = VertexColor::standard(&layout);
/// assert_eq!(standard.to_rgba(&layout), [1.0, 0.5, 0.0, 0.5]);
/// let painted = VertexColor::from_rgba([0.8, 0.5, 0.1, 0.7], &layout);
/// assert_eq!((painted.shadow_offset, painted.outline_thickness), (0.8, 0.7));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VertexColor {
    /// Shadow-threshold offset (R by default; 1 standard, 0 always in shadow).
    pub shadow_offset: f32,
    /// How the outline width follows camera distance (G by default).
    pub outline_distance: f32,
    /// Depth offset of the outline hull (B by default).
    pub outline_z_offset: f32,
    /// Outline thickness (A by default; 0.5 standard, 1 thickest, 0 none).
    pub outline_thickness: f32,
}

/// The alpha glTF readers give a `COLOR_0` stored without one (a VEC3
/// colour): 1, which here means the thickest outline.
const ALPHA_OF_RGB: f32 = 1.0;

/// What a glTF renderer reads for a primitive without `COLOR_0`: white
/// (CONVENTIONS.md §1), so A = 1 (the thickest outline) and B = 1 (the hull
/// pushed back by the whole `z_max`) under the default layout.
pub const MISSING_COLOR: [f32; 4] = [1.0; 4];

impl VertexColor {
    /// Every control at the profile's standard value.
    pub fn standard(layout: &VertexColorLayout) -> VertexColor {
        VertexColor {
            shadow_offset: layout.shadow_offset.standard,
            outline_distance: layout.outline_distance.standard,
            outline_z_offset: layout.outline_z_offset.standard,
            outline_thickness: layout.outline_thickness.standard,
        }
    }

    /// Reads the controls out of an RGBA in `layout`'s channels.
    pub fn from_rgba(rgba: [f32; 4], layout: &VertexColorLayout) -> VertexColor {
        VertexColor {
            shadow_offset: layout.shadow_offset.read(rgba),
            outline_distance: layout.outline_distance.read(rgba),
            outline_z_offset: layout.outline_z_offset.read(rgba),
            outline_thickness: layout.outline_thickness.read(rgba),
        }
    }

    /// The RGBA that carries these controls in `layout`'s channels. A
    /// channel no control claims (only a profile built in code, never a
    /// loaded one, can leave one free) is 1.
    pub fn to_rgba(self, layout: &VertexColorLayout) -> [f32; 4] {
        let mut rgba = [1.0; 4];
        rgba[layout.shadow_offset.channel.index()] = self.shadow_offset;
        rgba[layout.outline_distance.channel.index()] = self.outline_distance;
        rgba[layout.outline_z_offset.channel.index()] = self.outline_z_offset;
        rgba[layout.outline_thickness.channel.index()] = self.outline_thickness;
        rgba
    }

    /// The RGBA a shader reads at one vertex: `stored` is the vertex's
    /// `COLOR_0` as decoded, `None` where the primitive has none; `has_alpha`
    /// says whether the stored colour had an A channel. A colour without
    /// alpha reads A = 1, as glTF readers fill it. A vertex without a colour
    /// reads white, [`MISSING_COLOR`], as a glTF renderer does
    /// (CONVENTIONS.md §1), whatever the layout: every control at 1.
    ///
    /// The lint and the preview both read vertex colours through this one
    /// function, so the preview shows what the lint says the engine shows.
    ///
    /// ```
    /// use cel_profile::{Profile, VertexColor};
    /// let layout = Profile::ggxrd().vertex_color;
    /// assert_eq!(VertexColor::read_rgba(Some([0.2, 0.5, 0.0, 0.3]), true), [0.2, 0.5, 0.0, 0.3]);
    /// assert_eq!(VertexColor::read_rgba(Some([0.2, 0.5, 0.0, 0.3]), false), [0.2, 0.5, 0.0, 1.0]);
    /// let missing = VertexColor::from_rgba(VertexColor::read_rgba(None, false), &layout);
    /// assert_eq!((missing.outline_thickness, missing.outline_z_offset), (1.0, 1.0));
    /// assert_eq!(VertexColor::read_rgba(None, false), [1.0, 1.0, 1.0, 1.0]);
    /// ```
    pub fn read_rgba(stored: Option<[f32; 4]>, has_alpha: bool) -> [f32; 4] {
        match stored {
            Some(rgba) if has_alpha => rgba,
            Some([r, g, b, _]) => [r, g, b, ALPHA_OF_RGB],
            None => MISSING_COLOR,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Channel, Profile};

    /// The ggxrd layout with R and A swapped.
    fn swapped() -> VertexColorLayout {
        let mut layout = Profile::ggxrd().vertex_color;
        layout.shadow_offset.channel = Channel::A;
        layout.outline_thickness.channel = Channel::R;
        layout
    }

    #[test]
    fn controls_follow_the_channel_layout() {
        let rgba = [0.1, 0.2, 0.3, 0.4];
        let default = VertexColor::from_rgba(rgba, &Profile::ggxrd().vertex_color);
        assert_eq!(
            (default.shadow_offset, default.outline_thickness),
            (0.1, 0.4)
        );
        let swapped_read = VertexColor::from_rgba(rgba, &swapped());
        assert_eq!(
            (swapped_read.shadow_offset, swapped_read.outline_thickness),
            (0.4, 0.1)
        );
        assert_eq!(swapped_read.outline_distance, 0.2);
        assert_eq!(swapped_read.to_rgba(&swapped()), rgba);
    }

    #[test]
    fn missing_colours_read_white_whatever_the_layout() {
        for layout in [Profile::ggxrd().vertex_color, swapped()] {
            let read = VertexColor::from_rgba(VertexColor::read_rgba(None, true), &layout);
            assert_eq!(
                [
                    read.shadow_offset,
                    read.outline_distance,
                    read.outline_z_offset,
                    read.outline_thickness
                ],
                [1.0; 4]
            );
        }
    }
}
