//! Gait and posture: while walking, a lateral pelvis sway once per stride
//! (about 0.9 Hz, 1.5–3 cm), a small pelvis yaw oscillation and a vertical
//! bob at the step frequency; while standing, a slow postural sway
//! (Ornstein–Uhlenbeck, a few millimetres and a few tenths of a degree).

use rand_chacha::ChaCha8Rng;

use crate::human::standard_normal;

use super::traits::PersonTraits;

/// Speed at which the gait's oscillations reach their full size, m/s.
const FULL_GAIT: f64 = 0.5;
/// Correlation time of the postural sway, s.
const POSTURE_TAU: f64 = 1.5;
/// Vertical bob of the shoulders at full gait, m.
const BOB: f64 = 0.01;

/// What the gait adds to the body's pose this tick.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GaitOffset {
    /// Sideways offset (to the body's left), m.
    pub left: f64,
    /// Forward offset, m.
    pub forward: f64,
    /// Added yaw, rad.
    pub yaw: f64,
    /// Added height of the shoulders, m.
    pub up: f64,
}

/// The gait state of one person.
#[derive(Debug, Clone, Default)]
pub struct Gait {
    phase: f64,
    posture: [f64; 3],
}

impl Gait {
    /// Advances by `dt` at walking `speed`; returns this tick's offsets.
    pub fn step(
        &mut self,
        speed: f64,
        traits: &PersonTraits,
        dt: f64,
        rng: &mut ChaCha8Rng,
    ) -> GaitOffset {
        let w = (speed / FULL_GAIT).clamp(0.0, 1.0);
        let f = traits.stride_frequency * (0.7 + 0.3 * (speed / traits.peak_speed).min(1.0));
        if w > 0.0 {
            self.phase = (self.phase + std::f64::consts::TAU * f * dt) % std::f64::consts::TAU;
        }
        let a = (-dt / POSTURE_TAU).exp();
        let b = (1.0 - a * a).sqrt();
        let sds = [traits.posture_sd, traits.posture_sd, traits.posture_yaw_sd];
        for (x, sd) in self.posture.iter_mut().zip(sds) {
            *x = a * *x + b * sd * standard_normal(rng);
        }
        let still = 1.0 - w;
        GaitOffset {
            left: w * traits.sway_amplitude * self.phase.sin() + still * self.posture[1],
            forward: still * self.posture[0],
            yaw: w * traits.yaw_oscillation * self.phase.cos() + still * self.posture[2],
            up: w * BOB * (2.0 * self.phase).cos(),
        }
    }
}
