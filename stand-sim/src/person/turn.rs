//! Turning (the wheels-rotation resource): continuous steering toward the
//! target while walking; while standing, stepping turns: nothing until the
//! heading error exceeds the person's dead-band, then one minimum-jerk turn
//! of the body onto the target at up to the person's peak rate.
//! `turn_stop` and a free resource stop turning and hold the heading.

use nalgebra::Point2;

use crate::body::wrap_angle;
use crate::control::{Rotation, Targets};

use super::min_jerk;
use super::traits::PersonTraits;

/// Speed above which the person steers continuously, m/s.
pub const WALKING_SPEED: f64 = 0.3;
/// Angular acceleration limit of the body, rad/s².
const YAW_ACCEL: f64 = 6.0;
/// Shortest stepping turn, s.
const MIN_STEP: f64 = 0.4;
/// Yaw rate below which a standing person may start a step, rad/s.
const STILL_RATE: f64 = 0.05;

#[derive(Debug, Clone, Copy)]
struct Step {
    start: f64,
    amplitude: f64,
    elapsed: f64,
    duration: f64,
}

/// The turning state of one person.
#[derive(Debug, Clone, Default)]
pub struct Turn {
    /// Yaw rate, rad/s.
    pub yaw_rate: f64,
    step: Option<Step>,
    /// Stepping turns started so far.
    pub steps: usize,
}

impl Turn {
    /// One step of `dt`; returns the new heading.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        command: Option<Rotation>,
        position: Point2<f64>,
        yaw: f64,
        speed: f64,
        targets: &Targets,
        traits: &PersonTraits,
        dt: f64,
    ) -> f64 {
        let error = match command {
            Some(Rotation::TurnToward(t)) => {
                let to = targets.get(t) - position;
                (to.norm() > 0.3).then(|| wrap_angle(to.y.atan2(to.x) - yaw))
            }
            _ => None,
        };
        if let Some(mut s) = self.step {
            let keep = error.is_some() && speed < WALKING_SPEED;
            if keep {
                s.elapsed += dt;
                let tau = (s.elapsed / s.duration).min(1.0);
                let (p, _) = min_jerk(tau);
                let (_, v) = min_jerk((s.elapsed + 0.5 * dt).min(s.duration) / s.duration);
                self.yaw_rate = if tau >= 1.0 {
                    0.0
                } else {
                    s.amplitude * v / s.duration
                };
                let new = wrap_angle(s.start + s.amplitude * p);
                self.step = (tau < 1.0).then_some(s);
                return new;
            }
            self.step = None;
        }
        let wanted = match error {
            Some(e) if speed >= WALKING_SPEED => {
                (traits.turn_gain * e).clamp(-traits.turn_peak, traits.turn_peak)
            }
            Some(e) if self.yaw_rate.abs() < STILL_RATE && e.abs() > traits.turn_deadband => {
                let duration = (1.875 * e.abs() / traits.turn_peak).max(MIN_STEP);
                self.step = Some(Step {
                    start: yaw,
                    amplitude: e,
                    elapsed: 0.0,
                    duration,
                });
                self.steps += 1;
                self.yaw_rate = 0.0;
                return yaw;
            }
            _ => 0.0,
        };
        let change = (wanted - self.yaw_rate).clamp(-YAW_ACCEL * dt, YAW_ACCEL * dt);
        self.yaw_rate = (self.yaw_rate + change).clamp(-traits.turn_peak, traits.turn_peak);
        if wanted == 0.0 && self.yaw_rate.abs() < 1e-4 {
            self.yaw_rate = 0.0;
        }
        wrap_angle(yaw + self.yaw_rate * dt)
    }
}
