//! The suite's CSV files: the columns of each kind, declared once, and the
//! one writer, which puts a `schemaVersion` column first (the version of
//! celkit's machine output, `cel_report::SCHEMA_VERSION`). A column rather
//! than a `# schemaVersion` comment line: spreadsheets, pandas and R read
//! an extra column, and many readers take a comment line for a row.
//! `schemas/bench-csv.schema.json` describes a row of each kind (cells read
//! as numbers where the column is numeric, an empty cell as null); a test
//! holds the two lists together.

use std::path::Path;

use anyhow::{bail, Context, Result};

/// One kind of CSV file: its name in `schemas/bench-csv.schema.json` and
/// its columns after `schemaVersion`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Kind {
    /// The kind's `$defs` entry in the schema.
    pub name: &'static str,
    /// The columns the writers give, in order.
    pub columns: &'static [&'static str],
}

/// `accuracy/{outlines,supersampling,lines}.csv`: error against cost.
pub const ACCURACY: Kind = Kind {
    name: "accuracy",
    columns: &[
        "scene", "setting", "method", "metric", "value", "value_lo", "value_hi", "ms", "ms_lo",
        "ms_hi", "bytes", "label",
    ],
};

/// `lines/{lines,sizes,minification}.csv`: line methods by texture size and minification.
pub const LINES: Kind = Kind {
    name: "lines",
    columns: &[
        "experiment",
        "method",
        "texture_size",
        "texture_kib",
        "px_per_texel",
        "staircase_px",
        "width_error_px",
        "width_variation_px",
        "flicker_px",
        "render_ms",
    ],
};

/// `load.csv`: load throughput and peak memory.
pub const LOAD: Kind = Kind {
    name: "load",
    columns: &[
        "vertices",
        "method",
        "buffer_mb",
        "median_ms",
        "mb_per_s",
        "peak_mb",
        "peak_added_mb",
        "peak_added_over_buffer",
    ],
};

/// `lint.csv`: celkit lint against the validator.
pub const LINT: Kind = Kind {
    name: "lint",
    columns: &[
        "vertices", "method", "wall_ms", "cpu_ms", "peak_mib", "file_mib", "note",
    ],
};

/// `render.csv`: preview frame times.
pub const RENDER: Kind = Kind {
    name: "render",
    columns: &[
        "method",
        "model",
        "outline",
        "series",
        "threads",
        "size",
        "samples_per_pixel",
        "triangles",
        "ms",
        "ms_min",
        "ms_max",
        "cpu_ms",
        "triangles_per_s",
        "samples_per_s",
        "process_ms",
        "peak_mb",
        "x",
    ],
};

/// `render_memory.csv`: whole renders' time and peak memory.
pub const RENDER_MEMORY: Kind = Kind {
    name: "render_memory",
    columns: &[
        "model",
        "size",
        "samples_per_pixel",
        "process_ms",
        "peak_mb",
    ],
};

/// `render_agreement.csv`: the preview against the llvmpipe peer, pixel by pixel.
pub const RENDER_AGREEMENT: Kind = Kind {
    name: "render_agreement",
    columns: &[
        "pixels",
        "silhouette_iou",
        "lit_agreement",
        "disagreeing_pixels",
    ],
};

/// `pack_speed.csv`: packing against ImageMagick.
pub const PACK_SPEED: Kind = Kind {
    name: "pack_speed",
    columns: &["method", "size", "ms", "ratio_vs_imagemagick"],
};

/// `pack_compression.csv`: encode time and size per compression level.
pub const PACK_COMPRESSION: Kind = Kind {
    name: "pack_compression",
    columns: &["level", "size", "encode_ms", "bytes"],
};

/// Every kind (the writers name theirs; the test checks them all).
#[cfg(test)]
const ALL: &[Kind] = &[
    ACCURACY,
    LINES,
    LOAD,
    LINT,
    RENDER,
    RENDER_MEMORY,
    RENDER_AGREEMENT,
    PACK_SPEED,
    PACK_COMPRESSION,
];

impl Kind {
    /// The header line the rows are written under (without `schemaVersion`).
    pub fn header(&self) -> String {
        format!("{}\n", self.columns.join(","))
    }
}

/// Writes `text` (the [`Kind::header`] of `kind`, then its rows) to `path`,
/// with the `schemaVersion` column first.
pub fn write(path: &Path, kind: &Kind, text: &str) -> Result<()> {
    let mut lines = text.lines();
    if lines.next() != Some(kind.header().trim_end()) {
        bail!(
            "{}: the CSV does not start with the {} header",
            path.display(),
            kind.name
        );
    }
    let version = cel_report::SCHEMA_VERSION;
    let mut out = format!("schemaVersion,{}", kind.header());
    for line in lines.filter(|l| !l.is_empty()) {
        out.push_str(&format!("{version},{line}\n"));
    }
    std::fs::write(path, out).with_context(|| format!("{}: cannot write", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_version_column_comes_first_on_every_row() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        let text = format!("{}a,1,2,3\n", PACK_SPEED.header());
        assert!(write(&path, &PACK_SPEED, "method,size\na,1\n").is_err());
        write(&path, &PACK_SPEED, &text).unwrap();
        let written = std::fs::read_to_string(&path).unwrap();
        let version = cel_report::SCHEMA_VERSION;
        assert_eq!(
            written,
            format!("schemaVersion,method,size,ms,ratio_vs_imagemagick\n{version},a,1,2,3\n")
        );
        let (header, rows) = crate::chart::read_csv(&path).unwrap();
        assert_eq!(header[1], "method");
        assert_eq!(rows[0][1], "a");
    }

    #[test]
    fn every_kind_is_in_the_schema_with_its_columns_in_order() {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../schemas/bench-csv.schema.json");
        let schema: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let defs = schema["$defs"].as_object().unwrap();
        assert_eq!(defs.len(), ALL.len(), "one $defs entry per kind");
        for kind in ALL {
            let def = &defs[kind.name];
            let mut columns = vec!["schemaVersion"];
            columns.extend(kind.columns);
            assert_eq!(def["required"], serde_json::json!(columns), "{}", kind.name);
            assert_eq!(def["additionalProperties"], false, "{}", kind.name);
        }
    }
}
