//! The crate's error types. Every error on input data names the file, and the
//! row and column where it applies; nothing in this crate panics on bad input.

use std::io;

use thiserror::Error;

/// A configuration value (world, body, visitor, noise, ...) that cannot be used.
#[derive(Debug, Error)]
pub enum ConfigError {
    /// A field is out of its valid range.
    #[error("invalid `{field}`: {reason}")]
    Invalid {
        /// The field's name.
        field: String,
        /// Why it is rejected.
        reason: String,
    },
    /// A JSON configuration does not parse.
    #[error("JSON configuration, line {line}, column {column}: {message}")]
    Json {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The parser's message.
        message: String,
    },
}

/// A recorded visitor track (a `t,x,y` CSV or an ETH/UCY file) that cannot be
/// read. Rows are 1-based line numbers in the file (the header is line 1 of a
/// CSV); columns are 1-based field positions.
#[derive(Debug, Error)]
pub enum TrackError {
    /// The file cannot be opened or read.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The underlying error.
        #[source]
        source: io::Error,
    },
    /// The CSV header lacks a required column.
    #[error("{file}, row 1: the header has no column `{column}` (expected `t,x,y`)")]
    MissingColumn {
        /// The file.
        file: String,
        /// The missing column's name.
        column: &'static str,
    },
    /// The file is not well-formed CSV at this row.
    #[error("{file}, row {row}: {message}")]
    Malformed {
        /// The file.
        file: String,
        /// 1-based line.
        row: u64,
        /// What is wrong.
        message: String,
    },
    /// A row has the wrong number of fields.
    #[error("{file}, row {row}: expected {expected} fields, found {found}")]
    FieldCount {
        /// The file.
        file: String,
        /// 1-based line.
        row: u64,
        /// How many fields a row must have.
        expected: usize,
        /// How many this row has.
        found: usize,
    },
    /// A cell is not a number.
    #[error("{file}, row {row}, column {column} (`{name}`): `{value}` is not a number")]
    Parse {
        /// The file.
        file: String,
        /// 1-based line.
        row: u64,
        /// 1-based column.
        column: usize,
        /// The column's name.
        name: String,
        /// The offending text.
        value: String,
    },
    /// A cell is NaN or infinite, or an id/frame is not an integer.
    #[error("{file}, row {row}, column {column} (`{name}`): {reason}")]
    BadValue {
        /// The file.
        file: String,
        /// 1-based line.
        row: u64,
        /// 1-based column.
        column: usize,
        /// The column's name.
        name: String,
        /// Why the value is rejected.
        reason: String,
    },
    /// Time stamps do not strictly increase.
    #[error(
        "{file}, row {row}, column {column} (`{name}`): time {t} does not come after {previous}"
    )]
    NotIncreasing {
        /// The file.
        file: String,
        /// 1-based line.
        row: u64,
        /// 1-based column of the time (or frame) field.
        column: usize,
        /// The column's name.
        name: String,
        /// This row's time.
        t: f64,
        /// The previous row's time.
        previous: f64,
    },
    /// Fewer than two samples: nothing to interpolate.
    #[error("{file}: a track needs at least 2 samples, found {samples}")]
    TooShort {
        /// The file.
        file: String,
        /// How many samples there are.
        samples: usize,
    },
    /// The requested pedestrian is not in the file.
    #[error("{file}: no pedestrian with id {id}")]
    UnknownPedestrian {
        /// The file.
        file: String,
        /// The requested id.
        id: u32,
    },
    /// No pedestrian of the file satisfies the length criteria.
    #[error("{file}: no pedestrian lasts {min_duration} s and walks {min_path_length} m")]
    NoLongPedestrian {
        /// The file.
        file: String,
        /// Required duration, seconds.
        min_duration: f64,
        /// Required path length, metres.
        min_path_length: f64,
    },
}

/// Writing a recording (CSV) failed.
#[derive(Debug, Error)]
pub enum OutputError {
    /// The file cannot be created or written.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The underlying error.
        #[source]
        source: io::Error,
    },
    /// The CSV writer failed.
    #[error("{file}: {message}")]
    Csv {
        /// The file.
        file: String,
        /// The writer's message.
        message: String,
    },
}

/// Drawing a figure failed.
#[derive(Debug, Error)]
pub enum PlotError {
    /// There is nothing to draw.
    #[error("{file}: nothing to plot ({what})")]
    Empty {
        /// The output file.
        file: String,
        /// What is missing.
        what: String,
    },
    /// The plotting backend failed.
    #[error("{file}: drawing failed: {message}")]
    Draw {
        /// The output file.
        file: String,
        /// The backend's message.
        message: String,
    },
    /// The embedded font could not be loaded.
    #[error("the embedded DejaVu Sans font is not a valid font")]
    Font,
}
