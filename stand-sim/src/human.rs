//! The human demonstrator's imperfections: a reaction delay between deciding
//! a command and its effect, and imperfect control (per-run gain errors and
//! smooth velocity noise). The body itself is [`BodyParams::human`] driven by
//! the same controllers as the robot ([`crate::control`]).
//!
//! * Delay: a command decided at tick `k` takes effect at tick
//!   `k + round(reaction_delay / dt)`; before the first delayed command
//!   arrives every resource is free.
//! * Gains: each controller gain (`k_yaw`, `k_position`, `k_head`, `k_arm`) is
//!   multiplied once per run by a factor drawn uniformly from
//!   `[1 − gain_spread, 1 + gain_spread]`.
//! * Noise: an Ornstein–Uhlenbeck process (stationary standard deviation as
//!   given, correlation time `noise_time_constant`) is added to each desired
//!   velocity: base velocity (per axis), yaw rate, head rate and hand velocity
//!   (per axis). The body's limits still apply after the noise.
//!
//! Everything is drawn from one ChaCha8 generator seeded with
//! [`HumanModel::seed`], in a fixed order, so a seed always gives the same run.

use std::collections::VecDeque;

use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::body::{BodyParams, Setpoint};
use crate::control::MotorCommands;
use crate::error::ConfigError;

/// Longest reaction delay accepted, seconds.
pub const MAX_REACTION_DELAY: f64 = 5.0;

/// How imperfect a human demonstrator is (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HumanModel {
    /// Time between deciding a command and its effect, seconds.
    pub reaction_delay: f64,
    /// Relative spread of the per-run gain factors (0.2 = ±20 %).
    pub gain_spread: f64,
    /// Standard deviation of the base velocity noise, per axis, m/s.
    pub velocity_noise: f64,
    /// Standard deviation of the yaw rate noise, rad/s.
    pub yaw_rate_noise: f64,
    /// Standard deviation of the head rate noise, rad/s.
    pub head_rate_noise: f64,
    /// Standard deviation of the hand velocity noise, per axis, m/s.
    pub hand_noise: f64,
    /// Correlation time of the noise, seconds.
    pub noise_time_constant: f64,
    /// Seed of the generator.
    pub seed: u64,
}

impl Default for HumanModel {
    /// 0.2 s delay, ±20 % gains, 0.02 m/s, 0.05 rad/s, 0.05 rad/s and
    /// 0.03 m/s noise with a 0.5 s correlation time, seed 0.
    fn default() -> Self {
        Self {
            reaction_delay: 0.2,
            gain_spread: 0.2,
            velocity_noise: 0.02,
            yaw_rate_noise: 0.05,
            head_rate_noise: 0.05,
            hand_noise: 0.03,
            noise_time_constant: 0.5,
            seed: 0,
        }
    }
}

impl HumanModel {
    /// The default model with another seed.
    pub fn seeded(seed: u64) -> Self {
        Self {
            seed,
            ..Self::default()
        }
    }

    /// A perfect "human": no delay, no gain error, no noise.
    pub fn perfect() -> Self {
        Self {
            reaction_delay: 0.0,
            gain_spread: 0.0,
            velocity_noise: 0.0,
            yaw_rate_noise: 0.0,
            head_rate_noise: 0.0,
            hand_noise: 0.0,
            noise_time_constant: 0.5,
            seed: 0,
        }
    }

    /// Checks that every value is finite and non-negative, the delay at most
    /// [`MAX_REACTION_DELAY`], the gain spread below 1 and the time constant
    /// positive.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (name, v) in [
            ("reaction_delay", self.reaction_delay),
            ("gain_spread", self.gain_spread),
            ("velocity_noise", self.velocity_noise),
            ("yaw_rate_noise", self.yaw_rate_noise),
            ("head_rate_noise", self.head_rate_noise),
            ("hand_noise", self.hand_noise),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ConfigError::Invalid {
                    field: name.to_string(),
                    reason: format!("{v} must be finite and >= 0"),
                });
            }
        }
        if self.reaction_delay > MAX_REACTION_DELAY {
            return Err(ConfigError::Invalid {
                field: "reaction_delay".to_string(),
                reason: format!("{} s exceeds {MAX_REACTION_DELAY} s", self.reaction_delay),
            });
        }
        if self.gain_spread >= 1.0 {
            return Err(ConfigError::Invalid {
                field: "gain_spread".to_string(),
                reason: format!("{} must be < 1", self.gain_spread),
            });
        }
        if !(self.noise_time_constant.is_finite() && self.noise_time_constant > 0.0) {
            return Err(ConfigError::Invalid {
                field: "noise_time_constant".to_string(),
                reason: format!("{} must be finite and > 0", self.noise_time_constant),
            });
        }
        Ok(())
    }
}

/// A standard normal draw (Box–Muller).
pub(crate) fn standard_normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.gen::<f64>(); // (0, 1]
    let u2: f64 = rng.gen::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// The running imperfections of one human during one simulation.
#[derive(Debug, Clone)]
pub struct Imperfection {
    model: HumanModel,
    rng: ChaCha8Rng,
    pending: VecDeque<MotorCommands>,
    delay_ticks: usize,
    /// Noise state: vx, vy, yaw rate, head rate, hand x, y, z.
    noise: [f64; 7],
}

impl Imperfection {
    /// Starts the imperfections for time step `dt`; returns them with the
    /// body parameters whose gains carry this run's errors.
    pub fn new(
        model: &HumanModel,
        params: &BodyParams,
        dt: f64,
    ) -> Result<(Self, BodyParams), ConfigError> {
        model.validate()?;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ConfigError::Invalid {
                field: "dt".to_string(),
                reason: format!("{dt} must be finite and > 0"),
            });
        }
        let mut rng = ChaCha8Rng::seed_from_u64(model.seed);
        let spread = model.gain_spread;
        let mut factor = || {
            if spread > 0.0 {
                rng.gen_range(1.0 - spread..=1.0 + spread)
            } else {
                1.0
            }
        };
        let mut scaled = *params;
        scaled.k_yaw *= factor();
        scaled.k_position *= factor();
        scaled.k_head *= factor();
        scaled.k_arm *= factor();
        let delay_ticks = (model.reaction_delay / dt).round() as usize;
        Ok((
            Self {
                model: *model,
                rng,
                pending: VecDeque::from(vec![MotorCommands::FREE; delay_ticks]),
                delay_ticks,
                noise: [0.0; 7],
            },
            scaled,
        ))
    }

    /// The delay in whole ticks.
    pub fn delay_ticks(&self) -> usize {
        self.delay_ticks
    }

    /// Queues the command decided now and returns the one in effect now.
    pub fn delay(&mut self, decided: MotorCommands) -> MotorCommands {
        self.pending.push_back(decided);
        self.pending.pop_front().unwrap_or(decided)
    }

    /// Adds this tick's control noise to a setpoint (advancing the noise
    /// processes by `dt`).
    pub fn perturb(&mut self, set: &mut Setpoint, dt: f64) {
        let m = self.model;
        let sigmas = [
            m.velocity_noise,
            m.velocity_noise,
            m.yaw_rate_noise,
            m.head_rate_noise,
            m.hand_noise,
            m.hand_noise,
            m.hand_noise,
        ];
        let a = (-dt / m.noise_time_constant).exp();
        let b = (1.0 - a * a).sqrt();
        for (x, sigma) in self.noise.iter_mut().zip(sigmas) {
            let n = standard_normal(&mut self.rng);
            *x = a * *x + b * sigma * n;
        }
        let n = self.noise;
        set.velocity += Vector2::new(n[0], n[1]);
        set.yaw_rate += n[2];
        set.head_rate += n[3];
        set.hand_velocity += Vector3::new(n[4], n[5], n[6]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{Rotation, Target};

    #[test]
    fn commands_take_effect_after_the_reaction_delay() {
        let (mut imp, _) =
            Imperfection::new(&HumanModel::default(), &BodyParams::human(), 0.01).unwrap();
        assert_eq!(imp.delay_ticks(), 20);
        let turn = MotorCommands {
            rotation: Some(Rotation::TurnToward(Target::Visitor)),
            ..MotorCommands::FREE
        };
        let effective: Vec<MotorCommands> = (0..40).map(|_| imp.delay(turn)).collect();
        assert!(effective[..20].iter().all(|c| *c == MotorCommands::FREE));
        assert!(effective[20..].iter().all(|c| *c == turn));
        let (mut none, _) =
            Imperfection::new(&HumanModel::perfect(), &BodyParams::human(), 0.01).unwrap();
        assert_eq!(none.delay(turn), turn);
    }

    #[test]
    fn gains_vary_within_the_spread_and_per_seed() {
        let p = BodyParams::human();
        let (_, a) = Imperfection::new(&HumanModel::seeded(1), &p, 0.01).unwrap();
        let (_, b) = Imperfection::new(&HumanModel::seeded(1), &p, 0.01).unwrap();
        let (_, c) = Imperfection::new(&HumanModel::seeded(2), &p, 0.01).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, c);
        for k in [a.k_yaw / p.k_yaw, a.k_head / p.k_head, a.k_arm / p.k_arm] {
            assert!((0.8..=1.2).contains(&k));
        }
    }

    #[test]
    fn noise_has_the_configured_spread() {
        let model = HumanModel::seeded(3);
        let (mut imp, _) = Imperfection::new(&model, &BodyParams::human(), 0.01).unwrap();
        let mut samples = Vec::new();
        for _ in 0..200_000 {
            let mut set = Setpoint {
                velocity: Vector2::zeros(),
                accel: 1.0,
                yaw_rate: 0.0,
                yaw_accel: 1.0,
                head_rate: 0.0,
                hand_velocity: Vector3::zeros(),
            };
            imp.perturb(&mut set, 0.01);
            samples.push(set.velocity.x);
        }
        let var = samples.iter().map(|x| x * x).sum::<f64>() / samples.len() as f64;
        let sd = var.sqrt();
        assert!((sd - model.velocity_noise).abs() < 0.004, "sd {sd}");
        // Correlated: consecutive samples are close.
        let lag1 =
            samples.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / var / (samples.len() - 1) as f64;
        assert!(lag1 > 0.9, "lag-1 correlation {lag1}");
    }

    #[test]
    fn invalid_models_are_rejected() {
        let p = BodyParams::human();
        let m = HumanModel {
            reaction_delay: -0.1,
            ..HumanModel::default()
        };
        assert!(Imperfection::new(&m, &p, 0.01).is_err());
        let m = HumanModel {
            gain_spread: 1.5,
            ..HumanModel::default()
        };
        assert!(Imperfection::new(&m, &p, 0.01).is_err());
        assert!(Imperfection::new(&HumanModel::default(), &p, 0.0).is_err());
    }
}
