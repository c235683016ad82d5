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
        why: &'static str,
    },
}

impl Profile {
    /// The names of the built-in profiles.
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTINS.iter().map(|(n, _)| *n).collect()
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
        let err = |key: &str, value: f32, why: &'static str| ProfileError::Range {
            path: origin.to_string(),
            key: key.to_string(),
            value: value.to_string(),
            why,
        };
        let unit = "must be a number in [0, 1]";
        let positive = "must be a finite number greater than 0";
        for (name, control) in self.vertex_color.controls() {
            if !(0.0..=1.0).contains(&control.standard) {
                return Err(err(
                    &format!("vertex_color.{name}.standard"),
                    control.standard,
                    unit,
                ));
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
            return Err(ProfileError::Range {
                path: origin.to_string(),
                key: "vertex_color".into(),
                value: "…".into(),
                why: "each control needs its own channel",
            });
        }
        let finite_pos = [
            ("shade.shininess", self.shade.shininess),
            ("outline.width", self.outline.width),
            ("outline.d_ref", self.outline.d_ref),
            ("target.fov_deg", self.target.fov_deg),
            ("target.min_outline_pixels", self.target.min_outline_pixels),
            ("outline.fov_ref_deg", self.outline.fov_ref_deg),
            ("tolerances.seam_position", self.tolerances.seam_position),
            (
                "tolerances.hull_crack_angle_deg",
                self.tolerances.hull_crack_angle_deg,
            ),
        ];
        for (key, value) in finite_pos {
            if !(value.is_finite() && value > 0.0) {
                return Err(err(key, value, positive));
            }
        }
        for (key, value) in [
            ("outline.fov_ref_deg", self.outline.fov_ref_deg),
            ("target.fov_deg", self.target.fov_deg),
        ] {
            if value >= 180.0 {
                return Err(err(key, value, "must be below 180 degrees"));
            }
        }
        let non_negative = [
            ("shade.k_g", self.shade.k_g),
            ("outline.z_max", self.outline.z_max),
            ("tolerances.seam_value", self.tolerances.seam_value),
            ("tolerances.thickness_jump", self.tolerances.thickness_jump),
        ];
        for (key, value) in non_negative {
            if !(value.is_finite() && value >= 0.0) {
                return Err(err(key, value, "must be a finite number of at least 0"));
            }
        }
        if self.target.resolution.contains(&0) || self.target.resolution.iter().any(|&r| r > 65536)
        {
            return Err(ProfileError::Range {
                path: origin.to_string(),
                key: "target.resolution".into(),
                value: format!("{:?}", self.target.resolution),
                why: "must be two sizes from 1 to 65536 pixels",
            });
        }
        let clamp = [
            ("outline.min_px", self.outline.min_px),
            ("outline.max_px", self.outline.max_px),
        ];
        for (key, value) in clamp {
            if let Some(v) = value.filter(|v| !(v.is_finite() && *v > 0.0)) {
                return Err(err(key, v, positive));
            }
        }
        if let (Some(min), Some(max)) = (self.outline.min_px, self.outline.max_px) {
            if min > max {
                return Err(err(
                    "outline.min_px",
                    min,
                    "must not be above outline.max_px",
                ));
            }
        }
        for (i, d) in self.target.distances.iter().enumerate() {
            if !(d.is_finite() && *d > 0.0) {
                return Err(err(&format!("target.distances[{i}]"), *d, positive));
            }
        }
        Ok(())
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
