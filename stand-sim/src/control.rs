//! Typed motor commands, one per resource (the paper's table "Motor Primitive
//! descriptions"), and the controller that turns each primitive into a
//! [`Setpoint`] for the body. Resources, primitives and targets, and their
//! names, are the Pepper vocabulary's ([`lrpd_core::vocabulary`]).
//!
//! | resource | primitive | controller |
//! |---|---|---|
//! | wheels rotation | `turn_toward(target)` | yaw rate `= sign(e)·min(k_yaw·abs(e), √(yaw_accel·abs(e)), max_yaw_rate)`, `e` the heading error to the target's bearing (no overshoot under the acceleration limit) |
//! | | `turn_stop` | yaw rate → 0 with the full angular acceleration |
//! | wheels translation | `go_toward(target)` | velocity toward the target with speed `min(max_speed, k_position·r, √(accel·r))`, `r` = distance − safety distance; stops (never backs up) once `r ≤ 0`. Safety distance: [`BodyParams::safety_person`] (0.5 m) for the visitor, [`BodyParams::safety_point`] (0.3 m) for the stand and the intercept point |
//! | | `go_stop` | velocity → 0 with the full acceleration |
//! | head | `look_at(target)` | head rate `= k_head·(b − h) − yaw_rate`, `b` the target's bearing relative to the body clipped to the head limit, `h` the head yaw (the `− yaw_rate` term cancels the body's own rotation) |
//! | arm | `point_toward(target)` | hand → `0.95·arm_length` along the horizontal shoulder→target direction at shoulder height (arm raised and stretched), P control `k_arm` |
//! | | `waving` | hand raised above the shoulder (`arm_length·(0.2, 0.25, 0.75)` from it, body frame), oscillating sideways (body y) with amplitude `wave_amplitude·arm_length` at `wave_frequency` (1.5 Hz); feed-forward of the oscillation's velocity plus P control `k_arm` |
//! | | `arm_freeze` | hand still relative to the body |
//!
//! A free resource (`None`) decays smoothly: the wheels slow down to zero
//! with `coast_fraction` of the acceleration limits, the head returns to the
//! centre at `head_return_rate`, the arm stays still (like `arm_freeze`).
//! The gaze and the pointing direction ignore the small offset between body
//! centre and head. There are no joint limits on the pointing direction other
//! than the arm's length.

use std::fmt;

use nalgebra::{Point2, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use crate::body::{wrap_angle, BodyParams, BodyState, Setpoint};

/// The Pepper vocabulary: resources, primitives, targets and their names.
/// The command enums below carry the controller's meaning;
/// [`MotorCommands::label`] and [`MotorCommands::set`] map them to and from it.
pub use lrpd_core::vocabulary::{Primitive, Resource, Target};

/// Wheels-rotation command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rotation {
    /// Rotate the body to face the target.
    TurnToward(Target),
    /// Angular velocity set to 0.
    TurnStop,
}

/// Wheels-translation command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Translation {
    /// Move toward the target, keeping a safety distance.
    GoToward(Target),
    /// Linear velocity set to 0.
    GoStop,
}

/// Head command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Head {
    /// Keep the target in the centre of the field of view.
    LookAt(Target),
}

/// Left-arm command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Arm {
    /// Point the left arm toward the target.
    PointToward(Target),
    /// Wave the left arm.
    Waving,
    /// Stop moving the left arm.
    ArmFreeze,
}

/// One command per resource; `None` leaves the resource free.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct MotorCommands {
    /// Wheels rotation.
    pub rotation: Option<Rotation>,
    /// Wheels translation.
    pub translation: Option<Translation>,
    /// Head.
    pub head: Option<Head>,
    /// Left arm.
    pub arm: Option<Arm>,
}

/// The ground-truth label of one resource: a primitive and, for targeted
/// primitives, its target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Label {
    /// The primitive.
    pub primitive: Primitive,
    /// The target, for the four targeted primitives.
    pub target: Option<Target>,
}

impl fmt::Display for Label {
    /// `primitive target` (e.g. `turn_toward visitor`) or `primitive`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.target {
            Some(t) => write!(f, "{} {}", self.primitive.name(), t.name()),
            None => f.write_str(self.primitive.name()),
        }
    }
}

impl MotorCommands {
    /// All four resources free.
    pub const FREE: MotorCommands = MotorCommands {
        rotation: None,
        translation: None,
        head: None,
        arm: None,
    };

    /// The label of one resource (`None` when it is free).
    pub fn label(&self, resource: Resource) -> Option<Label> {
        let l = |primitive, target| Some(Label { primitive, target });
        match resource {
            Resource::WheelsRotation => match self.rotation? {
                Rotation::TurnToward(t) => l(Primitive::TurnToward, Some(t)),
                Rotation::TurnStop => l(Primitive::TurnStop, None),
            },
            Resource::WheelsTranslation => match self.translation? {
                Translation::GoToward(t) => l(Primitive::GoToward, Some(t)),
                Translation::GoStop => l(Primitive::GoStop, None),
            },
            Resource::Head => match self.head? {
                Head::LookAt(t) => l(Primitive::LookAt, Some(t)),
            },
            Resource::Arm => match self.arm? {
                Arm::PointToward(t) => l(Primitive::PointToward, Some(t)),
                Arm::Waving => l(Primitive::Waving, None),
                Arm::ArmFreeze => l(Primitive::ArmFreeze, None),
            },
        }
    }

    /// Sets the command of `primitive`'s resource to `primitive` (toward
    /// `target` when it is targeted; an untargeted one ignores `target`);
    /// returns false, changing nothing, for a targeted primitive without a
    /// target. The inverse of [`MotorCommands::label`].
    pub fn set(&mut self, primitive: Primitive, target: Option<Target>) -> bool {
        match (primitive, target) {
            (Primitive::TurnToward, Some(t)) => self.rotation = Some(Rotation::TurnToward(t)),
            (Primitive::TurnStop, _) => self.rotation = Some(Rotation::TurnStop),
            (Primitive::GoToward, Some(t)) => self.translation = Some(Translation::GoToward(t)),
            (Primitive::GoStop, _) => self.translation = Some(Translation::GoStop),
            (Primitive::LookAt, Some(t)) => self.head = Some(Head::LookAt(t)),
            (Primitive::PointToward, Some(t)) => self.arm = Some(Arm::PointToward(t)),
            (Primitive::Waving, _) => self.arm = Some(Arm::Waving),
            (Primitive::ArmFreeze, _) => self.arm = Some(Arm::ArmFreeze),
            (_, None) => return false,
        }
        true
    }

    /// The labels of all resources, in [`Resource::ALL`] order.
    pub fn labels(&self) -> [Option<Label>; 4] {
        Resource::ALL.map(|r| self.label(r))
    }
}

/// Where the three targets are now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Targets {
    /// The visitor's position.
    pub visitor: Point2<f64>,
    /// The stand's position.
    pub stand: Point2<f64>,
    /// The intercept point.
    pub intercept: Point2<f64>,
}

impl Targets {
    /// The position of one target.
    pub fn get(&self, target: Target) -> Point2<f64> {
        match target {
            Target::Visitor => self.visitor,
            Target::Stand => self.stand,
            Target::Intercept => self.intercept,
        }
    }
}

/// Desired yaw rate of `turn_toward` a point (0 if the point is on the body).
pub fn turn_toward(state: &BodyState, params: &BodyParams, target: Point2<f64>) -> f64 {
    let to = target - state.pose.position;
    if to.norm() < 1e-6 {
        return 0.0;
    }
    let error = wrap_angle(to.y.atan2(to.x) - state.pose.yaw);
    let magnitude = (params.k_yaw * error.abs())
        .min((params.yaw_accel * error.abs()).sqrt())
        .min(params.max_yaw_rate);
    magnitude.copysign(error)
}

/// Desired velocity of `go_toward` a point, stopping `safety` metres short.
pub fn go_toward(
    state: &BodyState,
    params: &BodyParams,
    target: Point2<f64>,
    safety: f64,
) -> Vector2<f64> {
    let to = target - state.pose.position;
    let dist = to.norm();
    let remaining = dist - safety;
    if remaining <= 0.0 || dist < 1e-9 {
        return Vector2::zeros();
    }
    let speed = params
        .max_speed
        .min(params.k_position * remaining)
        .min((params.accel * remaining).sqrt());
    to * (speed / dist)
}

/// The safety distance `go_toward` keeps from a target.
pub fn safety_distance(params: &BodyParams, target: Target) -> f64 {
    match target {
        Target::Visitor => params.safety_person,
        Target::Stand | Target::Intercept => params.safety_point,
    }
}

/// Desired head rate (relative to the body) of `look_at` a point.
pub fn look_at(state: &BodyState, params: &BodyParams, target: Point2<f64>) -> f64 {
    let to = target - state.pose.position;
    if to.norm() < 1e-6 {
        return 0.0;
    }
    let relative = wrap_angle(to.y.atan2(to.x) - state.pose.yaw);
    let wanted = relative.clamp(-params.head_limit, params.head_limit);
    let feed_forward = if relative.abs() < params.head_limit {
        -state.yaw_rate
    } else {
        0.0
    };
    params.k_head * (wanted - state.head) + feed_forward
}

/// Head rate of a free head: back to the centre at `head_return_rate`.
pub fn head_free(state: &BodyState, params: &BodyParams) -> f64 {
    -(params.k_head * state.head.abs())
        .min(params.head_return_rate)
        .copysign(state.head)
}

/// Where `point_toward` puts the hand (relative to the shoulder, body frame).
pub fn pointing_hand(state: &BodyState, params: &BodyParams, target: Point2<f64>) -> Vector3<f64> {
    let shoulder = state.shoulder_world(params);
    let to = Vector3::new(target.x - shoulder.x, target.y - shoulder.y, 0.0);
    if to.norm() < 1e-6 {
        return state.hand;
    }
    state.world_to_body(to.normalize()) * (0.95 * params.arm_length)
}

/// Desired hand velocity of `point_toward` a point.
pub fn point_toward(state: &BodyState, params: &BodyParams, target: Point2<f64>) -> Vector3<f64> {
    (pointing_hand(state, params, target) - state.hand) * params.k_arm
}

/// Where `waving` puts the hand at time `t` and how fast that point moves
/// (relative to the shoulder, body frame).
pub fn waving_hand(params: &BodyParams, t: f64) -> (Vector3<f64>, Vector3<f64>) {
    let l = params.arm_length;
    let omega = std::f64::consts::TAU * params.wave_frequency;
    let amplitude = params.wave_amplitude * l;
    let centre = Vector3::new(0.2, 0.25, 0.75) * l;
    let position = centre + Vector3::new(0.0, amplitude * (omega * t).sin(), 0.0);
    let velocity = Vector3::new(0.0, amplitude * omega * (omega * t).cos(), 0.0);
    (position, velocity)
}

/// Desired hand velocity of `waving` at time `t`.
pub fn waving(state: &BodyState, params: &BodyParams, t: f64) -> Vector3<f64> {
    let (position, velocity) = waving_hand(params, t);
    velocity + (position - state.hand) * params.k_arm
}

/// The setpoint for all resources at time `t` under `commands`.
pub fn setpoint(
    commands: &MotorCommands,
    state: &BodyState,
    params: &BodyParams,
    targets: &Targets,
    t: f64,
) -> Setpoint {
    let coast = params.coast_fraction;
    let (yaw_rate, yaw_accel) = match commands.rotation {
        Some(Rotation::TurnToward(target)) => (
            turn_toward(state, params, targets.get(target)),
            params.yaw_accel,
        ),
        Some(Rotation::TurnStop) => (0.0, params.yaw_accel),
        None => (0.0, params.yaw_accel * coast),
    };
    let (velocity, accel) = match commands.translation {
        Some(Translation::GoToward(target)) => (
            go_toward(
                state,
                params,
                targets.get(target),
                safety_distance(params, target),
            ),
            params.accel,
        ),
        Some(Translation::GoStop) => (Vector2::zeros(), params.accel),
        None => (Vector2::zeros(), params.accel * coast),
    };
    let head_rate = match commands.head {
        Some(Head::LookAt(target)) => look_at(state, params, targets.get(target)),
        None => head_free(state, params),
    };
    let hand_velocity = match commands.arm {
        Some(Arm::PointToward(target)) => point_toward(state, params, targets.get(target)),
        Some(Arm::Waving) => waving(state, params, t),
        Some(Arm::ArmFreeze) | None => Vector3::zeros(),
    };
    Setpoint {
        velocity,
        accel,
        yaw_rate,
        yaw_accel,
        head_rate,
        hand_velocity,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::Pose;
    use crate::world::WorldConfig;

    fn targets() -> Targets {
        let w = WorldConfig::default();
        Targets {
            visitor: Point2::new(1.0, 1.0),
            stand: w.stand(),
            intercept: w.intercept(),
        }
    }

    /// Runs `commands` for `seconds` from `state`.
    fn run(
        commands: MotorCommands,
        mut state: BodyState,
        params: &BodyParams,
        seconds: f64,
    ) -> BodyState {
        let world = WorldConfig::default();
        let dt = world.dt;
        let steps = (seconds / dt) as usize;
        for k in 0..steps {
            let set = setpoint(&commands, &state, params, &targets(), k as f64 * dt);
            state.step(&set, params, &world, dt);
        }
        state
    }

    fn bearing(from: Point2<f64>, to: Point2<f64>) -> f64 {
        (to.y - from.y).atan2(to.x - from.x)
    }

    /// `set` and `label` are inverse, for every primitive on its own resource.
    #[test]
    fn set_is_the_inverse_of_label() {
        for p in Primitive::ALL {
            let target = p.targeted().then_some(Target::Stand);
            let mut c = MotorCommands::FREE;
            assert!(c.set(p, target), "{p:?}");
            let want = Label {
                primitive: p,
                target,
            };
            assert_eq!(c.label(p.resource()), Some(want));
            assert_eq!(c.labels().iter().flatten().count(), 1);
            assert_eq!(MotorCommands::default().set(p, None), !p.targeted());
        }
    }

    #[test]
    fn names_are_canonical() {
        let c = MotorCommands {
            rotation: Some(Rotation::TurnToward(Target::Visitor)),
            translation: Some(Translation::GoStop),
            head: Some(Head::LookAt(Target::Intercept)),
            arm: None,
        };
        let labels: Vec<String> = c
            .labels()
            .iter()
            .map(|l| l.map_or(String::new(), |l| l.to_string()))
            .collect();
        assert_eq!(
            labels,
            ["turn_toward visitor", "go_stop", "look_at intercept", ""]
        );
        assert_eq!(Target::from_name("stand"), Some(Target::Stand));
        assert_eq!(Target::from_name("Stand"), None);
        assert_eq!(Resource::WheelsTranslation.name(), "wheels_translation");
    }

    #[test]
    fn turn_toward_reduces_heading_error_below_5_degrees() {
        for params in [BodyParams::pepper(), BodyParams::human()] {
            for &yaw in &[0.0, 1.0, -2.5, 3.1] {
                let s0 = BodyState::at_rest(Pose::new(3.0, 1.5, yaw), &params);
                let c = MotorCommands {
                    rotation: Some(Rotation::TurnToward(Target::Visitor)),
                    ..MotorCommands::FREE
                };
                let s = run(c, s0, &params, 6.0);
                let err = wrap_angle(bearing(s.pose.position, targets().visitor) - s.pose.yaw);
                assert!(err.abs() < 5f64.to_radians(), "yaw0 {yaw}: error {err}");
                assert!(s.yaw_rate.abs() < 0.05);
                // Rotation does not translate the body.
                assert!((s.pose.position - s0.pose.position).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn turn_stop_and_free_rotation_stop_the_body() {
        let params = BodyParams::pepper();
        let mut s0 = BodyState::at_rest(Pose::new(3.0, 1.5, 0.0), &params);
        s0.yaw_rate = 1.0;
        let stop = MotorCommands {
            rotation: Some(Rotation::TurnStop),
            ..MotorCommands::FREE
        };
        let s = run(stop, s0, &params, 0.6);
        assert_eq!(s.yaw_rate, 0.0);
        // Coasting stops too, but more slowly.
        let coasting = run(MotorCommands::FREE, s0, &params, 0.6);
        assert!(coasting.yaw_rate > 0.3);
        assert_eq!(run(MotorCommands::FREE, s0, &params, 2.0).yaw_rate, 0.0);
    }

    #[test]
    fn go_toward_stops_at_the_safety_distance() {
        for params in [BodyParams::pepper(), BodyParams::human()] {
            for (target, safety) in [
                (Target::Visitor, 0.5),
                (Target::Stand, 0.3),
                (Target::Intercept, 0.3),
            ] {
                let s0 = BodyState::at_rest(Pose::new(2.5, 0.6, 0.0), &params);
                let c = MotorCommands {
                    translation: Some(Translation::GoToward(target)),
                    ..MotorCommands::FREE
                };
                let s = run(c, s0, &params, 15.0);
                let d = nalgebra::distance(&s.pose.position, &targets().get(target));
                assert!((d - safety).abs() < 0.03, "{target:?}: stopped at {d}");
                assert!(s.velocity.norm() < 0.01);
            }
        }
    }

    #[test]
    fn go_stop_brakes_and_free_wheels_coast() {
        let params = BodyParams::pepper();
        let mut s0 = BodyState::at_rest(Pose::new(1.0, 1.5, 0.0), &params);
        s0.velocity = Vector2::new(0.5, 0.0);
        let stop = MotorCommands {
            translation: Some(Translation::GoStop),
            ..MotorCommands::FREE
        };
        assert_eq!(run(stop, s0, &params, 1.05).velocity.norm(), 0.0);
        let coast = run(MotorCommands::FREE, s0, &params, 1.05);
        assert!(coast.velocity.norm() > 0.2);
        assert_eq!(
            run(MotorCommands::FREE, s0, &params, 2.1).velocity.norm(),
            0.0
        );
    }

    #[test]
    fn look_at_centres_the_target() {
        for params in [BodyParams::pepper(), BodyParams::human()] {
            let s0 = BodyState::at_rest(Pose::new(4.0, 2.0, 0.3), &params);
            let c = MotorCommands {
                head: Some(Head::LookAt(Target::Visitor)),
                ..MotorCommands::FREE
            };
            let s = run(c, s0, &params, 3.0);
            // The visitor is behind-left: 0.3 rad body yaw, bearing ≈ −2.82.
            // Out of the head's reach: the head stops at its limit.
            assert!(
                s.head.abs() > params.head_limit - 1e-3,
                "head at {}",
                s.head
            );
            // Within reach: centred.
            let s0 = BodyState::at_rest(Pose::new(4.0, 2.0, 2.0), &params);
            let s = run(c, s0, &params, 3.0);
            let err = wrap_angle(bearing(s.pose.position, targets().visitor) - s.head_yaw_world());
            assert!(err.abs() < 1f64.to_radians(), "gaze error {err}");
        }
    }

    #[test]
    fn look_at_compensates_body_rotation() {
        let params = BodyParams::pepper();
        // The visitor (1, 1) stays within the head's reach during the turn
        // from yaw −2.0 to the intercept's bearing (≈ −0.17).
        let s0 = BodyState::at_rest(Pose::new(1.0, 2.5, -2.0), &params);
        let c = MotorCommands {
            rotation: Some(Rotation::TurnToward(Target::Intercept)),
            head: Some(Head::LookAt(Target::Visitor)),
            ..MotorCommands::FREE
        };
        let world = WorldConfig::default();
        let mut s = run(
            MotorCommands {
                rotation: None,
                ..c
            },
            s0,
            &params,
            2.0,
        );
        let mut worst: f64 = 0.0;
        for k in 0..300 {
            let set = setpoint(&c, &s, &params, &targets(), k as f64 * 0.01);
            s.step(&set, &params, &world, 0.01);
            let err = wrap_angle(bearing(s.pose.position, targets().visitor) - s.head_yaw_world());
            worst = worst.max(err.abs());
        }
        assert!(
            worst < 3f64.to_radians(),
            "gaze drifted {worst} rad while turning"
        );
        assert!(s.pose.yaw > -0.3, "the body turned");
    }

    #[test]
    fn free_head_returns_slowly_to_centre() {
        let params = BodyParams::pepper();
        let mut s0 = BodyState::at_rest(Pose::new(4.0, 2.0, 0.0), &params);
        s0.head = 1.0;
        let s = run(MotorCommands::FREE, s0, &params, 1.0);
        assert!((s.head - (1.0 - params.head_return_rate)).abs() < 0.02);
        assert!(run(MotorCommands::FREE, s0, &params, 5.0).head.abs() < 0.01);
    }

    #[test]
    fn point_toward_aligns_shoulder_hand_with_the_bearing() {
        for params in [BodyParams::pepper(), BodyParams::human()] {
            for target in Target::ALL {
                let s0 = BodyState::at_rest(Pose::new(2.5, 1.5, 0.7), &params);
                let c = MotorCommands {
                    arm: Some(Arm::PointToward(target)),
                    ..MotorCommands::FREE
                };
                let s = run(c, s0, &params, 2.0);
                let shoulder = s.shoulder_world(&params);
                let hand = s.hand_world(&params);
                let point = targets().get(target);
                let want = (point.y - shoulder.y).atan2(point.x - shoulder.x);
                let got = (hand.y - shoulder.y).atan2(hand.x - shoulder.x);
                assert!(
                    wrap_angle(want - got).abs() < 2f64.to_radians(),
                    "{target:?}"
                );
                // Raised and stretched: at shoulder height, arm extended.
                assert!((hand.z - shoulder.z).abs() < 0.01);
                assert!((hand - shoulder).norm() > 0.9 * params.arm_length);
            }
        }
    }

    #[test]
    fn waving_oscillates_the_raised_hand_at_1_5_hz() {
        let params = BodyParams::pepper();
        let world = WorldConfig::default();
        let mut s = BodyState::at_rest(Pose::new(2.5, 1.5, 0.0), &params);
        let c = MotorCommands {
            arm: Some(Arm::Waving),
            ..MotorCommands::FREE
        };
        let mut lateral = Vec::new();
        for k in 0..400 {
            let t = k as f64 * world.dt;
            let set = setpoint(&c, &s, &params, &targets(), t);
            s.step(&set, &params, &world, world.dt);
            if t >= 1.0 {
                lateral.push(s.hand.y);
                assert!(
                    s.hand_world(&params).z > params.shoulder[2],
                    "hand not raised"
                );
            }
        }
        // Upward zero crossings of the lateral motion around its mean: 1.5 Hz.
        let mean = lateral.iter().sum::<f64>() / lateral.len() as f64;
        let crossings = lateral
            .windows(2)
            .filter(|w| w[0] < mean && w[1] >= mean)
            .count();
        assert!((4..=5).contains(&crossings), "{crossings} cycles in 3 s");
        let span = lateral.iter().cloned().fold(f64::MIN, f64::max)
            - lateral.iter().cloned().fold(f64::MAX, f64::min);
        assert!(
            span > 1.6 * params.wave_amplitude * params.arm_length,
            "span {span}"
        );
    }

    #[test]
    fn arm_freeze_keeps_the_hand_still_relative_to_the_body() {
        let params = BodyParams::human();
        let mut s0 = BodyState::at_rest(Pose::new(2.5, 1.5, 0.0), &params);
        s0.hand = Vector3::new(0.3, 0.1, 0.2);
        let c = MotorCommands {
            rotation: Some(Rotation::TurnToward(Target::Stand)),
            translation: Some(Translation::GoToward(Target::Stand)),
            arm: Some(Arm::ArmFreeze),
            ..MotorCommands::FREE
        };
        let s = run(c, s0, &params, 2.0);
        assert_eq!(s.hand, s0.hand);
        assert!((s.pose.position - s0.pose.position).norm() > 0.5);
    }
}
