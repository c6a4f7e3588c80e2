//! The CSV demonstration format: reader and writer.
//!
//! Layout (see `docs/demonstration-schema.md`):
//!
//! ```text
//! # lrpd-demonstration v1
//! # source: "sim seed 7"
//! t,body_x,body_y,body_yaw,head_yaw,hand_x,hand_y,hand_z,visitor_x,visitor_y,stand_x,stand_y
//! 0.0,1.0,...
//! ```
//!
//! The version line is optional (absent means version 1) but, when present,
//! must be the first line. Other lines starting with `#` are comments; a
//! `# source: "..."` comment (a JSON string) carries the demonstration's
//! source. The header is required, column order is free and extra columns
//! are ignored. An empty cell is a dropout; gaps are filled by
//! [`validate`](super::gaps::validate).

use std::io::{Read, Write};

use super::error::{DemoError, Location, Row};
use super::frame::{Demonstration, SCHEMA_VERSION};
use super::gaps::{validate, RawRow, RawTable, COLUMNS, NUM_COLUMNS};
use super::load::{check_writable, flat_values, LoadOptions};

/// The tag of the version comment line: `# lrpd-demonstration v1`.
pub const VERSION_TAG: &str = "lrpd-demonstration";

/// The prefix of the source comment line: `# source: "..."`.
const SOURCE_TAG: &str = "source:";

/// Reads a CSV demonstration.
///
/// Errors carry line numbers and column names but no path; [`load`](super::load)
/// adds the path.
pub fn read_csv<R: Read>(mut reader: R, options: &LoadOptions) -> Result<Demonstration, DemoError> {
    let mut bytes = Vec::new();
    reader.read_to_end(&mut bytes).map_err(DemoError::io)?;
    let text = decode_utf8(&bytes)?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    // CRLF (Windows, many mocap exporters) and CR-only line ends become LF,
    // so that every line number below counts lines as an editor does.
    let normalized;
    let text = if text.contains('\r') {
        normalized = text.replace("\r\n", "\n").replace('\r', "\n");
        normalized.as_str()
    } else {
        text
    };
    if text.trim().is_empty() {
        return Err(DemoError::Empty {
            loc: Box::new(Location::none()),
        });
    }
    let source = read_leading_comments(text)?;
    let table = read_table(text, source)?;
    validate(table, options.max_gap)
}

/// Strict UTF-8 decoding with the line of the first bad byte.
fn decode_utf8(bytes: &[u8]) -> Result<&str, DemoError> {
    std::str::from_utf8(bytes).map_err(|e| {
        let valid = bytes.get(..e.valid_up_to()).unwrap_or_default();
        let line = 1 + valid.iter().filter(|&&b| b == b'\n').count();
        DemoError::Csv {
            loc: Box::new(Location::at(Row::Line(line))),
            message: format!("invalid UTF-8 at byte {}", e.valid_up_to()),
        }
    })
}

/// Checks the version line and extracts the source comment, if any.
pub(super) fn read_leading_comments(text: &str) -> Result<String, DemoError> {
    let mut source = String::new();
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim();
        let Some(comment) = trimmed.strip_prefix('#') else {
            if trimmed.is_empty() {
                continue;
            }
            break;
        };
        let comment = comment.trim();
        if let Some(rest) = comment.strip_prefix(VERSION_TAG) {
            let found = rest.trim();
            let version = found.strip_prefix('v').and_then(|v| v.parse::<u32>().ok());
            if i != 0 || version != Some(SCHEMA_VERSION) {
                if version == Some(SCHEMA_VERSION) {
                    // A correct version tag that is not on the first line.
                    return Err(DemoError::Csv {
                        loc: Box::new(Location::at(Row::Line(i + 1))),
                        message: format!("the '# {VERSION_TAG} v1' line must be the first line"),
                    });
                }
                return Err(DemoError::UnsupportedVersion {
                    loc: Box::new(Location::at(Row::Line(i + 1))),
                    found: clip(found),
                    supported: SCHEMA_VERSION,
                });
            }
        } else if let Some(rest) = comment.strip_prefix(SOURCE_TAG) {
            let rest = rest.trim();
            source = serde_json::from_str::<String>(rest).map_err(|e| DemoError::Csv {
                loc: Box::new(Location::at(Row::Line(i + 1))),
                message: format!("the source comment must hold a JSON string: {e}"),
            })?;
        }
    }
    Ok(source)
}

/// At most 40 characters of `s`, for echoing file contents in messages.
fn clip(s: &str) -> String {
    match s.char_indices().nth(40) {
        Some((at, _)) => format!("{}...", &s[..at]),
        None => s.to_string(),
    }
}

/// Parses header and data rows into a raw table.
fn read_table(text: &str, source: String) -> Result<RawTable, DemoError> {
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .comment(Some(b'#'))
        .trim(::csv::Trim::All)
        .from_reader(text.as_bytes());
    let mut records = reader.records();

    let Some(header) = records.next() else {
        return Err(DemoError::Empty {
            loc: Box::new(Location::none()),
        });
    };
    let header = header.map_err(csv_error)?;
    let header_line = line_of(&header);
    let mut index = [0usize; NUM_COLUMNS];
    let mut found = [false; NUM_COLUMNS];
    for (i, name) in header.iter().enumerate() {
        if let Some(c) = COLUMNS.iter().position(|&col| col == name) {
            if found[c] {
                return Err(DemoError::DuplicateColumn {
                    loc: Box::new(Location::at(Row::Line(header_line))),
                    column: name.to_string(),
                });
            }
            found[c] = true;
            index[c] = i;
        }
    }
    let missing: Vec<String> = COLUMNS
        .iter()
        .zip(found)
        .filter(|(_, f)| !f)
        .map(|(name, _)| (*name).to_string())
        .collect();
    if !missing.is_empty() {
        return Err(DemoError::MissingColumns {
            loc: Box::new(Location::at(Row::Line(header_line))),
            missing,
        });
    }

    let mut table = RawTable::new(source);
    for record in records {
        let record = record.map_err(csv_error)?;
        let line = line_of(&record);
        if record.len() != header.len() {
            let counts = format!(
                "row has {} fields but the header has {}",
                record.len(),
                header.len()
            );
            // Point at the first field that has no partner: a header column
            // with no value, or a value with no header column.
            let (loc, message) = match header.get(record.len()) {
                Some(name) => (
                    Location::cell(Row::Line(line), name),
                    format!("{counts}: no value from here on"),
                ),
                None => (
                    Location::at(Row::Line(line)),
                    format!(
                        "{counts}: field {} (`{}`) has no header column",
                        header.len() + 1,
                        clip(record.get(header.len()).unwrap_or(""))
                    ),
                ),
            };
            return Err(DemoError::Csv {
                loc: Box::new(loc),
                message,
            });
        }
        let mut values: RawRow = [None; NUM_COLUMNS];
        for (c, value) in values.iter_mut().enumerate() {
            let cell = record.get(index[c]).unwrap_or("");
            *value = parse_cell(cell, Row::Line(line), COLUMNS[c])?;
        }
        table.push(Row::Line(line), values);
    }
    Ok(table)
}

/// The 1-based line a record starts on.
fn line_of(record: &::csv::StringRecord) -> usize {
    record
        .position()
        .map_or(0, |p| usize::try_from(p.line()).unwrap_or(usize::MAX))
}

/// Converts a csv-crate error into a located [`DemoError::Csv`].
fn csv_error(e: ::csv::Error) -> DemoError {
    let line = e
        .position()
        .map(|p| usize::try_from(p.line()).unwrap_or(usize::MAX));
    DemoError::Csv {
        loc: Box::new(Location {
            row: line.map(Row::Line),
            ..Location::none()
        }),
        message: e.to_string(),
    }
}

/// Parses one cell: empty is a dropout, otherwise a finite number.
fn parse_cell(cell: &str, row: Row, column: &str) -> Result<Option<f64>, DemoError> {
    if cell.is_empty() {
        return Ok(None);
    }
    match cell.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(Some(v)),
        Ok(_) => Err(DemoError::NonFinite {
            loc: Box::new(Location::cell(row, column)),
            value: clip(cell),
        }),
        Err(_) => Err(DemoError::NotANumber {
            loc: Box::new(Location::cell(row, column)),
            value: clip(cell),
        }),
    }
}

/// Writes a demonstration as CSV: version line, source comment, header, one
/// line per frame. Numbers use Rust's shortest round-trip formatting, so
/// reading the output back gives bit-identical finite values.
///
/// Refuses (with the same errors as the readers) demonstrations that could
/// not be read back: non-finite values, non-increasing time, fewer than two
/// frames.
pub fn save_csv<W: Write>(demo: &Demonstration, mut writer: W) -> Result<(), DemoError> {
    check_writable(demo)?;
    let mut out = String::new();
    out.push_str(&format!("# {VERSION_TAG} v{SCHEMA_VERSION}\n"));
    let source = serde_json::to_string(&demo.source).map_err(|e| DemoError::Json {
        loc: Box::new(Location::none()),
        message: e.to_string(),
    })?;
    out.push_str(&format!("# {SOURCE_TAG} {source}\n"));
    out.push_str(&COLUMNS.join(","));
    out.push('\n');
    for frame in &demo.frames {
        let values = flat_values(frame);
        for (c, v) in values.iter().enumerate() {
            if c > 0 {
                out.push(',');
            }
            out.push_str(&format!("{v:?}"));
        }
        out.push('\n');
    }
    writer.write_all(out.as_bytes()).map_err(DemoError::io)?;
    writer.flush().map_err(DemoError::io)
}
