//! Inverse models φ_i: for every association (a motor primitive, with a
//! target when it takes one) a normalised residual between what the
//! demonstrator did and what the primitive would have done, so that the
//! paper's Gaussian emission density is `p(o_t | w_t^i) ∝ exp(-r_i(t)² / 2)`
//! with `r_i = |φ_i(x_t^i) - φ_i(x_t)| / σ_i`. The model functions below
//! ([`turn_toward`] … [`arm_freeze`]) each return the squared residual r_i².
//!
//! The Pepper library has 16 associations: `turn_toward`, `go_toward`,
//! `look_at` and `point_toward` with each of visitor, stand and intercept,
//! plus `turn_stop`, `go_stop`, `waving` and `arm_freeze`.

use crate::features::{wrap, FrameFeatures};
use crate::vocabulary::Target;

/// The motor primitives an inverse model exists for (the Pepper library's).
pub use crate::vocabulary::Primitive;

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
    /// Walking pace a walker heads for, m/s (the `go_toward` transient's
    /// desired velocity: people walk at 1.0–1.4 m/s).
    pub walking_pace: f64,
    /// Acceleration from which a walker counts as changing to a new
    /// velocity (starting, braking, curving), m/s² (people accelerate at
    /// 0.5–1 m/s²).
    pub transient_accel: f64,
    /// Residual of a walker accelerating toward a primitive's velocity
    /// (`go_toward`'s pace toward T, `go_stop`'s rest): the primitive
    /// explains the change a little less well than the steady motion.
    pub walk_transient_residual: f64,
    /// Residual of `go_toward` on arrival on top of standing still, so that
    /// standing still is `go_stop` unless the demonstrator just walked there.
    pub arrival_penalty: f64,
    /// Distance from a person within which a walker toward another target
    /// waits, m (people keep ~0.5 m clearance from a person's centre and
    /// do not walk through them).
    pub blocked_clearance: f64,
    /// Extra arrival band where the last walk went toward the target, m
    /// (a sloppy stop: people stop up to ~0.3 m short of where they usually do).
    pub sloppy_stop: f64,
    /// Band beyond the safety distance counted as "arrived", per target
    /// (visitor, stand, intercept), m: people stop 0.8–1.1 m from a person,
    /// 0.6–0.9 m from the stand and 0.5–0.7 m from a floor point.
    pub arrival_band: [f64; 3],
    /// σ of the head-yaw error of `look_at`, rad.
    pub sigma_head: f64,
    /// The head's share of the gaze's offset from the trunk (1: the head
    /// turns all the way onto what the person looks at). People turn the
    /// head part of the way and let the eyes do the rest, by a share that
    /// differs from person to person: `look_at` reads the gaze as the
    /// trunk's heading plus the head's offset over this share (a target
    /// beyond the neck's limit is looked at with the gaze at that limit).
    /// The learner estimates it from the
    /// demonstration ([`crate::LearnOptions::estimate_head_gain`]).
    pub head_gain: f64,
    /// The side of the arm the person gestures with: 1 the left shoulder
    /// (the project's demonstrators), −1 the right. The arm's features
    /// (its direction, reach and motion) are taken from that shoulder. The
    /// learner estimates it from the demonstration
    /// ([`crate::LearnOptions::estimate_arm_side`]).
    pub arm_side: f64,
    /// σ of the pointing azimuth error of `point_toward`, rad.
    pub sigma_point: f64,
    /// Horizontal shoulder–hand reach of a pointing arm, m.
    pub point_reach: f64,
    /// σ of the reach shortfall, m.
    pub sigma_reach: f64,
    /// Speed from which the hand counts as on its way to a pose, m/s (a
    /// raise or a reach takes 0.3–0.8 s for 0.3–0.8 m).
    pub arm_transient_speed: f64,
    /// Residual of an arm on its way to a primitive's pose (pointing's aim,
    /// waving's height): the primitive explains the movement, a little
    /// less well than the pose itself.
    pub arm_transient_residual: f64,
    /// Spread of the body-relative hand position of waving, m.
    pub waving_spread: f64,
    /// Fewest sideways reversals of the hand over the drift window for
    /// waving (one full period; [`FrameFeatures::hand_reversals`]).
    pub waving_reversals: f64,
    /// σ of the reversal shortfall.
    pub sigma_reversals: f64,
    /// σ of the hand spread (`arm_freeze`, and waving's shortfall), m.
    pub sigma_spread: f64,
    /// Spread over the short window a waving hand keeps, m (a still hand's
    /// mocap noise is ~1 cm; half a period of a 0.1–0.2 m wave, 4–8 cm).
    pub waving_motion: f64,
    /// σ of the short-window shortfall, m.
    pub sigma_motion: f64,
    /// Below this [`FrameFeatures::hand_fading`], a wave is fading out:
    /// waving pays `((ratio − hand_fading) / sigma_fade)²`, and a hand
    /// whose swings of at least `waving_spread` die down without
    /// travelling is `arm_freeze` at `arm_transient_residual` (people let
    /// a wave die down over 0.3–0.6 s after deciding to stop: the decision
    /// is where the swings start to shrink, not where they end).
    pub waving_fade_ratio: f64,
    /// σ of the fade below `waving_fade_ratio`.
    pub sigma_fade: f64,
    /// Heading error a standing person tolerates before stepping round,
    /// rad: within it, `turn_toward` expects no turning (people turn in
    /// steps with a dead-band of 5–10°, plus a few degrees of aim).
    pub turn_deadband: f64,
    /// σ of the heading error beyond the dead-band of a standing person
    /// pausing between stepping turns, rad (the trunk joins a gaze shift
    /// only beyond ~40°: a person lets a moving target run ahead).
    pub sigma_pause: f64,
    /// Bearing rate from which a target counts as running ahead of a
    /// standing person's heading, rad/s (a visitor walking by at 1 m/s,
    /// 3 m away, turns its bearing by 0.3 rad/s).
    pub running_ahead: f64,
    /// σ of the heading error beyond the dead-band of a standing person
    /// facing a target whose bearing stays put, rad: nothing runs ahead of
    /// the next step, so the person has turned to it.
    pub sigma_settled: f64,
    /// Residual of a standing person's stepping turn toward the target at
    /// a rate of their own (steps are minimum-jerk, not proportional).
    pub step_residual: f64,
    /// Heading error from which a standing person's stepping turn is slow
    /// to show, rad: a minimum-jerk turn of A takes about 1.9·A / peak
    /// rate (over a second beyond ~45° at 60–120 °/s) and turns the body
    /// only a few degrees in its first half second; beyond this error a
    /// body that turns toward T by more than the dead-band over the next
    /// `TURN_AHEAD_S` has begun its step.
    pub slow_step: f64,
    /// Deceleration with which a walker brakes toward where they stop,
    /// m/s per metre left (`go_toward`'s expected speed ramps down to 0 at
    /// the arrival band).
    pub braking_gain: f64,
    /// Speed at which a target drawing away makes braking to rest no walk
    /// toward it, m/s: a follower keeps pace with a visitor who walks off
    /// (`go_toward`).
    pub receding_speed: f64,
    /// Residual added to `go_toward` T for braking to rest while T draws
    /// away (see `receding_speed`): well outside the alias tolerance, so
    /// the decoder takes the stop where the braking starts instead of
    /// holding the walk a second longer on persistence (at the arrival
    /// penalty alone, 0.1 nat a frame, it held it 1.2 s on the grid's
    /// followers).
    pub receding_penalty: f64,
    /// Head yaw rate (world frame) from which a head turning toward a
    /// target counts as a gaze shift onto it, rad/s (`look_at`, 115 °/s): a
    /// large shift's head turns at 150–400 °/s at its peak (the head's rate is
    /// differentiated over ±0.05 s, which keeps most of it), a pursuit
    /// of a walking visitor a few metres away at 10–40 °/s.
    pub gaze_shift_rate: f64,
    /// How far round a target must still be for the head's turn toward it
    /// to count as a shift onto it, rad (`look_at`, 35°): a large shift,
    /// well beyond a fixation's error and a catch-up saccade, so that a
    /// pursuit keeps its own target.
    pub gaze_shift_error: f64,
    /// Residual of a gaze shift under way onto the target (`look_at`), and
    /// of a visitor too close to have a bearing: inside the idle residual,
    /// outside a fixation's, so that the fixation it leads to decides.
    pub gaze_shift_residual: f64,
    /// Distance from the body within which the visitor has no bearing for
    /// `look_at`, m: the two bodies overlap (a visitor walking through
    /// the person), and its bearing swings round in a step.
    pub no_bearing_within: f64,
    /// Largest yaw of the head relative to the body, rad (a person's neck:
    /// ±75–85°): `look_at` a target further round expects the head there.
    pub neck_limit: f64,
    /// Residual added to `arm_freeze` when the still arm is aimed at a
    /// target: pointing explains the pose a little better, within the
    /// aliasing margin (1 nat), so that a still arm aimed at a target keeps
    /// the association it had: an arm that stopped pointing and froze
    /// there (`arm_freeze`, the hand held in the body frame) stays frozen,
    /// a pointing arm held still stays pointing.
    pub freeze_aimed_penalty: f64,
    /// Residual (r²) added to `look_at` and `turn_toward` a floor point
    /// (the intercept) the person's last walk did not go toward: people
    /// face and fixate people and objects, and a point on the floor as
    /// where they walk (gaze and heading lead locomotion). When a visitor
    /// walks straight at the person along the line through the intercept,
    /// or walks away along it, both bearings agree for the whole stretch
    /// and a few degrees of the person's own gaze bias or heading sway
    /// would otherwise decide; 0.5 (a quarter of a nat, inside the
    /// aliasing margin) only breaks such near ties.
    pub floor_point_penalty: f64,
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
            arrival_band: [0.6, 0.6, 0.4],
            arrival_penalty: 0.5,
            walking_pace: 1.0,
            transient_accel: 0.3,
            walk_transient_residual: 1.0,
            sloppy_stop: 0.3,
            blocked_clearance: 0.6,
            turn_deadband: 0.2,
            sigma_pause: 0.6,
            running_ahead: 0.1,
            sigma_settled: 0.15,
            step_residual: 1.4,
            slow_step: 0.8,
            braking_gain: 0.8,
            receding_speed: 0.2,
            receding_penalty: 3.0,
            neck_limit: 1.35,
            gaze_shift_rate: 2.0,
            gaze_shift_error: 0.6,
            gaze_shift_residual: 1.4,
            no_bearing_within: 0.3,
            sigma_head: 0.15,
            head_gain: 1.0,
            arm_side: 1.0,
            sigma_point: 0.2,
            point_reach: 0.4,
            sigma_reach: 0.1,
            arm_transient_speed: 0.3,
            arm_transient_residual: 1.0,
            waving_spread: 0.04,
            waving_reversals: 2.0,
            sigma_reversals: 0.7,
            sigma_spread: 0.02,
            waving_motion: 0.025,
            sigma_motion: 0.008,
            waving_fade_ratio: 0.8,
            sigma_fade: 0.15,
            freeze_aimed_penalty: 1.0,
            floor_point_penalty: 0.5,
            idle_residual: 3.0,
        }
    }
}

/// An association: a primitive, with a target index ([`Target::index`]) when it takes one.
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
                Target::ALL.get(t).map_or("?", |t| t.name())
            ),
            None => primitive_name.to_string(),
        }
    }
}

/// r_i² of association `a` at frame `f`: dispatches to the primitive's
/// inverse model below (each returns the squared residual, so the emission
/// needs no square root).
pub fn residual_sq(a: Association, f: &FrameFeatures, p: &InverseParams) -> f64 {
    let t = a.target.unwrap_or(0).min(Target::ALL.len() - 1);
    match a.primitive {
        Primitive::TurnToward => turn_toward(f, t, p),
        Primitive::TurnStop => turn_stop(f, p),
        Primitive::GoToward => go_toward(f, t, p),
        Primitive::GoStop => go_stop(f, p),
        Primitive::LookAt => look_at(f, t, p),
        Primitive::PointToward => point_toward(f, t, p),
        Primitive::Waving => waving(f, p),
        Primitive::ArmFreeze => arm_freeze(f, p),
    }
}

/// `turn_toward T`. Geometry: the heading error e = bearing(body → T) − body
/// yaw. φ is the yaw rate; the ideal one is the turning controller's
/// k·e, limited to `max_yaw_rate` (turning that reduces the error). The
/// rate residual is scaled by σ_ω (`sigma_yaw_rate`) plus half the ideal
/// rate, because people turn with their own gain. The heading error itself
/// counts with the wide σ_heading, so that facing away from T never fits.
/// Within `turn_deadband` of T not turning fits too (a standing person
/// steps round only once the error exceeds a few degrees) —
/// except in the share the body is already turning toward T: turning at the
/// ideal rate (a turn from one target to the next) costs no heading
/// penalty, so the whole turn is explained by the target it ends on rather
/// than by whichever other target it sweeps past. A person standing (below
/// walking speed) turns in steps: a step toward T at any rate fits at
/// `step_residual`, and a pause between steps with the error beyond the
/// dead-band at σ_pause (within it, standing still fits exactly as well as
/// `turn_stop`, so persistence decides). A visitor within `safety_person`
/// of the body (one who walked up against the person) fits holding the
/// heading as well as `turn_stop` does: so close, the bearing says nothing.
/// The intercept, a point on the floor, pays `floor_point_penalty` unless
/// the last walk went toward it.
#[inline(always)]
pub fn turn_toward(f: &FrameFeatures, t: usize, p: &InverseParams) -> f64 {
    let r = turn_toward_far(f, t, p);
    if t == Target::Visitor.index() && f.distance(t) < p.safety_person {
        // A visitor within arm's reach (one who walked up against the
        // person) has no bearing worth turning to: holding the heading
        // explains it as well as stopping, and the association the body
        // had goes on (persistence decides).
        r.min(turn_stop(f, p))
    } else {
        r + floor_point(f, t, p)
    }
}

/// The price of facing or looking at target `t` when it is a point on the
/// floor (the intercept) the person is not walking to:
/// [`InverseParams::floor_point_penalty`], else 0.
#[inline(always)]
fn floor_point(f: &FrameFeatures, t: usize, p: &InverseParams) -> f64 {
    if t == Target::Intercept.index() && f.walked_toward & (1 << t.min(7)) == 0 {
        p.floor_point_penalty
    } else {
        0.0
    }
}

/// [`turn_toward`] by the target's bearing alone (see there).
#[inline(always)]
fn turn_toward_far(f: &FrameFeatures, t: usize, p: &InverseParams) -> f64 {
    let e = wrap(f.bearing(t) - f.body_yaw);
    let ideal = (p.turn_gain * e).clamp(-p.max_yaw_rate, p.max_yaw_rate);
    let rate = (f.yaw_rate - ideal) / (p.sigma_yaw_rate + 0.5 * ideal.abs());
    let progress = if ideal.abs() > p.sigma_yaw_rate {
        (f.yaw_rate / ideal).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let heading = (e / p.sigma_heading) * (1.0 - progress);
    let turning = rate * rate + heading * heading;
    let standing =
        f.velocity.norm_squared() < crate::features::WALKING_SPEED * crate::features::WALKING_SPEED;
    if e.abs() < p.turn_deadband && !standing {
        // Within the dead-band a walker may also hold the heading, the
        // error spread over the band.
        let still = (f.yaw_rate / p.sigma_yaw_rate).powi(2) + (e / p.turn_deadband).powi(2);
        return turning.min(still);
    }
    if standing {
        // Standing, people turn in steps: a step toward T at the person's
        // own rate (`step_residual`, whatever the rate), or a pause between
        // steps, in which the error beyond the dead-band counts only at
        // σ_pause (a moving target runs ahead of the next step).
        // The pause's tolerance is for a target that runs ahead: one whose
        // bearing stays put (a fixed point, a visitor standing still) a
        // person has long turned to, within the dead-band.
        let sigma = if f.bearing_rates[t].abs() >= p.running_ahead {
            p.sigma_pause
        } else {
            p.sigma_settled
        };
        let pause = (f.yaw_rate / p.sigma_yaw_rate).powi(2)
            + ((e.abs() - p.turn_deadband).max(0.0) / sigma).powi(2);
        // A step under way, or one that has begun and barely shows yet
        // (a minimum-jerk turn's first half second turns a few degrees;
        // a large turn takes seconds): the body turns toward T by more
        // than the dead-band over the next `TURN_AHEAD_S`.
        let begun = e.abs() > p.slow_step && f.yaw_ahead * e.signum() > p.turn_deadband;
        let step = if f.yaw_rate * e.signum() >= 2.0 * p.sigma_yaw_rate || begun {
            p.step_residual * p.step_residual
        } else {
            f64::INFINITY
        };
        return turning.min(pause).min(step);
    }
    turning
}

/// `turn_stop`. Geometry: the body's yaw rate ω; ideal 0; r = |ω| / σ_ω.
pub fn turn_stop(f: &FrameFeatures, p: &InverseParams) -> f64 {
    (f.yaw_rate / p.sigma_yaw_rate).powi(2)
}

/// `go_toward T`. Geometry: the body velocity v split along and across the
/// unit bearing u from the body to T. Away from T the body moves along u
/// at least at `approach_speed` with no sideways component (σ_forward,
/// σ_lateral). Within the safety distance (0.5 m to the visitor, 0.3 m to a
/// point) plus `arrival_band` (people stop 0.5–1.1 m short of a target) it
/// either stands still (σ_stop, plus `arrival_penalty`, so that standing is
/// `go_stop` unless the walk explains it better) or still walks in, at a
/// speed ramping down to 0 at the safety distance (`braking_gain`), or
/// brakes to rest there as `go_stop` does ([`braking_to_rest`]), or,
/// where the last walk went toward T, brakes there no longer approaching
/// it (a visitor who walked past the person is overshot) at
/// `walk_transient_residual`, whatever walk follows. Where
/// the last walk went toward T ([`FrameFeatures::walked_toward`]), standing
/// is arriving: no `arrival_penalty`, and the band is `sloppy_stop` wider,
/// so that `go_toward` and `go_stop` explain the stop alike and the
/// evaluation keeps the association the walk had (persistence) instead of
/// writing a `go_stop` the robot would execute wherever it happens to be;
/// standing after a walk to another point target whose band overlaps T's
/// is arriving at T too, without the penalty (`co_arrived`).
/// Away from T, a walker accelerating toward `walking_pace` along u
/// (starting, braking out of another walk, curving onto T) fits at
/// `walk_transient_residual`, so a switch shows when the walk starts to
/// change, not only once it has; one braking to rest while T draws away
/// (faster than `receding_speed`) fits worse than `go_stop` does, by
/// `arrival_penalty` and `receding_penalty`: a follower keeps pace with a
/// visitor who walks off, and the stop shows when the braking starts, not
/// once the walker has slowed below `approach_speed` a second or two
/// later.
#[inline(always)]
pub fn go_toward(f: &FrameFeatures, t: usize, p: &InverseParams) -> f64 {
    let to = f.targets[t] - f.body;
    let dist = f.distance(t);
    let safety = safety_of(t, p);
    if dist < 1e-9 {
        return f.velocity.norm_squared() / (p.sigma_stop * p.sigma_stop)
            + p.arrival_penalty * p.arrival_penalty;
    }
    let u = to / dist;
    let along = f.velocity.dot(&u);
    let across = (f.velocity - u * along).norm();
    // The last walk went toward T: standing where it ended is arriving,
    // and so is waiting there since, unless another target is reached
    // there too (then nothing tells which one the person waits at).
    let bit = 1 << t.min(7);
    let walked_here =
        f.walked_toward & bit != 0 || (f.waiting_for & bit != 0 && !arrived_elsewhere(f, t, p));
    let band = p.arrival_band[t.min(2)] + if walked_here { p.sloppy_stop } else { 0.0 };
    if dist <= safety + band {
        // Arrived, or arriving: standing, or still walking toward it.
        let penalty = if walked_here { 0.0 } else { p.arrival_penalty };
        let standing_penalty = if penalty == 0.0 || co_arrived(f, t, p) {
            0.0
        } else {
            penalty
        };
        let standing = f.velocity.norm_squared() / (p.sigma_stop * p.sigma_stop)
            + standing_penalty * standing_penalty;
        let expected = p
            .approach_speed
            .min(p.braking_gain * (dist - safety).max(0.0));
        let walking = (across / p.sigma_lateral).powi(2)
            + ((expected - along).max(0.0) / p.sigma_forward).powi(2)
            + p.arrival_penalty * p.arrival_penalty;
        // Braking to rest here is arriving, as well as `go_stop` explains
        // it. Where the walk toward T ended, braking no longer approaching
        // it at `approach_speed` (the walking branch's expectation) is the
        // arrival whatever follows: a visitor who walked past the person
        // is overshot for a step or two, and the person brakes with T
        // beside or behind them, then walks wherever comes next.
        let braking = if walked_here && along < p.approach_speed {
            transient_from(f, -f.velocity, STOP_GAP, p)
        } else {
            braking_to_rest(f, p) + penalty * penalty
        };
        return standing.min(walking).min(braking);
    }
    let short = (p.approach_speed - along).max(0.0);
    let mut steady = (across / p.sigma_lateral).powi(2) + (short / p.sigma_forward).powi(2);
    if f.distance_rates[t.min(2)] > p.receding_speed && braking_to_rest(f, p).is_finite() {
        // Braking to rest while T draws away: the stop it leads to, not
        // a walk toward T (which fits it worse than `go_stop` does, by
        // the arrival and the receding penalties).
        steady = steady.max(
            p.walk_transient_residual * p.walk_transient_residual
                + p.arrival_penalty * p.arrival_penalty
                + p.receding_penalty * p.receding_penalty,
        );
    }
    let person = Target::Visitor.index();
    if t != person && f.distance(person) <= p.blocked_clearance {
        // Someone within arm's reach: a walker toward T waits (people do
        // not walk through a person; a robot's safety stop holds too).
        let waiting = f.velocity.norm_squared() / (p.sigma_stop * p.sigma_stop)
            + p.arrival_penalty * p.arrival_penalty;
        steady = steady.min(waiting);
    }
    if f.acceleration.norm_squared() < p.transient_accel * p.transient_accel {
        return steady;
    }
    steady.min(walk_transient(f, u * p.walking_pace - f.velocity, p))
}

/// Whether the person, standing within point target `t`'s arrival band,
/// arrived there by a walk toward another point target (within
/// [`crate::features::WALK_MEMORY_S`]) that ended within that target's
/// band (widened by `sloppy_stop`): the two bands overlap where the person
/// stands (the stand and the intercept are a metre apart), and nothing in
/// the motion tells which of the two the person walked to and now waits
/// at, so standing is arriving at `t` as much as at the target the walk
/// aimed at, and both explain it as `go_stop` does. The visitor is left
/// out either way: a person's band is wider and the person moves.
fn co_arrived(f: &FrameFeatures, t: usize, p: &InverseParams) -> bool {
    // The walk's target: `walked_toward` holds one bit (0: no walk).
    let u = f.walked_toward.trailing_zeros() as usize;
    let person = Target::Visitor.index();
    u < Target::ALL.len()
        && t != person
        && u != t
        && u != person
        && f.distance(u) <= safety_of(u, p) + p.arrival_band[u.min(2)] + p.sloppy_stop
}

/// Whether the body stands within the arrival band of a target other than `t`.
fn arrived_elsewhere(f: &FrameFeatures, t: usize, p: &InverseParams) -> bool {
    (0..Target::ALL.len())
        .any(|u| u != t && f.distance(u) <= safety_of(u, p) + p.arrival_band[u.min(2)])
}

/// The distance `go_toward` keeps to target `t`: a person's or a point's.
fn safety_of(t: usize, p: &InverseParams) -> f64 {
    if t == Target::Visitor.index() {
        p.safety_person
    } else {
        p.safety_point
    }
}

/// A walker changing velocity toward `change` (the desired velocity less
/// the current one): accelerating at `transient_accel` or more within 45°
/// of it, while it is still more than 0.3 m/s away. Starting, braking and
/// curving onto a new target belong to the primitive they lead to.
fn walk_transient(f: &FrameFeatures, change: nalgebra::Vector2<f64>, p: &InverseParams) -> f64 {
    transient_from(f, change, WALK_GAP, p)
}

/// [`walk_transient`] while the change left is more than `gap` m/s.
#[inline(always)]
fn transient_from(
    f: &FrameFeatures,
    change: nalgebra::Vector2<f64>,
    gap: f64,
    p: &InverseParams,
) -> f64 {
    let (left, a) = (change.norm(), f.acceleration.norm());
    if left > gap && a >= p.transient_accel && f.acceleration.dot(&change) >= 0.707 * left * a {
        p.walk_transient_residual * p.walk_transient_residual
    } else {
        f64::INFINITY
    }
}

/// Speed from which a walker counts as still changing toward a new walk's
/// velocity, m/s.
const WALK_GAP: f64 = 0.3;

/// Speed down to which a walker who brakes to rest counts as stopping,
/// m/s: a person brakes at 0.4–0.8 m/s², over 1–2 s from a walk, and the
/// last, slow steps are still the stop.
const STOP_GAP: f64 = 0.1;

/// Speed below which the body counts as at rest `STOP_AHEAD_S` later, m/s.
const REST_SPEED: f64 = 0.15;

/// A walker braking (at `transient_accel` or more, down to `STOP_GAP`) who
/// stands still `STOP_AHEAD_S` later ([`FrameFeatures::velocity_ahead`]):
/// `walk_transient_residual`. A braking walker who walks on, or turns back
/// after a pause, is changing to another walk instead.
#[inline(always)]
fn braking_to_rest(f: &FrameFeatures, p: &InverseParams) -> f64 {
    if f.velocity_ahead.norm_squared() > REST_SPEED * REST_SPEED {
        return f64::INFINITY;
    }
    transient_from(f, -f.velocity, STOP_GAP, p)
}

/// `go_stop`. Geometry: the body's speed |v|; ideal 0; r = |v| / σ_stop.
/// Braking to rest ([`braking_to_rest`]) fits at `walk_transient_residual`.
pub fn go_stop(f: &FrameFeatures, p: &InverseParams) -> f64 {
    let steady = f.velocity.norm_squared() / (p.sigma_stop * p.sigma_stop);
    steady.min(braking_to_rest(f, p))
}

/// How far off straight behind a target may be sought over either
/// shoulder, rad (20°).
const BEHIND: f64 = 0.35;

/// `look_at T`. Geometry: the head's world heading against the bearing from
/// the body to T; r = |wrap(bearing − head yaw)| / σ_head. A target further
/// round than a person's neck turns (`neck_limit`) is looked at with the
/// head at that limit, or at the bearing itself (a robot's head turns
/// further), whichever is nearer; a target within `BEHIND` of straight
/// behind, over either shoulder. The intercept, a point on the floor, pays
/// `floor_point_penalty` unless the last walk went toward it.
///
/// A gaze shift under way is looking at where it goes: the head turning
/// toward T at `gaze_shift_rate` or more (world frame) while T is still
/// more than `gaze_shift_error` round fits at `gaze_shift_residual`, so
/// that a large shift (a saccade and the head's turn, half a second or
/// more for a target behind) belongs to the target it leads to.
///
/// A visitor within `no_bearing_within` of the body has no bearing worth
/// looking along (one who walked into or through the person, whose
/// bearing swings round in a step): it fits at `gaze_shift_residual`
/// whatever the head does, and the association the head had goes on
/// (persistence decides).
#[inline(always)]
pub fn look_at(f: &FrameFeatures, t: usize, p: &InverseParams) -> f64 {
    let fixation = look_at_fixation(f, t, p);
    let shift = p.gaze_shift_residual * p.gaze_shift_residual;
    if t == Target::Visitor.index() && f.distance(t) < p.no_bearing_within {
        return fixation.min(shift);
    }
    // The gaze's heading and its rate (world frame): the head's, or with a
    // head that turns only part of the way, the trunk's plus the head's
    // offset and rate over its share.
    let (toward, rate) = if p.head_gain == 1.0 {
        (wrap(f.bearing(t) - f.head_yaw), f.head_yaw_rate)
    } else {
        let gaze = gaze_offset(f, p);
        (
            wrap(wrap(f.bearing(t) - f.body_yaw) - gaze),
            f.yaw_rate + (f.head_yaw_rate - f.yaw_rate) / p.head_gain,
        )
    };
    if toward.abs() > p.gaze_shift_error && rate * toward.signum() >= p.gaze_shift_rate {
        fixation.min(shift + floor_point(f, t, p))
    } else {
        fixation
    }
}

/// The gaze's offset from the trunk's heading, rad: the head's over
/// [`InverseParams::head_gain`] (within a half turn).
#[inline(always)]
fn gaze_offset(f: &FrameFeatures, p: &InverseParams) -> f64 {
    let head = wrap(f.head_yaw - f.body_yaw);
    if p.head_gain == 1.0 {
        head
    } else {
        (head / p.head_gain).clamp(-std::f64::consts::PI, std::f64::consts::PI)
    }
}

/// [`look_at`] by the head's heading alone (see there).
#[inline(always)]
pub(crate) fn look_at_fixation(f: &FrameFeatures, t: usize, p: &InverseParams) -> f64 {
    let wanted = wrap(f.bearing(t) - f.body_yaw);
    let gaze = gaze_offset(f, p);
    let e = if wanted.abs() <= p.neck_limit {
        wrap(wanted - gaze)
    } else {
        // At the neck's limit, or (a robot's head) at the bearing itself.
        // A target nearly behind may be sought over either shoulder (a
        // person's own aim bias of a few degrees decides the side).
        let limit = p.neck_limit.copysign(wanted) - gaze;
        let other = -p.neck_limit.copysign(wanted) - gaze;
        let limit = if wanted.abs() > std::f64::consts::PI - BEHIND && other.abs() < limit.abs() {
            other
        } else {
            limit
        };
        let bearing = wrap(wanted - gaze);
        if limit.abs() < bearing.abs() {
            limit
        } else {
            bearing
        }
    };
    // People fixate people and objects; a floor point, only as where
    // they walk to (gaze leads locomotion).
    (e / p.sigma_head).powi(2) + floor_point(f, t, p)
}

/// `point_toward T`. Geometry: the horizontal direction of the
/// shoulder→hand vector against the bearing from the shoulder to T
/// (σ_point), with the arm reaching out horizontally at least
/// `point_reach` (σ_reach).
///
/// An arm on its way there — the hand moving at `arm_transient_speed` or
/// more toward the pointing pose (the arm held out horizontally toward T
/// at `point_reach` plus 0.15 m), within 45° — is pointing too, at
/// `arm_transient_residual`: the raise belongs to the pointing it leads to.
#[inline(always)]
pub fn point_toward(f: &FrameFeatures, t: usize, p: &InverseParams) -> f64 {
    let e = wrap(f.shoulder_bearing(t) - f.arm_azimuth);
    let short = (p.point_reach - f.arm_reach).max(0.0);
    let pose = (e / p.sigma_point).powi(2) + (short / p.sigma_reach).powi(2);
    if f.arm_velocity.norm_squared() < p.arm_transient_speed * p.arm_transient_speed {
        return pose;
    }
    let (sin, cos) = f.shoulder_bearing(t).sin_cos();
    let reach = p.point_reach + 0.15;
    let aim = nalgebra::Vector3::new(reach * cos, reach * sin, 0.0);
    pose.min(arm_transient(f, aim - f.arm, p))
}

/// [`point_toward`]'s and [`waving`]'s arm on its way to a pose: the hand
/// moves at `arm_transient_speed` or more within 45° of `toward` (still
/// more than 0.1 m away).
fn arm_transient(f: &FrameFeatures, toward: nalgebra::Vector3<f64>, p: &InverseParams) -> f64 {
    let (gap, speed) = (toward.norm(), f.arm_velocity.norm());
    if gap > 0.1
        && speed >= p.arm_transient_speed
        && f.arm_velocity.dot(&toward) >= 0.707 * gap * speed
    {
        p.arm_transient_residual * p.arm_transient_residual
    } else {
        f64::INFINITY
    }
}

/// `waving`, recognised by its frequency band. Geometry: the hand's sideways
/// velocity (body frame) reverses at least `waving_reversals` times over the
/// 1.4 s drift window (a wave at 1.2–2 Hz reverses 3.4–5.6 times, raising,
/// lowering or holding the arm at most once; σ_reversals), with some
/// oscillation energy — the RMS spread of the body-frame hand over a sliding
/// window of [`crate::features::WAVING_WINDOW_S`] reaches `waving_spread`
/// (σ_spread) — and the hand no more than 0.3 m below the shoulder, still
/// moving now (its spread over [`crate::features::MOTION_WINDOW_S`] at
/// least `waving_motion`: the longer windows outlast a wave's end).
///
/// And the swings keep their size: a wave whose amplitude falls below
/// `waving_fade_ratio` of its last half second's
/// ([`crate::features::FrameFeatures::hand_fading`], σ_fade) is fading out,
/// and a person lets a wave die down after deciding to stop.
///
/// A hand on its way to waving height, 0.2 m above the shoulder (up from a
/// hanging arm, back and up from a pointing one), is waving too, at
/// `arm_transient_residual` (see [`point_toward`]): a wave too brief to
/// oscillate is still the raise it began with, and a reach from pointing
/// to waving is the wave's, not the pointing's.
#[inline(always)]
pub fn waving(f: &FrameFeatures, p: &InverseParams) -> f64 {
    let short = (p.waving_spread - f.hand_spread).max(0.0);
    let low = (-0.3 - f.arm.z).max(0.0);
    let few = (p.waving_reversals - f.hand_reversals).max(0.0);
    // And the hand moves now: the windows above outlast a wave's end.
    let resting = (p.waving_motion - f.hand_motion).max(0.0);
    // And the swings go on: a wave ends at its last one.
    let ended = if f.hand_waves_on { 0.0 } else { 1.0 };
    // And the swings keep their size: a wave that fades out has ended.
    let fading = (p.waving_fade_ratio - f.hand_fading).max(0.0);
    let wave = (ended / p.sigma_reversals).powi(2)
        + (fading / p.sigma_fade).powi(2)
        + (short / p.sigma_spread).powi(2)
        + (low / 0.1).powi(2)
        + (few / p.sigma_reversals).powi(2)
        + (resting / p.sigma_motion).powi(2);
    // Toward 0.2 m above the shoulder: up from a hanging arm, back and up
    // from a pointing one.
    let up = nalgebra::Vector3::new(-f.arm.x, -f.arm.y, 0.2 - f.arm.z);
    if f.arm.z < 0.1 {
        wave.min(arm_transient(f, up, p))
    } else {
        wave
    }
}

/// `arm_freeze`. Geometry: the hand is still relative to the body — the
/// spread of its body-frame position over the short motion window is ~0
/// (σ_spread). A still arm that reaches out aimed at a target is a little
/// better explained by `point_toward`, so it adds `freeze_aimed_penalty`
/// weighted by how well it is aimed (the two stay aliases: persistence
/// decides, see [`InverseParams::freeze_aimed_penalty`]).
///
/// A wave dying down where the hand is (swings of at least `waving_spread`
/// shrinking below `waving_fade_ratio`, the hand not on its way anywhere)
/// is the arm settling into the freeze, at `arm_transient_residual`.
#[inline(always)]
pub fn arm_freeze(f: &FrameFeatures, p: &InverseParams) -> f64 {
    let still = f.hand_motion / p.sigma_spread;
    let mut aimed = 0.0f64;
    if f.arm_reach >= p.point_reach {
        for i in 0..Target::ALL.len() {
            let e = wrap(f.shoulder_bearing(i) - f.arm_azimuth) / p.sigma_point;
            aimed = aimed.max((-0.5 * e * e).exp());
        }
    }
    let r = still * still + (p.freeze_aimed_penalty * aimed).powi(2);
    // A wave dying down where the hand stays is the arm settling.
    let settling = f.hand_amplitude >= p.waving_spread
        && f.hand_fading < p.waving_fade_ratio
        && f.arm_velocity.norm_squared() < p.arm_transient_speed * p.arm_transient_speed;
    if settling {
        r.min(p.arm_transient_residual * p.arm_transient_residual)
    } else {
        r
    }
}

/// Whether `primitive`'s inverse model reads the hand's window statistics
/// ([`FrameFeatures::hand_spread`], [`FrameFeatures::hand_motion`],
/// [`FrameFeatures::hand_reversals`], [`FrameFeatures::hand_waves_on`]):
/// only waving and the frozen arm do.
pub(crate) fn reads_hand_windows(primitive: Primitive) -> bool {
    matches!(primitive, Primitive::Waving | Primitive::ArmFreeze)
}

/// `-r²/2`, or a large finite penalty when the residual is not finite (a
/// degenerate frame), so emission tables stay finite.
#[inline(always)]
fn emission_of(r2: f64) -> f64 {
    if r2.is_finite() {
        -0.5 * r2
    } else {
        -1e6
    }
}

/// The log emission density `-r²/2` of `a` for every frame of `frames`, written into
/// `cells` in order (as many as both have). The primitive's model is chosen
/// once, outside the loop, so each model runs in a loop of its own.
pub fn log_emissions_into<'c>(
    a: Association,
    frames: &[FrameFeatures],
    p: &InverseParams,
    cells: impl Iterator<Item = &'c mut f64>,
) {
    #[inline(always)]
    fn run<'c>(
        frames: &[FrameFeatures],
        cells: impl Iterator<Item = &'c mut f64>,
        model: impl Fn(&FrameFeatures) -> f64,
    ) {
        for (cell, f) in cells.zip(frames) {
            *cell = emission_of(model(f));
        }
    }
    let t = a.target.unwrap_or(0).min(Target::ALL.len() - 1);
    match a.primitive {
        Primitive::TurnToward => run(frames, cells, |f| turn_toward(f, t, p)),
        Primitive::TurnStop => run(frames, cells, |f| turn_stop(f, p)),
        Primitive::GoToward => run(frames, cells, |f| go_toward(f, t, p)),
        Primitive::GoStop => run(frames, cells, |f| go_stop(f, p)),
        Primitive::LookAt => run(frames, cells, |f| look_at(f, t, p)),
        Primitive::PointToward => run(frames, cells, |f| point_toward(f, t, p)),
        Primitive::Waving => run(frames, cells, |f| waving(f, p)),
        Primitive::ArmFreeze => run(frames, cells, |f| arm_freeze(f, p)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demo::{Demonstration, Frame};
    use nalgebra::{Point2, Point3};

    /// `n` frames at 100 Hz; `make(t)` gives each frame.
    fn recording(n: usize, make: impl Fn(f64) -> Frame) -> Demonstration {
        Demonstration {
            version: 1,
            source: String::new(),
            frames: (0..n).map(|i| make(i as f64 * 0.01)).collect(),
        }
    }

    /// 2 s at 100 Hz; `make(t)` gives each frame. Returns the middle frame's features.
    fn mid(make: impl Fn(f64) -> Frame) -> FrameFeatures {
        let demo = recording(200, make);
        crate::features::compute(&demo)[100]
    }

    fn still(t: f64) -> Frame {
        Frame {
            t,
            body: Point2::new(2.0, 1.5),
            body_yaw: 0.0,
            head_yaw: 0.0,
            hand: Point3::new(2.0, 1.7, 0.8),
            visitor: Point2::new(0.0, 1.5),
            stand: Point2::new(4.7, 2.7),
        }
    }

    /// Below it a body counts as standing.
    const WALKING_SPEED_FOR_TESTS: f64 = crate::features::WALKING_SPEED;

    /// The normalised residual r_i.
    fn r(p: Primitive, t: Option<usize>, f: &FrameFeatures) -> f64 {
        residual_sq(
            Association {
                primitive: p,
                target: t,
            },
            f,
            &InverseParams::default(),
        )
        .sqrt()
    }

    #[test]
    fn turning_toward_the_visitor() {
        // The visitor is behind (bearing π); the body turns left toward it.
        let f = mid(|t| Frame {
            body_yaw: 1.0 + 1.5 * t,
            ..still(t)
        });
        assert!(r(Primitive::TurnToward, Some(0), &f) < 3.0);
        assert!(r(Primitive::TurnToward, Some(0), &f) < r(Primitive::TurnToward, Some(1), &f));
        assert!(r(Primitive::TurnStop, None, &f) > 5.0);
        let s = mid(still);
        assert!(r(Primitive::TurnStop, None, &s) < 0.5);
    }

    #[test]
    fn a_visitor_against_the_person_needs_no_turning() {
        // The visitor stands 0.1 m from the body, 90° off its heading: a
        // bearing that small shuffles swing says nothing; holding the
        // heading is turning toward them as much as stopping. Turning
        // toward them still fits (a step onto them).
        let f = mid(|t| Frame {
            visitor: Point2::new(2.0, 1.6),
            ..still(t)
        });
        let (toward, stop) = (
            r(Primitive::TurnToward, Some(0), &f),
            r(Primitive::TurnStop, None, &f),
        );
        assert!((toward - stop).abs() < 1e-9, "{toward} {stop}");
        // At 2 m, 90° off, it is not.
        let far = mid(|t| Frame {
            visitor: Point2::new(2.0, 3.5),
            ..still(t)
        });
        assert!(r(Primitive::TurnToward, Some(0), &far) > 3.0);
    }

    #[test]
    fn a_standing_person_turns_in_steps() {
        // The visitor walks by at bearing π (behind-left, 0.5 rad/s); the
        // body faces π − 0.5 and does not turn: a pause between steps, not
        // a stop.
        let pause = mid(|t| Frame {
            body_yaw: std::f64::consts::PI - 0.5,
            visitor: Point2::new(0.0, 1.5 + (t - 1.0)),
            ..still(t)
        });
        assert!(
            pause.bearing_rates[0].abs() > 0.4,
            "{:?}",
            pause.bearing_rates
        );
        let toward = r(Primitive::TurnToward, Some(0), &pause);
        assert!(toward < 1.0, "{toward}");
        // A visitor standing there has long been turned to: facing 0.5 rad
        // off them is not turning toward them (nothing runs ahead).
        let settled = mid(|t| Frame {
            body_yaw: std::f64::consts::PI - 0.5,
            ..still(t)
        });
        assert_eq!(settled.bearing_rates[0], 0.0);
        assert!(r(Primitive::TurnToward, Some(0), &settled) > 1.5);
        assert!(r(Primitive::TurnStop, None, &settled) < 0.5);
        // Walking past with that error and not turning is not turning toward.
        let walking = mid(|t| Frame {
            body: Point2::new(2.0, 1.5 + 0.8 * t),
            body_yaw: std::f64::consts::PI - 0.5,
            ..still(t)
        });
        assert!(r(Primitive::TurnToward, Some(0), &walking) > 2.0);
        // A step toward the visitor at the person's own rate fits; a step
        // the other way does not.
        let step = mid(|t| Frame {
            body_yaw: std::f64::consts::PI - 1.5 + 0.5 * t,
            ..still(t)
        });
        assert!(r(Primitive::TurnToward, Some(0), &step) <= 1.5);
        let away = mid(|t| Frame {
            body_yaw: std::f64::consts::PI - 1.5 - 0.5 * t,
            ..still(t)
        });
        assert!(r(Primitive::TurnToward, Some(0), &away) > 3.0);
    }

    #[test]
    fn a_walker_waits_for_a_person_in_the_way() {
        // Standing still 2.7 m from the stand: not going toward it, unless
        // the visitor stands within arm's reach (then the walk waits).
        let apart = mid(|t| Frame {
            body: Point2::new(2.0, 1.5),
            ..still(t)
        });
        assert!(r(Primitive::GoToward, Some(1), &apart) > 2.0);
        let blocked = mid(|t| Frame {
            body: Point2::new(2.0, 1.5),
            visitor: Point2::new(2.4, 1.7),
            ..still(t)
        });
        let waiting = r(Primitive::GoToward, Some(1), &blocked);
        assert!(waiting < 1.0, "{waiting}");
        // Still costlier than the stop itself (the arrival penalty).
        assert!(waiting > r(Primitive::GoStop, None, &blocked));
    }

    #[test]
    fn standing_where_a_walk_toward_a_target_ended_is_going_toward_it() {
        // Walks toward the visitor (at x = 0) for 1 s, then stands 0.9 m
        // from them: as good as a stop. Standing there without the walk is a
        // stop (the arrival penalty).
        let walk_then_stand = |t: f64| Frame {
            body: Point2::new(0.9 + 0.8 * (1.0 - t).max(0.0), 1.5),
            body_yaw: std::f64::consts::PI,
            ..still(t)
        };
        let demo = recording(300, walk_then_stand);
        let f = crate::features::compute(&demo)[250];
        assert_eq!(f.walked_toward, 0b001);
        let go = r(Primitive::GoToward, Some(0), &f);
        let stop = r(Primitive::GoStop, None, &f);
        assert!((go - stop).abs() < 0.05, "{go} {stop}");
        let stood = mid(|t| Frame {
            body: Point2::new(0.9, 1.5),
            ..still(t)
        });
        assert_eq!(stood.walked_toward, 0);
        assert!(r(Primitive::GoToward, Some(0), &stood) > r(Primitive::GoStop, None, &stood) + 0.3);
    }

    #[test]
    fn waiting_where_a_walk_ended_is_still_going_there() {
        // Walks 1 s up toward the intercept point, then waits 0.5 m short
        // of it for a minute: 50 s on, past the walk memory, going toward
        // the intercept still explains the wait as well as a stop. With
        // the visitor standing by (reached there too), nothing tells which
        // target the person waits at, and the wait is a stop.
        let goal = still(0.0).intercept();
        let stop = goal - nalgebra::Vector2::new(0.0, 0.5);
        for (visitor, waits) in [
            (Point2::new(-3.0, 1.5), true),
            (stop + nalgebra::Vector2::new(-0.9, 0.0), false),
        ] {
            let make = move |t: f64| Frame {
                body: stop - nalgebra::Vector2::new(0.0, 0.8 * (1.0 - t).max(0.0)),
                visitor,
                ..still(t)
            };
            let demo = recording(6000, make);
            let features = crate::features::compute(&demo);
            let intercept = 1 << Target::Intercept.index();
            assert_eq!(features[500].walked_toward, intercept);
            let f = features[5000];
            assert_eq!((f.walked_toward, f.waiting_for), (0, intercept));
            let go = r(Primitive::GoToward, Some(Target::Intercept.index()), &f);
            let halt = r(Primitive::GoStop, None, &f);
            if waits {
                assert!((go - halt).abs() < 0.05, "{go} {halt}");
            } else {
                assert!(go > halt + 0.3, "{go} {halt}");
            }
        }
    }

    #[test]
    fn an_arm_on_its_way_to_point_is_pointing() {
        // The hand moves from rest toward the pointing pose at the stand.
        let shoulder = Point2::new(2.0, 1.7);
        let dir = (Point2::new(4.7, 2.7) - shoulder).normalize();
        let f = mid(|t| {
            // Half a second from the hanging hand to the pose, 1 s in.
            let s = ((t - 0.75) / 0.5).clamp(0.0, 1.0);
            Frame {
                hand: Point3::new(
                    2.0 + s * 0.55 * dir.x,
                    1.7 + s * 0.55 * dir.y,
                    0.8 + s * 0.6,
                ),
                ..still(t)
            }
        });
        let p = InverseParams::default();
        let stand = r(Primitive::PointToward, Some(1), &f);
        assert!(stand <= p.arm_transient_residual + 1e-9, "{stand}");
        assert!(r(Primitive::PointToward, Some(0), &f) > 3.0);
    }

    #[test]
    fn starting_and_braking_show_the_new_walk() {
        // From rest, accelerating at 0.8 m/s² toward the stand: going
        // toward it from the first steps, not a stop.
        let dir = (Point2::new(4.7, 2.7) - Point2::new(2.0, 1.5)).normalize();
        let start = mid(|t| {
            let s = 0.4 * (t - 0.9).max(0.0).powi(2);
            Frame {
                body: Point2::new(2.0, 1.5) + dir * s,
                ..still(t)
            }
        });
        assert!(start.velocity.norm() < WALKING_SPEED_FOR_TESTS);
        assert!(r(Primitive::GoToward, Some(1), &start) <= 1.0 + 1e-9);
        assert!(r(Primitive::GoToward, Some(0), &start) > 2.0);
        // Walking toward the visitor at 1 m/s and braking at 0.8 m/s²
        // toward the stand behind: the stand's walk (or a stop), no longer
        // the visitor's.
        let brake = mid(|t| {
            let x = 1.0 * t - 0.4 * (t - 0.8).max(0.0).powi(2);
            Frame {
                body: Point2::new(3.0 - x, 1.5),
                ..still(t)
            }
        });
        assert!(r(Primitive::GoToward, Some(1), &brake) <= 1.0 + 1e-9);
        assert!(r(Primitive::GoStop, None, &brake) <= 1.0 + 1e-9);
    }

    #[test]
    fn braking_while_the_visitor_walks_off_is_the_stop_not_the_follow() {
        // Following the visitor along +x at 0.9 m/s, braking at 0.6 m/s²
        // from 1 s (at rest from 2.5 s). The visitor walks on at 1 m/s,
        // 2 m ahead at first (drawing away once the walker brakes), or
        // comes toward the walker at 1 m/s from 5 m ahead (to meet them).
        let braking = |toward: bool| {
            move |t: f64| {
                let b = (t - 1.0).clamp(0.0, 1.5);
                let x = 1.0 + 0.9 * t.min(1.0) + 0.9 * b - 0.3 * b * b;
                let visitor = if toward { 6.0 - t } else { 3.0 + t };
                Frame {
                    body: Point2::new(x, 1.5),
                    visitor: Point2::new(visitor, 1.5),
                    stand: Point2::new(1.0, 4.0),
                    ..still(t)
                }
            }
        };
        let at = |toward: bool| crate::features::compute(&recording(600, braking(toward)))[170];
        // At 1.7 s, still at 0.5 m/s (above `approach_speed`) and braking.
        let off = at(false);
        assert!(off.velocity.norm() > 0.4 && off.distance_rates[0] > 0.5);
        let visitor = r(Primitive::GoToward, Some(0), &off);
        assert!(r(Primitive::GoStop, None, &off) <= 1.0 + 1e-9);
        // Outside the alias tolerance: the stop, not a tie persistence decides.
        let nats = 0.5 * (visitor - r(Primitive::GoStop, None, &off));
        assert!(nats > crate::evaluate::segment::ALIAS_NATS, "{nats}");
        // The same braking to meet a visitor who comes closer is still the
        // walk toward them.
        let meet = at(true);
        assert!(meet.distance_rates[0] < 0.0);
        assert!(r(Primitive::GoToward, Some(0), &meet) < 0.1);
    }

    #[test]
    fn overshooting_a_visitor_who_walked_past_is_still_the_arrival() {
        // The walker goes along −x at 1 m/s toward a visitor coming along
        // +x at 1 m/s, 0.3 m to the side; they pass at 2 s. The walker
        // brakes at 1 m/s² from then on (at rest at 3 s, 0.5 m past the
        // meeting point), stands half a second and walks off along +y
        // toward the stand: braking with the visitor behind, at rest
        // `STOP_AHEAD_S` later no more.
        let walk = |t: f64| {
            let b = (t - 2.0).clamp(0.0, 1.0);
            let x = 4.0 - t.min(2.0) - b + 0.5 * b * b;
            let y = (t - 3.5).max(0.0);
            Frame {
                body: Point2::new(x, y),
                visitor: Point2::new(t, 0.3),
                stand: Point2::new(1.5, 8.0),
                ..still(t)
            }
        };
        let f = crate::features::compute(&recording(700, walk))[250];
        // Braking at 0.5 m/s along −x, the visitor 0.9 m behind; the last
        // walk aimed at the visitor.
        assert!(f.velocity.x < -0.4 && f.velocity_ahead.norm() > 0.5);
        assert!(f.walked_toward & 1 != 0 && f.distance(0) < 1.0);
        let toward_visitor = r(Primitive::GoToward, Some(0), &f);
        assert!(toward_visitor <= 1.0 + 1e-9, "{toward_visitor}");
        // As well as the braking fits the next walk (the decoder's
        // persistence keeps the arrival), and better than stopping.
        assert!(toward_visitor <= r(Primitive::GoToward, Some(1), &f) + 1e-9);
        assert!(toward_visitor < r(Primitive::GoStop, None, &f));
    }

    #[test]
    fn braking_to_rest_is_the_stop_or_the_arrival_turning_back_is_neither() {
        // Walking along +x at 0.9 m/s, braking at 0.6 m/s² from 1 s: at
        // rest from 2.5 s (x = 2.575). The stand is 0.725 m beyond.
        let braking = |back: bool| {
            move |t: f64| {
                let b = (t - 1.0).clamp(0.0, 1.5);
                let mut x = 1.0 + 0.9 * t.min(1.0) + 0.9 * b - 0.3 * b * b;
                if back && t > 3.0 {
                    // After half a second's pause, back the way it came.
                    x -= 0.25 * (t - 3.0).powi(2);
                }
                Frame {
                    body: Point2::new(x, 1.5),
                    stand: Point2::new(3.3, 1.5),
                    ..still(t)
                }
            }
        };
        let at = |back: bool, t: f64| {
            crate::features::compute(&recording(600, braking(back)))[(t * 100.0) as usize]
        };
        // At 2.2 s, 0.18 m/s and still braking: the last slow steps of a stop.
        let stop = at(false, 2.2);
        assert!(stop.velocity.norm() > 0.1 && stop.velocity.norm() < WALKING_SPEED_FOR_TESTS);
        assert!(r(Primitive::GoStop, None, &stop) <= 1.0 + 1e-9);
        // Within the stand's arrival band, the walk toward it arrives alike.
        assert!(stop.walked_toward & (1 << 1) != 0);
        assert!(r(Primitive::GoToward, Some(1), &stop) <= 1.0 + 1e-9);
        // The same braking that turns back 2 s later is no stop.
        let turn = at(true, 2.2);
        assert!(
            turn.velocity_ahead.norm() > 0.3,
            "{:?}",
            turn.velocity_ahead
        );
        assert!(r(Primitive::GoStop, None, &turn) > 2.0);
        let p = InverseParams::default();
        assert!(braking_to_rest(&stop, &p).is_finite());
        assert!(braking_to_rest(&turn, &p).is_infinite());
    }

    #[test]
    fn standing_where_the_stand_and_the_intercept_bands_overlap_arrives_at_both() {
        // Still's stand is at (4.7, 2.7), the intercept at (4.0, 2.0). P is
        // 0.72 m from the stand and 0.32 m from the intercept: within both
        // arrival bands.
        let p = Point2::new(4.1, 2.3);
        let u = (Point2::new(4.7, 2.7) - p).normalize();
        // A walk at 1 m/s straight toward the stand that ends at P at 2.5 s.
        let walk = |t: f64| Frame {
            body: p - u * (2.5 - t.min(2.5)),
            body_yaw: u.y.atan2(u.x),
            ..still(t)
        };
        let f = crate::features::compute(&recording(800, walk))[600];
        assert_eq!(f.walked_toward, 1 << 1, "the walk went toward the stand");
        assert_eq!(f.velocity.norm(), 0.0);
        let stop = r(Primitive::GoStop, None, &f);
        // The stand, where the walk went, and the intercept, whose band the
        // walk ended in as well, explain the standing as the stop does.
        assert_eq!(r(Primitive::GoToward, Some(1), &f), stop);
        assert_eq!(r(Primitive::GoToward, Some(2), &f), stop);
        // The visitor, 4 m away, does not.
        assert!(r(Primitive::GoToward, Some(0), &f) > stop + 1.0);
        // Standing at P without having walked there: the intercept is only
        // as good as the stop plus the arrival penalty.
        let stood = crate::features::compute(&recording(800, |t| Frame {
            body: p,
            ..still(t)
        }))[600];
        assert_eq!(stood.walked_toward, 0);
        let penalty = InverseParams::default().arrival_penalty;
        let stop = r(Primitive::GoStop, None, &stood);
        let intercept = r(Primitive::GoToward, Some(2), &stood);
        assert!((intercept * intercept - stop * stop - penalty * penalty).abs() < 1e-9);
    }

    /// A frame at `t` whose hand swings sideways at 1.5 Hz with
    /// `amplitude` (m), its phase held from `until` on (s).
    fn swinging(t: f64, amplitude: f64, until: f64) -> Frame {
        let phase = std::f64::consts::TAU * 1.5 * t.min(until);
        Frame {
            hand: Point3::new(2.1, 1.8 + amplitude * phase.sin(), 1.8),
            ..still(t)
        }
    }

    #[test]
    fn a_wave_ends_where_the_hand_stops() {
        // Waves at 1.5 Hz until 1.0 s, then holds the hand where it is: a
        // quarter of a second later the arm is frozen, not waving.
        let demo = recording(200, |t| swinging(t, 0.16, 1.0));
        let f = crate::features::compute(&demo)[125];
        assert!(f.hand_motion < 0.02, "{}", f.hand_motion);
        assert!(r(Primitive::Waving, None, &f) > 1.5);
        assert!(r(Primitive::ArmFreeze, None, &f) < r(Primitive::Waving, None, &f));
    }

    #[test]
    fn a_wave_that_fades_out_ends_where_the_swings_start_to_shrink() {
        // Waves at 1.5 Hz (0.15 m) until 1.0 s, then lets the swings die
        // down over 0.5 s (smoothstep) where the hand is: the person
        // decided to stop at 1.0 s. A quarter of a second into the fade the
        // swings still cross the reversal threshold, but the arm is
        // settling, not waving; just before the fade it waves.
        let at = |t: f64| {
            let x = (1.0 - (t - 1.0) / 0.5).clamp(0.0, 1.0);
            swinging(t, 0.15 * x * x * (3.0 - 2.0 * x), f64::INFINITY)
        };
        let features = crate::features::compute(&recording(300, at));
        let before = &features[95];
        assert!(
            (before.hand_fading - 1.0).abs() < 0.2,
            "{}",
            before.hand_fading
        );
        assert!(r(Primitive::Waving, None, before) < 0.5);
        let fading = &features[123];
        assert!(fading.hand_waves_on, "the swings go on");
        assert!(fading.hand_fading < 0.6, "{}", fading.hand_fading);
        assert!(r(Primitive::Waving, None, fading) > 1.5);
        assert!(r(Primitive::ArmFreeze, None, fading) <= 1.0 + 1e-9);
        // The same wave without the fade: waving to the end of the swings.
        let steady = |t: f64| swinging(t, 0.15, f64::INFINITY);
        let features = crate::features::compute(&recording(300, steady));
        for f in &features[60..240] {
            assert!(
                r(Primitive::Waving, None, f) < 0.5,
                "{} {}",
                f.t,
                f.hand_fading
            );
        }
    }

    #[test]
    fn a_wave_that_stops_at_once_waves_until_it_stops() {
        // Swings at full size until the top of a swing at 1.5 s, then the
        // hand holds there. The swings keep their size up to the stop, so
        // the fade takes nothing off the wave: it waves up to its last
        // swing (which ends it, as before, see
        // `a_wave_ends_where_the_hand_stops`).
        let at = |t: f64| swinging(t, 0.16, 1.5);
        let features = crate::features::compute(&recording(300, at));
        let p = InverseParams::default();
        let last = (0..features.len())
            .rev()
            .find(|&i| features[i].hand_waves_on && features[i].t < 1.5)
            .expect("a swing");
        assert!(features[last].t > 1.1, "{}", features[last].t);
        for f in &features[60..=last] {
            assert!(
                f.hand_fading >= p.waving_fade_ratio,
                "{} {}",
                f.t,
                f.hand_fading
            );
            assert!(r(Primitive::Waving, None, f) < 0.5, "{}", f.t);
        }
    }

    #[test]
    fn a_reach_from_pointing_up_to_wave_is_the_wave() {
        // Points at the stand until 1.0 s, then brings the hand back and up
        // to 0.2 m above the shoulder over 0.6 s (min-jerk), where a wave
        // would begin: halfway there the arm is on its way to wave.
        let shoulder = Point3::new(2.0, 1.7, 1.4);
        let dir = (Point2::new(4.7, 2.7) - Point2::new(shoulder.x, shoulder.y)).normalize();
        let aim = Point3::new(shoulder.x + 0.6 * dir.x, shoulder.y + 0.6 * dir.y, 1.3);
        let top = Point3::new(shoulder.x, shoulder.y, 1.65);
        let at = |t: f64| {
            let s = ((t - 1.0) / 0.6).clamp(0.0, 1.0);
            let s = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
            Frame {
                hand: aim + (top - aim) * s,
                ..still(t)
            }
        };
        let features = crate::features::compute(&recording(300, at));
        let f = &features[130];
        assert!(f.arm_velocity.norm() > 0.3, "{}", f.arm_velocity.norm());
        assert!(r(Primitive::Waving, None, f) <= 1.0 + 1e-9);
        assert!(r(Primitive::PointToward, Some(1), f) > r(Primitive::Waving, None, f));
        // Before the reach, pointing.
        assert!(r(Primitive::PointToward, Some(1), &features[80]) < 0.5);
    }

    #[test]
    fn a_wave_that_leads_into_a_reach_ends_at_its_last_swing() {
        // Waves at 1.5 Hz until 1.0 s, then reaches out to point at the
        // stand over 0.6 s: the reach moves the hand (so the windows still
        // see motion and reversals), but no swing follows, so 0.2 s after
        // the last one the hand is on its way to point, not waving.
        let shoulder = Point2::new(2.0, 1.7);
        let dir = (Point2::new(4.7, 2.7) - shoulder).normalize();
        let at = |t: f64| {
            let phase = std::f64::consts::TAU * 1.5 * t.min(1.0);
            let s = ((t - 1.0) / 0.6).clamp(0.0, 1.0);
            let wave = Point3::new(2.1, 1.8 + 0.16 * phase.sin(), 1.8);
            let aim = Point3::new(shoulder.x + 0.6 * dir.x, shoulder.y + 0.6 * dir.y, 1.4);
            Frame {
                hand: wave + (aim - wave) * s,
                ..still(t)
            }
        };
        let demo = recording(300, at);
        let features = crate::features::compute(&demo);
        // Mid-wave the swings go on; after the last one they do not.
        assert!(features[60].hand_waves_on);
        assert!(r(Primitive::Waving, None, &features[60]) < 0.5);
        let f = &features[120];
        assert!(!f.hand_waves_on);
        assert!(f.hand_reversals >= 2.0, "the window still counts the wave");
        let p = InverseParams::default();
        let point = r(Primitive::PointToward, Some(1), f);
        assert!(point <= p.arm_transient_residual + 1e-9, "{point}");
        assert!(r(Primitive::Waving, None, f) > point);
    }

    #[test]
    fn a_slow_large_stepping_turn_counts_from_its_start() {
        // The stand is behind (bearing ≈ 0.42, body facing π − 0.3): the
        // body holds still until 1.0 s, then turns toward the stand in one
        // minimum-jerk step of 4 s. At 1.1 s it has turned 0.001 rad, far
        // below a step's rate, yet the step has begun: it turns 0.3 rad
        // over the next second.
        let to: nalgebra::Vector2<f64> = Point2::new(4.7, 2.7) - Point2::new(2.0, 1.5);
        let bearing = to.y.atan2(to.x);
        let step = |start: f64, amplitude: f64, duration: f64| {
            move |t: f64| {
                let tau = ((t - 1.0) / duration).clamp(0.0, 1.0);
                let p = tau.powi(3) * (10.0 - 15.0 * tau + 6.0 * tau * tau);
                Frame {
                    body_yaw: start + amplitude * p,
                    ..still(t)
                }
            }
        };
        let start = std::f64::consts::PI - 0.3;
        let at = step(start, wrap(bearing - start), 4.0);
        let demo = recording(400, at);
        let features = crate::features::compute(&demo);
        let f = &features[110];
        assert!(f.yaw_rate.abs() < 0.1, "{}", f.yaw_rate);
        let p = InverseParams::default();
        let stand = r(Primitive::TurnToward, Some(1), f);
        assert!(stand <= p.step_residual + 1e-9, "{stand}");
        // Before the step, facing away from the stand is not turning to it.
        let before = r(Primitive::TurnToward, Some(1), &features[40]);
        assert!(before > 3.0, "{before}");
        // A small error is no slow step: a short step onto a target
        // nearly ahead shows by its rate, and 0.3 s before it the body
        // facing 0.5 rad off a fixed target is not turning to it.
        let near = step(bearing - 0.5, 0.5, 0.6);
        let near = crate::features::compute(&recording(300, near))[70];
        assert!(near.yaw_ahead > p.turn_deadband);
        assert!(r(Primitive::TurnToward, Some(1), &near) > p.step_residual);
    }

    #[test]
    fn a_target_behind_is_looked_at_over_either_shoulder() {
        // The visitor straight behind the body (bearing π, body yaw 0.1):
        // the head at the neck's limit over the right shoulder fits as
        // well as over the left.
        let p = InverseParams::default();
        for side in [1.0, -1.0] {
            let f = mid(|t| Frame {
                body_yaw: 0.1,
                head_yaw: 0.1 + side * p.neck_limit,
                ..still(t)
            });
            let look = r(Primitive::LookAt, Some(0), &f);
            assert!(look < 0.1, "side {side}: {look}");
        }
        // A target well round to the left (bearing π, body yaw 0.6: 2.5 rad
        // off) is sought over the left shoulder only.
        let f = mid(|t| Frame {
            body_yaw: 0.6,
            head_yaw: 0.6 - p.neck_limit,
            ..still(t)
        });
        assert!(r(Primitive::LookAt, Some(0), &f) > 5.0);
    }

    #[test]
    fn going_toward_the_stand() {
        let f = mid(|t| {
            let dir = (Point2::new(4.7, 2.7) - Point2::new(2.0, 1.5)).normalize();
            Frame {
                body: Point2::new(2.0, 1.5) + dir * (0.8 * t),
                ..still(t)
            }
        });
        assert!(r(Primitive::GoToward, Some(1), &f) < 0.5);
        assert!(r(Primitive::GoToward, Some(0), &f) > 5.0);
        assert!(r(Primitive::GoStop, None, &f) > 5.0);
        let s = mid(still);
        assert!(r(Primitive::GoStop, None, &s) < 0.5);
        assert!(r(Primitive::GoToward, Some(1), &s) > 1.5);
    }

    #[test]
    fn a_large_gaze_shift_under_way_is_looking_where_it_goes() {
        // Standing, the body at yaw 1.5: the head sweeps from the stand's
        // bearing (~0.42 rad) round to the visitor's (π) at 3 rad/s. Half
        // way, the visitor is still 1.2 rad off: neither fixation explains
        // the head, the shift explains it as looking at the visitor, and
        // not as looking at the stand it left.
        let p = InverseParams::default();
        let f = mid(|t| Frame {
            body_yaw: 1.5,
            head_yaw: 0.42 + 3.0 * (t - 0.5).clamp(0.0, 0.9),
            ..still(t)
        });
        assert!(f.head_yaw_rate > p.gaze_shift_rate, "{}", f.head_yaw_rate);
        let (visitor, stand) = (
            r(Primitive::LookAt, Some(0), &f),
            r(Primitive::LookAt, Some(1), &f),
        );
        assert!((visitor - p.gaze_shift_residual).abs() < 1e-9, "{visitor}");
        assert!(stand > 5.0, "{stand}");
        // Held still there, it is neither's.
        let held = mid(|t| Frame {
            body_yaw: 1.5,
            head_yaw: 0.42 + 3.0 * 0.5,
            ..still(t)
        });
        assert!(r(Primitive::LookAt, Some(0), &held) > 5.0);
        // A slow pursuit-speed turn is not a shift.
        let slow = mid(|t| Frame {
            body_yaw: 1.5,
            head_yaw: 0.42 + 0.5 * t,
            ..still(t)
        });
        assert!(r(Primitive::LookAt, Some(0), &slow) > 5.0);
    }

    #[test]
    fn a_visitor_walking_through_the_person_has_no_bearing_to_look_along() {
        // The visitor 0.1 m from the body, on the far side of the gaze: the
        // head explains it as well as the shift residual, whatever it does.
        let p = InverseParams::default();
        let f = mid(|t| Frame {
            visitor: Point2::new(1.9, 1.5),
            head_yaw: 0.3,
            ..still(t)
        });
        assert!(f.distance(0) < p.no_bearing_within);
        let visitor = r(Primitive::LookAt, Some(0), &f);
        assert!((visitor - p.gaze_shift_residual).abs() < 1e-9, "{visitor}");
        // At a metre the bearing counts again.
        let f = mid(|t| Frame {
            visitor: Point2::new(1.0, 1.5),
            head_yaw: 0.3,
            ..still(t)
        });
        assert!(r(Primitive::LookAt, Some(0), &f) > 5.0);
    }

    #[test]
    fn a_head_turned_part_of_the_way_looks_by_its_share() {
        // The visitor 1 rad to the left of the trunk, the head turned 0.7
        // of the way: read as the gaze, the head misses by 0.3 rad; with
        // the head's share at 0.7 it fixates the visitor, and a target
        // beyond the neck's limit is looked at with the gaze at the limit
        // (the head at 0.7 of it).
        let yaw = std::f64::consts::PI - 1.0;
        let f = mid(|t| Frame {
            body_yaw: yaw,
            head_yaw: yaw + 0.7,
            ..still(t)
        });
        let full = InverseParams::default();
        let share = InverseParams {
            head_gain: 0.7,
            ..InverseParams::default()
        };
        assert!(look_at(&f, 0, &full) > 3.0, "{}", look_at(&f, 0, &full));
        assert!(look_at(&f, 0, &share) < 0.1, "{}", look_at(&f, 0, &share));
        assert!(look_at(&f, 1, &share) > 5.0);
        let yaw = std::f64::consts::PI - 1.6;
        let beyond = mid(|t| Frame {
            body_yaw: yaw,
            head_yaw: yaw + 0.7 * full.neck_limit,
            ..still(t)
        });
        assert!(
            look_at(&beyond, 0, &share) < 0.1,
            "{}",
            look_at(&beyond, 0, &share)
        );
    }

    #[test]
    fn looking_at_the_visitor() {
        let f = mid(|t| Frame {
            head_yaw: std::f64::consts::PI,
            ..still(t)
        });
        assert!(r(Primitive::LookAt, Some(0), &f) < 0.1);
        assert!(r(Primitive::LookAt, Some(1), &f) > 5.0);
    }

    #[test]
    fn a_floor_point_in_line_with_the_visitor_is_not_what_is_faced_or_looked_at() {
        // The visitor stands beyond the intercept (the stand's corner point,
        // (4.0, 2.0)), on the same bearing: both explain the gaze and the
        // heading exactly, and the person, who is not walking there, looks
        // at and faces the visitor.
        let body = Point2::new(2.0f64, 1.5);
        let intercept = Point2::new(4.0f64, 2.0);
        let dir = (intercept - body).normalize();
        let aligned = |t| Frame {
            head_yaw: dir.y.atan2(dir.x),
            body_yaw: dir.y.atan2(dir.x),
            visitor: intercept + dir * 2.0,
            ..still(t)
        };
        let f = mid(aligned);
        let (visitor, point) = (
            r(Primitive::LookAt, Some(0), &f),
            r(Primitive::LookAt, Some(2), &f),
        );
        let p = InverseParams::default();
        assert!(visitor < 0.05, "{visitor}");
        assert!((point * point - visitor * visitor - p.floor_point_penalty).abs() < 0.01);
        // Within the aliasing margin (a quarter of a nat): still an explanation.
        assert!(point * point - visitor * visitor < 2.0 * crate::evaluate::segment::ALIAS_NATS);
        let (facing_visitor, facing_point) = (
            r(Primitive::TurnToward, Some(0), &f),
            r(Primitive::TurnToward, Some(2), &f),
        );
        assert!(
            (facing_point.powi(2) - facing_visitor.powi(2) - p.floor_point_penalty).abs() < 0.01,
            "{facing_visitor} {facing_point}"
        );
        // Walking to the intercept, looking where one goes (the visitor
        // behind, at (0, 1.5)): no penalty.
        let walking = mid(|t| Frame {
            body: body + dir * (0.8 * t - 0.8),
            head_yaw: dir.y.atan2(dir.x),
            ..still(t)
        });
        assert!(walking.walked_toward & (1 << 2) != 0);
        assert!(r(Primitive::LookAt, Some(2), &walking) < 0.05);
        let walking_turn = mid(|t| Frame {
            body: body + dir * (0.8 * t - 0.8),
            body_yaw: dir.y.atan2(dir.x),
            ..still(t)
        });
        assert!(r(Primitive::TurnToward, Some(2), &walking_turn) < 0.1);
    }

    #[test]
    fn pointing_at_the_stand() {
        // Shoulder at body + (0, 0.2, 1.4); reach 0.6 m toward the stand.
        let shoulder = Point2::new(2.0, 1.7);
        let dir = (Point2::new(4.7, 2.7) - shoulder).normalize();
        let f = mid(|t| Frame {
            hand: Point3::new(shoulder.x + 0.6 * dir.x, shoulder.y + 0.6 * dir.y, 1.4),
            ..still(t)
        });
        assert!(r(Primitive::PointToward, Some(1), &f) < 0.1);
        assert!(r(Primitive::PointToward, Some(0), &f) > 5.0);
        // Held still and aimed: pointing explains it better than a frozen
        // arm, within the aliasing margin (an arm that froze where it
        // pointed is the same pose: persistence decides).
        let (freeze, point) = (
            r(Primitive::ArmFreeze, None, &f),
            r(Primitive::PointToward, Some(1), &f),
        );
        assert!(freeze > point);
        let alias = 2.0 * crate::evaluate::segment::ALIAS_NATS;
        assert!(freeze * freeze - point * point < alias, "{freeze} {point}");
        // A hand hanging at rest does not point.
        assert!(r(Primitive::PointToward, Some(1), &mid(still)) > 3.0);
    }

    #[test]
    fn waving_and_freezing() {
        let w = mid(|t| Frame {
            hand: Point3::new(
                2.1,
                1.8 + 0.16 * (std::f64::consts::TAU * 1.5 * t).sin(),
                1.8,
            ),
            ..still(t)
        });
        assert!(r(Primitive::Waving, None, &w) < 0.5);
        assert!(r(Primitive::ArmFreeze, None, &w) > 3.0);
        let s = mid(still);
        assert!(r(Primitive::ArmFreeze, None, &s) < 0.5);
        assert!(r(Primitive::Waving, None, &s) > 2.0);
        // Raising the arm steadily is not waving.
        let raise = mid(|t| Frame {
            hand: Point3::new(2.0, 1.7, 0.8 + 0.5 * t),
            ..still(t)
        });
        // ... though a raise toward waving height is waving's transient:
        // explained, less well than the wave itself.
        let rw = r(Primitive::Waving, None, &raise);
        assert!(rw >= 1.0 && rw > r(Primitive::Waving, None, &w));
        // A hand already above the shoulder moving on up is not waving.
        let high = mid(|t| Frame {
            hand: Point3::new(2.0, 1.7, 1.6 + 0.3 * t),
            ..still(t)
        });
        assert!(r(Primitive::Waving, None, &high) > 1.5);
    }
}
