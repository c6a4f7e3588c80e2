//! Errors raised while reading, validating or writing demonstrations.
//!
//! Every [`DemoError`] says WHAT went wrong and WHERE: the file (when known),
//! the row (1-based line number for CSV, 0-based frame index for JSON and
//! C3D) and the column or entity. Messages follow the compiler convention
//! `file:line: column 'name': message`, for example
//! `demo.csv:14: column 'hand_z': value 'abc' is not a number`.

use std::fmt;
use std::path::{Path, PathBuf};

/// A position inside a demonstration file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Row {
    /// A 1-based line number in a text file (CSV).
    Line(usize),
    /// A 1-based line and column in a text file (JSON syntax errors).
    Text {
        /// 1-based line number.
        line: usize,
        /// 1-based column number.
        column: usize,
    },
    /// A 0-based frame index (JSON `frames[i]`, C3D frame `i` of the file).
    Frame(usize),
}

impl Row {
    /// The row as a stand-alone phrase: `line 14`, `line 3, column 7`, `frame 14`.
    pub fn describe(&self) -> String {
        match self {
            Row::Line(n) => format!("line {n}"),
            Row::Text { line, column } => format!("line {line}, column {column}"),
            Row::Frame(n) => format!("frame {n}"),
        }
    }

    /// An inclusive range of rows of the same kind: `lines 20 to 35`, `frames 3 to 9`.
    pub fn describe_range(&self, last: &Row) -> String {
        match (self, last) {
            (Row::Line(a), Row::Line(b)) => format!("lines {a} to {b}"),
            (Row::Frame(a), Row::Frame(b)) => format!("frames {a} to {b}"),
            (a, b) => format!("{} to {}", a.describe(), b.describe()),
        }
    }
}

impl fmt::Display for Row {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe())
    }
}

/// Where an error happened: file, row and column, each optional.
///
/// Its `Display` renders a prefix ending in `": "` (or nothing when all parts
/// are unknown), so that messages read `demo.csv:14: column 'hand_z': ...`.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Location {
    /// The file, when the input came from a file.
    pub path: Option<PathBuf>,
    /// The row inside the file.
    pub row: Option<Row>,
    /// The column name (`hand_z`), or the entity for C3D data (`hand_x`).
    pub column: Option<String>,
    /// Extra detail on where the column's values come from, e.g. the C3D
    /// markers feeding it (`marker 'LFIN'`).
    pub entity: Option<String>,
}

impl Location {
    /// A location with nothing known yet.
    pub fn none() -> Self {
        Self::default()
    }

    /// A location at a row.
    pub fn at(row: Row) -> Self {
        Self {
            row: Some(row),
            ..Self::default()
        }
    }

    /// A location at a row and column.
    pub fn cell(row: Row, column: impl Into<String>) -> Self {
        Self {
            row: Some(row),
            column: Some(column.into()),
            ..Self::default()
        }
    }

    /// Returns this location with its column set.
    pub fn with_column(mut self, column: impl Into<String>) -> Self {
        self.column = Some(column.into());
        self
    }

    /// Returns this location with its entity detail set (or cleared).
    pub fn with_entity(mut self, entity: Option<String>) -> Self {
        self.entity = entity;
        self
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = self.path.as_ref().map(|p| p.display());
        match (&path, &self.row) {
            (Some(p), Some(Row::Line(n))) => write!(f, "{p}:{n}: ")?,
            (Some(p), Some(Row::Text { line, column })) => write!(f, "{p}:{line}:{column}: ")?,
            (Some(p), Some(Row::Frame(n))) => write!(f, "{p}: frame {n}: ")?,
            (Some(p), None) => write!(f, "{p}: ")?,
            (None, Some(row)) => write!(f, "{row}: ")?,
            (None, None) => {}
        }
        if let Some(column) = &self.column {
            write!(f, "column '{column}'")?;
            if let Some(entity) = &self.entity {
                write!(f, " ({entity})")?;
            }
            f.write_str(": ")?;
        } else if let Some(entity) = &self.entity {
            write!(f, "{entity}: ")?;
        }
        Ok(())
    }
}

/// Joins names as `a, b, c`.
fn join(names: &[String]) -> String {
    names.join(", ")
}

/// ` (previous ...)` phrase for time errors.
fn time_phrase(t: f64, previous_t: f64, previous: &Row) -> String {
    if t == previous_t {
        format!("time {t} repeats the time of {}", previous.describe())
    } else {
        format!(
            "time {t} goes backwards (it is before {previous_t} at {})",
            previous.describe()
        )
    }
}

/// "; did you mean 'x'?" when a suggestion exists.
fn suggestion_phrase(suggestion: &Option<String>) -> String {
    match suggestion {
        Some(s) => format!("; did you mean '{s}'?"),
        None => String::new(),
    }
}

/// Everything that can go wrong reading, validating or writing a demonstration.
#[derive(Debug, thiserror::Error)]
pub enum DemoError {
    /// The file could not be read or written.
    #[error("{loc}I/O error: {source}")]
    Io {
        /// Where.
        loc: Box<Location>,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },

    /// The file has no frames at all.
    #[error("{loc}no frames: the input holds no data rows")]
    Empty {
        /// Where.
        loc: Box<Location>,
    },

    /// The CSV header lacks required columns.
    #[error("{loc}header is missing required columns: {}", join(.missing))]
    MissingColumns {
        /// Where (the header line).
        loc: Box<Location>,
        /// The missing column names, in schema order.
        missing: Vec<String>,
    },

    /// A CSV header names the same column twice.
    #[error("{loc}header names column '{column}' twice")]
    DuplicateColumn {
        /// Where (the header line).
        loc: Box<Location>,
        /// The repeated column name.
        column: String,
    },

    /// Fewer than two frames: a demonstration needs at least two.
    #[error("{loc}only {found} frame; a demonstration needs at least 2 frames")]
    TooFewFrames {
        /// Where.
        loc: Box<Location>,
        /// How many frames were found.
        found: usize,
    },

    /// A cell does not parse as a number.
    #[error("{loc}value '{value}' is not a number")]
    NotANumber {
        /// Where (row and column).
        loc: Box<Location>,
        /// The offending text.
        value: String,
    },

    /// A cell holds NaN or an infinity. (An empty cell is a dropout, a NaN is an error.)
    #[error(
        "{loc}value '{value}' is not finite (NaN and infinities are not allowed; \
         leave the cell empty to mark a dropout)"
    )]
    NonFinite {
        /// Where (row and column).
        loc: Box<Location>,
        /// The offending value as text.
        value: String,
    },

    /// The time stamp is missing: `t` cannot be a dropout.
    #[error("{loc}time is missing (column 't' cannot have dropouts)")]
    MissingTime {
        /// Where (row and column `t`).
        loc: Box<Location>,
    },

    /// Time goes backwards or repeats.
    #[error("{loc}{}", time_phrase(*.t, *.previous_t, .previous_row))]
    TimeNotIncreasing {
        /// Where (the later row, column `t`).
        loc: Box<Location>,
        /// The offending time stamp.
        t: f64,
        /// The earlier row.
        previous_row: Row,
        /// The earlier row's time stamp.
        previous_t: f64,
    },

    /// A run of missing values is longer than allowed.
    #[error(
        "{loc}{length} consecutive missing values ({}) exceed the maximum gap of {max_gap} frames",
        .first.describe_range(.last)
    )]
    GapTooLong {
        /// Where (the first missing row, plus column/entity).
        loc: Box<Location>,
        /// First missing row.
        first: Row,
        /// Last missing row.
        last: Row,
        /// Number of consecutive missing frames.
        length: usize,
        /// The allowed maximum.
        max_gap: usize,
    },

    /// A column has no valid value at all, so nothing can fill its gaps.
    #[error("{loc}every value is missing ({frames} frames)")]
    AllMissing {
        /// Where (column/entity).
        loc: Box<Location>,
        /// Number of frames.
        frames: usize,
    },

    /// The schema version is unknown to this build.
    #[error("{loc}unsupported schema version '{found}' (this build reads version {supported})")]
    UnsupportedVersion {
        /// Where.
        loc: Box<Location>,
        /// The version as written in the file.
        found: String,
        /// The version this build reads.
        supported: u32,
    },

    /// A JSON file is not an LRPD demonstration (its `schema` field is wrong).
    #[error("{loc}not an LRPD demonstration: schema is '{found}', expected 'lrpd-demonstration'")]
    WrongSchema {
        /// Where.
        loc: Box<Location>,
        /// The schema name found.
        found: String,
    },

    /// A marker required by the [`MarkerMap`](crate::demo::MarkerMap) is not in the C3D file.
    #[error(
        "{loc}marker '{marker}' ({role}) not found; available markers: {}{}",
        join(.available),
        suggestion_phrase(.suggestion)
    )]
    MarkerNotFound {
        /// Where.
        loc: Box<Location>,
        /// The missing label.
        marker: String,
        /// What the marker is used for (`body`, `head yaw`, ...).
        role: String,
        /// Labels present in the file.
        available: Vec<String>,
        /// The closest available label by edit distance, if any is close.
        suggestion: Option<String>,
    },

    /// A marker map is unusable (e.g. no body marker listed).
    #[error("{loc}invalid marker map: {message}")]
    InvalidMarkerMap {
        /// Where.
        loc: Box<Location>,
        /// What is wrong.
        message: String,
    },

    /// The JSON text is malformed or does not match the schema.
    #[error("{loc}invalid JSON: {message}")]
    Json {
        /// Where (file, line and column from serde_json).
        loc: Box<Location>,
        /// serde_json's description.
        message: String,
    },

    /// The CSV text is malformed (bad quoting, wrong number of fields, bad UTF-8).
    #[error("{loc}invalid CSV: {message}")]
    Csv {
        /// Where.
        loc: Box<Location>,
        /// What is wrong.
        message: String,
    },

    /// The demonstration parses but is not plausible for the stand
    /// scenario (see [`check_plausible`](super::check_plausible)).
    #[error("{loc}implausible demonstration: {message}")]
    Implausible {
        /// Where.
        loc: Box<Location>,
        /// What is implausible, and the limit.
        message: String,
    },

    /// The C3D file is malformed or unusable.
    #[error("{loc}invalid C3D: {message}")]
    C3d {
        /// Where.
        loc: Box<Location>,
        /// What is wrong.
        message: String,
    },

    /// The file extension is not one of `.csv`, `.json`, `.c3d`.
    #[error("{loc}unsupported file format '{extension}' (expected .csv, .json or .c3d)")]
    UnsupportedFormat {
        /// Where.
        loc: Box<Location>,
        /// The extension found (empty when there is none).
        extension: String,
    },
}

impl DemoError {
    /// The location of the error.
    pub fn location(&self) -> &Location {
        match self {
            DemoError::Io { loc, .. }
            | DemoError::Empty { loc }
            | DemoError::MissingColumns { loc, .. }
            | DemoError::DuplicateColumn { loc, .. }
            | DemoError::TooFewFrames { loc, .. }
            | DemoError::NotANumber { loc, .. }
            | DemoError::NonFinite { loc, .. }
            | DemoError::MissingTime { loc }
            | DemoError::TimeNotIncreasing { loc, .. }
            | DemoError::GapTooLong { loc, .. }
            | DemoError::AllMissing { loc, .. }
            | DemoError::UnsupportedVersion { loc, .. }
            | DemoError::WrongSchema { loc, .. }
            | DemoError::MarkerNotFound { loc, .. }
            | DemoError::InvalidMarkerMap { loc, .. }
            | DemoError::Json { loc, .. }
            | DemoError::Csv { loc, .. }
            | DemoError::C3d { loc, .. }
            | DemoError::Implausible { loc, .. }
            | DemoError::UnsupportedFormat { loc, .. } => loc,
        }
    }

    fn location_mut(&mut self) -> &mut Location {
        match self {
            DemoError::Io { loc, .. }
            | DemoError::Empty { loc }
            | DemoError::MissingColumns { loc, .. }
            | DemoError::DuplicateColumn { loc, .. }
            | DemoError::TooFewFrames { loc, .. }
            | DemoError::NotANumber { loc, .. }
            | DemoError::NonFinite { loc, .. }
            | DemoError::MissingTime { loc }
            | DemoError::TimeNotIncreasing { loc, .. }
            | DemoError::GapTooLong { loc, .. }
            | DemoError::AllMissing { loc, .. }
            | DemoError::UnsupportedVersion { loc, .. }
            | DemoError::WrongSchema { loc, .. }
            | DemoError::MarkerNotFound { loc, .. }
            | DemoError::InvalidMarkerMap { loc, .. }
            | DemoError::Json { loc, .. }
            | DemoError::Csv { loc, .. }
            | DemoError::C3d { loc, .. }
            | DemoError::Implausible { loc, .. }
            | DemoError::UnsupportedFormat { loc, .. } => loc,
        }
    }

    /// Attaches the file path (keeps an already-set path).
    pub fn with_path(mut self, path: &Path) -> Self {
        let loc = self.location_mut();
        if loc.path.is_none() {
            loc.path = Some(path.to_path_buf());
        }
        self
    }

    /// An I/O error without location.
    pub(crate) fn io(source: std::io::Error) -> Self {
        DemoError::Io {
            loc: Box::new(Location::none()),
            source,
        }
    }
}
