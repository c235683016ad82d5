//! What a report's pointers and channel letters are called, for people: the
//! names of the meshes, materials and textures a pointer reaches, and the
//! control each `COLOR_0` channel holds under the checker's profile. The
//! checkers fill it from their scene and profile; the human and HTML
//! renderers read it. It is not part of the JSON: a pipeline has the
//! pointers.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// Names of the objects a report's pointers reach, and of its channels.
///
/// ```
/// let objects = [("/meshes/0".to_string(), "head".to_string())].into();
/// let names = cel_report::Names::new(objects, [('R', "shadow_offset")]);
/// assert_eq!(names.object("/meshes/0"), Some("head"));
/// assert_eq!(names.channel("R"), "R (shadow offset)");
/// assert_eq!(names.channel("Q"), "Q");
/// ```
/// Serializable for a cache of reports; the JSON report leaves it out.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Names {
    /// JSON pointer of a named object (`/meshes/0`, `/materials/2`,
    /// `/textures/1`) → its name (`head`, `skin`, `ilm.png`).
    pub objects: BTreeMap<String, String>,
    /// `COLOR_0` channel letter → the control it holds (`R` → `shadow offset`).
    pub channels: BTreeMap<String, String>,
}

impl Names {
    /// The name of the object at `pointer`, if it has one.
    pub fn object(&self, pointer: &str) -> Option<&str> {
        self.objects
            .get(pointer)
            .map(String::as_str)
            .filter(|n| !n.is_empty())
    }

    /// A channel letter with its control, `R (shadow offset)`, or the letter alone.
    pub fn channel(&self, letter: &str) -> String {
        match self.channels.get(letter) {
            Some(control) => format!("{letter} ({control})"),
            None => letter.to_string(),
        }
    }

    /// Names of `objects` (pointer → name) and of the controls in each
    /// channel, given as `(letter, control)` with the control in snake case
    /// as profiles name it (`('R', "shadow_offset")` → `R (shadow offset)`).
    pub fn new<'a>(
        objects: BTreeMap<String, String>,
        controls: impl IntoIterator<Item = (char, &'a str)>,
    ) -> Self {
        Names {
            objects,
            channels: controls
                .into_iter()
                .map(|(letter, control)| (letter.to_string(), control.replace('_', " ")))
                .collect(),
        }
    }
}
