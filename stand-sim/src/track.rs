//! Recorded visitor tracks: reading a `t,x,y` CSV, placing the track into the
//! corridor ([`Placement`]) and replaying it at the simulation rate
//! ([`TrackVisitor`]).
//!
//! CSV format: a header naming the columns `t`, `x` and `y` (any order, other
//! columns ignored, names trimmed), then one row per sample: `t` in seconds,
//! strictly increasing; `x`, `y` in metres. Errors give the file, the 1-based
//! row (line; the header is row 1) and the 1-based column.

use std::path::Path;

use nalgebra::{Point2, Rotation2, Vector2};
use serde::{Deserialize, Serialize};

use crate::error::TrackError;
use crate::visitor::VisitorMotion;
use crate::world::WorldConfig;

/// The largest coordinate a track may hold, metres (a scene is well within
/// a kilometre).
pub const MAX_TRACK_COORDINATE: f64 = 1000.0;

/// The largest time a track may hold, seconds (about 11.6 days).
pub const MAX_TRACK_TIME: f64 = 1.0e6;

/// One sample of a track.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrackSample {
    /// Time, seconds.
    pub t: f64,
    /// Position, metres (in the track's own frame until placed).
    pub position: Point2<f64>,
}

/// A recorded trajectory of one walking person, in its own frame and clock.
/// Always at least two finite samples with strictly increasing times
/// (deserialization checks this too).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "UncheckedTrack")]
pub struct Track {
    /// Where it comes from (a file name, "eth-ucy biwi_eth.txt #12", ...).
    pub source: String,
    samples: Vec<TrackSample>,
}

/// The serialized form of a [`Track`], checked by [`Track::new`].
#[derive(Deserialize)]
struct UncheckedTrack {
    source: String,
    samples: Vec<TrackSample>,
}

impl TryFrom<UncheckedTrack> for Track {
    type Error = TrackError;

    fn try_from(raw: UncheckedTrack) -> Result<Self, TrackError> {
        Track::new(raw.source, raw.samples)
    }
}

/// Most samples [`Track::resample`] produces.
pub const MAX_RESAMPLED: usize = 100_000_000;

impl Track {
    /// A track from samples; fails unless there are at least two, all finite,
    /// with strictly increasing times. `source` names the origin in errors,
    /// whose `row` is then the 1-based sample index (columns: 1 = t, 2 = x,
    /// 3 = y).
    pub fn new(source: impl Into<String>, samples: Vec<TrackSample>) -> Result<Self, TrackError> {
        let source = source.into();
        if samples.len() < 2 {
            return Err(TrackError::TooShort {
                file: source,
                samples: samples.len(),
            });
        }
        for (i, s) in samples.iter().enumerate() {
            for (column, name, value) in [
                (1, "t", s.t),
                (2, "x", s.position.x),
                (3, "y", s.position.y),
            ] {
                if !value.is_finite() {
                    return Err(TrackError::BadValue {
                        file: source,
                        row: i as u64 + 1,
                        column,
                        name: name.to_string(),
                        reason: format!("{value} is not finite"),
                    });
                }
            }
            if i > 0 && s.t <= samples[i - 1].t {
                return Err(TrackError::NotIncreasing {
                    file: source,
                    row: i as u64 + 1,
                    column: 1,
                    name: "t".to_string(),
                    t: s.t,
                    previous: samples[i - 1].t,
                });
            }
        }
        Ok(Self { source, samples })
    }

    /// Reads a `t,x,y` CSV file (see the module documentation).
    pub fn from_csv_path(path: impl AsRef<Path>) -> Result<Self, TrackError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| TrackError::Io {
            file: file.clone(),
            source,
        })?;
        Self::from_csv_str(&file, &text)
    }

    /// Parses `t,x,y` CSV text; `file` names it in errors.
    ///
    /// CRLF and CR-only line ends count as one line each (the csv crate
    /// alone would number CRLF rows one short). Coordinates beyond
    /// [`MAX_TRACK_COORDINATE`] metres and times beyond [`MAX_TRACK_TIME`]
    /// seconds are refused: no scene is that large, and such values would
    /// overflow the simulation to infinity.
    pub fn from_csv_str(file: &str, text: &str) -> Result<Self, TrackError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let normalized;
        let text = if text.contains('\r') {
            normalized = text.replace("\r\n", "\n").replace('\r', "\n");
            normalized.as_str()
        } else {
            text
        };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let malformed = |e: csv::Error| TrackError::Malformed {
            file: file.to_string(),
            row: e.position().map_or(1, |p| p.line()),
            message: e.to_string(),
        };
        let header = reader.headers().map_err(malformed)?.clone();
        let find = |name: &'static str| {
            header
                .iter()
                .position(|h| h == name)
                .ok_or(TrackError::MissingColumn {
                    file: file.to_string(),
                    column: name,
                })
        };
        let columns = [("t", find("t")?), ("x", find("x")?), ("y", find("y")?)];
        let mut samples = Vec::new();
        let mut previous: Option<f64> = None;
        for record in reader.records() {
            let record = record.map_err(malformed)?;
            let row = record.position().map_or(0, |p| p.line());
            if record.len() != header.len() {
                return Err(TrackError::FieldCount {
                    file: file.to_string(),
                    row,
                    expected: header.len(),
                    found: record.len(),
                });
            }
            let mut values = [0.0; 3];
            for (slot, (name, index)) in values.iter_mut().zip(columns) {
                let cell = record.get(index).unwrap_or("");
                let value: f64 = cell.parse().map_err(|_| TrackError::Parse {
                    file: file.to_string(),
                    row,
                    column: index + 1,
                    name: name.to_string(),
                    value: cell.to_string(),
                })?;
                if !value.is_finite() {
                    return Err(TrackError::BadValue {
                        file: file.to_string(),
                        row,
                        column: index + 1,
                        name: name.to_string(),
                        reason: format!("{value} is not finite"),
                    });
                }
                let limit = if name == "t" {
                    MAX_TRACK_TIME
                } else {
                    MAX_TRACK_COORDINATE
                };
                if value.abs() > limit {
                    return Err(TrackError::BadValue {
                        file: file.to_string(),
                        row,
                        column: index + 1,
                        name: name.to_string(),
                        reason: format!(
                            "`{cell}` is beyond ±{limit} {} (not a plausible walk)",
                            if name == "t" { "s" } else { "m" }
                        ),
                    });
                }
                *slot = value;
            }
            let [t, x, y] = values;
            if let Some(prev) = previous {
                if t <= prev {
                    return Err(TrackError::NotIncreasing {
                        file: file.to_string(),
                        row,
                        column: columns[0].1 + 1,
                        name: "t".to_string(),
                        t,
                        previous: prev,
                    });
                }
            }
            previous = Some(t);
            samples.push(TrackSample {
                t,
                position: Point2::new(x, y),
            });
        }
        Self::new(file, samples)
    }

    /// Writes the track as `t,x,y` CSV text (what [`Track::from_csv_str`] reads).
    pub fn to_csv_string(&self) -> String {
        let mut out = String::from("t,x,y\n");
        for s in &self.samples {
            out.push_str(&format!("{},{},{}\n", s.t, s.position.x, s.position.y));
        }
        out
    }

    /// The samples, in time order.
    pub fn samples(&self) -> &[TrackSample] {
        &self.samples
    }

    /// Time from the first to the last sample, seconds.
    pub fn duration(&self) -> f64 {
        self.samples[self.samples.len() - 1].t - self.samples[0].t
    }

    /// Length of the polyline through the samples, metres.
    pub fn path_length(&self) -> f64 {
        self.samples
            .windows(2)
            .map(|w| nalgebra::distance(&w[0].position, &w[1].position))
            .sum()
    }

    /// Net displacement, last sample minus first, metres.
    pub fn displacement(&self) -> Vector2<f64> {
        self.samples[self.samples.len() - 1].position - self.samples[0].position
    }

    /// Position at time `t` (track clock) by linear interpolation; clamped to
    /// the first/last sample outside the recorded interval.
    pub fn position_at(&self, t: f64) -> Point2<f64> {
        let s = &self.samples;
        if t <= s[0].t {
            return s[0].position;
        }
        let last = s[s.len() - 1];
        if t >= last.t {
            return last.position;
        }
        // First sample strictly after t; 1 <= i < len here.
        let i = s.partition_point(|x| x.t <= t);
        let (a, b) = (s[i - 1], s[i]);
        let u = (t - a.t) / (b.t - a.t);
        a.position + (b.position - a.position) * u
    }

    /// Positions at `t0, t0 + dt, ...` up to the last sample (inclusive when it
    /// falls on the grid), `t0` the first sample's time: linear resampling.
    /// An invalid `dt` (not finite, ≤ 0, or so small that more than
    /// [`MAX_RESAMPLED`] samples would result) gives an empty list.
    pub fn resample(&self, dt: f64) -> Vec<Point2<f64>> {
        if !(dt.is_finite() && dt > 0.0) {
            return Vec::new();
        }
        let t0 = self.samples[0].t;
        let steps = (self.duration() / dt + 1e-9).floor();
        if steps >= MAX_RESAMPLED as f64 {
            return Vec::new();
        }
        let n = steps as usize;
        (0..=n)
            .map(|k| self.position_at(t0 + k as f64 * dt))
            .collect()
    }
}

/// How a track's own coordinates map into the corridor:
///
/// `p_world = start + R(rotation) · (p − p₀)`, `t_sim = t − t₀ + delay`
///
/// where `p₀`, `t₀` are the track's first sample and `R(θ)` the
/// counter-clockwise rotation by `θ`. Before `t_sim = delay` the visitor
/// stands at `start`; after the last sample it stands at the last point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Placement {
    /// Where the track's first sample lands, `[x, y]`, metres.
    pub start: [f64; 2],
    /// Rotation about the first sample, radians counter-clockwise.
    pub rotation: f64,
    /// Simulation time at which the track's first sample plays, seconds.
    pub delay: f64,
}

impl Placement {
    /// The automatic placement: rotate so that the net displacement (first
    /// sample → last sample) points along +x (`rotation = −atan2(Δy, Δx)`),
    /// start at the corridor entrance one metre before it on the corridor's
    /// centre line (`start = (−1, width / 2)`, where the scripted visitors
    /// start), no delay.
    pub fn auto(track: &Track, world: &WorldConfig) -> Self {
        let d = track.displacement();
        let rotation = if d.norm() > 1e-9 {
            -d.y.atan2(d.x)
        } else {
            0.0
        };
        Self {
            start: [-1.0, world.centre_y()],
            rotation,
            delay: 0.0,
        }
    }

    /// Maps a point of the track's frame into the world (`p₀` = first sample).
    pub fn apply(&self, p0: Point2<f64>, p: Point2<f64>) -> Point2<f64> {
        let r = Rotation2::new(self.rotation);
        Point2::new(self.start[0], self.start[1]) + r * (p - p0)
    }

    /// The whole track in world coordinates and simulation time.
    pub fn place(&self, track: &Track) -> Track {
        let first = track.samples[0];
        let samples = track
            .samples
            .iter()
            .map(|s| TrackSample {
                t: s.t - first.t + self.delay,
                position: self.apply(first.position, s.position),
            })
            .collect();
        Track {
            source: track.source.clone(),
            samples,
        }
    }
}

/// Replays a placed track as a visitor ([`VisitorMotion`]): position by linear
/// interpolation at the simulation clock, velocity by finite difference over
/// the current interpolation segment (zero before the start and after the end).
#[derive(Debug, Clone)]
pub struct TrackVisitor {
    placed: Track,
    t: f64,
}

impl TrackVisitor {
    /// Replays `track` placed by `placement`, starting at simulation time 0.
    pub fn new(track: &Track, placement: &Placement) -> Self {
        Self {
            placed: placement.place(track),
            t: 0.0,
        }
    }

    /// Replays `track` with [`Placement::auto`].
    pub fn auto(track: &Track, world: &WorldConfig) -> Self {
        Self::new(track, &Placement::auto(track, world))
    }

    /// The track in world coordinates and simulation time.
    pub fn placed(&self) -> &Track {
        &self.placed
    }

    /// Simulation time at which the replay ends.
    pub fn end_time(&self) -> f64 {
        self.placed.samples[self.placed.samples.len() - 1].t
    }
}

impl VisitorMotion for TrackVisitor {
    fn position(&self) -> Point2<f64> {
        self.placed.position_at(self.t)
    }

    fn velocity(&self) -> Vector2<f64> {
        let s = &self.placed.samples;
        if self.t < s[0].t || self.t >= s[s.len() - 1].t {
            return Vector2::zeros();
        }
        let i = s.partition_point(|x| x.t <= self.t);
        let (a, b) = (s[i - 1], s[i]);
        (b.position - a.position) / (b.t - a.t)
    }

    fn step(&mut self, dt: f64) {
        if dt.is_finite() && dt > 0.0 {
            self.t += dt;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> TrackError {
        Track::from_csv_str("walk.csv", text).unwrap_err()
    }

    #[test]
    fn reads_and_writes_csv() {
        let t = Track::from_csv_str("walk.csv", "t, x ,y\n0,1,2\n0.5,2,2\n1.0,2,3\n").unwrap();
        assert_eq!(t.samples().len(), 3);
        assert_eq!(t.duration(), 1.0);
        assert!((t.path_length() - 2.0).abs() < 1e-12);
        let again = Track::from_csv_str("walk.csv", &t.to_csv_string()).unwrap();
        assert_eq!(again.samples(), t.samples());
        // Columns in another order, plus an ignored one.
        let t2 = Track::from_csv_str("w", "y,id,t,x\n2,a,0,1\n2,a,1,2\n").unwrap();
        assert_eq!(t2.samples()[1].position, Point2::new(2.0, 2.0));
    }

    #[test]
    fn csv_errors_name_row_and_column() {
        match err("t,x,y\n0,0,0\n1,abc,0\n") {
            TrackError::Parse {
                row,
                column,
                name,
                value,
                ..
            } => {
                assert_eq!(
                    (row, column, name.as_str(), value.as_str()),
                    (3, 2, "x", "abc")
                );
            }
            e => panic!("{e}"),
        }
        match err("t,x,y\n0,0,0\n1,0\n") {
            TrackError::FieldCount {
                row,
                expected,
                found,
                ..
            } => {
                assert_eq!((row, expected, found), (3, 3, 2))
            }
            e => panic!("{e}"),
        }
        match err("t,x,y\n0,0,0\n1,0,0\n0.5,0,0\n") {
            TrackError::NotIncreasing { row, column, .. } => assert_eq!((row, column), (4, 1)),
            e => panic!("{e}"),
        }
        match err("t,x,z\n0,0,0\n") {
            TrackError::MissingColumn { column, .. } => assert_eq!(column, "y"),
            e => panic!("{e}"),
        }
        match err("t,x,y\n0,0,NaN\n1,0,0\n") {
            TrackError::BadValue { row, column, .. } => assert_eq!((row, column), (2, 3)),
            e => panic!("{e}"),
        }
        assert!(matches!(
            err("t,x,y\n0,0,0\n"),
            TrackError::TooShort { samples: 1, .. }
        ));
        assert!(matches!(
            err(""),
            TrackError::MissingColumn { column: "t", .. }
        ));
        let message = err("t,x,y\n0,0,0\n1,abc,0\n").to_string();
        assert!(
            message.contains("walk.csv")
                && message.contains("row 3")
                && message.contains("column 2")
        );
        assert!(matches!(
            Track::from_csv_path("/nonexistent/track.csv"),
            Err(TrackError::Io { .. })
        ));
    }

    #[test]
    fn deserialization_is_checked() {
        let t = Track::from_csv_str("w", "t,x,y\n0,0,0\n1,1,0\n").unwrap();
        let json = serde_json::to_string(&t).unwrap();
        assert_eq!(serde_json::from_str::<Track>(&json).unwrap(), t);
        let empty = r#"{"source": "w", "samples": []}"#;
        assert!(serde_json::from_str::<Track>(empty).is_err());
        assert!(Track::new("w", vec![]).is_err());
    }

    #[test]
    fn resampling_is_linear() {
        let t = Track::from_csv_str("w", "t,x,y\n0,0,0\n0.4,0.4,0\n0.8,0.4,0.8\n").unwrap();
        let r = t.resample(0.1);
        assert_eq!(r.len(), 9);
        assert!((r[2] - Point2::new(0.2, 0.0)).norm() < 1e-12);
        assert!((r[6] - Point2::new(0.4, 0.4)).norm() < 1e-12);
        assert!((r[8] - Point2::new(0.4, 0.8)).norm() < 1e-12);
        assert!(t.resample(0.0).is_empty());
        assert!(t.resample(1e-300).is_empty());
    }

    #[test]
    fn auto_placement_starts_at_the_entrance_heading_plus_x() {
        let world = WorldConfig::default();
        // Walks toward −y in its own frame, from (10, 10).
        let t = Track::from_csv_str("w", "t,x,y\n3,10,10\n4,10.1,9\n5,10,8\n").unwrap();
        let p = Placement::auto(&t, &world);
        let placed = p.place(&t);
        let s = placed.samples();
        assert!((s[0].position - Point2::new(-1.0, 1.5)).norm() < 1e-12);
        assert!((s[2].position - Point2::new(1.0, 1.5)).norm() < 1e-9);
        assert_eq!((s[0].t, s[2].t), (0.0, 2.0));
        // Distances are preserved.
        assert!((placed.path_length() - t.path_length()).abs() < 1e-9);

        let mut v = TrackVisitor::new(&t, &p);
        assert_eq!(v.end_time(), 2.0);
        for _ in 0..150 {
            v.step(0.01);
        }
        assert!((v.position().x - 0.5).abs() < 1e-9);
        assert!(v.velocity().x > 0.9);
        for _ in 0..100 {
            v.step(0.01);
        }
        assert!((v.position() - Point2::new(1.0, 1.5)).norm() < 1e-9);
        assert_eq!(v.velocity(), Vector2::zeros());
    }

    #[test]
    fn explicit_placement_with_delay() {
        let t = Track::from_csv_str("w", "t,x,y\n0,0,0\n1,1,0\n").unwrap();
        let p = Placement {
            start: [0.0, 1.0],
            rotation: std::f64::consts::FRAC_PI_2,
            delay: 0.5,
        };
        let mut v = TrackVisitor::new(&t, &p);
        v.step(0.5);
        assert!((v.position() - Point2::new(0.0, 1.0)).norm() < 1e-12);
        v.step(0.5);
        assert!((v.position() - Point2::new(0.0, 1.5)).norm() < 1e-12);
    }
}
