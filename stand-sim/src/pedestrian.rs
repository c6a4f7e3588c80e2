//! A realistic pedestrian visitor for the three behaviors (approach,
//! pass-by, return), implementing [`VisitorMotion`]: a walker with a heading
//! and a speed, a personal preferred speed (0.3–1.3 m/s) that changes
//! slowly, curved paths (a bowed lane, a slowly wandering heading and a
//! rate-limited turn), braking before it stops.
//!
//! * [`Behavior::Approach`]: waits 2–4 s at x ≈ −1.5…−0.8 (d ≳ 5.5 m),
//!   walks in on its lane, heads for the stand once within 1.8–2.6 m of it,
//!   stops 0.47–0.58 m from it for 4–8 s, then turns and leaves toward −x.
//! * [`Behavior::PassBy`]: walks through on a lane 1.05–1.45 m from the
//!   stand's y (so it passes 1–1.5 m from the stand) and goes on walking.
//! * [`Behavior::Return`]: as a pass-by until x ≥ 5.2–5.8, turns back, stops
//!   farther from the stand (0.7–1.0 m) for 2–4 s, then leaves toward −x.
//!
//! Ranges: preferred speeds of pedestrians 0.3–1.3 m/s, from strolling and
//! browsing to walking (Willis et al. 2004, *Environ. Plann. B* 31:805;
//! ETH/UCY tracks, Pellegrini et al. 2009, ICCV); speed fluctuations of
//! 5–15 % over 3–6 s and heading wander of 3–8° (assumptions in line with
//! those tracks); stopping 0.45–0.6 m from an object looked at (Hall's close
//! personal distance, Hall 1966, *The Hidden Dimension*). Everything is drawn
//! from the seed (ChaCha8), so one seed gives one visitor.

use nalgebra::{Point2, Vector2};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::body::wrap_angle;
use crate::error::ConfigError;
use crate::human::standard_normal;
use crate::visitor::{Behavior, VisitorMotion};
use crate::world::WorldConfig;

/// Slowest and fastest walking speed, m/s.
pub const SPEED_RANGE: (f64, f64) = (0.3, 1.3);
/// Generator stream of the visitor (distinct from the person's).
const STREAM: u64 = 21;
/// Deceleration available when the planned braking comes too late, m/s².
const HARD_BRAKE: f64 = 1.0;
/// How far ahead on its lane the pedestrian aims, m.
const LOOKAHEAD: f64 = 2.0;

/// Every parameter of one pedestrian (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PedestrianParams {
    /// Which behavior it follows.
    pub behavior: Behavior,
    /// Start position `[x, y]`, m.
    pub start: [f64; 2],
    /// The lane's y, m.
    pub lane: f64,
    /// The lane's bow: the lane is `lane + bow·sin(π·x / corridor length)`, m.
    pub bow: f64,
    /// Preferred speed, m/s.
    pub speed: f64,
    /// Relative standard deviation of the speed fluctuation.
    pub speed_variation: f64,
    /// Correlation time of the speed fluctuation, s.
    pub speed_tau: f64,
    /// Standard deviation of the heading wander, rad.
    pub wander: f64,
    /// Correlation time of the heading wander, s.
    pub wander_tau: f64,
    /// Acceleration limit, m/s².
    pub accel: f64,
    /// Braking deceleration of a stop, m/s².
    pub brake: f64,
    /// Fastest turn, rad/s.
    pub turn_rate: f64,
    /// Time at the start before walking in, s.
    pub enter_delay: f64,
    /// Approach: distance to the stand at which it heads for it, m.
    pub divert_distance: f64,
    /// Approach and return: distance from the stand where it stops, m.
    pub stop_distance: f64,
    /// Approach and return: time spent at the stand, s.
    pub dwell: f64,
    /// Return: x at which it turns back, m.
    pub turn_x: f64,
    /// Seed of the fluctuations.
    pub seed: u64,
}

impl PedestrianParams {
    /// Draws a pedestrian of `behavior` for `world` under `seed`.
    pub fn sample(behavior: Behavior, world: &WorldConfig, seed: u64) -> Result<Self, ConfigError> {
        world.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(STREAM);
        let mut u = |lo: f64, hi: f64| rng.gen_range(lo..=hi);
        let stand = world.stand();
        let width = world.corridor_width;
        let lane = match behavior {
            Behavior::Approach => u(0.9, 1.8).min(width - 0.3),
            Behavior::PassBy | Behavior::Return => {
                (stand.y - u(1.05, 1.45)).clamp(0.3, width - 0.3)
            }
        };
        let bow = match behavior {
            Behavior::Approach => u(-0.3, 0.3),
            // Bowed away from the stand's side at most: it must not come closer.
            Behavior::PassBy | Behavior::Return => -u(0.0, 0.25),
        };
        let start_x = u(-1.5, -0.8);
        let params = Self {
            behavior,
            start: [start_x, lane],
            lane,
            bow,
            speed: u(SPEED_RANGE.0, SPEED_RANGE.1),
            speed_variation: u(0.05, 0.15),
            speed_tau: u(3.0, 6.0),
            wander: u(3.0, 8.0).to_radians(),
            wander_tau: u(1.5, 3.0),
            accel: u(0.3, 0.6),
            brake: u(0.25, 0.45),
            turn_rate: u(60.0, 90.0).to_radians(),
            enter_delay: u(2.0, 4.0),
            divert_distance: u(1.8, 2.6),
            stop_distance: match behavior {
                Behavior::Return => u(0.7, 1.0),
                _ => u(0.47, 0.58),
            },
            dwell: match behavior {
                Behavior::Return => u(2.0, 4.0),
                _ => u(4.0, 8.0),
            },
            turn_x: u(5.2, 5.8),
            seed,
        };
        params.validate()?;
        Ok(params)
    }

    /// Checks that everything is finite, speeds, rates and times positive
    /// where they must be.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let positive = [
            ("speed", self.speed),
            ("speed_tau", self.speed_tau),
            ("wander_tau", self.wander_tau),
            ("accel", self.accel),
            ("brake", self.brake),
            ("turn_rate", self.turn_rate),
        ];
        let non_negative = [
            ("speed_variation", self.speed_variation),
            ("wander", self.wander),
            ("enter_delay", self.enter_delay),
            ("divert_distance", self.divert_distance),
            ("stop_distance", self.stop_distance),
            ("dwell", self.dwell),
        ];
        let finite = [
            ("start.x", self.start[0]),
            ("start.y", self.start[1]),
            ("lane", self.lane),
            ("bow", self.bow),
            ("turn_x", self.turn_x),
        ];
        let bad = |name: &str, v: f64, why: &str| ConfigError::Invalid {
            field: name.to_string(),
            reason: format!("{v} must be {why}"),
        };
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(name, v, "finite and > 0"));
            }
        }
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(name, v, "finite and >= 0"));
            }
        }
        for (name, v) in finite {
            if !v.is_finite() {
                return Err(bad(name, v, "finite"));
            }
        }
        if self.speed > 10.0 || self.speed_variation > 1.0 {
            return Err(bad(
                "speed",
                self.speed,
                "at most 10 m/s with a variation of at most 1",
            ));
        }
        Ok(())
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    Waiting,
    Walking,
    ToStand,
    AtStand { remaining: f64 },
    Leaving,
}

/// A realistic pedestrian visitor.
#[derive(Debug, Clone)]
pub struct Pedestrian {
    params: PedestrianParams,
    stand: Point2<f64>,
    length: f64,
    position: Point2<f64>,
    heading: f64,
    speed: f64,
    t: f64,
    phase: Phase,
    speed_noise: f64,
    wander: f64,
    rng: ChaCha8Rng,
}

impl Pedestrian {
    /// A pedestrian at its start, facing into the corridor.
    pub fn new(params: PedestrianParams, world: &WorldConfig) -> Result<Self, ConfigError> {
        params.validate()?;
        world.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
        rng.set_stream(STREAM + 1);
        Ok(Self {
            params,
            stand: world.stand(),
            length: world.corridor_length,
            position: Point2::new(params.start[0], params.start[1]),
            heading: 0.0,
            speed: 0.0,
            t: 0.0,
            phase: Phase::Waiting,
            speed_noise: 0.0,
            wander: 0.0,
            rng,
        })
    }

    /// A pedestrian of `behavior` drawn with [`PedestrianParams::sample`].
    pub fn sampled(
        behavior: Behavior,
        world: &WorldConfig,
        seed: u64,
    ) -> Result<Self, ConfigError> {
        Self::new(PedestrianParams::sample(behavior, world, seed)?, world)
    }

    /// Its parameters.
    pub fn params(&self) -> &PedestrianParams {
        &self.params
    }

    /// Whether it is standing at the stand now.
    pub fn at_stand(&self) -> bool {
        matches!(self.phase, Phase::AtStand { .. })
    }

    fn lane_y(&self, x: f64) -> f64 {
        let s = (std::f64::consts::PI * (x / self.length).clamp(0.0, 1.0)).sin();
        self.params.lane + self.params.bow * s
    }

    /// Heading toward a point `LOOKAHEAD` ahead on the lane, direction `sign`.
    fn lane_heading(&self, sign: f64) -> f64 {
        let x = self.position.x + sign * LOOKAHEAD;
        let y = self.lane_y(x);
        (y - self.position.y).atan2(x - self.position.x)
    }

    /// Desired heading and speed (before the fluctuations' speed factor).
    fn intent(&mut self, dt: f64) -> (f64, f64, bool) {
        let p = self.params;
        loop {
            match self.phase {
                Phase::Waiting => {
                    if self.t >= p.enter_delay {
                        self.phase = Phase::Walking;
                        continue;
                    }
                    return (self.heading, 0.0, false);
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
                        continue;
                    }
                    return (self.lane_heading(1.0), 1.0, true);
                }
                Phase::ToStand => {
                    let to = self.stand - self.position;
                    let r = to.norm() - p.stop_distance;
                    if r < 0.02 {
                        self.phase = Phase::AtStand { remaining: p.dwell };
                        continue;
                    }
                    let brake = (2.0 * p.brake * r).sqrt() / p.speed.max(1e-6);
                    return (to.y.atan2(to.x), brake.min(1.0), r > 0.5);
                }
                Phase::AtStand { remaining } => {
                    if remaining <= 0.0 {
                        self.phase = Phase::Leaving;
                        continue;
                    }
                    self.phase = Phase::AtStand {
                        remaining: remaining - dt,
                    };
                    // Facing the stand while there.
                    let to = self.stand - self.position;
                    return (to.y.atan2(to.x), 0.0, false);
                }
                Phase::Leaving => {
                    // Stepping away from the stand before taking the lane
                    // (never walking through it).
                    let lane = self.lane_heading(-1.0);
                    let away = self.position - self.stand;
                    let d = away.norm();
                    if d < p.stop_distance + 0.5 && d > 1e-6 {
                        let dir = away / d + Vector2::new(lane.cos(), lane.sin());
                        if dir.norm() > 1e-6 {
                            return (dir.y.atan2(dir.x), 1.0, false);
                        }
                    }
                    return (lane, 1.0, true);
                }
            }
        }
    }
}

impl VisitorMotion for Pedestrian {
    fn position(&self) -> Point2<f64> {
        self.position
    }

    fn velocity(&self) -> Vector2<f64> {
        Vector2::new(self.heading.cos(), self.heading.sin()) * self.speed
    }

    fn step(&mut self, dt: f64) {
        if !(dt.is_finite() && dt > 0.0) {
            return;
        }
        let p = self.params;
        let (a_s, a_w) = ((-dt / p.speed_tau).exp(), (-dt / p.wander_tau).exp());
        let n1 = standard_normal(&mut self.rng);
        let n2 = standard_normal(&mut self.rng);
        self.speed_noise =
            a_s * self.speed_noise + (1.0 - a_s * a_s).sqrt() * p.speed_variation * n1;
        self.wander = a_w * self.wander + (1.0 - a_w * a_w).sqrt() * p.wander * n2;
        let (heading, fraction, wanders) = self.intent(dt);
        let wanted = if wanders {
            heading + self.wander
        } else {
            heading
        };
        let error = wrap_angle(wanted - self.heading);
        let max_turn = p.turn_rate * dt;
        self.heading = wrap_angle(self.heading + error.clamp(-max_turn, max_turn));
        let cruise =
            (p.speed * (1.0 + self.speed_noise)).clamp(SPEED_RANGE.0, SPEED_RANGE.1.max(p.speed));
        // Slower while turning sharply; turning on the spot first when the
        // wanted heading is more than 60° off.
        let turning = if error.cos() < 0.5 { 0.0 } else { error.cos() };
        let desired = if fraction <= 0.0 {
            0.0
        } else {
            (cruise * turning).min(cruise * fraction)
        };
        let change = (desired - self.speed).clamp(-HARD_BRAKE.max(p.brake) * dt, p.accel * dt);
        self.speed = (self.speed + change).max(0.0);
        self.position += Vector2::new(self.heading.cos(), self.heading.sin()) * (self.speed * dt);
        self.t += dt;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(v: &mut Pedestrian, seconds: f64, dt: f64) -> Vec<Point2<f64>> {
        let mut out = vec![v.position()];
        for _ in 0..(seconds / dt).round() as usize {
            v.step(dt);
            out.push(v.position());
        }
        out
    }

    #[test]
    fn seeded_and_valid() {
        let w = WorldConfig::default();
        let a = Pedestrian::sampled(Behavior::Approach, &w, 3).unwrap();
        assert_eq!(
            a.params(),
            Pedestrian::sampled(Behavior::Approach, &w, 3)
                .unwrap()
                .params()
        );
        let mut bad = *a.params();
        bad.speed = f64::NAN;
        assert!(Pedestrian::new(bad, &w).is_err());
        let r = run(
            &mut Pedestrian::sampled(Behavior::Return, &w, 5).unwrap(),
            30.0,
            0.01,
        );
        assert!(r.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
    }
}
