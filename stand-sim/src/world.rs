//! The world of the paper's experiment: the corridor, the stand, the
//! `intercept` point and the simulation time step.
//!
//! Frame: x along the corridor (the visitor enters near x = 0 and walks
//! toward +x), y across it, z up; metres and radians, angles counter-clockwise
//! from +x. The corridor is the rectangle `[0, length] × [0, width]`; its walls
//! run along y = 0 and y = width, its two ends (x = 0 and x = length) are open.

use lrpd_core::demo::INTERCEPT_OFFSET;
use nalgebra::Point2;
use serde::{Deserialize, Serialize};

use crate::error::ConfigError;

/// Finest accepted time step, seconds.
pub const MIN_DT: f64 = 1e-5;
/// Coarsest accepted time step, seconds.
pub const MAX_DT: f64 = 0.1;

/// Geometry and clock of the stand scenario. Serde-able (JSON via
/// [`WorldConfig::from_json`] / [`WorldConfig::to_json`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldConfig {
    /// Corridor length along x, metres (the paper: 5 m).
    pub corridor_length: f64,
    /// Corridor width along y, metres (the paper: 3 m).
    pub corridor_width: f64,
    /// Stand position `[x, y]`, metres ("at the end and side of the corridor").
    pub stand: [f64; 2],
    /// Simulation time step, seconds (default 0.01 s = 100 Hz; accepted
    /// range [`MIN_DT`]–[`MAX_DT`]).
    pub dt: f64,
}

impl Default for WorldConfig {
    /// The paper's corridor (5 m × 3 m), the stand at (4.7, 2.7), 100 Hz.
    fn default() -> Self {
        Self {
            corridor_length: 5.0,
            corridor_width: 3.0,
            stand: [4.7, 2.7],
            dt: 0.01,
        }
    }
}

impl WorldConfig {
    /// The default world with another time step (seconds).
    pub fn with_dt(dt: f64) -> Self {
        Self {
            dt,
            ..Self::default()
        }
    }

    /// The stand position.
    pub fn stand(&self) -> Point2<f64> {
        Point2::new(self.stand[0], self.stand[1])
    }

    /// The `intercept` target: `stand + INTERCEPT_OFFSET` (the same point as
    /// [`lrpd_core::demo::Frame::intercept`]).
    pub fn intercept(&self) -> Point2<f64> {
        Point2::new(
            self.stand[0] + INTERCEPT_OFFSET[0],
            self.stand[1] + INTERCEPT_OFFSET[1],
        )
    }

    /// Sampling rate, Hz (`1 / dt`).
    pub fn rate_hz(&self) -> f64 {
        1.0 / self.dt
    }

    /// The middle of the corridor across its width (y = width / 2).
    pub fn centre_y(&self) -> f64 {
        self.corridor_width / 2.0
    }

    /// Checks that every number is finite and positive where it must be and
    /// that the stand lies inside the corridor.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let positive = [
            ("corridor_length", self.corridor_length),
            ("corridor_width", self.corridor_width),
            ("dt", self.dt),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(ConfigError::Invalid {
                    field: name.to_string(),
                    reason: format!("must be finite and > 0, got {value}"),
                });
            }
        }
        let [sx, sy] = self.stand;
        if !(sx.is_finite()
            && sy.is_finite()
            && (0.0..=self.corridor_length).contains(&sx)
            && (0.0..=self.corridor_width).contains(&sy))
        {
            return Err(ConfigError::Invalid {
                field: "stand".to_string(),
                reason: format!("({sx}, {sy}) is not inside the corridor"),
            });
        }
        if !(MIN_DT..=MAX_DT).contains(&self.dt) {
            return Err(ConfigError::Invalid {
                field: "dt".to_string(),
                reason: format!(
                    "{} s is outside [{MIN_DT}, {MAX_DT}] s (coarser steps break the \
                     controllers, finer ones the time stamps)",
                    self.dt
                ),
            });
        }
        Ok(())
    }

    /// Parses and validates a JSON world description.
    pub fn from_json(text: &str) -> Result<Self, ConfigError> {
        let config: Self = serde_json::from_str(text).map_err(|e| ConfigError::Json {
            line: e.line(),
            column: e.column(),
            message: e.to_string(),
        })?;
        config.validate()?;
        Ok(config)
    }

    /// The JSON form read by [`WorldConfig::from_json`].
    pub fn to_json(&self) -> String {
        // A struct of plain numbers always serializes.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_the_paper_corridor() {
        let w = WorldConfig::default();
        assert_eq!((w.corridor_length, w.corridor_width), (5.0, 3.0));
        assert_eq!(w.stand(), Point2::new(4.7, 2.7));
        let i = w.intercept();
        assert!((i.x - 4.0).abs() < 1e-12 && (i.y - 2.0).abs() < 1e-12);
        assert!((w.rate_hz() - 100.0).abs() < 1e-9);
        w.validate().unwrap();
    }

    #[test]
    fn json_round_trip_and_errors() {
        let w = WorldConfig::with_dt(0.02);
        assert_eq!(WorldConfig::from_json(&w.to_json()).unwrap(), w);
        let bad = r#"{"corridor_length": 5, "corridor_width": 3, "stand": [9, 1], "dt": 0.01}"#;
        match WorldConfig::from_json(bad) {
            Err(ConfigError::Invalid { field, .. }) => assert_eq!(field, "stand"),
            other => panic!("expected an invalid stand, got {other:?}"),
        }
        match WorldConfig::from_json("{\n \"dt\": }") {
            Err(ConfigError::Json { line, .. }) => assert_eq!(line, 2),
            other => panic!("expected a JSON error, got {other:?}"),
        }
        for dt in [0.0, 1e-7, 0.5, f64::NAN] {
            assert!(WorldConfig::with_dt(dt).validate().is_err(), "dt {dt}");
        }
    }
}
