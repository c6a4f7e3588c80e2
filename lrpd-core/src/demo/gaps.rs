//! Shared validation of every reader: a raw table of optional values becomes a
//! [`Demonstration`].
//!
//! This module owns the rules that are the same for every file format:
//! values must be finite (a NaN is an error, a missing value is a dropout),
//! `t` must be present and strictly increasing, there must be at least two
//! frames, and dropouts are filled in. A run of at most `max_gap` consecutive
//! missing values in one column is linearly interpolated in time between the
//! valid values around it (yaws along the shortest arc); a run touching the
//! start or end of the recording is filled with the nearest valid value. A
//! longer run is an error naming its first and last row.

use std::f64::consts::{PI, TAU};

use nalgebra::{Point2, Point3};

use super::error::{DemoError, Location, Row};
use super::frame::{Demonstration, Frame, SCHEMA_VERSION};

/// Number of columns of the flat demonstration table.
pub const NUM_COLUMNS: usize = 12;

/// The flat demonstration columns in schema order (CSV header names).
pub const COLUMNS: [&str; NUM_COLUMNS] = [
    "t",
    "body_x",
    "body_y",
    "body_yaw",
    "head_yaw",
    "hand_x",
    "hand_y",
    "hand_z",
    "visitor_x",
    "visitor_y",
    "stand_x",
    "stand_y",
];

/// Index of `t` in [`COLUMNS`].
const T: usize = 0;

/// Whether column `c` of [`COLUMNS`] is an angle (interpolated along the shortest arc).
pub fn is_angle_column(c: usize) -> bool {
    c == 3 || c == 4
}

/// Default maximum number of consecutive missing frames that are interpolated.
pub const DEFAULT_MAX_GAP: usize = 10;

/// One row of raw values in [`COLUMNS`] order; `None` is a dropout.
pub type RawRow = [Option<f64>; NUM_COLUMNS];

/// A demonstration as read from a file, before validation: one optional value
/// per cell, plus where each row came from (for error messages).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RawTable {
    source: String,
    rows: Vec<Row>,
    cells: Vec<RawRow>,
    entities: [Option<String>; NUM_COLUMNS],
}

impl RawTable {
    /// An empty table whose demonstration will carry `source`.
    pub fn new(source: impl Into<String>) -> Self {
        Self {
            source: source.into(),
            ..Self::default()
        }
    }

    /// Appends a row read at `row`.
    pub fn push(&mut self, row: Row, values: RawRow) {
        self.rows.push(row);
        self.cells.push(values);
    }

    /// Sets the entity detail reported in errors about column `column`
    /// (e.g. the C3D markers feeding it). Out-of-range columns are ignored.
    pub fn set_entity(&mut self, column: usize, entity: impl Into<String>) {
        if let Some(slot) = self.entities.get_mut(column) {
            *slot = Some(entity.into());
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Whether the table has no rows.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    fn loc(&self, row: Row, column: usize) -> Location {
        let name = COLUMNS.get(column).copied().unwrap_or("?");
        Location::cell(row, name).with_entity(self.entities.get(column).cloned().flatten())
    }

    fn column_loc(&self, column: usize) -> Location {
        let name = COLUMNS.get(column).copied().unwrap_or("?");
        Location::none()
            .with_column(name)
            .with_entity(self.entities.get(column).cloned().flatten())
    }
}

/// Wraps an angle to (-π, π]. Angles already in range are returned unchanged.
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let r = a.rem_euclid(TAU);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// Formats a non-finite value the way Rust parses it back.
fn show(v: f64) -> String {
    format!("{v}")
}

/// Validates a raw table and fills its gaps (see the module documentation).
///
/// Errors, in the order they are checked: [`DemoError::Empty`];
/// then row by row [`DemoError::NonFinite`], [`DemoError::MissingTime`],
/// [`DemoError::TimeNotIncreasing`]; then [`DemoError::TooFewFrames`];
/// then column by column [`DemoError::AllMissing`] and
/// [`DemoError::GapTooLong`].
pub fn validate(table: RawTable, max_gap: usize) -> Result<Demonstration, DemoError> {
    let n = table.cells.len().min(table.rows.len());
    if n == 0 {
        return Err(DemoError::Empty {
            loc: Box::new(Location::none()),
        });
    }
    let mut times = Vec::with_capacity(n);
    let mut previous: Option<(Row, f64)> = None;
    for (row, cells) in table.rows.iter().zip(&table.cells) {
        for (c, cell) in cells.iter().enumerate() {
            if let Some(v) = cell {
                if !v.is_finite() {
                    return Err(DemoError::NonFinite {
                        loc: Box::new(table.loc(*row, c)),
                        value: show(*v),
                    });
                }
            }
        }
        let Some(t) = cells[T] else {
            return Err(DemoError::MissingTime {
                loc: Box::new(table.loc(*row, T)),
            });
        };
        if let Some((previous_row, previous_t)) = previous {
            if t <= previous_t {
                return Err(DemoError::TimeNotIncreasing {
                    loc: Box::new(table.loc(*row, T)),
                    t,
                    previous_row,
                    previous_t,
                });
            }
        }
        previous = Some((*row, t));
        times.push(t);
    }
    if n < 2 {
        return Err(DemoError::TooFewFrames {
            loc: Box::new(Location::none()),
            found: n,
        });
    }

    // Column-major filled values for the 11 value columns.
    let mut filled: Vec<Vec<f64>> = Vec::with_capacity(NUM_COLUMNS - 1);
    for c in 1..NUM_COLUMNS {
        let column: Vec<Option<f64>> = table.cells.iter().take(n).map(|r| r[c]).collect();
        filled.push(fill_column(&table, c, &column, &times, max_gap)?);
    }

    let value = |c: usize, i: usize| -> f64 {
        filled
            .get(c - 1)
            .and_then(|col| col.get(i))
            .copied()
            .unwrap_or(0.0)
    };
    let frames = (0..n)
        .map(|i| Frame {
            t: times[i],
            body: Point2::new(value(1, i), value(2, i)),
            body_yaw: value(3, i),
            head_yaw: value(4, i),
            hand: Point3::new(value(5, i), value(6, i), value(7, i)),
            visitor: Point2::new(value(8, i), value(9, i)),
            stand: Point2::new(value(10, i), value(11, i)),
        })
        .collect();
    Ok(Demonstration {
        version: SCHEMA_VERSION,
        source: table.source,
        frames,
    })
}

/// Fills the gaps of one column (see the module documentation).
fn fill_column(
    table: &RawTable,
    c: usize,
    column: &[Option<f64>],
    times: &[f64],
    max_gap: usize,
) -> Result<Vec<f64>, DemoError> {
    let angle = is_angle_column(c);
    let n = column.len();
    if column.iter().all(Option::is_none) {
        return Err(DemoError::AllMissing {
            loc: Box::new(table.column_loc(c)),
            frames: n,
        });
    }
    let prepared = |v: f64| if angle { wrap_angle(v) } else { v };
    let mut out: Vec<f64> = column.iter().map(|v| v.map_or(0.0, prepared)).collect();
    let mut i = 0;
    while i < n {
        if column[i].is_some() {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && column[i].is_none() {
            i += 1;
        }
        let end = i; // exclusive
        let length = end - start;
        if length > max_gap {
            let first = table.rows[start];
            let last = table.rows[end - 1];
            return Err(DemoError::GapTooLong {
                loc: Box::new(table.loc(first, c)),
                first,
                last,
                length,
                max_gap,
            });
        }
        let before = start.checked_sub(1).map(|p| (times[p], out[p]));
        let after = (end < n).then(|| (times[end], out[end]));
        for k in start..end {
            out[k] = match (before, after) {
                (Some((ta, va)), Some((tb, vb))) => {
                    let w = (times[k] - ta) / (tb - ta);
                    if angle {
                        wrap_angle(va + w * wrap_angle(vb - va))
                    } else {
                        va + w * (vb - va)
                    }
                }
                (Some((_, v)), None) | (None, Some((_, v))) => v,
                // Unreachable: the column has at least one valid value.
                (None, None) => 0.0,
            };
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(t: f64, v: Option<f64>) -> RawRow {
        let mut r = [Some(0.0); NUM_COLUMNS];
        r[0] = Some(t);
        r[5] = v;
        r[3] = v;
        r
    }

    #[test]
    fn wrap_angle_keeps_in_range_values_and_wraps_others() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(0.25), 0.25);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-5.0 * TAU + 0.5) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn interpolates_interior_gap_linearly_in_time() {
        let mut t = RawTable::new("x");
        t.push(Row::Line(2), row(0.0, Some(1.0)));
        t.push(Row::Line(3), row(1.0, None));
        t.push(Row::Line(4), row(3.0, None));
        t.push(Row::Line(5), row(4.0, Some(3.0)));
        let d = validate(t, 10).expect("valid");
        let xs: Vec<f64> = d.frames.iter().map(|f| f.hand.x).collect();
        assert_eq!(xs, vec![1.0, 1.5, 2.5, 3.0]);
    }

    #[test]
    fn angle_gap_takes_the_short_way_across_pi() {
        let mut t = RawTable::new("x");
        t.push(Row::Frame(0), row(0.0, Some(PI - 0.1)));
        t.push(Row::Frame(1), row(1.0, None));
        t.push(Row::Frame(2), row(2.0, Some(-PI + 0.1)));
        let d = validate(t, 10).expect("valid");
        let mid = d.frames[1].body_yaw;
        assert!((mid.abs() - PI).abs() < 1e-12, "mid = {mid}");
    }
}
