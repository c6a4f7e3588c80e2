//! Gaze (the head resource): a saccade of the head onto the target (peak
//! speed growing with the amplitude up to the person's 270–400 °/s, a small
//! undershoot, ballistic: once started it runs to its end), then smooth
//! pursuit with a lag, catch-up saccades when the error grows past a
//! threshold, and a vestibulo-ocular cancellation of the body's own
//! rotation. The gaze carries a per-target bias; the head stays within the
//! neck range (a target behind needs the body to turn). A free head holds
//! still relative to the body.

use nalgebra::Point2;
use rand_chacha::ChaCha8Rng;

use crate::body::wrap_angle;
use crate::control::{Head, Targets};
use crate::human::standard_normal;

use super::min_jerk;
use super::traits::PersonTraits;

/// Amplitude constant of the main sequence `peak = vmax·(1 − e^(−A/A0))`.
pub const MAIN_SEQUENCE_A0: f64 = 15.0 * std::f64::consts::PI / 180.0;
/// Shortest saccade, s.
const MIN_SACCADE: f64 = 0.05;
/// Pause after a saccade before the next can start, s.
const REFRACTORY: f64 = 0.15;
/// Fastest smooth pursuit relative to the body, rad/s (100 °/s).
const PURSUIT_MAX: f64 = 100.0 * std::f64::consts::PI / 180.0;
/// Gain of the vestibulo-ocular cancellation of the body's rotation.
const VOR_GAIN: f64 = 0.95;

/// One head saccade (body frame), as logged for analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Saccade {
    /// Start time, s.
    pub t0: f64,
    /// Duration, s.
    pub duration: f64,
    /// Head yaw relative to the body at the start, rad.
    pub start: f64,
    /// Signed amplitude, rad.
    pub amplitude: f64,
    /// Planned peak speed, rad/s.
    pub peak: f64,
}

/// The gaze state of one person.
#[derive(Debug, Clone, Default)]
pub struct Gaze {
    /// Head yaw relative to the body, rad.
    pub head: f64,
    current: Option<Saccade>,
    since: f64,
    /// Every saccade so far.
    pub saccades: Vec<Saccade>,
}

impl Gaze {
    /// One step of `dt` at time `t`; `yaw_rate` is the body's. Returns the
    /// new head yaw relative to the body.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        t: f64,
        command: Option<Head>,
        position: Point2<f64>,
        yaw: f64,
        yaw_rate: f64,
        targets: &Targets,
        traits: &PersonTraits,
        dt: f64,
        rng: &mut ChaCha8Rng,
    ) -> f64 {
        let neck = traits.neck_limit;
        self.since += dt;
        if let Some(s) = self.current {
            let tau = ((t + dt - s.t0) / s.duration).min(1.0);
            self.head = (s.start + s.amplitude * min_jerk(tau).0).clamp(-neck, neck);
            if tau >= 1.0 {
                self.current = None;
                self.since = 0.0;
            }
            return self.head;
        }
        let Some(Head::LookAt(target)) = command else {
            return self.head;
        };
        let to = targets.get(target) - position;
        if to.norm() < 1e-6 {
            return self.head;
        }
        let raw = wrap_angle(to.y.atan2(to.x) + traits.gaze_bias_of(target) - yaw);
        let wanted = raw.clamp(-neck, neck);
        let error = wanted - self.head;
        if error.abs() > traits.saccade_threshold && self.since >= REFRACTORY {
            let undershoot =
                (traits.saccade_undershoot * (1.0 + 0.3 * standard_normal(rng))).clamp(0.0, 0.3);
            let amplitude = error * (1.0 - undershoot);
            let peak = traits.saccade_peak * (1.0 - (-amplitude.abs() / MAIN_SEQUENCE_A0).exp());
            let duration = (1.875 * amplitude.abs() / peak).max(MIN_SACCADE);
            let s = Saccade {
                t0: t,
                duration,
                start: self.head,
                amplitude,
                peak: 1.875 * amplitude.abs() / duration,
            };
            self.saccades.push(s);
            self.current = Some(s);
            let tau = (dt / duration).min(1.0);
            self.head = (s.start + amplitude * min_jerk(tau).0).clamp(-neck, neck);
            return self.head;
        }
        let vor = if raw.abs() < neck {
            -VOR_GAIN * yaw_rate
        } else {
            0.0
        };
        let rate = (traits.pursuit_gain * error + vor).clamp(-PURSUIT_MAX, PURSUIT_MAX);
        self.head = (self.head + rate * dt).clamp(-neck, neck);
        self.head
    }
}
