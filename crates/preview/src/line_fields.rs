//! The distance-field lines of a bound texture (`cel_sampling::distance_line`),
//! one per channel, derived from the texels the first time a sample asks for
//! that channel under `--line-filter distance`, and shared by every clone of
//! the binding (a frame's bands and later frames of the same model).

use std::sync::OnceLock;

use cel_sampling::distance_line::LineField;
use cel_sampling::Texture;

/// Lazily derived line fields of one texture, by channel.
#[derive(Debug, Default)]
pub struct LineFields([OnceLock<LineField>; 4]);

impl LineFields {
    /// The field of `channel` (0–3) of `texture`, the texture this cache
    /// belongs to.
    pub fn get(&self, texture: &Texture, channel: usize) -> &LineField {
        self.0[channel].get_or_init(|| LineField::from_channel(texture, channel))
    }
}

/// Derived from the texture alone: two caches of equal textures are equal
/// whatever they have derived so far.
impl PartialEq for LineFields {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_channel_is_derived_once_and_channels_are_apart() {
        // Channel 3 has an ink row at 1, channel 0 none.
        let t = Texture::from_fn(4, 4, |_, y| [1.0, 1.0, 1.0, if y == 1 { 0.0 } else { 1.0 }]);
        let fields = LineFields::default();
        let a = fields.get(&t, 3) as *const LineField;
        assert_eq!(a, fields.get(&t, 3) as *const LineField);
        assert_eq!(fields.get(&t, 3).span_bytes(), 4 * 8);
        assert_eq!(fields.get(&t, 0).span_bytes(), 0);
    }
}
