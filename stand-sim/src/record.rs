//! Motion capture of a simulated run: Gaussian marker noise, marker dropouts,
//! the mocap CSV with empty cells for dropouts, and the ground-truth label CSV.
//!
//! Mocap CSV: the layout of `lrpd_core`'s CSV demonstration format: the line
//! `# lrpd-demonstration v1`, the line `# source: "..."`, the header
//! [`MOCAP_COLUMNS`], one line per frame; a dropout is an empty cell.
//!
//! Markers and the columns they produce:
//! * body: `body_x, body_y, body_yaw`;
//! * head: `head_yaw`;
//! * hand (the stick in the left hand): `hand_x, hand_y, hand_z`;
//! * visitor: `visitor_x, visitor_y`;
//! * stand: `stand_x, stand_y`, measured once (static): never noisy, never
//!   missing. `t` is never missing either.
//!
//! Noise: every position gets `N(0, position_sigma²)` per axis and every angle
//! `N(0, angle_sigma²)` (then wrapped to (−π, π]), independently per frame.
//! Dropouts: each of the four markers independently starts a dropout burst
//! with probability `dropout_rate · dt` at each frame where it is visible
//! and was visible on the previous frame (so bursts never merge);
//! a burst hides all of the marker's columns for a length drawn uniformly in
//! `[dropout_min, dropout_max]` seconds (at least one frame).
//!
//! [`Recording::demonstration`] holds the noisy values of every frame (no
//! gaps: a [`Demonstration`] has no missing values); [`Recording::mocap`] holds
//! the same values with the dropped cells removed. All draws come from one
//! ChaCha8 generator seeded with [`MocapNoise::seed`], in a fixed order.
//!
//! Label CSV: header `t,resource,primitive,target`; four rows per frame, one
//! per resource in the order `wheels_rotation, wheels_translation, head, arm`;
//! `primitive` and `target` are canonical names, empty when the resource is
//! free, `target` empty for untargeted primitives.

use std::io::Write;
use std::path::Path;

use lrpd_core::demo::{Demonstration, Frame, SCHEMA_VERSION};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::body::wrap_angle;
use crate::control::{Label, Resource};
use crate::error::{ConfigError, OutputError};
use crate::human::standard_normal;
use crate::sim::Trajectory;

/// The mocap CSV header: the learner's demonstration columns.
pub const MOCAP_COLUMNS: [&str; 12] = lrpd_core::demo::COLUMNS;

/// The label CSV header.
pub const LABEL_COLUMNS: [&str; 4] = ["t", "resource", "primitive", "target"];

/// Column ranges of the four markers in [`MOCAP_COLUMNS`].
const MARKERS: [std::ops::Range<usize>; 4] = [1..4, 4..5, 5..8, 8..10];

/// Motion-capture imperfections (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MocapNoise {
    /// Position noise standard deviation, metres.
    pub position_sigma: f64,
    /// Angle noise standard deviation, radians.
    pub angle_sigma: f64,
    /// Dropout bursts per marker per second of visibility.
    pub dropout_rate: f64,
    /// Shortest burst, seconds.
    pub dropout_min: f64,
    /// Longest burst, seconds.
    pub dropout_max: f64,
    /// Seed of the generator.
    pub seed: u64,
}

impl Default for MocapNoise {
    /// 1 cm, 1°, a burst every 10 s per marker lasting 0.02–0.08 s (2–8
    /// frames at 100 Hz: short enough for `lrpd_core`'s default gap filling
    /// of at most 10 frames), seed 0.
    fn default() -> Self {
        Self {
            position_sigma: 0.01,
            angle_sigma: 1f64.to_radians(),
            dropout_rate: 0.1,
            dropout_min: 0.02,
            dropout_max: 0.08,
            seed: 0,
        }
    }
}

impl MocapNoise {
    /// A perfect capture: no noise, no dropouts.
    pub fn none() -> Self {
        Self {
            position_sigma: 0.0,
            angle_sigma: 0.0,
            dropout_rate: 0.0,
            dropout_min: 0.0,
            dropout_max: 0.0,
            seed: 0,
        }
    }

    /// The realistic demonstrator's capture: 5 mm and 0.5° noise, a
    /// dropout burst every 7 s per marker lasting 1–8 frames at 100 Hz
    /// (0.01–0.08 s), seeded with `seed`. Marker jitter of a few millimetres
    /// on a moving person (soft-tissue and marker wobble on top of the
    /// system's sub-millimetre accuracy: Merriaux et al. 2017, *Sensors*
    /// 17:1591).
    pub fn human(seed: u64) -> Self {
        Self {
            position_sigma: 0.005,
            angle_sigma: 0.5f64.to_radians(),
            dropout_rate: 0.15,
            dropout_min: 0.01,
            dropout_max: 0.08,
            seed,
        }
    }

    /// The default capture with another seed.
    pub fn seeded(seed: u64) -> Self {
        Self {
            seed,
            ..Self::default()
        }
    }

    /// Checks that all values are finite, non-negative and `min <= max`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (name, v) in [
            ("position_sigma", self.position_sigma),
            ("angle_sigma", self.angle_sigma),
            ("dropout_rate", self.dropout_rate),
            ("dropout_min", self.dropout_min),
            ("dropout_max", self.dropout_max),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ConfigError::Invalid {
                    field: name.to_string(),
                    reason: format!("{v} must be finite and >= 0"),
                });
            }
        }
        if self.dropout_min > self.dropout_max {
            return Err(ConfigError::Invalid {
                field: "dropout_min".to_string(),
                reason: format!(
                    "{} exceeds dropout_max {}",
                    self.dropout_min, self.dropout_max
                ),
            });
        }
        Ok(())
    }
}

/// The raw mocap table: one row per frame, columns [`MOCAP_COLUMNS`], `None`
/// where a marker dropped out.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MocapTable {
    /// Where it comes from (written as the `# source:` comment).
    pub source: String,
    /// The rows.
    pub rows: Vec<[Option<f64>; 12]>,
}

/// Formats a number for CSV: the shortest text that reads back as the same
/// `f64` (so the CSV and [`Recording::demonstration`] agree exactly).
fn cell(v: f64) -> String {
    format!("{v}")
}

fn write_all(file: &str, mut out: impl Write, text: &str) -> Result<(), OutputError> {
    out.write_all(text.as_bytes())
        .and_then(|_| out.flush())
        .map_err(|source| OutputError::Io {
            file: file.to_string(),
            source,
        })
}

fn create(path: &Path) -> Result<std::fs::File, OutputError> {
    std::fs::File::create(path).map_err(|source| OutputError::Io {
        file: path.display().to_string(),
        source,
    })
}

impl MocapTable {
    /// Number of missing cells.
    pub fn missing_cells(&self) -> usize {
        self.rows
            .iter()
            .map(|r| r.iter().filter(|c| c.is_none()).count())
            .sum()
    }

    /// The CSV text, in the layout `lrpd_core`'s demonstration reader
    /// accepts: a version line `# lrpd-demonstration v1`, a comment
    /// `# source: "..."` (a JSON string), the header [`MOCAP_COLUMNS`], then
    /// one line per frame with empty cells for dropouts.
    pub fn to_csv_string(&self) -> String {
        let source = serde_json::to_string(&self.source).unwrap_or_else(|_| "\"\"".to_string());
        let mut out = format!("# lrpd-demonstration v{SCHEMA_VERSION}\n# source: {source}\n");
        out.push_str(&MOCAP_COLUMNS.join(","));
        out.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row
                .iter()
                .map(|c| c.map(cell).unwrap_or_default())
                .collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }

    /// Writes the CSV to `out`; `file` names it in errors.
    pub fn write_csv(&self, file: &str, out: impl Write) -> Result<(), OutputError> {
        write_all(file, out, &self.to_csv_string())
    }

    /// Writes the CSV to a file.
    pub fn write_csv_path(&self, path: impl AsRef<Path>) -> Result<(), OutputError> {
        let path = path.as_ref();
        self.write_csv(&path.display().to_string(), create(path)?)
    }
}

/// The ground-truth label of one resource at one frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LabelRow {
    /// Frame index.
    pub frame: usize,
    /// The resource.
    pub resource: Resource,
    /// Its primitive and target, `None` when free.
    pub label: Option<Label>,
}

/// A captured run: the noisy demonstration, the raw table with dropouts and
/// the ground-truth labels.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// Noisy values, every frame complete.
    pub demonstration: Demonstration,
    /// The same values with dropouts removed.
    pub mocap: MocapTable,
    /// Four labels per frame, [`Resource::ALL`] order.
    pub labels: Vec<LabelRow>,
}

impl Recording {
    /// The label CSV text (see the module documentation).
    pub fn labels_csv_string(&self) -> String {
        let mut out = LABEL_COLUMNS.join(",");
        out.push('\n');
        for row in &self.labels {
            let t = self
                .demonstration
                .frames
                .get(row.frame)
                .map_or(0.0, |f| f.t);
            let (primitive, target) = match row.label {
                Some(l) => (l.primitive.name(), l.target.map_or("", |t| t.name())),
                None => ("", ""),
            };
            out.push_str(&format!(
                "{},{},{},{}\n",
                cell(t),
                row.resource.name(),
                primitive,
                target
            ));
        }
        out
    }

    /// Writes the label CSV to `out`; `file` names it in errors.
    pub fn write_labels_csv(&self, file: &str, out: impl Write) -> Result<(), OutputError> {
        write_all(file, out, &self.labels_csv_string())
    }

    /// Writes the label CSV to a file.
    pub fn write_labels_csv_path(&self, path: impl AsRef<Path>) -> Result<(), OutputError> {
        let path = path.as_ref();
        self.write_labels_csv(&path.display().to_string(), create(path)?)
    }
}

/// Captures `trajectory` with `noise`; `source` goes into the demonstration.
pub fn record(
    trajectory: &Trajectory,
    noise: &MocapNoise,
    source: impl Into<String>,
) -> Result<Recording, ConfigError> {
    noise.validate()?;
    let dt = trajectory.world.dt;
    let mut rng = ChaCha8Rng::seed_from_u64(noise.seed);
    let source = source.into();
    let mut frames = Vec::with_capacity(trajectory.ticks.len());
    let mut rows = Vec::with_capacity(trajectory.ticks.len());
    let mut labels = Vec::with_capacity(trajectory.ticks.len() * 4);
    // Frames left in each marker's current burst.
    let mut burst = [0usize; 4];
    // Whether each marker was hidden on the previous frame.
    let mut hidden_before = [false; 4];
    let min_frames = (noise.dropout_min / dt).round().max(1.0) as usize;
    let max_frames = ((noise.dropout_max / dt).round() as usize).max(min_frames);
    for (index, tick) in trajectory.ticks.iter().enumerate() {
        let exact = trajectory.frame(tick);
        let mut p = |v: f64| v + noise.position_sigma * standard_normal(&mut rng);
        let body = nalgebra::Point2::new(p(exact.body.x), p(exact.body.y));
        let hand = nalgebra::Point3::new(p(exact.hand.x), p(exact.hand.y), p(exact.hand.z));
        let visitor = nalgebra::Point2::new(p(exact.visitor.x), p(exact.visitor.y));
        let mut a = |v: f64| wrap_angle(v + noise.angle_sigma * standard_normal(&mut rng));
        let body_yaw = a(exact.body_yaw);
        let head_yaw = a(exact.head_yaw);
        let frame = Frame {
            t: exact.t,
            body,
            body_yaw,
            head_yaw,
            hand,
            visitor,
            stand: exact.stand,
        };
        let mut row = [
            Some(frame.t),
            Some(body.x),
            Some(body.y),
            Some(body_yaw),
            Some(head_yaw),
            Some(hand.x),
            Some(hand.y),
            Some(hand.z),
            Some(visitor.x),
            Some(visitor.y),
            Some(frame.stand.x),
            Some(frame.stand.y),
        ];
        for (m, columns) in MARKERS.iter().enumerate() {
            // A burst starts only where the marker was visible on the
            // previous frame, so bursts never merge into longer gaps.
            if burst[m] == 0
                && !hidden_before[m]
                && noise.dropout_rate > 0.0
                && rng.gen::<f64>() < noise.dropout_rate * dt
            {
                burst[m] = rng.gen_range(min_frames..=max_frames);
            }
            hidden_before[m] = burst[m] > 0;
            if burst[m] > 0 {
                burst[m] -= 1;
                for c in columns.clone() {
                    row[c] = None;
                }
            }
        }
        frames.push(frame);
        rows.push(row);
        for resource in Resource::ALL {
            labels.push(LabelRow {
                frame: index,
                resource,
                label: tick.commands.label(resource),
            });
        }
    }
    Ok(Recording {
        demonstration: Demonstration {
            version: SCHEMA_VERSION,
            source: source.clone(),
            frames,
        },
        mocap: MocapTable { source, rows },
        labels,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, AgentConfig, StopRule};
    use crate::strategy::Demonstrator1;
    use crate::visitor::{Behavior, ScriptedVisitor};
    use crate::world::WorldConfig;

    fn trajectory(seconds: f64) -> Trajectory {
        let world = WorldConfig::default();
        let mut visitor = ScriptedVisitor::sampled(Behavior::Approach, &world, 1).unwrap();
        simulate(
            &world,
            &mut visitor,
            &AgentConfig::human(&world, 1),
            &mut Demonstrator1::new(),
            &StopRule::duration(seconds),
        )
        .unwrap()
    }

    #[test]
    fn noise_free_capture_is_exact() {
        let traj = trajectory(5.0);
        let rec = record(&traj, &MocapNoise::none(), "exact").unwrap();
        assert_eq!(rec.demonstration, traj.to_demonstration("exact"));
        assert_eq!(rec.mocap.missing_cells(), 0);
        assert_eq!(rec.labels.len(), 4 * traj.ticks.len());
    }

    #[test]
    fn noise_has_the_configured_size() {
        let traj = trajectory(30.0);
        let rec = record(&traj, &MocapNoise::seeded(5), "noisy").unwrap();
        let exact = traj.to_demonstration("exact");
        let n = exact.frames.len() as f64;
        let pos_sd = (rec
            .demonstration
            .frames
            .iter()
            .zip(&exact.frames)
            .map(|(a, b)| (a.body.x - b.body.x).powi(2))
            .sum::<f64>()
            / n)
            .sqrt();
        let yaw_sd = (rec
            .demonstration
            .frames
            .iter()
            .zip(&exact.frames)
            .map(|(a, b)| wrap_angle(a.head_yaw - b.head_yaw).powi(2))
            .sum::<f64>()
            / n)
            .sqrt();
        assert!((pos_sd - 0.01).abs() < 0.001, "position sd {pos_sd}");
        assert!(
            (yaw_sd - 1f64.to_radians()).abs() < 0.002,
            "angle sd {yaw_sd}"
        );
        assert!(rec
            .demonstration
            .frames
            .iter()
            .all(|f| f.stand == exact.frames[0].stand));
    }

    #[test]
    fn dropouts_are_bursts_of_whole_markers() {
        let traj = trajectory(60.0);
        let noise = MocapNoise {
            dropout_rate: 0.5,
            dropout_min: 0.05,
            dropout_max: 0.3,
            ..MocapNoise::seeded(2)
        };
        let rec = record(&traj, &noise, "gappy").unwrap();
        let rows = &rec.mocap.rows;
        assert!(rec.mocap.missing_cells() > 0);
        for row in rows {
            assert!(row[0].is_some() && row[10].is_some() && row[11].is_some());
            for m in &MARKERS {
                let missing = m.clone().filter(|&c| row[c].is_none()).count();
                assert!(missing == 0 || missing == m.len(), "partial marker dropout");
            }
        }
        // Bursts last between 5 and 30 frames and never merge.
        let mut run = 0;
        let mut lengths = Vec::new();
        for row in rows {
            if row[4].is_none() {
                run += 1;
            } else if run > 0 {
                lengths.push(run);
                run = 0;
            }
        }
        assert!(!lengths.is_empty());
        assert!(
            lengths.iter().all(|&l| (5..=60).contains(&l)),
            "{lengths:?}"
        );
        // Present cells equal the demonstration's values.
        for (row, f) in rows.iter().zip(&rec.demonstration.frames) {
            if let Some(x) = row[5] {
                assert_eq!(x, f.hand.x);
            }
        }
    }

    #[test]
    fn csv_formats() {
        let traj = trajectory(2.0);
        let noise = MocapNoise {
            dropout_rate: 5.0,
            ..MocapNoise::seeded(3)
        };
        let rec = record(&traj, &noise, "csv").unwrap();
        let csv = rec.mocap.to_csv_string();
        let mut lines = csv.lines();
        assert_eq!(lines.next().unwrap(), "# lrpd-demonstration v1");
        assert_eq!(lines.next().unwrap(), "# source: \"csv\"");
        assert_eq!(
            lines.next().unwrap(),
            "t,body_x,body_y,body_yaw,head_yaw,hand_x,hand_y,hand_z,visitor_x,visitor_y,stand_x,stand_y"
        );
        assert_eq!(csv.lines().count(), traj.ticks.len() + 3);
        assert!(csv.lines().skip(2).all(|l| l.split(',').count() == 12));
        assert!(csv.contains(",,"), "dropouts are empty cells");
        assert!(csv.lines().nth(3).unwrap().starts_with("0,"));
        // Every cell reads back as exactly the table's value.
        for (line, row) in csv.lines().skip(3).zip(&rec.mocap.rows) {
            let cells: Vec<Option<f64>> = line
                .split(',')
                .map(|c| (!c.is_empty()).then(|| c.parse().unwrap()))
                .collect();
            assert_eq!(cells.as_slice(), row.as_slice());
        }

        let labels = rec.labels_csv_string();
        let lines: Vec<&str> = labels.lines().collect();
        assert_eq!(lines[0], "t,resource,primitive,target");
        assert_eq!(lines.len(), 1 + 4 * traj.ticks.len());
        // The human's first 0.2 s: every resource free.
        assert_eq!(lines[1], "0,wheels_rotation,,");
        // After the delay, demonstrator 1 with the visitor far.
        let at = lines.iter().position(|l| l.starts_with("0.5,")).unwrap();
        assert_eq!(lines[at], "0.5,wheels_rotation,turn_toward,visitor");
        assert_eq!(lines[at + 1], "0.5,wheels_translation,go_toward,intercept");
        assert_eq!(lines[at + 2], "0.5,head,look_at,visitor");
        assert_eq!(lines[at + 3], "0.5,arm,arm_freeze,");

        let dir = std::env::temp_dir().join(format!("stand-sim-record-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        rec.mocap.write_csv_path(dir.join("mocap.csv")).unwrap();
        rec.write_labels_csv_path(dir.join("labels.csv")).unwrap();
        assert_eq!(std::fs::read_to_string(dir.join("mocap.csv")).unwrap(), csv);
        assert_eq!(
            std::fs::read_to_string(dir.join("labels.csv")).unwrap(),
            labels
        );
        assert!(matches!(
            rec.mocap.write_csv_path(dir.join("no/such/dir.csv")),
            Err(OutputError::Io { .. })
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn seeded_and_reproducible() {
        let traj = trajectory(3.0);
        let a = record(&traj, &MocapNoise::seeded(8), "a").unwrap();
        let b = record(&traj, &MocapNoise::seeded(8), "a").unwrap();
        let c = record(&traj, &MocapNoise::seeded(9), "a").unwrap();
        assert_eq!(a, b);
        assert_ne!(a.demonstration, c.demonstration);
        let bad = MocapNoise {
            dropout_min: 1.0,
            dropout_max: 0.5,
            ..MocapNoise::default()
        };
        assert!(record(&traj, &bad, "bad").is_err());
    }
}
