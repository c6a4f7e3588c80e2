//! The agent's body: a holonomic mobile base, a head that turns relative to
//! the body and a left arm, with their physical limits ([`BodyParams`]), state
//! ([`BodyState`]) and integration ([`BodyState::step`]).
//!
//! Integration of one step `dt` from a [`Setpoint`] (computed by
//! [`crate::control`]):
//! * linear velocity (world frame) moves toward the desired velocity by at
//!   most `accel · dt` (a norm limit), then is clipped to `max_speed`;
//! * yaw rate moves toward the desired yaw rate by at most `yaw_accel · dt`,
//!   then is clipped to `max_yaw_rate`;
//! * the head yaw (relative to the body) moves at the desired head rate,
//!   clipped to `head_max_rate`, and stays within `±head_limit`;
//! * the hand (relative to the shoulder, body frame) moves at the desired hand
//!   velocity, clipped to `arm_max_speed`, and stays within `arm_length` of the
//!   shoulder.
//!
//! The corridor walls (y = 0 and y = width) keep the body centre at least
//! `radius` away: the position is clamped and the velocity component into the
//! wall removed. The corridor ends are open.

use nalgebra::{Point2, Point3, Rotation2, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::ConfigError;
use crate::world::WorldConfig;

/// Wraps an angle to (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let mut r = a.rem_euclid(tau);
    if r > std::f64::consts::PI {
        r -= tau;
    }
    r
}

/// Physical limits and controller gains of a body (Pepper or a human).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyParams {
    /// Maximum linear speed, m/s.
    pub max_speed: f64,
    /// Maximum linear acceleration, m/s².
    pub accel: f64,
    /// Maximum yaw rate, rad/s.
    pub max_yaw_rate: f64,
    /// Maximum yaw acceleration, rad/s².
    pub yaw_accel: f64,
    /// Fraction of `accel` / `yaw_accel` with which a *free* wheel resource
    /// slows down (coasting); stop primitives brake with the full limit.
    pub coast_fraction: f64,
    /// Head yaw limit relative to the body, radians (±).
    pub head_limit: f64,
    /// Maximum head yaw rate relative to the body, rad/s.
    pub head_max_rate: f64,
    /// Rate at which a free head returns to the centre, rad/s.
    pub head_return_rate: f64,
    /// Shoulder position in the body frame `[forward, left, height]`, metres.
    pub shoulder: [f64; 3],
    /// Distance from shoulder to hand with the arm stretched, metres.
    pub arm_length: f64,
    /// Maximum hand speed relative to the shoulder, m/s.
    pub arm_max_speed: f64,
    /// Body radius kept from the corridor walls, metres.
    pub radius: f64,
    /// P gain of `turn_toward` on the heading error, 1/s.
    pub k_yaw: f64,
    /// P gain of `go_toward` near the goal (speed per metre to go), 1/s.
    pub k_position: f64,
    /// P gain of `look_at` on the gaze error, 1/s.
    pub k_head: f64,
    /// P gain of the arm on the hand position error, 1/s.
    pub k_arm: f64,
    /// Distance `go_toward` keeps from the visitor (a person), metres.
    pub safety_person: f64,
    /// Distance `go_toward` keeps from a point target (stand, intercept), metres.
    pub safety_point: f64,
    /// `waving` frequency, Hz.
    pub wave_frequency: f64,
    /// `waving` lateral amplitude, as a fraction of `arm_length`.
    pub wave_amplitude: f64,
}

impl BodyParams {
    /// Softbank Pepper: 0.55 m/s, 0.5 m/s², 1.0 rad/s base; head ±2.0 rad at
    /// 1.5 rad/s; shoulder 1.0 m high, 0.15 m left of the centre; 0.45 m arm,
    /// hand up to 1.5 m/s.
    pub fn pepper() -> Self {
        Self {
            max_speed: 0.55,
            accel: 0.5,
            max_yaw_rate: 1.0,
            yaw_accel: 2.0,
            coast_fraction: 0.5,
            head_limit: 2.0,
            head_max_rate: 1.5,
            head_return_rate: 0.3,
            shoulder: [0.0, 0.15, 1.0],
            arm_length: 0.45,
            arm_max_speed: 1.5,
            radius: 0.25,
            k_yaw: 2.5,
            k_position: 1.5,
            k_head: 5.0,
            k_arm: 8.0,
            safety_person: 0.5,
            safety_point: 0.3,
            wave_frequency: 1.5,
            wave_amplitude: 0.25,
        }
    }

    /// A walking human: up to 1.3 m/s at 1.0 m/s², 2.0 rad/s turns; head
    /// ±2.0 rad at 3.0 rad/s; shoulder 1.4 m high, 0.2 m left; 0.65 m arm, hand
    /// up to 2.5 m/s.
    pub fn human() -> Self {
        Self {
            max_speed: 1.3,
            accel: 1.0,
            max_yaw_rate: 2.0,
            yaw_accel: 4.0,
            coast_fraction: 0.5,
            head_limit: 2.0,
            head_max_rate: 3.0,
            head_return_rate: 0.5,
            shoulder: [0.0, 0.2, 1.4],
            arm_length: 0.65,
            arm_max_speed: 2.5,
            radius: 0.25,
            k_yaw: 3.0,
            k_position: 1.5,
            k_head: 6.0,
            k_arm: 8.0,
            safety_person: 0.5,
            safety_point: 0.3,
            wave_frequency: 1.5,
            wave_amplitude: 0.25,
        }
    }

    /// Checks that every limit and gain is finite and positive (fractions in
    /// (0, 1]).
    pub fn validate(&self) -> Result<(), ConfigError> {
        let positive = [
            ("max_speed", self.max_speed),
            ("accel", self.accel),
            ("max_yaw_rate", self.max_yaw_rate),
            ("yaw_accel", self.yaw_accel),
            ("head_limit", self.head_limit),
            ("head_max_rate", self.head_max_rate),
            ("head_return_rate", self.head_return_rate),
            ("arm_length", self.arm_length),
            ("arm_max_speed", self.arm_max_speed),
            ("k_yaw", self.k_yaw),
            ("k_position", self.k_position),
            ("k_head", self.k_head),
            ("k_arm", self.k_arm),
            ("wave_frequency", self.wave_frequency),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(invalid(name, format!("{v} must be finite and > 0")));
            }
        }
        let non_negative = [
            ("radius", self.radius),
            ("safety_person", self.safety_person),
            ("safety_point", self.safety_point),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(name, format!("{v} must be finite and >= 0")));
            }
        }
        for (name, v) in [
            ("coast_fraction", self.coast_fraction),
            ("wave_amplitude", self.wave_amplitude),
        ] {
            if !(v.is_finite() && v > 0.0 && v <= 1.0) {
                return Err(invalid(name, format!("{v} must be in (0, 1]")));
            }
        }
        if self.shoulder.iter().any(|v| !v.is_finite()) {
            return Err(invalid("shoulder", "must be finite".to_string()));
        }
        Ok(())
    }

    /// Shoulder position in the body frame.
    pub fn shoulder_offset(&self) -> Vector3<f64> {
        Vector3::new(self.shoulder[0], self.shoulder[1], self.shoulder[2])
    }

    /// The hand at rest, relative to the shoulder (body frame): hanging down,
    /// slightly forward and outward.
    pub fn hand_rest(&self) -> Vector3<f64> {
        Vector3::new(0.1, 0.1, -0.9) * self.arm_length
    }
}

fn invalid(field: &str, reason: String) -> ConfigError {
    ConfigError::Invalid {
        field: field.to_string(),
        reason,
    }
}

/// Position and heading on the floor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position, metres.
    pub position: Point2<f64>,
    /// Heading, radians (world frame).
    pub yaw: f64,
}

impl Pose {
    /// A pose from coordinates.
    pub fn new(x: f64, y: f64, yaw: f64) -> Self {
        Self {
            position: Point2::new(x, y),
            yaw,
        }
    }

    /// Where a demonstrator or the robot starts: next to the stand, 0.5 m
    /// toward the corridor's centre (`stand − (0, 0.5)`), facing the entrance
    /// (yaw = π).
    pub fn start(world: &WorldConfig) -> Self {
        let s = world.stand();
        Self::new(s.x, s.y - 0.5, std::f64::consts::PI)
    }
}

/// What the controllers ask of the body for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setpoint {
    /// Desired linear velocity, world frame, m/s.
    pub velocity: Vector2<f64>,
    /// Acceleration allowed to reach it, m/s².
    pub accel: f64,
    /// Desired yaw rate, rad/s.
    pub yaw_rate: f64,
    /// Angular acceleration allowed to reach it, rad/s².
    pub yaw_accel: f64,
    /// Desired head yaw rate relative to the body, rad/s.
    pub head_rate: f64,
    /// Desired hand velocity relative to the shoulder (body frame), m/s.
    pub hand_velocity: Vector3<f64>,
}

/// The full kinematic state of a body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState {
    /// Base pose.
    pub pose: Pose,
    /// Base linear velocity, world frame, m/s.
    pub velocity: Vector2<f64>,
    /// Base yaw rate, rad/s.
    pub yaw_rate: f64,
    /// Head yaw relative to the body, radians.
    pub head: f64,
    /// Hand relative to the shoulder, body frame, metres.
    pub hand: Vector3<f64>,
}

impl BodyState {
    /// At rest at `pose`, head centred, hand at rest.
    pub fn at_rest(pose: Pose, params: &BodyParams) -> Self {
        Self {
            pose,
            velocity: Vector2::zeros(),
            yaw_rate: 0.0,
            head: 0.0,
            hand: params.hand_rest(),
        }
    }

    /// Head yaw in the world frame (body yaw + head yaw), wrapped.
    pub fn head_yaw_world(&self) -> f64 {
        wrap_angle(self.pose.yaw + self.head)
    }

    /// Shoulder position in the world.
    pub fn shoulder_world(&self, params: &BodyParams) -> Point3<f64> {
        let r = Rotation2::new(self.pose.yaw);
        let s = params.shoulder_offset();
        let xy = self.pose.position + r * Vector2::new(s.x, s.y);
        Point3::new(xy.x, xy.y, s.z)
    }

    /// Converts a body-frame vector into the world frame (rotation about z).
    pub fn body_to_world(&self, v: Vector3<f64>) -> Vector3<f64> {
        let r = Rotation2::new(self.pose.yaw);
        let xy = r * Vector2::new(v.x, v.y);
        Vector3::new(xy.x, xy.y, v.z)
    }

    /// Converts a world-frame vector into the body frame.
    pub fn world_to_body(&self, v: Vector3<f64>) -> Vector3<f64> {
        let r = Rotation2::new(-self.pose.yaw);
        let xy = r * Vector2::new(v.x, v.y);
        Vector3::new(xy.x, xy.y, v.z)
    }

    /// Hand position in the world.
    pub fn hand_world(&self, params: &BodyParams) -> Point3<f64> {
        self.shoulder_world(params) + self.body_to_world(self.hand)
    }

    /// Integrates one step of `dt` seconds toward `set` under the limits of
    /// `params`, inside the corridor of `world` (see the module documentation).
    pub fn step(&mut self, set: &Setpoint, params: &BodyParams, world: &WorldConfig, dt: f64) {
        if !(dt.is_finite() && dt > 0.0) {
            return;
        }
        // Base translation.
        let change = limit_norm(set.velocity - self.velocity, set.accel * dt);
        self.velocity = limit_norm(self.velocity + change, params.max_speed);
        let mut p = self.pose.position + self.velocity * dt;
        let (lo, hi) = (params.radius, world.corridor_width - params.radius);
        if lo <= hi {
            if p.y < lo {
                p.y = lo;
                self.velocity.y = self.velocity.y.max(0.0);
            } else if p.y > hi {
                p.y = hi;
                self.velocity.y = self.velocity.y.min(0.0);
            }
        }
        self.pose.position = p;
        // Base rotation.
        let dw = (set.yaw_rate - self.yaw_rate).clamp(-set.yaw_accel * dt, set.yaw_accel * dt);
        self.yaw_rate = (self.yaw_rate + dw).clamp(-params.max_yaw_rate, params.max_yaw_rate);
        self.pose.yaw = wrap_angle(self.pose.yaw + self.yaw_rate * dt);
        // Head.
        let rate = set
            .head_rate
            .clamp(-params.head_max_rate, params.head_max_rate);
        self.head = (self.head + rate * dt).clamp(-params.head_limit, params.head_limit);
        // Arm.
        let v = limit_norm(set.hand_velocity, params.arm_max_speed);
        self.hand = limit_norm(self.hand + v * dt, params.arm_length);
    }
}

/// `v` scaled down to norm `max` if it is longer.
pub(crate) fn limit_norm<const D: usize>(
    v: nalgebra::SVector<f64, D>,
    max: f64,
) -> nalgebra::SVector<f64, D> {
    let n = v.norm();
    if n > max && n > 0.0 {
        v * (max / n)
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_range() {
        use std::f64::consts::PI;
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-12);
        assert!((wrap_angle(7.0) - (7.0 - 2.0 * PI)).abs() < 1e-12);
    }

    #[test]
    fn presets_are_valid_and_differ() {
        let (p, h) = (BodyParams::pepper(), BodyParams::human());
        p.validate().unwrap();
        h.validate().unwrap();
        assert_eq!(p.max_speed, 0.55);
        assert_eq!(h.max_speed, 1.3);
        assert_eq!((p.shoulder[2], h.shoulder[2]), (1.0, 1.4));
        let mut bad = p;
        bad.accel = -1.0;
        assert!(bad.validate().is_err());
    }

    #[test]
    fn limits_hold_under_extreme_setpoints() {
        let params = BodyParams::pepper();
        let world = WorldConfig::default();
        let mut s = BodyState::at_rest(Pose::new(2.0, 1.5, 0.0), &params);
        let set = Setpoint {
            velocity: Vector2::new(10.0, 10.0),
            accel: params.accel,
            yaw_rate: 10.0,
            yaw_accel: params.yaw_accel,
            head_rate: 10.0,
            hand_velocity: Vector3::new(0.0, 0.0, 10.0),
        };
        let mut prev = s;
        for _ in 0..500 {
            s.step(&set, &params, &world, 0.01);
            assert!(s.velocity.norm() <= params.max_speed + 1e-12);
            // The wall stops the body abruptly; elsewhere the acceleration limit holds.
            let at_wall = s.pose.position.y == world.corridor_width - params.radius;
            assert!(at_wall || (s.velocity - prev.velocity).norm() <= params.accel * 0.01 + 1e-12);
            assert!(s.yaw_rate.abs() <= params.max_yaw_rate + 1e-12);
            assert!(s.head.abs() <= params.head_limit + 1e-12);
            assert!(s.hand.norm() <= params.arm_length + 1e-12);
            assert!(s.pose.position.y <= world.corridor_width - params.radius + 1e-12);
            prev = s;
        }
        assert_eq!(s.head, params.head_limit);
        assert!((s.pose.position.y - (3.0 - params.radius)).abs() < 1e-12);
    }

    #[test]
    fn frames_and_shoulder() {
        let params = BodyParams::human();
        let s = BodyState::at_rest(Pose::new(1.0, 1.0, std::f64::consts::FRAC_PI_2), &params);
        let sh = s.shoulder_world(&params);
        // Left of a body facing +y is −x.
        assert!((sh - Point3::new(0.8, 1.0, 1.4)).norm() < 1e-12);
        let v = Vector3::new(0.3, -0.2, 0.5);
        assert!((s.world_to_body(s.body_to_world(v)) - v).norm() < 1e-12);
        assert!(s.hand_world(&params).z < 1.0);
    }
}
