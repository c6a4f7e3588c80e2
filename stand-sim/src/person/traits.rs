//! The per-person draws: every constant of one demonstrator ("a person"),
//! drawn once per demonstration from the ranges documented in
//! [`super`](crate::person) with a seeded ChaCha8 generator.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::control::Target;
use crate::error::ConfigError;

/// The generator stream of the per-person draws (other streams: per-event
/// draws of the same seed, see [`crate::person`]).
pub(crate) const TRAIT_STREAM: u64 = 11;

/// Which people the traits are drawn from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Population {
    /// The documented ranges (the realistic demonstrator).
    #[default]
    Typical,
    /// Every documented range twice as wide about its centre, never below
    /// half its low end (so every value keeps its sign), and the walking
    /// pace no faster than the walking body's 1.3 m/s: slower and quicker
    /// reactions, slower walkers, slower and faster wavers and turners,
    /// wider dead-bands, a noisier judgement of `d`. People the learner was
    /// not tuned on.
    Wide,
}

impl Population {
    /// The range a documented range `lo..=hi` becomes.
    pub fn range(self, lo: f64, hi: f64) -> (f64, f64) {
        match self {
            Population::Typical => (lo, hi),
            Population::Wide => {
                let (centre, width) = ((lo + hi) / 2.0, hi - lo);
                ((centre - width).max(lo / 2.0), centre + width)
            }
        }
    }
}

/// Every constant of one person. Angles in radians, distances in metres,
/// times in seconds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonTraits {
    /// Visual latency of the perceived visitor, s (0.08–0.12).
    pub visual_latency: f64,
    /// Stationary standard deviation of the error on the judged `d`, m (0.02–0.05).
    pub d_error_sd: f64,
    /// Correlation time of that error, s (3–8).
    pub d_error_tau: f64,
    /// Median reaction delay per resource, [`crate::Resource::ALL`] order, s.
    /// The head's is drawn in 0.18–0.26; the wheels add 0.02–0.10, the arm
    /// 0.05–0.12.
    pub reaction_median: [f64; 4],
    /// Log-normal spread of the per-switch delay around the median (0.2–0.3).
    pub reaction_spread: f64,
    /// Peak walking speed, m/s (0.6–1.3).
    pub peak_speed: f64,
    /// Acceleration limit of walking, m/s² (0.5–1.0).
    pub accel: f64,
    /// Braking deceleration, m/s² (0.4–0.8).
    pub brake: f64,
    /// Sideways walking speed as a fraction of the peak (0.5–0.7).
    pub side_factor: f64,
    /// Backward walking speed as a fraction of the peak (0.45–0.65).
    pub back_factor: f64,
    /// Where a walk toward each target stops short of it, [`Target::ALL`]
    /// order: visitor 0.8–1.1, stand 0.6–0.9, intercept 0.5–0.7.
    pub stop_distance: [f64; 3],
    /// Personal-space radius within which walking slows down, m (1.0–1.5).
    pub personal_space: f64,
    /// Peak turning rate, rad/s (60–120 °/s).
    pub turn_peak: f64,
    /// Heading error that triggers a stepping turn while standing (5–10°).
    pub turn_deadband: f64,
    /// Proportional gain of continuous turning while walking, 1/s (2–3).
    pub turn_gain: f64,
    /// Peak head speed of a large saccade, rad/s (270–400 °/s).
    pub saccade_peak: f64,
    /// Mean saccade undershoot, fraction of the amplitude (0.05–0.10).
    pub saccade_undershoot: f64,
    /// Gaze error that triggers a (catch-up) saccade (6–10°).
    pub saccade_threshold: f64,
    /// Smooth-pursuit gain on the gaze error, 1/s (3–6): the pursuit's lag.
    pub pursuit_gain: f64,
    /// Gaze bias per target, [`Target::ALL`] order (±1–4°).
    pub gaze_bias: [f64; 3],
    /// Neck range, ± (75–85°).
    pub neck_limit: f64,
    /// Mean minimum-jerk reach duration, s (0.5–0.7; per reach ±0.1 within 0.4–0.8).
    pub reach_duration: f64,
    /// Waving frequency, Hz (1.2–2.0).
    pub wave_frequency: f64,
    /// Waving lateral amplitude (half the sweep), m (0.10–0.20).
    pub wave_amplitude: f64,
    /// Time the waving takes to start or stop, s (0.3–0.6).
    pub wave_ramp: f64,
    /// Shoulder height, m (1.35–1.50).
    pub shoulder_height: f64,
    /// Shoulder offset to the left of the body centre, m (0.17–0.22);
    /// negative: the right shoulder, a person who gestures with the right
    /// arm (`DemonstratorSetup::right_arm`).
    pub shoulder_left: f64,
    /// Shoulder–hand distance with the arm stretched, m (0.60–0.70).
    pub arm_length: f64,
    /// Where pointing aims: the visitor's chest height, m (1.2–1.4).
    pub chest_height: f64,
    /// Where pointing aims: the stand's top, m (1.0–1.2).
    pub stand_height: f64,
    /// Stride frequency at the peak speed, Hz (0.8–1.0).
    pub stride_frequency: f64,
    /// Lateral pelvis sway amplitude at walking speed, m (0.015–0.03).
    pub sway_amplitude: f64,
    /// Pelvis yaw oscillation amplitude while walking (1–3°).
    pub yaw_oscillation: f64,
    /// Postural sway while standing, standard deviation per axis, m (0.003–0.006).
    pub posture_sd: f64,
    /// Postural yaw sway while standing, standard deviation (0.2–0.5°).
    pub posture_yaw_sd: f64,
}

impl PersonTraits {
    /// One person drawn from the documented ranges under `seed`.
    pub fn draw(seed: u64) -> Self {
        Self::draw_from(seed, Population::Typical)
    }

    /// One person of `population` under `seed`: [`Population::Typical`] is
    /// [`PersonTraits::draw`].
    pub fn draw_from(seed: u64, population: Population) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(TRAIT_STREAM);
        let rng = std::cell::RefCell::new(rng);
        // A trait in its (population's) range, at most `cap`; a fair coin.
        let capped = |lo: f64, hi: f64, cap: f64| {
            let (lo, hi) = population.range(lo, hi);
            rng.borrow_mut().gen_range(lo..=hi.min(cap))
        };
        let u = |lo: f64, hi: f64| capped(lo, hi, f64::INFINITY);
        let coin = || rng.borrow_mut().gen_range(0.0..=1.0) < 0.5;
        // A walker's pace stops at the walking body's top speed.
        let top = crate::body::BodyParams::human().max_speed;
        let deg = |d: f64| d.to_radians();
        let head = u(0.18, 0.26);
        let rotation = head + u(0.02, 0.10);
        let translation = head + u(0.02, 0.10);
        let arm = head + u(0.05, 0.12);
        let sign_bias = |lo: f64, hi: f64| {
            let m = u(lo, hi);
            if coin() {
                -m
            } else {
                m
            }
        };
        let gaze_bias = [
            deg(sign_bias(1.0, 4.0)),
            deg(sign_bias(1.0, 4.0)),
            deg(sign_bias(1.0, 4.0)),
        ];
        Self {
            visual_latency: u(0.08, 0.12),
            d_error_sd: u(0.02, 0.05),
            d_error_tau: u(3.0, 8.0),
            reaction_median: [rotation, translation, head, arm],
            reaction_spread: u(0.2, 0.3),
            peak_speed: capped(0.6, 1.3, top),
            accel: u(0.5, 1.0),
            brake: u(0.4, 0.8),
            side_factor: u(0.5, 0.7),
            back_factor: u(0.45, 0.65),
            stop_distance: [u(0.8, 1.1), u(0.6, 0.9), u(0.5, 0.7)],
            personal_space: u(1.0, 1.5),
            turn_peak: deg(u(60.0, 120.0)),
            turn_deadband: deg(u(5.0, 10.0)),
            turn_gain: u(2.0, 3.0),
            saccade_peak: deg(u(270.0, 400.0)),
            saccade_undershoot: u(0.05, 0.10),
            saccade_threshold: deg(u(6.0, 10.0)),
            pursuit_gain: u(3.0, 6.0),
            gaze_bias,
            neck_limit: deg(u(75.0, 85.0)),
            reach_duration: u(0.5, 0.7),
            wave_frequency: u(1.2, 2.0),
            wave_amplitude: u(0.10, 0.20),
            wave_ramp: u(0.3, 0.6),
            shoulder_height: u(1.35, 1.50),
            shoulder_left: u(0.17, 0.22),
            arm_length: u(0.60, 0.70),
            chest_height: u(1.2, 1.4),
            stand_height: u(1.0, 1.2),
            stride_frequency: u(0.8, 1.0),
            sway_amplitude: u(0.015, 0.03),
            yaw_oscillation: deg(u(1.0, 3.0)),
            posture_sd: u(0.003, 0.006),
            posture_yaw_sd: deg(u(0.2, 0.5)),
        }
    }

    /// Where a walk toward `target` stops short of it, m.
    pub fn stop_distance_of(&self, target: Target) -> f64 {
        self.stop_distance[target_index(target)]
    }

    /// The gaze bias on `target`, radians.
    pub fn gaze_bias_of(&self, target: Target) -> f64 {
        self.gaze_bias[target_index(target)]
    }

    /// Checks that every value is finite and in a range a body can execute
    /// (positive rates, gains and durations; the arm reaching its waving
    /// centre; a neck range below 180°).
    pub fn validate(&self) -> Result<(), ConfigError> {
        let positive = [
            ("visual_latency", self.visual_latency),
            ("d_error_tau", self.d_error_tau),
            ("peak_speed", self.peak_speed),
            ("accel", self.accel),
            ("brake", self.brake),
            ("side_factor", self.side_factor),
            ("back_factor", self.back_factor),
            ("personal_space", self.personal_space),
            ("turn_peak", self.turn_peak),
            ("turn_gain", self.turn_gain),
            ("saccade_peak", self.saccade_peak),
            ("saccade_threshold", self.saccade_threshold),
            ("pursuit_gain", self.pursuit_gain),
            ("neck_limit", self.neck_limit),
            ("reach_duration", self.reach_duration),
            ("wave_frequency", self.wave_frequency),
            ("wave_ramp", self.wave_ramp),
            ("arm_length", self.arm_length),
            ("stride_frequency", self.stride_frequency),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(invalid(name, format!("{v} must be finite and > 0")));
            }
        }
        let mut non_negative = vec![
            ("d_error_sd", self.d_error_sd),
            ("reaction_spread", self.reaction_spread),
            ("turn_deadband", self.turn_deadband),
            ("saccade_undershoot", self.saccade_undershoot),
            ("wave_amplitude", self.wave_amplitude),
            ("shoulder_height", self.shoulder_height),
            ("chest_height", self.chest_height),
            ("stand_height", self.stand_height),
            ("sway_amplitude", self.sway_amplitude),
            ("yaw_oscillation", self.yaw_oscillation),
            ("posture_sd", self.posture_sd),
            ("posture_yaw_sd", self.posture_yaw_sd),
        ];
        non_negative.extend(self.reaction_median.map(|v| ("reaction_median", v)));
        non_negative.extend(self.stop_distance.map(|v| ("stop_distance", v)));
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(name, format!("{v} must be finite and >= 0")));
            }
        }
        if self
            .gaze_bias
            .iter()
            .any(|b| !b.is_finite() || b.abs() > 0.5)
            || !self.shoulder_left.is_finite()
        {
            return Err(invalid(
                "gaze_bias",
                "gaze biases must be finite and within ±0.5 rad; the shoulder finite".into(),
            ));
        }
        if self.neck_limit >= std::f64::consts::PI {
            return Err(invalid("neck_limit", "must be below π".to_string()));
        }
        if self.saccade_undershoot >= 0.5 {
            return Err(invalid(
                "saccade_undershoot",
                "must be below 0.5".to_string(),
            ));
        }
        if self
            .reaction_median
            .iter()
            .any(|&m| m > crate::human::MAX_REACTION_DELAY)
        {
            return Err(invalid(
                "reaction_median",
                format!("exceeds {} s", crate::human::MAX_REACTION_DELAY),
            ));
        }
        if self.peak_speed > 3.0 || self.turn_peak > 10.0 || self.saccade_peak > 20.0 {
            return Err(invalid(
                "peak_speed",
                "peak speeds beyond a human's (3 m/s, 10 rad/s, 20 rad/s)".to_string(),
            ));
        }
        if self.wave_amplitude > 0.5 * self.arm_length {
            return Err(invalid(
                "wave_amplitude",
                "must be at most half the arm's length".to_string(),
            ));
        }
        Ok(())
    }
}

/// Index of a target in [`Target::ALL`].
pub(crate) fn target_index(target: Target) -> usize {
    match target {
        Target::Visitor => 0,
        Target::Stand => 1,
        Target::Intercept => 2,
    }
}

pub(crate) fn invalid(field: &str, reason: String) -> ConfigError {
    ConfigError::Invalid {
        field: field.to_string(),
        reason,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_are_valid_seeded_and_vary() {
        let a = PersonTraits::draw(3);
        assert_eq!(a, PersonTraits::draw(3));
        assert_ne!(a, PersonTraits::draw(4));
        for seed in 0..200 {
            let p = PersonTraits::draw(seed);
            p.validate().unwrap();
            assert!((0.6..=1.3).contains(&p.peak_speed));
            assert!(p.reaction_median[2] < p.reaction_median[3]);
        }
        let mut bad = a;
        bad.peak_speed = f64::NAN;
        assert!(bad.validate().is_err());
    }

    #[test]
    fn the_wide_population_spreads_twice_as_far_and_stays_valid() {
        assert_eq!(Population::Typical.range(0.6, 1.3), (0.6, 1.3));
        let (lo, hi) = Population::Wide.range(0.6, 1.3);
        assert!((lo - 0.3).abs() < 1e-12 && (hi - 1.65).abs() < 1e-12);
        let (lo, hi) = Population::Wide.range(0.18, 0.26);
        assert!((lo - 0.14).abs() < 1e-12 && (hi - 0.30).abs() < 1e-12);
        // Typical is `draw`, bit for bit; wide people are other people.
        assert_eq!(
            PersonTraits::draw_from(5, Population::Typical),
            PersonTraits::draw(5)
        );
        assert_ne!(
            PersonTraits::draw_from(5, Population::Wide),
            PersonTraits::draw(5)
        );
        let (mut slow, mut fast, mut late, mut negative) = (0, 0, 0, 0);
        for seed in 0..400 {
            let p = PersonTraits::draw_from(seed, Population::Wide);
            p.validate().unwrap();
            assert!((0.3..=1.3).contains(&p.peak_speed));
            slow += usize::from(p.peak_speed < 0.6);
            fast += usize::from(p.wave_frequency > 2.0);
            late += usize::from(p.reaction_median[2] > 0.26);
            negative += usize::from(p.gaze_bias[0] < 0.0);
        }
        // Outside the typical ranges on both sides, about a quarter each
        // (slow walkers are clamped at half the low end); the gaze bias's
        // sign is still a fair coin.
        assert!(slow > 40 && fast > 70 && late > 70, "{slow} {fast} {late}");
        assert!((150..250).contains(&negative), "{negative}");
    }
}
