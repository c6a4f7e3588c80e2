//! Visitors: the paper's three scripted behaviors (approach, pass-by,
//! return) and the [`VisitorMotion`] interface that recorded tracks
//! ([`crate::track::TrackVisitor`]) implement too.
//!
//! A scripted visitor is a point whose velocity tracks a *desired* velocity
//! under an acceleration limit ([`VisitorParams::accel`]), so its velocity is
//! continuous. The desired velocity comes from a small phase machine:
//!
//! * walking: along +x at [`VisitorParams::speed`] on the lane
//!   y = [`VisitorParams::start`]`[1]` (a proportional lane-keeping correction
//!   plus a sinusoidal heading wobble);
//! * heading for the stand: straight toward the stand, slowing down with a
//!   square-root profile (half the acceleration limit) so that it stops
//!   [`VisitorParams::stop_distance`] from the stand;
//! * leaving (return behavior only): back along the lane toward −x.
//!
//! Behaviors ([`Behavior`]):
//! * [`Behavior::Approach`]: waits [`VisitorParams::enter_delay`] at its start
//!   (x ≈ −1, so d ≈ 5.8 m), walks, diverts toward the stand once it is within
//!   [`VisitorParams::divert_distance`] (≈ 2 m) of it, stops ≈ 0.5 m from the
//!   stand and stays there.
//! * [`Behavior::PassBy`]: walks through the corridor on a lane far from the
//!   stand and goes on walking past x = 6 (it never stops).
//! * [`Behavior::Return`]: walks past the stand until x ≥
//!   [`VisitorParams::turn_x`], turns around, heads for the stand, stays
//!   [`VisitorParams::dwell`] seconds ≈ 0.5 m from it, then walks back along
//!   its lane toward x < 0 and goes on walking.
//!
//! Variation is seeded: [`VisitorParams::sample`] draws every parameter
//! uniformly from the ranges of a [`VisitorVariation`] with a ChaCha8 generator,
//! so one seed always yields the same visitor.

use nalgebra::{Point2, Vector2};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::ConfigError;
use crate::world::WorldConfig;

/// Anything that moves like a visitor: scripted behaviors and replayed tracks.
pub trait VisitorMotion {
    /// Current position on the floor.
    fn position(&self) -> Point2<f64>;
    /// Current velocity, m/s.
    fn velocity(&self) -> Vector2<f64>;
    /// Advances the visitor by `dt` seconds.
    fn step(&mut self, dt: f64);
}

/// The paper's three visitor behaviors (figure "generalization" b, c, d).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Behavior {
    /// Walks in, diverts toward the stand at ≈ 2 m and stays at ≈ 0.5 m from it.
    Approach,
    /// Walks through the corridor without visiting, leaves at x > 6.
    PassBy,
    /// Passes the stand, comes back to it for a while, then leaves toward x < 0.
    Return,
}

/// Ranges (inclusive `(low, high)`) from which [`VisitorParams::sample`] draws.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VisitorVariation {
    /// Walking speed, m/s.
    pub speed: (f64, f64),
    /// Lane (y of the start and of the straight walk), metres.
    pub lane: (f64, f64),
    /// Start x, metres (the corridor entrance is x = 0).
    pub start_x: (f64, f64),
    /// Heading wobble amplitude, radians.
    pub wobble_amplitude: (f64, f64),
    /// Heading wobble frequency, Hz.
    pub wobble_frequency: (f64, f64),
    /// Time standing at the start before walking in, seconds.
    pub enter_delay: (f64, f64),
    /// Distance to the stand at which an approaching visitor diverts, metres.
    pub divert_distance: (f64, f64),
    /// Distance from the stand at which the visitor stops, metres.
    pub stop_distance: (f64, f64),
    /// x at which a returning visitor turns around, metres.
    pub turn_x: (f64, f64),
    /// Time a returning visitor stays at the stand, seconds.
    pub dwell: (f64, f64),
}

impl VisitorVariation {
    /// The default ranges for a behavior: speed 1.0–1.4 m/s, start x ≈ −1,
    /// wobble up to 0.05 rad at 0.3–0.7 Hz, no entry delay; lanes 1.0–1.8 m
    /// for an approach and 0.5–1.3 m (at least 1.4 m from the stand's y) for
    /// the pass-by and return behaviors; divert at 1.8–2.2 m, stop at
    /// 0.45–0.55 m; turn around at x = 5.3–5.8; dwell 2–3 s.
    pub fn for_behavior(behavior: Behavior) -> Self {
        let lane = match behavior {
            Behavior::Approach => (1.0, 1.8),
            Behavior::PassBy | Behavior::Return => (0.5, 1.3),
        };
        Self {
            speed: (1.0, 1.4),
            lane,
            start_x: (-1.1, -0.9),
            wobble_amplitude: (0.0, 0.05),
            wobble_frequency: (0.3, 0.7),
            enter_delay: (0.0, 0.0),
            divert_distance: (1.8, 2.2),
            stop_distance: (0.45, 0.55),
            turn_x: (5.3, 5.8),
            dwell: (2.0, 3.0),
        }
    }

    /// A slow visitor for 30–60 s demonstrations: walks at 0.15–0.25 m/s and
    /// enters after 2–4 s (the demonstrator waits at the stand meanwhile).
    pub fn slow(behavior: Behavior) -> Self {
        Self {
            speed: (0.15, 0.25),
            enter_delay: (2.0, 4.0),
            ..Self::for_behavior(behavior)
        }
    }

    fn ranges(&self) -> [(&'static str, (f64, f64)); 10] {
        [
            ("speed", self.speed),
            ("lane", self.lane),
            ("start_x", self.start_x),
            ("wobble_amplitude", self.wobble_amplitude),
            ("wobble_frequency", self.wobble_frequency),
            ("enter_delay", self.enter_delay),
            ("divert_distance", self.divert_distance),
            ("stop_distance", self.stop_distance),
            ("turn_x", self.turn_x),
            ("dwell", self.dwell),
        ]
    }
}

/// Every parameter of one scripted visitor (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VisitorParams {
    /// Which behavior it follows.
    pub behavior: Behavior,
    /// Start position `[x, y]`; y is also the lane it walks on.
    pub start: [f64; 2],
    /// Walking speed, m/s.
    pub speed: f64,
    /// Acceleration limit of the velocity tracking, m/s².
    pub accel: f64,
    /// Heading wobble amplitude, radians.
    pub wobble_amplitude: f64,
    /// Heading wobble frequency, Hz.
    pub wobble_frequency: f64,
    /// Heading wobble phase, radians.
    pub wobble_phase: f64,
    /// Time standing at the start before walking, seconds.
    pub enter_delay: f64,
    /// Approach: distance to the stand at which it diverts toward it, metres.
    pub divert_distance: f64,
    /// Approach and return: distance from the stand where it stops, metres.
    pub stop_distance: f64,
    /// Return: x at which it turns around, metres.
    pub turn_x: f64,
    /// Return: time spent at the stand, seconds.
    pub dwell: f64,
}

/// Gain of the lane keeping: heading correction `atan(LANE_GAIN · Δy)`.
const LANE_GAIN: f64 = 1.0;
/// Acceleration of a scripted visitor, m/s².
const VISITOR_ACCEL: f64 = 1.5;

impl VisitorParams {
    /// The middle of every default range of [`VisitorVariation::for_behavior`].
    pub fn nominal(behavior: Behavior) -> Self {
        let v = VisitorVariation::for_behavior(behavior);
        let mid = |r: (f64, f64)| (r.0 + r.1) / 2.0;
        Self {
            behavior,
            start: [mid(v.start_x), mid(v.lane)],
            speed: mid(v.speed),
            accel: VISITOR_ACCEL,
            wobble_amplitude: 0.0,
            wobble_frequency: mid(v.wobble_frequency),
            wobble_phase: 0.0,
            enter_delay: mid(v.enter_delay),
            divert_distance: mid(v.divert_distance),
            stop_distance: mid(v.stop_distance),
            turn_x: mid(v.turn_x),
            dwell: mid(v.dwell),
        }
    }

    /// Draws a visitor from `variation` with the seeded ChaCha8 generator.
    /// Fails if a range is reversed or not finite.
    pub fn sample(
        behavior: Behavior,
        variation: &VisitorVariation,
        seed: u64,
    ) -> Result<Self, ConfigError> {
        for (name, (lo, hi)) in variation.ranges() {
            if !(lo.is_finite() && hi.is_finite() && lo <= hi && (hi - lo).is_finite()) {
                return Err(ConfigError::Invalid {
                    field: name.to_string(),
                    reason: format!("range ({lo}, {hi}) must be finite with low <= high"),
                });
            }
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut draw = |r: (f64, f64)| {
            if r.0 == r.1 {
                r.0
            } else {
                rng.gen_range(r.0..=r.1)
            }
        };
        let start_x = draw(variation.start_x);
        let lane = draw(variation.lane);
        let params = Self {
            behavior,
            start: [start_x, lane],
            speed: draw(variation.speed),
            accel: VISITOR_ACCEL,
            wobble_amplitude: draw(variation.wobble_amplitude),
            wobble_frequency: draw(variation.wobble_frequency),
            wobble_phase: draw((0.0, std::f64::consts::TAU)),
            enter_delay: draw(variation.enter_delay),
            divert_distance: draw(variation.divert_distance),
            stop_distance: draw(variation.stop_distance),
            turn_x: draw(variation.turn_x),
            dwell: draw(variation.dwell),
        };
        params.validate()?;
        Ok(params)
    }

    /// Checks ranges: positive speed and acceleration, non-negative times and
    /// distances, everything finite.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let fields = [
            ("start.x", self.start[0], f64::NEG_INFINITY),
            ("start.y", self.start[1], f64::NEG_INFINITY),
            ("speed", self.speed, f64::MIN_POSITIVE),
            ("accel", self.accel, f64::MIN_POSITIVE),
            ("wobble_amplitude", self.wobble_amplitude, 0.0),
            ("wobble_frequency", self.wobble_frequency, 0.0),
            ("wobble_phase", self.wobble_phase, f64::NEG_INFINITY),
            ("enter_delay", self.enter_delay, 0.0),
            ("divert_distance", self.divert_distance, 0.0),
            ("stop_distance", self.stop_distance, 0.0),
            ("turn_x", self.turn_x, f64::NEG_INFINITY),
            ("dwell", self.dwell, 0.0),
        ];
        for (name, value, min) in fields {
            if !value.is_finite() || value < min {
                return Err(ConfigError::Invalid {
                    field: name.to_string(),
                    reason: format!("{value} must be finite and >= {min}"),
                });
            }
        }
        Ok(())
    }
}

/// Where a scripted visitor is in its behavior.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Standing at the start until `enter_delay` has passed.
    Waiting,
    /// Walking along the lane toward +x.
    Walking,
    /// Heading for the stand (approach after diverting, return after turning).
    ToStand,
    /// At the stand; `remaining` seconds until leaving (infinite: stays).
    AtStand { remaining: f64 },
    /// Walking back along the lane toward −x.
    Leaving,
}

/// A visitor following one of the paper's [`Behavior`]s.
#[derive(Debug, Clone)]
pub struct ScriptedVisitor {
    params: VisitorParams,
    stand: Point2<f64>,
    position: Point2<f64>,
    velocity: Vector2<f64>,
    t: f64,
    phase: Phase,
}

impl ScriptedVisitor {
    /// A visitor at its start, at rest, in `world`.
    pub fn new(params: VisitorParams, world: &WorldConfig) -> Result<Self, ConfigError> {
        params.validate()?;
        world.validate()?;
        Ok(Self {
            params,
            stand: world.stand(),
            position: Point2::new(params.start[0], params.start[1]),
            velocity: Vector2::zeros(),
            t: 0.0,
            phase: Phase::Waiting,
        })
    }

    /// A visitor drawn with [`VisitorParams::sample`] from the default ranges
    /// of `behavior`.
    pub fn sampled(
        behavior: Behavior,
        world: &WorldConfig,
        seed: u64,
    ) -> Result<Self, ConfigError> {
        let params =
            VisitorParams::sample(behavior, &VisitorVariation::for_behavior(behavior), seed)?;
        Self::new(params, world)
    }

    /// The parameters it was built with.
    pub fn params(&self) -> &VisitorParams {
        &self.params
    }

    /// Whether it is standing at the stand now.
    pub fn at_stand(&self) -> bool {
        matches!(self.phase, Phase::AtStand { .. })
    }

    fn wobble(&self) -> f64 {
        let p = &self.params;
        p.wobble_amplitude
            * (std::f64::consts::TAU * p.wobble_frequency * self.t + p.wobble_phase).sin()
    }

    /// Desired velocity along the lane in direction `sign` (+1: +x, −1: −x).
    fn lane_velocity(&self, sign: f64) -> Vector2<f64> {
        let correction = (LANE_GAIN * (self.params.start[1] - self.position.y)).atan();
        let heading = if sign > 0.0 {
            correction
        } else {
            std::f64::consts::PI - correction
        } + self.wobble();
        Vector2::new(heading.cos(), heading.sin()) * self.params.speed
    }

    /// Desired velocity toward the stop point in front of the stand, and
    /// whether that point is reached.
    fn stand_velocity(&self) -> (Vector2<f64>, bool) {
        let to_stand = self.stand - self.position;
        let dist = to_stand.norm();
        let remaining = dist - self.params.stop_distance;
        if remaining <= 0.01 || dist < 1e-9 {
            return (Vector2::zeros(), true);
        }
        let speed = self
            .params
            .speed
            .min((self.params.accel * remaining).sqrt());
        let wobble = self.wobble();
        let dir = to_stand / dist;
        let (s, c) = wobble.sin_cos();
        let dir = Vector2::new(c * dir.x - s * dir.y, s * dir.x + c * dir.y);
        (dir * speed, false)
    }

    fn desired_velocity(&mut self, dt: f64) -> Vector2<f64> {
        let p = self.params;
        match self.phase {
            Phase::Waiting => {
                if self.t >= p.enter_delay {
                    self.phase = Phase::Walking;
                    self.desired_velocity(dt)
                } else {
                    Vector2::zeros()
                }
            }
            Phase::Walking => {
                let turn = match p.behavior {
                    Behavior::Approach => {
                        nalgebra::distance(&self.position, &self.stand) <= p.divert_distance
                    }
                    Behavior::PassBy => false,
                    Behavior::Return => self.position.x >= p.turn_x,
                };
                if turn {
                    self.phase = Phase::ToStand;
                    self.desired_velocity(dt)
                } else {
                    self.lane_velocity(1.0)
                }
            }
            Phase::ToStand => {
                let (v, reached) = self.stand_velocity();
                if reached {
                    let remaining = match p.behavior {
                        Behavior::Return => p.dwell,
                        Behavior::Approach | Behavior::PassBy => f64::INFINITY,
                    };
                    self.phase = Phase::AtStand { remaining };
                }
                v
            }
            Phase::AtStand { remaining } => {
                let remaining = remaining - dt;
                if remaining <= 0.0 {
                    self.phase = Phase::Leaving;
                    self.lane_velocity(-1.0)
                } else {
                    self.phase = Phase::AtStand { remaining };
                    Vector2::zeros()
                }
            }
            Phase::Leaving => self.lane_velocity(-1.0),
        }
    }
}

impl VisitorMotion for ScriptedVisitor {
    fn position(&self) -> Point2<f64> {
        self.position
    }

    fn velocity(&self) -> Vector2<f64> {
        self.velocity
    }

    fn step(&mut self, dt: f64) {
        if !(dt.is_finite() && dt > 0.0) {
            return;
        }
        let desired = self.desired_velocity(dt);
        let change = desired - self.velocity;
        let max_change = self.params.accel * dt;
        let change = if change.norm() > max_change {
            change * (max_change / change.norm())
        } else {
            change
        };
        self.velocity += change;
        self.position += self.velocity * dt;
        self.t += dt;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs a visitor for `seconds` and returns its positions.
    fn run(visitor: &mut ScriptedVisitor, seconds: f64, dt: f64) -> Vec<Point2<f64>> {
        let steps = (seconds / dt).round() as usize;
        let mut out = vec![visitor.position()];
        for _ in 0..steps {
            visitor.step(dt);
            out.push(visitor.position());
        }
        out
    }

    fn dists(path: &[Point2<f64>], stand: Point2<f64>) -> Vec<f64> {
        path.iter().map(|p| nalgebra::distance(p, &stand)).collect()
    }

    #[test]
    fn approach_starts_near_5_8_m_and_ends_near_the_stand() {
        let world = WorldConfig::default();
        for seed in 0..20 {
            let mut v = ScriptedVisitor::sampled(Behavior::Approach, &world, seed).unwrap();
            let path = run(&mut v, 20.0, world.dt);
            let d = dists(&path, world.stand());
            assert!((5.3..6.4).contains(&d[0]), "seed {seed}: d0 = {}", d[0]);
            let last = *d.last().unwrap();
            assert!((0.4..0.6).contains(&last), "seed {seed}: final d = {last}");
            assert!(v.at_stand());
            // It walked straight (along its lane) until about 2 m from the stand.
            let lane = v.params().start[1];
            for (p, di) in path.iter().zip(&d) {
                if *di > 2.4 {
                    assert!((p.y - lane).abs() < 0.1, "seed {seed}: left its lane early");
                }
            }
            // And it stays: the last 5 s do not move.
            let late = &path[path.len() - 500..];
            assert!(nalgebra::distance(&late[0], late.last().unwrap()) < 1e-3);
        }
    }

    #[test]
    fn pass_by_never_comes_within_1_2_m_and_leaves() {
        let world = WorldConfig::default();
        for seed in 0..20 {
            let mut v = ScriptedVisitor::sampled(Behavior::PassBy, &world, seed).unwrap();
            let path = run(&mut v, 12.0, world.dt);
            let min = dists(&path, world.stand())
                .into_iter()
                .fold(f64::INFINITY, f64::min);
            assert!(min > 1.2, "seed {seed}: came within {min} m");
            assert!(path.last().unwrap().x > 6.0, "seed {seed}: did not leave");
        }
    }

    #[test]
    fn return_comes_back_within_0_7_m_then_leaves() {
        let world = WorldConfig::default();
        for seed in 0..20 {
            let mut v = ScriptedVisitor::sampled(Behavior::Return, &world, seed).unwrap();
            let path = run(&mut v, 30.0, world.dt);
            let d = dists(&path, world.stand());
            let (i_min, min) = d
                .iter()
                .copied()
                .enumerate()
                .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            assert!(min < 0.7, "seed {seed}: closest {min} m");
            // Before coming back it passed the stand (x beyond the stand).
            assert!(path[..i_min].iter().any(|p| p.x > 5.2), "seed {seed}");
            // It stays a couple of seconds, then leaves toward x < 0.
            let near = d.iter().filter(|&&x| x < 0.6).count() as f64 * world.dt;
            assert!(near >= 1.9, "seed {seed}: only {near} s at the stand");
            assert!(path.last().unwrap().x < 0.0, "seed {seed}: did not leave");
        }
    }

    #[test]
    fn velocity_is_continuous_and_limited() {
        let world = WorldConfig::default();
        let mut v = ScriptedVisitor::sampled(Behavior::Return, &world, 3).unwrap();
        let mut prev = v.velocity();
        for _ in 0..3000 {
            v.step(world.dt);
            let dv = (v.velocity() - prev).norm();
            assert!(dv <= v.params().accel * world.dt + 1e-12);
            assert!(v.velocity().norm() <= 1.4 + 1e-9);
            prev = v.velocity();
        }
    }

    #[test]
    fn same_seed_same_visitor_other_seed_other_visitor() {
        let world = WorldConfig::default();
        let mut a = ScriptedVisitor::sampled(Behavior::Approach, &world, 11).unwrap();
        let mut b = ScriptedVisitor::sampled(Behavior::Approach, &world, 11).unwrap();
        let mut c = ScriptedVisitor::sampled(Behavior::Approach, &world, 12).unwrap();
        assert_eq!(run(&mut a, 5.0, 0.01), run(&mut b, 5.0, 0.01));
        assert_ne!(run(&mut a, 5.0, 0.01), run(&mut c, 5.0, 0.01));
    }

    #[test]
    fn slow_visitor_and_enter_delay() {
        let world = WorldConfig::default();
        let variation = VisitorVariation::slow(Behavior::Approach);
        let params = VisitorParams::sample(Behavior::Approach, &variation, 5).unwrap();
        assert!((0.15..=0.25).contains(&params.speed));
        let mut v = ScriptedVisitor::new(params, &world).unwrap();
        let path = run(&mut v, 1.9, world.dt);
        assert_eq!(
            path[0],
            *path.last().unwrap(),
            "moved before its entry delay"
        );
        let path = run(&mut v, 60.0, world.dt);
        let d = nalgebra::distance(path.last().unwrap(), &world.stand());
        assert!((0.4..0.6).contains(&d), "slow approach ended at {d}");
    }

    #[test]
    fn bad_ranges_are_errors_not_panics() {
        let mut variation = VisitorVariation::for_behavior(Behavior::PassBy);
        variation.speed = (1.4, 1.0);
        assert!(VisitorParams::sample(Behavior::PassBy, &variation, 0).is_err());
        variation.speed = (f64::NAN, 1.0);
        assert!(VisitorParams::sample(Behavior::PassBy, &variation, 0).is_err());
        variation.speed = (-f64::MAX, f64::MAX);
        assert!(VisitorParams::sample(Behavior::PassBy, &variation, 0).is_err());
        let mut params = VisitorParams::nominal(Behavior::Approach);
        params.speed = 0.0;
        assert!(ScriptedVisitor::new(params, &WorldConfig::default()).is_err());
    }
}
