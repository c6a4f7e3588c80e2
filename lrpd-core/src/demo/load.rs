//! Loading demonstrations from files by extension, the [`LoadOptions`], and
//! writer-side checks shared by the CSV and JSON writers.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::csv::read_csv;
use super::error::{DemoError, Location, Row};
use super::frame::{Demonstration, Frame};
use super::gaps::{validate, RawTable, DEFAULT_MAX_GAP};
use super::json::read_json;
use super::marker_map::{read_c3d, MarkerMap};

/// Options of every reader.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LoadOptions {
    /// Longest run of consecutive missing values (frames) that is filled
    /// in; a longer run is an error. Default [`DEFAULT_MAX_GAP`] (10).
    pub max_gap: usize,
    /// How C3D marker labels map to entities (ignored for CSV and JSON).
    pub markers: MarkerMap,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            max_gap: DEFAULT_MAX_GAP,
            markers: MarkerMap::default(),
        }
    }
}

/// The file formats [`load`] understands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `.csv`
    Csv,
    /// `.json`
    Json,
    /// `.c3d`
    C3d,
}

impl Format {
    /// The format of a path from its extension (case-insensitive).
    pub fn from_path(path: &Path) -> Result<Format, DemoError> {
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        match extension.as_str() {
            "csv" => Ok(Format::Csv),
            "json" => Ok(Format::Json),
            "c3d" => Ok(Format::C3d),
            _ => Err(DemoError::UnsupportedFormat {
                loc: Box::new(Location {
                    path: Some(path.to_path_buf()),
                    ..Location::none()
                }),
                extension,
            }),
        }
    }
}

/// Loads a demonstration, choosing the reader from the extension (`.csv`,
/// `.json`, `.c3d`, case-insensitive). Errors carry the path. When the file
/// names no source, the demonstration's `source` is the path.
///
/// Only regular files are read (a device such as `/dev/zero` never ends),
/// and at most [`MAX_FILE_BYTES`]; [`load_bytes`] takes bytes read by the
/// caller under its own limit.
pub fn load(path: impl AsRef<Path>, options: &LoadOptions) -> Result<Demonstration, DemoError> {
    let path = path.as_ref();
    let format = Format::from_path(path)?;
    let io = |e: std::io::Error| DemoError::io(e).with_path(path);
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(io(std::io::Error::other("not a regular file")));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(io(std::io::Error::other(format!(
            "larger than {MAX_FILE_BYTES} bytes"
        ))));
    }
    let bytes = std::fs::read(path).map_err(io)?;
    load_bytes(path, format, &bytes, options)
}

/// The largest file [`load`] reads, bytes (256 MiB).
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// Reads a demonstration from the bytes of the file `path` in `format`.
/// Errors carry the path; when the file names no source, the
/// demonstration's `source` is the path.
pub fn load_bytes(
    path: &Path,
    format: Format,
    bytes: &[u8],
    options: &LoadOptions,
) -> Result<Demonstration, DemoError> {
    let demo = match format {
        Format::Csv => read_csv(bytes, options),
        Format::Json => read_json(bytes, options),
        Format::C3d => read_c3d(bytes, options),
    };
    let mut demo = demo.map_err(|e| e.with_path(path))?;
    if demo.source.is_empty() {
        demo.source = path.display().to_string();
    }
    Ok(demo)
}

/// A frame's values in [`COLUMNS`](super::gaps::COLUMNS) order.
pub fn flat_values(f: &Frame) -> [f64; 12] {
    [
        f.t,
        f.body.x,
        f.body.y,
        f.body_yaw,
        f.head_yaw,
        f.hand.x,
        f.hand.y,
        f.hand.z,
        f.visitor.x,
        f.visitor.y,
        f.stand.x,
        f.stand.y,
    ]
}

/// Checks that a demonstration could be read back: finite values, strictly
/// increasing time, at least two frames. Rows are frame indices.
pub fn check_writable(demo: &Demonstration) -> Result<(), DemoError> {
    let mut table = RawTable::new(String::new());
    for (i, f) in demo.frames.iter().enumerate() {
        table.push(Row::Frame(i), flat_values(f).map(Some));
    }
    validate(table, 0).map(|_| ())
}
