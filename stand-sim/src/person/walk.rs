//! Walking (the wheels-translation resource): toward a target at the
//! person's pace, slower sideways and backwards, slowing down inside the
//! visitor's personal space as far as the walk closes in on them, braking
//! to stop short of the target; `go_stop` and a free resource brake to a
//! halt.

use nalgebra::{Point2, Vector2};

use crate::body::limit_norm;
use crate::control::{Target, Targets, Translation};

use super::traits::PersonTraits;

/// Time constant of the low-pass on the desired velocity (smooth
/// acceleration onsets), s.
const INTENT_TAU: f64 = 0.3;
/// Distance beyond the stop distance at which an arrived person walks
/// again, m (no creeping toward a target already reached).
const RESTART_MARGIN: f64 = 0.3;
/// The closest the person walks to the visitor's centre whatever the target, m.
const MIN_CLEARANCE: f64 = 0.5;

/// The walking state of one person.
#[derive(Debug, Clone, Default)]
pub struct Walk {
    /// Progression velocity (world frame, no gait sway), m/s.
    pub velocity: Vector2<f64>,
    intent: Vector2<f64>,
    arrived: Option<Target>,
}

/// Speed factor of walking in a direction `angle` off the body's heading.
pub fn direction_factor(traits: &PersonTraits, angle: f64) -> f64 {
    let c = angle.cos();
    let side = traits.side_factor;
    if c >= 0.0 {
        side + (1.0 - side) * c * c
    } else {
        side + (traits.back_factor - side) * c * c
    }
}

impl Walk {
    /// One step of `dt` under `command` (perceived `targets`), from
    /// `position` with heading `yaw`; returns the new progression velocity.
    pub fn step(
        &mut self,
        command: Option<Translation>,
        position: Point2<f64>,
        yaw: f64,
        targets: &Targets,
        traits: &PersonTraits,
        dt: f64,
    ) -> Vector2<f64> {
        let mut desired = Vector2::zeros();
        // The braking profile, applied after the smoothing of the intent.
        let mut cap = f64::INFINITY;
        if let Some(Translation::GoToward(target)) = command {
            let to = targets.get(target) - position;
            let dist = to.norm();
            let remaining = dist - traits.stop_distance_of(target);
            if self.arrived == Some(target) && remaining > RESTART_MARGIN {
                self.arrived = None;
            }
            if self.arrived == Some(target) {
                cap = 0.0;
            }
            if self.arrived != Some(target) && dist > 1e-6 {
                if remaining <= 0.02 {
                    self.arrived = Some(target);
                    cap = 0.0;
                } else {
                    let dir = to / dist;
                    let off = dir.y.atan2(dir.x) - yaw;
                    let mut speed = traits.peak_speed * direction_factor(traits, off);
                    cap = (2.0 * traits.brake * remaining).sqrt();
                    speed = speed.min(cap);
                    // Inside the visitor's personal space the person slows
                    // down as far as the walk closes in on them (heading
                    // straight at them: to 30 %, and not at all within the
                    // clearance); a walk away from them or past them goes
                    // on (people step back from someone who comes too close).
                    let to_visitor = targets.visitor - position;
                    let gap = to_visitor.norm();
                    let closing = if gap > 1e-9 {
                        dir.dot(&to_visitor) / gap
                    } else {
                        1.0
                    };
                    if gap < traits.personal_space && closing > 0.0 {
                        let span = (traits.personal_space - MIN_CLEARANCE).max(1e-3);
                        let factor = if gap <= MIN_CLEARANCE {
                            0.0
                        } else {
                            ((gap - MIN_CLEARANCE) / span).clamp(0.0, 1.0) * 0.7 + 0.3
                        };
                        speed *= 1.0 - closing * (1.0 - factor);
                    }
                    desired = dir * speed;
                }
            }
        } else {
            self.arrived = None;
        }
        let a = 1.0 - (-dt / INTENT_TAU).exp();
        self.intent += (desired - self.intent) * a;
        if desired == Vector2::zeros() && self.intent.norm() < 1e-3 {
            self.intent = Vector2::zeros();
        }
        self.intent = limit_norm(self.intent, cap);
        let slowing = self.intent.norm() < self.velocity.norm();
        let limit = if slowing { traits.brake } else { traits.accel };
        let change = limit_norm(self.intent - self.velocity, limit * dt);
        self.velocity += change;
        if self.velocity.norm() < 1e-4 && desired == Vector2::zeros() {
            self.velocity = Vector2::zeros();
        }
        self.velocity
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::WorldConfig;

    #[test]
    fn walks_to_a_standing_visitor_slows_down_and_stops_short() {
        let w = WorldConfig::default();
        for seed in 0..20 {
            let traits = PersonTraits::draw(seed);
            let targets = Targets {
                visitor: Point2::new(1.0, 1.5),
                stand: w.stand(),
                intercept: w.intercept(),
            };
            let mut walk = Walk::default();
            let mut p = Point2::new(4.5, 1.5);
            let (mut peak, mut inside) = (0.0f64, 0.0f64);
            for _ in 0..2000 {
                let v = walk.step(
                    Some(Translation::GoToward(Target::Visitor)),
                    p,
                    std::f64::consts::PI,
                    &targets,
                    &traits,
                    0.01,
                );
                p += v * 0.01;
                let gap = nalgebra::distance(&p, &targets.visitor);
                peak = peak.max(v.norm());
                if gap < traits.stop_distance[0] + 0.2 {
                    inside = inside.max(v.norm());
                }
            }
            let gap = nalgebra::distance(&p, &targets.visitor);
            assert!(
                (gap - traits.stop_distance[0]).abs() < 0.05,
                "seed {seed}: {gap}"
            );
            assert!(
                inside < 0.95 * peak,
                "seed {seed}: {inside} inside vs {peak}"
            );
            assert!(
                (peak - traits.peak_speed).abs() < 0.02,
                "seed {seed}: {peak}"
            );
        }
    }

    #[test]
    fn a_visitor_who_comes_too_close_does_not_block_a_walk_away() {
        // The visitor stands 0.4 m in front (inside the clearance); the
        // person backs toward a target behind: the walk goes on. Toward
        // the visitor it does not.
        let w = WorldConfig::default();
        for seed in 0..10 {
            let traits = PersonTraits::draw(seed);
            let start = Point2::new(3.0, 1.5);
            let targets = Targets {
                visitor: Point2::new(2.6, 1.5),
                stand: Point2::new(5.5, 1.5),
                intercept: w.intercept(),
            };
            let walk_to = |target: Target| {
                let mut walk = Walk::default();
                let mut p = start;
                for _ in 0..200 {
                    let v = walk.step(
                        Some(Translation::GoToward(target)),
                        p,
                        std::f64::consts::PI,
                        &targets,
                        &traits,
                        0.01,
                    );
                    p += v * 0.01;
                }
                p
            };
            let away = walk_to(Target::Stand);
            assert!(away.x > start.x + 0.3, "seed {seed}: {away}");
            let toward = walk_to(Target::Visitor);
            assert!(
                nalgebra::distance(&toward, &start) < 1e-9,
                "seed {seed}: {toward}"
            );
        }
    }
}
