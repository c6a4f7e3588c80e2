//! The left arm: minimum-jerk reaches of 0.4–0.8 s onto each new posture,
//! pointing aimed at the target's height (the visitor's chest, the stand's
//! top, the floor at the intercept point), waving above the shoulder at the
//! person's frequency and amplitude with a smooth start and stop, and a
//! freeze (or a free arm) that holds the hand in the body frame after a
//! short deceleration.
//!
//! The hand is relative to the shoulder, in the body frame (x forward, y
//! left, z up).

use nalgebra::{Point2, Vector3};
use rand_chacha::ChaCha8Rng;

use crate::body::limit_norm;
use crate::control::{Arm as ArmCommand, Target, Targets};
use crate::human::standard_normal;

use super::min_jerk;
use super::traits::PersonTraits;

/// Shortest and longest reach, s.
pub const REACH_RANGE: (f64, f64) = (0.4, 0.8);
/// Time constant of tracking a moving goal after a reach, s.
const TRACK_TAU: f64 = 0.2;
/// Time constant of the hand's deceleration on a freeze, s.
const FREEZE_TAU: f64 = 0.08;
/// Stretch of the arm when pointing, fraction of its length.
const POINT_STRETCH: f64 = 0.92;
/// Forearm length used for the waving arc, m.
const FOREARM: f64 = 0.3;

#[derive(Debug, Clone, Copy)]
struct Reach {
    start: Vector3<f64>,
    elapsed: f64,
    duration: f64,
}

/// The arm state of one person.
#[derive(Debug, Clone)]
pub struct ArmState {
    /// Hand without the waving oscillation (shoulder frame), m.
    base: Vector3<f64>,
    velocity: Vector3<f64>,
    reach: Option<Reach>,
    command: Option<ArmCommand>,
    envelope: f64,
    phase: f64,
}

/// `1` for a left arm, `-1` for a right one (a negative
/// [`PersonTraits::shoulder_left`]): which way is outward.
fn outward(traits: &PersonTraits) -> f64 {
    if traits.shoulder_left < 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// The hand hanging at rest (shoulder frame).
pub fn rest(traits: &PersonTraits) -> Vector3<f64> {
    Vector3::new(0.06, 0.05 * outward(traits), -0.95) * traits.arm_length
}

/// The centre of waving (shoulder frame): above the shoulder, a little
/// forward and outward.
pub fn wave_centre(traits: &PersonTraits) -> Vector3<f64> {
    Vector3::new(0.25, 0.12 * outward(traits), 0.55) * traits.arm_length
}

/// Smooth step on [0, 1].
fn smooth(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

impl ArmState {
    /// The hand at rest.
    pub fn new(traits: &PersonTraits) -> Self {
        Self {
            base: rest(traits),
            velocity: Vector3::zeros(),
            reach: None,
            command: None,
            envelope: 0.0,
            phase: 0.0,
        }
    }

    /// Where `point_toward target` puts the hand now (shoulder frame), for
    /// a shoulder at `shoulder` (world, with height) and body heading `yaw`.
    fn pointing(
        target: Target,
        shoulder: (Point2<f64>, f64),
        yaw: f64,
        targets: &Targets,
        traits: &PersonTraits,
    ) -> Option<Vector3<f64>> {
        let p = targets.get(target);
        let height = match target {
            Target::Visitor => traits.chest_height,
            Target::Stand => traits.stand_height,
            Target::Intercept => 0.0,
        };
        let d = p - shoulder.0;
        if d.norm() < 0.1 {
            return None;
        }
        let (s, c) = (-yaw).sin_cos();
        let body = Vector3::new(c * d.x - s * d.y, s * d.x + c * d.y, height - shoulder.1);
        Some(body.normalize() * (POINT_STRETCH * traits.arm_length))
    }

    /// One step of `dt` under `command`; returns the hand (shoulder frame).
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        command: Option<ArmCommand>,
        shoulder: (Point2<f64>, f64),
        yaw: f64,
        targets: &Targets,
        traits: &PersonTraits,
        dt: f64,
        rng: &mut ChaCha8Rng,
    ) -> Vector3<f64> {
        let moving = matches!(
            command,
            Some(ArmCommand::PointToward(_) | ArmCommand::Waving)
        );
        if command != self.command {
            self.command = command;
            self.reach = moving.then(|| {
                let jitter = 0.1 * standard_normal(rng).clamp(-1.0, 1.0);
                Reach {
                    start: self.base,
                    elapsed: 0.0,
                    duration: (traits.reach_duration + jitter).clamp(REACH_RANGE.0, REACH_RANGE.1),
                }
            });
        }
        let goal = match command {
            Some(ArmCommand::PointToward(t)) => Self::pointing(t, shoulder, yaw, targets, traits),
            Some(ArmCommand::Waving) => Some(wave_centre(traits)),
            Some(ArmCommand::ArmFreeze) | None => None,
        };
        let before = self.base;
        match (goal, self.reach.as_mut()) {
            (Some(goal), Some(r)) => {
                r.elapsed += dt;
                let tau = (r.elapsed / r.duration).min(1.0);
                self.base = r.start + (goal - r.start) * min_jerk(tau).0;
                if tau >= 1.0 {
                    self.reach = None;
                }
            }
            (Some(goal), None) => {
                self.base += (goal - self.base) * (1.0 - (-dt / TRACK_TAU).exp());
            }
            (None, _) => {
                self.velocity *= (-dt / FREEZE_TAU).exp();
                self.base += self.velocity * dt;
            }
        }
        self.base = limit_norm(self.base, traits.arm_length);
        if goal.is_some() {
            self.velocity = (self.base - before) / dt;
        }
        // Waving: the oscillation fades in once the reach is half done and
        // fades out on any other command.
        let waving = command == Some(ArmCommand::Waving)
            && self.reach.is_none_or(|r| r.elapsed >= 0.5 * r.duration);
        let step = dt / traits.wave_ramp;
        self.envelope = if waving {
            (self.envelope + step).min(1.0)
        } else {
            (self.envelope - step).max(0.0)
        };
        if self.envelope > 0.0 {
            self.phase = (self.phase + std::f64::consts::TAU * traits.wave_frequency * dt)
                % std::f64::consts::TAU;
        } else {
            self.phase = 0.0;
        }
        let e = smooth(self.envelope);
        let lateral = e * traits.wave_amplitude * self.phase.sin();
        let dip = lateral * lateral / (2.0 * FOREARM);
        limit_norm(
            self.base + Vector3::new(0.0, lateral, -dip),
            traits.arm_length,
        )
    }
}
