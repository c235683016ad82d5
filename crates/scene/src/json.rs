//! Typed reads from the glTF JSON document, each failure naming the file and
//! the JSON pointer (RFC 6901) of the field that is wrong.

use std::path::Path;

use cel_limits::Meter;
use serde_json::Value;

use crate::SceneError;

/// Reads fields of one document, naming `path` in every error, and charges
/// what they make the loader allocate to the load's memory budget.
#[derive(Clone, Copy)]
pub(crate) struct Fields<'a> {
    /// The file the document came from.
    pub path: &'a Path,
    /// The load's memory tally.
    pub meter: &'a Meter,
}

impl<'a> Fields<'a> {
    /// Charges `count` items of `size` bytes, about to be allocated for
    /// what is at `pointer`, to the memory budget.
    pub fn charge(&self, pointer: &str, count: u64, size: u64) -> Result<(), SceneError> {
        self.meter
            .charge_items(count, size, || "reading it".to_string())
            .map_err(|source| SceneError::OverBudget {
                path: self.path.to_path_buf(),
                pointer: pointer.to_string(),
                source,
            })
    }

    /// An [`SceneError::Invalid`] at `pointer`.
    pub fn invalid(&self, pointer: impl Into<String>, reason: impl Into<String>) -> SceneError {
        SceneError::Invalid {
            path: self.path.to_path_buf(),
            pointer: pointer.into(),
            reason: reason.into(),
        }
    }

    /// A [`SceneError::OutsideRoot`]: `uri`, at `pointer`, resolves outside `root`.
    pub fn outside_root(
        &self,
        pointer: impl Into<String>,
        uri: &str,
        root: &crate::AssetRoot,
    ) -> SceneError {
        SceneError::OutsideRoot {
            path: self.path.to_path_buf(),
            pointer: pointer.into(),
            uri: uri.to_string(),
            root: root.dir().to_path_buf(),
        }
    }

    /// Array `key` of `obj` (at `at`); missing is empty.
    pub fn list<'v>(&self, obj: &'v Value, key: &str, at: &str) -> Result<&'v [Value], SceneError> {
        match obj.get(key) {
            None | Some(Value::Null) => Ok(&[]),
            Some(Value::Array(items)) => Ok(items),
            Some(_) => Err(self.invalid(format!("{at}/{key}"), "must be an array")),
        }
    }

    /// Non-negative integer `key` of `obj`, `None` when absent.
    pub fn opt_u64(&self, obj: &Value, key: &str, at: &str) -> Result<Option<u64>, SceneError> {
        match obj.get(key) {
            None | Some(Value::Null) => Ok(None),
            Some(v) => v.as_u64().map(Some).ok_or_else(|| {
                self.invalid(
                    format!("{at}/{key}"),
                    format!("must be a non-negative integer, found {v}"),
                )
            }),
        }
    }

    /// Required non-negative integer `key`.
    pub fn u64(&self, obj: &Value, key: &str, at: &str) -> Result<u64, SceneError> {
        self.opt_u64(obj, key, at)?
            .ok_or_else(|| self.invalid(format!("{at}/{key}"), "required field is missing"))
    }

    /// Optional index `key` that must be below `len` (the size of the array it indexes).
    pub fn opt_index(
        &self,
        obj: &Value,
        key: &str,
        at: &str,
        len: usize,
        what: &str,
    ) -> Result<Option<usize>, SceneError> {
        match self.opt_u64(obj, key, at)? {
            None => Ok(None),
            Some(i) if (i as u128) < len as u128 => Ok(Some(i as usize)),
            Some(i) => Err(self.invalid(
                format!("{at}/{key}"),
                format!("{what} index {i} does not exist (the file has {len})"),
            )),
        }
    }

    /// Required index `key` below `len`.
    pub fn index(
        &self,
        obj: &Value,
        key: &str,
        at: &str,
        len: usize,
        what: &str,
    ) -> Result<usize, SceneError> {
        self.opt_index(obj, key, at, len, what)?
            .ok_or_else(|| self.invalid(format!("{at}/{key}"), "required field is missing"))
    }

    /// Optional string `key`.
    pub fn opt_str<'v>(
        &self,
        obj: &'v Value,
        key: &str,
        at: &str,
    ) -> Result<Option<&'v str>, SceneError> {
        match obj.get(key) {
            None | Some(Value::Null) => Ok(None),
            Some(Value::String(s)) => Ok(Some(s)),
            Some(_) => Err(self.invalid(format!("{at}/{key}"), "must be a string")),
        }
    }

    /// Optional array of `N` numbers `key` (matrix, TRS, colour factors).
    pub fn opt_floats<const N: usize>(
        &self,
        obj: &Value,
        key: &str,
        at: &str,
    ) -> Result<Option<[f32; N]>, SceneError> {
        let Some(v) = obj.get(key) else {
            return Ok(None);
        };
        let bad = || {
            self.invalid(
                format!("{at}/{key}"),
                format!("must be an array of {N} numbers"),
            )
        };
        let items = v.as_array().ok_or_else(bad)?;
        if items.len() != N {
            return Err(bad());
        }
        let mut out = [0.0f32; N];
        for (o, item) in out.iter_mut().zip(items) {
            *o = item.as_f64().ok_or_else(bad)? as f32;
        }
        Ok(Some(out))
    }
}

/// A tally no charge passes, for reads that allocate nothing sized by the
/// file (the writer's URI rebasing).
static UNCHARGED: Meter = Meter::new(cel_limits::MemoryBudget::bytes(u64::MAX));

impl<'a> Fields<'a> {
    /// Fields of the document at `path` whose reads are not charged.
    pub fn uncharged(path: &'a Path) -> Fields<'a> {
        Fields {
            path,
            meter: &UNCHARGED,
        }
    }
}

#[cfg(test)]
impl Fields<'static> {
    /// Fields of a document read from `path` (named in errors only),
    /// not charged.
    pub fn for_tests(path: &'static str) -> Fields<'static> {
        Fields::uncharged(Path::new(path))
    }
}

/// Escapes one RFC 6901 reference token (`~` → `~0`, `/` → `~1`).
pub(crate) fn escape_token(token: &str) -> String {
    token.replace('~', "~0").replace('/', "~1")
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn errors_name_the_pointer() {
        let f = Fields::for_tests("a.gltf");
        let doc = json!({"count": -1, "mesh": 3});
        let e = f
            .u64(&doc, "count", "/accessors/2")
            .unwrap_err()
            .to_string();
        assert!(e.contains("a.gltf: /accessors/2/count"), "{e}");
        let e = f
            .opt_index(&doc, "mesh", "/nodes/0", 2, "mesh")
            .unwrap_err()
            .to_string();
        assert!(e.contains("mesh index 3 does not exist"), "{e}");
    }

    #[test]
    fn tokens_are_escaped() {
        assert_eq!(escape_token("a/b~c"), "a~1b~0c");
    }
}
