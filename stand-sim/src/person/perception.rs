//! What the person perceives: the visitor as seen a visual latency ago and
//! the visitor–stand distance `d` judged with a slowly drifting error (an
//! Ornstein–Uhlenbeck process of a few centimetres).

use std::collections::VecDeque;

use nalgebra::Point2;
use rand_chacha::ChaCha8Rng;

use crate::human::standard_normal;

/// The running perception of one person.
#[derive(Debug, Clone)]
pub struct Perception {
    /// Past visitor positions, oldest first; the front is the perceived one.
    seen: VecDeque<Point2<f64>>,
    latency_ticks: usize,
    error: f64,
    error_sd: f64,
    a: f64,
    b: f64,
}

impl Perception {
    /// Starts with the visitor at `visitor`, a latency of `latency` s, a
    /// `d` error of stationary standard deviation `error_sd` and correlation
    /// time `tau`, at time step `dt`; the initial error is drawn from `rng`.
    pub fn new(
        visitor: Point2<f64>,
        latency: f64,
        error_sd: f64,
        tau: f64,
        dt: f64,
        rng: &mut ChaCha8Rng,
    ) -> Self {
        let latency_ticks = (latency / dt).round().max(0.0) as usize;
        let a = (-dt / tau).exp();
        Self {
            seen: VecDeque::from(vec![visitor; latency_ticks + 1]),
            latency_ticks,
            error: error_sd * standard_normal(rng),
            error_sd,
            a,
            b: (1.0 - a * a).sqrt(),
        }
    }

    /// Takes in the visitor's true position now; returns the perceived
    /// visitor position and the judged `d` (never negative).
    pub fn observe(
        &mut self,
        visitor: Point2<f64>,
        stand: Point2<f64>,
        rng: &mut ChaCha8Rng,
    ) -> (Point2<f64>, f64) {
        self.seen.push_back(visitor);
        while self.seen.len() > self.latency_ticks + 1 {
            self.seen.pop_front();
        }
        let perceived = self.seen.front().copied().unwrap_or(visitor);
        self.error = self.a * self.error + self.b * self.error_sd * standard_normal(rng);
        let d = (nalgebra::distance(&perceived, &stand) + self.error).max(0.0);
        (perceived, d)
    }
}
