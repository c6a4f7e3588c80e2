//! Inverse models φ_i: for every association (a motor primitive, with a
//! target when it takes one) a normalised residual between what the
//! demonstrator did and what the primitive would have done, so that the
//! paper's Gaussian emission density is `p(o_t | w_t^i) ∝ exp(-r_i(t)² / 2)`
//! with `r_i = |φ_i(x_t^i) - φ_i(x_t)| / σ_i`.
//!
//! The Pepper library has 16 associations: `turn_toward`, `go_toward`,
//! `look_at` and `point_toward` with each of visitor, stand and intercept,
//! plus `turn_stop`, `go_stop`, `waving` and `arm_freeze`.

use crate::features::{wrap, FrameFeatures, TARGETS};

/// The motor primitives an inverse model exists for (the Pepper library's).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Primitive {
    /// Rotates the body to face the target.
    TurnToward,
    /// Angular velocity set to 0.
    TurnStop,
    /// Moves toward the target, keeping a safety distance.
    GoToward,
    /// Linear velocity set to 0.
    GoStop,
    /// Keeps the target in the centre of the field of view.
    LookAt,
    /// Points the left arm toward the target.
    PointToward,
    /// Waves the left arm.
    Waving,
    /// Stops moving the left arm.
    ArmFreeze,
}

impl Primitive {
    /// The primitive with this canonical name.
    pub fn from_name(name: &str) -> Option<Primitive> {
        Some(match name {
            "turn_toward" => Primitive::TurnToward,
            "turn_stop" => Primitive::TurnStop,
            "go_toward" => Primitive::GoToward,
            "go_stop" => Primitive::GoStop,
            "look_at" => Primitive::LookAt,
            "point_toward" => Primitive::PointToward,
            "waving" => Primitive::Waving,
            "arm_freeze" => Primitive::ArmFreeze,
            _ => return None,
        })
    }
}

/// The σ_i and thresholds of the inverse models. Defaults suit a walking
/// human recorded at 100 Hz with ~1 cm / 1° mocap noise.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct InverseParams {
    /// σ of the yaw-rate residual, rad/s (`turn_toward`, `turn_stop`).
    pub sigma_yaw_rate: f64,
    /// σ of the heading error of `turn_toward`, rad (wide: a turn in
    /// progress has a large error).
    pub sigma_heading: f64,
    /// Heading gain of the ideal turning controller, 1/s.
    pub turn_gain: f64,
    /// Largest yaw rate the ideal turning controller commands, rad/s.
    pub max_yaw_rate: f64,
    /// σ of the sideways velocity residual of `go_toward`, m/s.
    pub sigma_lateral: f64,
    /// Forward speed `go_toward` is expected to reach away from the target, m/s.
    pub approach_speed: f64,
    /// σ of the forward-speed shortfall of `go_toward`, m/s.
    pub sigma_forward: f64,
    /// σ of the speed residual of `go_stop` (and of `go_toward` on arrival), m/s.
    pub sigma_stop: f64,
    /// Safety distance `go_toward` keeps to a person, m.
    pub safety_person: f64,
    /// Safety distance `go_toward` keeps to a point target, m.
    pub safety_point: f64,
    /// Residual of `go_toward` on arrival on top of standing still, so that
    /// standing still is `go_stop` unless the demonstrator just walked there.
    pub arrival_penalty: f64,
    /// Band beyond the safety distance counted as "arrived", m.
    pub arrival_band: f64,
    /// σ of the head-yaw error of `look_at`, rad.
    pub sigma_head: f64,
    /// σ of the pointing azimuth error of `point_toward`, rad.
    pub sigma_point: f64,
    /// Horizontal shoulder–hand reach of a pointing arm, m.
    pub point_reach: f64,
    /// σ of the reach shortfall, m.
    pub sigma_reach: f64,
    /// Spread of the body-relative hand position of waving, m.
    pub waving_spread: f64,
    /// Steady hand drift that rules waving out, m/s.
    pub waving_drift: f64,
    /// σ of the hand spread (`arm_freeze`, and waving's shortfall), m.
    pub sigma_spread: f64,
    /// Residual added to `arm_freeze` when the still arm is aimed at a
    /// target (then pointing explains the pose better).
    pub freeze_aimed_penalty: f64,
    /// Constant residual of each resource's extra *idle* state, which
    /// explains motion no association explains (a resource left free, a
    /// transient between primitives); frames decoded idle belong to no
    /// association.
    pub idle_residual: f64,
}

impl Default for InverseParams {
    fn default() -> Self {
        InverseParams {
            sigma_yaw_rate: 0.15,
            sigma_heading: 0.6,
            turn_gain: 2.0,
            max_yaw_rate: 1.5,
            sigma_lateral: 0.12,
            approach_speed: 0.25,
            sigma_forward: 0.12,
            sigma_stop: 0.08,
            safety_person: 0.5,
            safety_point: 0.3,
            arrival_band: 0.15,
            arrival_penalty: 0.0,
            sigma_head: 0.15,
            sigma_point: 0.2,
            point_reach: 0.4,
            sigma_reach: 0.1,
            waving_spread: 0.07,
            waving_drift: 0.25,
            sigma_spread: 0.02,
            freeze_aimed_penalty: 1.5,
            idle_residual: 3.0,
        }
    }
}

/// An association: a primitive, with a target index ([`TARGETS`]) when it takes one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct Association {
    /// The primitive.
    pub primitive: Primitive,
    /// Its target, for targeted primitives.
    pub target: Option<usize>,
}

impl Association {
    /// `turn_toward visitor`, `waving`, ...
    pub fn label(&self, primitive_name: &str) -> String {
        match self.target {
            Some(t) => format!(
                "{primitive_name} {}",
                TARGETS.get(t).copied().unwrap_or("?")
            ),
            None => primitive_name.to_string(),
        }
    }
}

/// The normalised residual r_i of association `a` at frame `f`.
pub fn residual(a: Association, f: &FrameFeatures, p: &InverseParams) -> f64 {
    let t = a.target.unwrap_or(0).min(TARGETS.len() - 1);
    match a.primitive {
        // φ: yaw rate. The ideal controller turns at k·(bearing − heading),
        // limited; a tolerance grows with the commanded rate because people
        // turn with their own gain.
        Primitive::TurnToward => {
            let e = wrap(f.bearing(t) - f.body_yaw);
            let ideal = (p.turn_gain * e).clamp(-p.max_yaw_rate, p.max_yaw_rate);
            let rate = (f.yaw_rate - ideal) / (p.sigma_yaw_rate + 0.5 * ideal.abs());
            (rate * rate + (e / p.sigma_heading).powi(2)).sqrt()
        }
        // φ: yaw rate; ideal 0.
        Primitive::TurnStop => f.yaw_rate.abs() / p.sigma_yaw_rate,
        // φ: body velocity, split along and across the bearing to the target.
        // Away from the target the body moves along the bearing at least at
        // `approach_speed`; within the safety distance (plus a band) it stands still.
        Primitive::GoToward => {
            let to = f.targets[t] - f.body;
            let dist = f.distance(t);
            let safety = if t == 0 {
                p.safety_person
            } else {
                p.safety_point
            };
            if dist <= safety + p.arrival_band || dist < 1e-9 {
                let still = f.velocity.norm() / p.sigma_stop;
                return (still * still + p.arrival_penalty * p.arrival_penalty).sqrt();
            }
            let u = to / dist;
            let along = f.velocity.dot(&u);
            let across = (f.velocity - u * along).norm();
            let short = (p.approach_speed - along).max(0.0);
            ((across / p.sigma_lateral).powi(2) + (short / p.sigma_forward).powi(2)).sqrt()
        }
        // φ: speed; ideal 0.
        Primitive::GoStop => f.velocity.norm() / p.sigma_stop,
        // φ: head yaw; ideal: the bearing to the target.
        Primitive::LookAt => wrap(f.bearing(t) - f.head_yaw).abs() / p.sigma_head,
        // φ: shoulder→hand direction; ideal: horizontal, toward the target,
        // with the arm reaching out.
        Primitive::PointToward => {
            let e = wrap(f.shoulder_bearing(t) - f.arm_azimuth);
            let reach = f.arm_reach;
            let short = (p.point_reach - reach).max(0.0);
            ((e / p.sigma_point).powi(2) + (short / p.sigma_reach).powi(2)).sqrt()
        }
        // φ: oscillation of the hand relative to the body: its spread over
        // a sliding window, with the hand raised and not drifting steadily.
        Primitive::Waving => {
            let short = (p.waving_spread - f.hand_spread).max(0.0);
            let low = (-0.3 - f.arm.z).max(0.0);
            let drift = f.hand_drift_speed;
            ((short / p.sigma_spread).powi(2)
                + (low / 0.1).powi(2)
                + (drift / p.waving_drift).powi(2))
            .sqrt()
        }
        // φ: spread of the body-relative hand position; ideal 0. A still arm
        // aimed at a target is better explained by `point_toward`.
        Primitive::ArmFreeze => {
            let still = f.hand_spread / p.sigma_spread;
            let mut aimed = 0.0f64;
            if f.arm_reach >= p.point_reach {
                for i in 0..TARGETS.len() {
                    let e = wrap(f.shoulder_bearing(i) - f.arm_azimuth) / p.sigma_point;
                    aimed = aimed.max((-0.5 * e * e).exp());
                }
            }
            (still * still + (p.freeze_aimed_penalty * aimed).powi(2)).sqrt()
        }
    }
}

/// The log emission density `-r²/2` of association `a` at frame `f`.
pub fn log_emission(a: Association, f: &FrameFeatures, p: &InverseParams) -> f64 {
    let r = residual(a, f, p);
    if r.is_finite() {
        -0.5 * r * r
    } else {
        -1e6
    }
}
