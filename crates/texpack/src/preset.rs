//! Presets: the declared schema of a channel-packed texture, one slot per
//! output channel (source channel, invert, constant fill, expected range,
//! role). Built-ins are the JSON files in `presets/`, compiled in; a user
//! preset file has the same shape and is checked the same way, once, here.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::TexError;

/// The built-in presets, as shipped in `presets/`.
const BUILTINS: &[(&str, &str)] = &[
    ("ggxrd-ilm", include_str!("../presets/ggxrd-ilm.json")),
    ("orm", include_str!("../presets/orm.json")),
    ("unity-mask", include_str!("../presets/unity-mask.json")),
    ("mra", include_str!("../presets/mra.json")),
    ("rma", include_str!("../presets/rma.json")),
    ("line-mask", include_str!("../presets/line-mask.json")),
];

/// Which channel of an input image a slot reads. Always explicit: there is
/// no guessing from the image's colour type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Source {
    /// Red (the grey value of a greyscale image).
    R,
    /// Green (the grey value of a greyscale image).
    G,
    /// Blue (the grey value of a greyscale image).
    B,
    /// Alpha; an image without alpha is an error, not a silent 1.
    A,
    /// Rec. 709 weights (0.2126, 0.7152, 0.0722) on the stored values,
    /// without any gamma conversion; a grey image gives its grey exactly.
    Luma,
}

impl Source {
    /// Parses `r`, `g`, `b`, `a` or `luma`.
    pub fn parse(text: &str) -> Option<Source> {
        match text.to_ascii_lowercase().as_str() {
            "r" => Some(Source::R),
            "g" => Some(Source::G),
            "b" => Some(Source::B),
            "a" => Some(Source::A),
            "luma" => Some(Source::Luma),
            _ => None,
        }
    }

    /// The lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Source::R => "r",
            Source::G => "g",
            Source::B => "b",
            Source::A => "a",
            Source::Luma => "luma",
        }
    }
}

/// What a slot's values mean to the texture check beyond their range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// Plain data: only the range is checked.
    #[default]
    Data,
    /// The ilm shadow threshold (CONVENTIONS §2, §5): shares of permanent
    /// shadow and always-lit texels are reported.
    ShadowThreshold,
    /// A Motomura line mask (CONVENTIONS §6): 1 paper, 0 ink; diagonal-only
    /// connections, thin runs and isolated texels are reported.
    Lines,
}

/// One output channel of a preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Slot {
    /// The map's name: the file name `unpack` writes (`<name>.png`).
    pub name: String,
    /// Which channel of the input image is read.
    pub source: Source,
    /// Store `1 − v` (and `unpack` gives `v` back).
    #[serde(default)]
    pub invert: bool,
    /// The value used when no input file is given, in [0, 1] (after invert: stored as is).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub constant: Option<f32>,
    /// The range stored values are expected in, `[min, max]` within [0, 1].
    pub range: [f32; 2],
    /// What the texture check looks for in this channel.
    #[serde(default)]
    pub role: Role,
}

/// The four slots, by output channel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Slots {
    /// Output red.
    pub r: Slot,
    /// Output green.
    pub g: Slot,
    /// Output blue.
    pub b: Slot,
    /// Output alpha.
    pub a: Slot,
}

/// A channel-packing schema.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    /// The preset's name.
    pub name: String,
    /// One line on what it is for.
    #[serde(default)]
    pub description: String,
    /// The output channels.
    pub slots: Slots,
}

/// The output channel letters, in order.
pub const CHANNELS: [char; 4] = ['r', 'g', 'b', 'a'];

impl Preset {
    /// The names of the built-in presets.
    ///
    /// ```
    /// assert!(cel_texpack::Preset::builtin_names().contains(&"ggxrd-ilm"));
    /// ```
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTINS.iter().map(|(n, _)| *n).collect()
    }

    /// The built-in presets as `(name, JSON text)`, the text exactly as
    /// compiled in (`celkit --version --format json` hashes it).
    pub fn builtin_sources() -> &'static [(&'static str, &'static str)] {
        BUILTINS
    }

    /// A built-in preset by name.
    pub fn builtin(name: &str) -> Option<Preset> {
        let (_, text) = BUILTINS.iter().find(|(n, _)| *n == name)?;
        Some(Preset::from_json(text, name).expect("built-in presets are valid"))
    }

    /// `--preset NAME|FILE`: a built-in name, else a JSON file.
    pub fn resolve(name_or_path: &str) -> Result<Preset, TexError> {
        if let Some(p) = Preset::builtin(name_or_path) {
            return Ok(p);
        }
        let path = Path::new(name_or_path);
        if !path.exists() {
            return Err(TexError::Preset {
                origin: name_or_path.to_string(),
                reason: format!(
                    "no built-in preset of that name and no such file (built-ins: {})",
                    Preset::builtin_names().join(", ")
                ),
            });
        }
        let text = std::fs::read_to_string(path).map_err(|e| TexError::io(path, e))?;
        Preset::from_json(&text, name_or_path)
    }

    /// Parses and checks a preset; `origin` names it in errors.
    ///
    /// ```
    /// let bad = r#"{"name":"x","slots":{"r":{"name":"a","source":"q","range":[0,1]}}}"#;
    /// assert!(cel_texpack::Preset::from_json(bad, "x.json").is_err());
    /// ```
    pub fn from_json(text: &str, origin: &str) -> Result<Preset, TexError> {
        let preset: Preset = serde_json::from_str(text).map_err(|e| TexError::Preset {
            origin: origin.to_string(),
            reason: e.to_string(),
        })?;
        preset.validate(origin)?;
        Ok(preset)
    }

    /// The slots in output order `r, g, b, a`.
    pub fn slots(&self) -> [(char, &Slot); 4] {
        let s = &self.slots;
        [('r', &s.r), ('g', &s.g), ('b', &s.b), ('a', &s.a)]
    }

    /// The first slot with `role`, as (channel index, slot).
    pub fn slot_with_role(&self, role: Role) -> Option<(usize, &Slot)> {
        self.slots()
            .into_iter()
            .enumerate()
            .find(|(_, (_, s))| s.role == role)
            .map(|(i, (_, s))| (i, s))
    }

    fn validate(&self, origin: &str) -> Result<(), TexError> {
        let err = |reason: String| TexError::Preset {
            origin: origin.to_string(),
            reason,
        };
        let mut names = Vec::new();
        for (ch, slot) in self.slots() {
            let key = format!("slots.{ch}");
            let safe = |c: char| c.is_ascii_alphanumeric() || c == '-' || c == '_';
            if slot.name.is_empty() || !slot.name.chars().all(safe) {
                return Err(err(format!(
                    "`{key}.name` = {:?}: must be a non-empty file name of letters, digits, - and _",
                    slot.name
                )));
            }
            if names.contains(&slot.name) {
                return Err(err(format!(
                    "`{key}.name` = {:?}: two slots have this name",
                    slot.name
                )));
            }
            names.push(slot.name.clone());
            let [lo, hi] = slot.range;
            if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi && hi <= 1.0) {
                return Err(err(format!(
                    "`{key}.range` = [{lo}, {hi}]: must be [min, max] with 0 ≤ min ≤ max ≤ 1"
                )));
            }
            if let Some(c) = slot.constant {
                if !(0.0..=1.0).contains(&c) {
                    return Err(err(format!(
                        "`{key}.constant` = {c}: must be a number in [0, 1]"
                    )));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_loads_with_its_own_name() {
        for name in Preset::builtin_names() {
            assert_eq!(Preset::builtin(name).unwrap().name, name);
        }
    }

    #[test]
    fn ggxrd_ilm_follows_conventions_section_2() {
        let p = Preset::builtin("ggxrd-ilm").unwrap();
        assert_eq!(p.slot_with_role(Role::ShadowThreshold).unwrap().0, 1);
        assert_eq!(p.slot_with_role(Role::Lines).unwrap().0, 3);
    }

    #[test]
    fn unity_mask_stores_smoothness_as_inverted_roughness() {
        let p = Preset::builtin("unity-mask").unwrap();
        assert!(p.slots.a.invert);
        assert!(!p.slots.r.invert && !p.slots.g.invert && !p.slots.b.invert);
    }

    fn ilm_json() -> serde_json::Value {
        serde_json::from_str(BUILTINS[0].1).unwrap()
    }

    #[test]
    fn unknown_key_is_named() {
        let mut v = ilm_json();
        v["slots"]["r"]["invertt"] = true.into();
        let e = Preset::from_json(&v.to_string(), "p.json").unwrap_err();
        assert!(e.to_string().contains("invertt"), "{e}");
    }

    #[test]
    fn missing_source_is_an_error() {
        let mut v = ilm_json();
        v["slots"]["g"].as_object_mut().unwrap().remove("source");
        let e = Preset::from_json(&v.to_string(), "p.json").unwrap_err();
        assert!(e.to_string().contains("source"), "{e}");
    }

    #[test]
    fn bad_range_constant_and_names_are_named() {
        let mut v = ilm_json();
        v["slots"]["b"]["range"] = serde_json::json!([0.5, 0.2]);
        let e = Preset::from_json(&v.to_string(), "p.json").unwrap_err();
        assert!(e.to_string().contains("slots.b.range"), "{e}");
        let mut v = ilm_json();
        v["slots"]["a"]["constant"] = 2.0.into();
        let e = Preset::from_json(&v.to_string(), "p.json").unwrap_err();
        assert!(e.to_string().contains("slots.a.constant"), "{e}");
        let mut v = ilm_json();
        v["slots"]["a"]["name"] = "specular".into();
        let e = Preset::from_json(&v.to_string(), "p.json").unwrap_err();
        assert!(e.to_string().contains("two slots"), "{e}");
        let mut v = ilm_json();
        v["slots"]["a"]["name"] = "../x".into();
        assert!(Preset::from_json(&v.to_string(), "p.json").is_err());
    }
}
