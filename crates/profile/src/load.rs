//! Loading profiles: built-ins by name, user files by path, and the range
//! checks that run once at that boundary.

use std::path::Path;

use crate::Profile;

/// The built-in profiles, as the JSON files shipped in `profiles/`.
const BUILTINS: &[(&str, &str)] = &[
    ("ggxrd", include_str!("../profiles/ggxrd.json")),
    (
        "ggxrd-scaled",
        include_str!("../profiles/ggxrd-scaled.json"),
    ),
    (
        "ggxrd-multiplicative",
        include_str!("../profiles/ggxrd-multiplicative.json"),
    ),
];

/// Why a profile could not be used.
#[derive(Debug, thiserror::Error)]
pub enum ProfileError {
    /// Neither a built-in name nor a readable file.
    #[error("no built-in profile `{0}` and no such file (built-ins: ggxrd, ggxrd-scaled, ggxrd-multiplicative)")]
    NotFound(String),
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// Bad JSON, an unknown key, or a missing one (serde names it).
    #[error("{path}: {message}")]
    Parse {
        /// The file.
        path: String,
        /// serde's message, with line and column.
        message: String,
    },
    /// A value outside its range.
    #[error("{path}: `{key}` = {value}: {why}")]
    Range {
        /// The file.
        path: String,
        /// Dotted key (`outline.width`).
        key: String,
        /// The value as written.
        value: String,
        /// What it must be.
        why: String,
    },
}

impl Profile {
    /// The names of the built-in profiles.
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTINS.iter().map(|(n, _)| *n).collect()
    }

    /// The built-in profiles as `(name, JSON text)`, the text exactly as
    /// compiled in (`celkit --version --format json` hashes it).
    pub fn builtin_sources() -> &'static [(&'static str, &'static str)] {
        BUILTINS
    }

    /// A built-in profile by name.
    pub fn builtin(name: &str) -> Option<Profile> {
        let (_, text) = BUILTINS.iter().find(|(n, _)| *n == name)?;
        Some(Profile::from_json(text, name).expect("built-in profiles are valid"))
    }

    /// The default profile, `ggxrd`.
    pub fn ggxrd() -> Profile {
        Profile::builtin("ggxrd").expect("ggxrd is built in")
    }

    /// `--profile NAME|FILE`: a built-in name, else a JSON file.
    pub fn resolve(name_or_path: &str) -> Result<Profile, ProfileError> {
        if let Some(p) = Profile::builtin(name_or_path) {
            return Ok(p);
        }
        let path = Path::new(name_or_path);
        if !path.exists() {
            return Err(ProfileError::NotFound(name_or_path.to_string()));
        }
        let text = std::fs::read_to_string(path).map_err(|source| ProfileError::Io {
            path: name_or_path.to_string(),
            source,
        })?;
        Profile::from_json(&text, name_or_path)
    }

    /// Parses and range-checks a profile; `origin` names it in errors.
    pub fn from_json(text: &str, origin: &str) -> Result<Profile, ProfileError> {
        let profile: Profile = serde_json::from_str(text).map_err(|e| ProfileError::Parse {
            path: origin.to_string(),
            message: e.to_string(),
        })?;
        profile.validate(origin)?;
        Ok(profile)
    }

    fn validate(&self, origin: &str) -> Result<(), ProfileError> {
        let range_error = |key: String, value: String, why: String| ProfileError::Range {
            path: origin.to_string(),
            key,
            value,
            why,
        };
        for (key, value, range) in self.ranges() {
            if !range.contains(value) {
                return Err(range_error(key, value.to_string(), range.to_string()));
            }
        }
        let mut channels: Vec<_> = self
            .vertex_color
            .controls()
            .iter()
            .map(|(_, c)| c.channel)
            .collect();
        channels.sort_by_key(|c| c.index());
        channels.dedup();
        if channels.len() != 4 {
            return Err(range_error(
                "vertex_color".into(),
                "…".into(),
                "each control needs its own channel".into(),
            ));
        }
        if let Some(&r) = self
            .target
            .resolution
            .iter()
            .find(|&&r| r == 0 || r > MAX_RESOLUTION)
        {
            return Err(range_error(
                "target.resolution".into(),
                format!("{:?}", self.target.resolution),
                format!("must be two sizes from 1 to {MAX_RESOLUTION} pixels ({r} is not)"),
            ));
        }
        if let (Some(min), Some(max)) = (self.outline.min_px, self.outline.max_px) {
            if min > max {
                return Err(range_error(
                    "outline.min_px".into(),
                    min.to_string(),
                    "must not be above outline.max_px".into(),
                ));
            }
        }
        if self.lines.texcoord > MAX_TEXCOORD {
            return Err(range_error(
                "lines.texcoord".into(),
                self.lines.texcoord.to_string(),
                format!("must be a UV set from 0 to {MAX_TEXCOORD}"),
            ));
        }
        if self.target.distances.is_empty() || self.target.distances.len() > MAX_DISTANCES {
            return Err(range_error(
                "target.distances".into(),
                format!("{} distances", self.target.distances.len()),
                format!("must list 1 to {MAX_DISTANCES} distances"),
            ));
        }
        Ok(())
    }

    /// Every number of the profile with its key and the range it must lie
    /// in: what each means physically bounds it (a fraction, an angle, a
    /// length in metres on a model, a distance to the camera).
    fn ranges(&self) -> Vec<(String, f32, Range)> {
        let mut ranges: Vec<(String, f32, Range)> = self
            .vertex_color
            .controls()
            .iter()
            .map(|(name, control)| {
                (
                    format!("vertex_color.{name}.standard"),
                    control.standard,
                    Range::UNIT,
                )
            })
            .collect();
        let fixed = [
            // The G weight of the additive shade term: a mix factor.
            ("shade.k_g", self.shade.k_g, Range::closed(0.0, 16.0)),
            // Blinn-Phong exponent.
            (
                "shade.shininess",
                self.shade.shininess,
                Range::above(0.0, 4096.0),
            ),
            // Outline width in world units (metres) at d_ref: at most a metre.
            ("outline.width", self.outline.width, Range::above(0.0, 1.0)),
            // Reference camera distance, metres.
            (
                "outline.d_ref",
                self.outline.d_ref,
                Range::above(0.0, 10_000.0),
            ),
            (
                "outline.fov_ref_deg",
                self.outline.fov_ref_deg,
                Range::FIELD_OF_VIEW,
            ),
            // Hull push-back in view space, metres.
            (
                "outline.z_max",
                self.outline.z_max,
                Range::closed(0.0, 10.0),
            ),
            ("target.fov_deg", self.target.fov_deg, Range::FIELD_OF_VIEW),
            // Thinnest outline, pixels: at most the largest frame.
            (
                "target.min_outline_pixels",
                self.target.min_outline_pixels,
                Range::above(0.0, MAX_RESOLUTION as f32),
            ),
            // A fraction of the mesh's bounding-box diagonal.
            (
                "tolerances.seam_position",
                self.tolerances.seam_position,
                Range::above(0.0, 1.0),
            ),
            // Differences of [0, 1] vertex-colour values.
            (
                "tolerances.seam_value",
                self.tolerances.seam_value,
                Range::UNIT,
            ),
            // A change of A per unit of length (a target pixel or a world unit).
            (
                "tolerances.thickness_jump",
                self.tolerances.thickness_jump,
                Range::above(0.0, 1e6),
            ),
            // An angle between two normals.
            (
                "tolerances.hull_crack_angle_deg",
                self.tolerances.hull_crack_angle_deg,
                Range::above(0.0, 180.0),
            ),
        ];
        ranges.extend(fixed.into_iter().map(|(k, v, r)| (k.to_string(), v, r)));
        // The optional pixel clamp of the outline width, pixels.
        let clamp = [
            ("outline.min_px", self.outline.min_px),
            ("outline.max_px", self.outline.max_px),
        ];
        for (key, value) in clamp {
            if let Some(v) = value {
                ranges.push((key.to_string(), v, Range::above(0.0, MAX_RESOLUTION as f32)));
            }
        }
        for (i, &d) in self.target.distances.iter().enumerate() {
            // Camera distances in metres.
            ranges.push((
                format!("target.distances[{i}]"),
                d,
                Range::above(0.0, 10_000.0),
            ));
        }
        ranges
    }
}

/// Largest `target.resolution` side, and largest outline in pixels.
const MAX_RESOLUTION: u32 = 65536;
/// Highest UV set the loader keeps (`TEXCOORD_31`).
const MAX_TEXCOORD: u32 = 31;
/// Most target distances.
const MAX_DISTANCES: usize = 64;

/// A closed range `[min, max]`, or with `open_min` the half-open `(min, max]`.
#[derive(Debug, Clone, Copy)]
struct Range {
    min: f32,
    max: f32,
    open_min: bool,
}

impl Range {
    const UNIT: Range = Range::closed(0.0, 1.0);
    /// A field of view: (0, 179] degrees.
    const FIELD_OF_VIEW: Range = Range::above(0.0, 179.0);

    const fn closed(min: f32, max: f32) -> Range {
        Range {
            min,
            max,
            open_min: false,
        }
    }

    const fn above(min: f32, max: f32) -> Range {
        Range {
            min,
            max,
            open_min: true,
        }
    }

    fn contains(&self, v: f32) -> bool {
        let above = if self.open_min {
            v > self.min
        } else {
            v >= self.min
        };
        v.is_finite() && above && v <= self.max
    }
}

impl std::fmt::Display for Range {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let open = if self.open_min { '(' } else { '[' };
        write!(f, "must be a number in {open}{}, {}]", self.min, self.max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_load() {
        for name in Profile::builtin_names() {
            assert_eq!(Profile::builtin(name).unwrap().name, name);
        }
        assert!(Profile::builtin("nope").is_none());
    }

    #[test]
    fn unknown_key_is_an_error_naming_it() {
        let mut v: serde_json::Value = serde_json::from_str(BUILTINS[0].1).unwrap();
        v["outline"]["widht"] = 1.0.into();
        let e = Profile::from_json(&v.to_string(), "p.json")
            .unwrap_err()
            .to_string();
        assert!(e.contains("widht"), "{e}");
        assert!(e.starts_with("p.json"), "{e}");
    }

    #[test]
    fn out_of_range_is_an_error_naming_the_key() {
        let mut v: serde_json::Value = serde_json::from_str(BUILTINS[0].1).unwrap();
        v["vertex_color"]["outline_thickness"]["standard"] = 1.5.into();
        let e = Profile::from_json(&v.to_string(), "p.json")
            .unwrap_err()
            .to_string();
        assert!(e.contains("vertex_color.outline_thickness.standard"), "{e}");
        let mut v: serde_json::Value = serde_json::from_str(BUILTINS[0].1).unwrap();
        v["outline"]["width"] = (-1.0).into();
        let e = Profile::from_json(&v.to_string(), "p.json")
            .unwrap_err()
            .to_string();
        assert!(e.contains("outline.width"), "{e}");
    }

    #[test]
    fn every_number_has_a_physical_range() {
        // Values a hostile or careless profile once got through.
        let cases: [(&str, &str, serde_json::Value); 8] = [
            ("tolerances", "hull_crack_angle_deg", 4194304.0.into()),
            ("outline", "width", 2147483648.0.into()),
            ("tolerances", "seam_position", 2147483648.0.into()),
            ("outline", "z_max", 1e30.into()),
            ("shade", "k_g", 1e9.into()),
            ("target", "fov_deg", 179.5.into()),
            ("lines", "texcoord", 4000000000u64.into()),
            ("target", "distances", serde_json::json!([])),
        ];
        for (section, key, value) in cases {
            let mut v: serde_json::Value = serde_json::from_str(BUILTINS[0].1).unwrap();
            v[section][key] = value.clone();
            let e = Profile::from_json(&v.to_string(), "p.json")
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(&format!("`{section}.{key}`")),
                "{section}.{key} = {value}: {e}"
            );
        }
        let mut v: serde_json::Value = serde_json::from_str(BUILTINS[0].1).unwrap();
        v["target"]["distances"] = serde_json::json!([1.0, 1e9]);
        let e = Profile::from_json(&v.to_string(), "p.json")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`target.distances[1]` = 1000000000: must be a number in (0, 10000]"),
            "{e}"
        );
    }

    #[test]
    fn the_pixel_clamp_is_off_by_default_and_range_checked() {
        assert_eq!(Profile::ggxrd().outline.min_px, None);
        assert_eq!(Profile::ggxrd().outline.max_px, None);
        let with = |min: serde_json::Value, max: serde_json::Value| {
            let mut v: serde_json::Value = serde_json::from_str(BUILTINS[0].1).unwrap();
            v["outline"]["min_px"] = min;
            v["outline"]["max_px"] = max;
            Profile::from_json(&v.to_string(), "p.json")
        };
        let p = with(1.5.into(), 6.0.into()).unwrap();
        assert_eq!((p.outline.min_px, p.outline.max_px), (Some(1.5), Some(6.0)));
        for (min, max, key) in [
            (0.0, 6.0, "outline.min_px"),
            (1.0, -2.0, "outline.max_px"),
            (7.0, 6.0, "outline.min_px"),
        ] {
            let e = with(min.into(), max.into()).unwrap_err().to_string();
            assert!(e.starts_with(&format!("p.json: `{key}`")), "{e}");
        }
        // One side alone is fine.
        assert!(with(serde_json::Value::Null, 3.0.into()).is_ok());
    }

    #[test]
    fn missing_file_is_not_found() {
        assert!(matches!(
            Profile::resolve("/no/such/profile.json"),
            Err(ProfileError::NotFound(_))
        ));
    }
}
