//! The realistic human demonstrator: a person who decides with the truth
//! script on what they *perceive* and executes the decisions with human
//! motor control. This module owns the model and its ranges; the submodules
//! own one part each:
//!
//! * [`traits`]: the per-person draws ([`PersonTraits`]);
//! * [`perception`]: latency and the drifting error on `d`;
//! * [`reaction`]: per-resource, per-switch reaction delays;
//! * [`walk`], [`turn`], [`gaze`], [`arm`]: one controller per resource;
//! * [`gait`]: pelvis sway, gait yaw oscillation and postural sway.
//!
//! The ideal demonstrator ([`crate::human`], run by [`crate::sim::simulate`])
//! is the robot's controllers plus a constant delay and noise; this one
//! shares nothing with it but the [`Trajectory`] it produces (ticks of pose,
//! head yaw and hand in the world frame, the visitor, and the commands in
//! effect per resource = the ground-truth labels), so that
//! [`crate::record()`] and everything downstream apply unchanged.
//!
//! # One tick (time `t = k·dt`)
//! 1. Perception: the visitor is seen where it was a visual latency ago;
//!    `d` is the distance of that position to the stand plus the drifting
//!    error.
//! 2. Decision: the truth script ([`crate::drive::ScriptPolicy`], the
//!    reference interpreter) decides on the perceived observation.
//! 3. Reaction: each resource's switch takes effect after its own delay.
//! 4. The tick is stored: the recorded pose (pelvis plus gait or postural
//!    sway), the head and hand, the visitor and the commands in effect.
//! 5. Execution: the controllers act on the perceived targets; the visitor
//!    moves.
//!
//! # The model and its ranges
//! Every quantity below is drawn once per demonstration ("a person",
//! [`PersonTraits::draw`]) or per event (a switch, a saccade, a reach) from
//! the seed. References are given where a range comes from published data;
//! the rest are marked as assumptions.
//!
//! | part | model | range | source |
//! |---|---|---|---|
//! | perception | visitor seen with a latency | 0.08–0.12 s | visual latency ≈ 0.1 s (Nijhawan 2008, *Behav. Brain Sci.* 31:179) |
//! | | drifting error on the judged `d` (OU) | sd 2–5 cm, correlation 3–8 s | distance judgements within a few % at 2–6 m (Loomis et al. 1992, *JEP:HPP* 18:906) |
//! | reaction | log-normal per switch around a personal median, clipped | 0.15–0.5 s; head median 0.18–0.26 s, wheels +0.02–0.10 s, arm +0.05–0.12 s | simple to choice reaction times (Luce 1986, *Response Times*); the head moves before the arm (Biguer, Jeannerod & Prablanc 1982, *Exp. Brain Res.* 46:301) |
//! | walking | peak speed | 0.6–1.3 m/s | comfortable gait 1.3–1.5 m/s (Bohannon 1997, *Age Ageing* 26:15), slower indoors over a few metres |
//! | | acceleration / braking | 0.5–1.0 / 0.4–0.8 m/s² | gait initiation and termination (assumption within ≲ 1 m/s²) |
//! | | sideways / backwards | 0.5–0.7 / 0.45–0.65 of the peak | Handford & Srinivasan 2014 (*Biol. Lett.* 10:20131006); Thorstensson 1986 (*Exp. Brain Res.* 61:664) |
//! | | stop short of the target | visitor 0.8–1.1 m, stand 0.6–0.9 m, intercept 0.5–0.7 m | personal distance 0.45–1.2 m (Hall 1966, *The Hidden Dimension*) |
//! | | slow down near the visitor, as far as the walk closes in on them (a walk away goes on) | linearly to 30 % from 1.0–1.5 m in to 0.5 m; never closer than 0.5 m | Hall 1966 |
//! | turning | continuous while walking (P gain 2–3 /s) | peak 60–120 °/s | Hase & Stein 1999 (*J. Neurophysiol.* 81:2914) |
//! | | standing: stepping turns, minimum-jerk, after a dead-band | 5–10° | step turns (Hase & Stein 1999); dead-band an assumption |
//! | gaze | head saccade, main sequence `vmax·(1 − e^(−A/15°))` | vmax 270–400 °/s (so 250–400 °/s for A ≥ 40°) | head peak velocities of large gaze shifts (Guitton & Volle 1987, *J. Neurophysiol.* 58:427; Zangemeister, Lehman & Stark 1981, *Biol. Cybern.* 41:19) |
//! | | undershoot | 5–10 % (±30 % per saccade) | saccadic undershoot (Becker & Fuchs 1969, *Vision Res.* 9:1247) |
//! | | smooth pursuit with lag, catch-up saccades | gain 3–6 /s, threshold 6–10°, ≤ 100 °/s | Lisberger, Morris & Tychsen 1987 (*Annu. Rev. Neurosci.* 10:97) |
//! | | bias per target | ±1–4° | assumption |
//! | | neck range | ±75–85° | cervical rotation (Youdas et al. 1992, *Phys. Ther.* 72:770) |
//! | arm | minimum-jerk reaches | 0.4–0.8 s (personal mean 0.5–0.7 s) | Flash & Hogan 1985 (*J. Neurosci.* 5:1688) |
//! | | pointing aimed at the target's height | visitor's chest 1.2–1.4 m, stand top 1.0–1.2 m, floor at the intercept | assumption |
//! | | waving above the shoulder, lateral, smooth fade in/out | 1.2–2 Hz, amplitude 0.10–0.20 m, fade 0.3–0.6 s | assumption (no published norm found) |
//! | | freeze | hand held in the body frame after an 80 ms deceleration | — |
//! | gait | lateral pelvis sway once per stride | 1.5–3 cm at 0.8–1.0 Hz | Saunders, Inman & Eberhart 1953 (*J. Bone Joint Surg.* 35-A:543) |
//! | | pelvis yaw oscillation; vertical bob (twice per stride) | 1–3°; 1 cm | Saunders et al. 1953 |
//! | | postural sway while standing (OU, 1.5 s) | 3–6 mm, 0.2–0.5° | Prieto et al. 1996 (*IEEE Trans. Biomed. Eng.* 43:956) |
//!
//! # Free resources
//! Where no statement of the script is active on a resource, the person
//! holds still: the walk brakes to a halt and stays, the body stops turning
//! and keeps its heading, the head holds its angle relative to the body and
//! the hand holds its place in the body frame (waving fades out). Only the
//! gait and the postural sway go on.
//!
//! # Limits
//! The visitor does not see the person: it follows its own path and may walk
//! on toward a person who stopped short of it (the person does not step
//! aside either). Bodies are points; the walls keep the body centre 0.25 m
//! away.
//!
//! # Determinism
//! Everything comes from ChaCha8 generators seeded with the run's seed, on
//! separate streams (traits, reactions, perception, gait, arm and gaze
//! events), so one seed gives one run, bit for bit.

pub mod arm;
pub mod gait;
pub mod gaze;
pub mod perception;
pub mod reaction;
pub mod traits;
pub mod turn;
pub mod walk;

use nalgebra::{Point2, Point3, Rotation2, Vector2};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

pub use gaze::Saccade;
pub use traits::PersonTraits;

use crate::body::{wrap_angle, BodyParams, Pose};
use crate::control::{MotorCommands, Targets};
use crate::error::ConfigError;
use crate::sim::{
    AgentConfig, Observation, Policy, StopReason, StopRule, Tick, Trajectory, MAX_TICKS,
};
use crate::visitor::VisitorMotion;
use crate::world::WorldConfig;

/// Distance kept from the corridor walls by the body centre, m.
pub const BODY_RADIUS: f64 = 0.25;

/// The minimum-jerk profile at normalised time `tau ∈ [0, 1]`: position
/// `10τ³ − 15τ⁴ + 6τ⁵` and its derivative in τ (peak 1.875 at τ = 0.5).
pub fn min_jerk(tau: f64) -> (f64, f64) {
    let t = tau.clamp(0.0, 1.0);
    let t2 = t * t;
    (
        t2 * t * (10.0 - 15.0 * t + 6.0 * t2),
        30.0 * t2 * (1.0 - 2.0 * t + t2),
    )
}

/// When a realistic demonstration ends: the [`StopRule`] plus a shortest
/// duration (the run goes on until both are met, at most
/// `stop.max_duration`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunLimits {
    /// Maximum duration, visitor-reached distance and linger time.
    pub stop: StopRule,
    /// Shortest run, seconds.
    pub min_duration: f64,
}

/// A realistic run: the trajectory and what only the simulation knows.
#[derive(Debug, Clone, PartialEq)]
pub struct PersonRun {
    /// The run (labels = the commands in effect).
    pub trajectory: Trajectory,
    /// The commands the script decided at each tick (before the delays).
    pub decided: Vec<MotorCommands>,
    /// The `d` the person judged at each tick.
    pub perceived_d: Vec<f64>,
    /// The person.
    pub traits: PersonTraits,
    /// Every head saccade.
    pub saccades: Vec<Saccade>,
    /// How many stepping turns the person made.
    pub stepping_turns: usize,
}

/// Stream numbers of the per-event generators.
const REACTION_STREAM: u64 = 12;
const PERCEPTION_STREAM: u64 = 13;
const GAIT_STREAM: u64 = 14;
const EVENT_STREAM: u64 = 15;

fn stream(seed: u64, n: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(n);
    rng
}

/// The body parameters that describe `traits` in a [`Trajectory`]'s agent
/// (for reference only: the person's controllers do not use them).
pub fn body_params(traits: &PersonTraits) -> BodyParams {
    BodyParams {
        max_speed: traits.peak_speed,
        accel: traits.accel,
        max_yaw_rate: traits.turn_peak,
        head_limit: traits.neck_limit,
        head_max_rate: traits.saccade_peak,
        shoulder: [0.0, traits.shoulder_left, traits.shoulder_height],
        arm_length: traits.arm_length,
        radius: BODY_RADIUS,
        wave_frequency: traits.wave_frequency,
        ..BodyParams::human()
    }
}

fn all_finite(tick: &Tick) -> bool {
    [
        tick.pose.position.x,
        tick.pose.position.y,
        tick.pose.yaw,
        tick.head_yaw,
        tick.hand.x,
        tick.hand.y,
        tick.hand.z,
        tick.visitor.x,
        tick.visitor.y,
    ]
    .iter()
    .all(|v| v.is_finite())
}

/// Runs `person` executing `policy`'s decisions from `start` against
/// `visitor` in `world` until `limits`; per-event draws come from `seed`.
/// Fails on an invalid configuration (world, traits, start pose, limits, a
/// run longer than [`MAX_TICKS`], a non-finite visitor).
#[allow(clippy::too_many_arguments)]
pub fn simulate<V, P>(
    world: &WorldConfig,
    visitor: &mut V,
    person: &PersonTraits,
    start: Pose,
    policy: &mut P,
    limits: &RunLimits,
    seed: u64,
) -> Result<PersonRun, ConfigError>
where
    V: VisitorMotion + ?Sized,
    P: Policy + ?Sized,
{
    world.validate()?;
    person.validate()?;
    limits.stop.validate()?;
    let min_duration = limits.min_duration;
    if !(min_duration.is_finite() && min_duration >= 0.0) {
        return Err(traits::invalid(
            "min_duration",
            format!("{min_duration} must be finite and >= 0"),
        ));
    }
    let p = start.position;
    if !(p.x.is_finite() && p.y.is_finite() && start.yaw.is_finite()) {
        return Err(traits::invalid(
            "start",
            "the start pose must be finite".to_string(),
        ));
    }
    let dt = world.dt;
    let stop = limits.stop;
    let ticks_needed = (stop.max_duration / dt + 1e-9).floor();
    if ticks_needed >= MAX_TICKS as f64 {
        return Err(traits::invalid(
            "max_duration",
            format!(
                "{} s at {dt} s steps exceeds {MAX_TICKS} ticks",
                stop.max_duration
            ),
        ));
    }
    let max_ticks = ticks_needed as usize;
    let stand = world.stand();
    let intercept = world.intercept();
    let (lo, hi) = (
        BODY_RADIUS,
        (world.corridor_width - BODY_RADIUS).max(BODY_RADIUS),
    );

    let mut rng_reaction = stream(seed, REACTION_STREAM);
    let mut rng_perception = stream(seed, PERCEPTION_STREAM);
    let mut rng_gait = stream(seed, GAIT_STREAM);
    let mut rng_event = stream(seed, EVENT_STREAM);
    let mut perception = perception::Perception::new(
        visitor.position(),
        person.visual_latency,
        person.d_error_sd,
        person.d_error_tau,
        dt,
        &mut rng_perception,
    );
    let mut reaction = reaction::Reaction::new(person.reaction_median, person.reaction_spread);
    let mut walk = walk::Walk::default();
    let mut turn = turn::Turn::default();
    let mut gaze = gaze::Gaze::default();
    let mut arm = arm::ArmState::new(person);
    let mut gait = gait::Gait::default();

    let mut position = Point2::new(p.x, p.y.clamp(lo, hi));
    let mut yaw = wrap_angle(start.yaw);
    let mut hand = arm::rest(person);
    let mut offset = gait::GaitOffset::default();

    let capacity = (max_ticks + 1).min(1 << 16);
    let mut ticks = Vec::with_capacity(capacity);
    let mut decided_log = Vec::with_capacity(capacity);
    let mut perceived_log = Vec::with_capacity(capacity);
    let mut reached_at: Option<f64> = None;
    let mut reason = StopReason::MaxDuration;
    for k in 0..=max_ticks {
        let t = (k as f64 * dt * 1e9).round() / 1e9;
        let seen_visitor = visitor.position();
        let (perceived, d_judged) = perception.observe(seen_visitor, stand, &mut rng_perception);
        // The recorded pose: the pelvis plus this tick's sway.
        let r = Rotation2::new(yaw);
        let pose = Pose {
            position: position + r * Vector2::new(offset.forward, offset.left),
            yaw: wrap_angle(yaw + offset.yaw),
        };
        let head_world = wrap_angle(yaw + gaze.head);
        let shoulder_xy = pose.position + r * Vector2::new(0.0, person.shoulder_left);
        let shoulder_z = person.shoulder_height + offset.up;
        let hand_xy = shoulder_xy + r * Vector2::new(hand.x, hand.y);
        let obs = Observation {
            t,
            visitor: perceived,
            stand,
            intercept,
            agent: pose,
            head_yaw: head_world,
            d: d_judged,
        };
        let decided = policy.decide(&obs);
        let commands = reaction.step(t, dt, decided, &mut rng_reaction);
        let tick = Tick {
            t,
            pose,
            head_yaw: head_world,
            hand: Point3::new(hand_xy.x, hand_xy.y, shoulder_z + hand.z),
            visitor: seen_visitor,
            commands,
        };
        if !all_finite(&tick) {
            return Err(traits::invalid(
                "trajectory",
                format!("a non-finite value at t = {t} s (a non-finite visitor?)"),
            ));
        }
        ticks.push(tick);
        decided_log.push(decided);
        perceived_log.push(d_judged);
        let d_true = nalgebra::distance(&seen_visitor, &stand);
        if let Some(limit) = stop.visitor_reached {
            if reached_at.is_none() && d_true <= limit {
                reached_at = Some(t);
            }
            if reached_at.is_some_and(|t0| t - t0 >= stop.linger - 1e-9) && t >= min_duration - 1e-9
            {
                reason = StopReason::VisitorReached;
                break;
            }
        }
        // Execution on the perceived targets.
        let targets = Targets {
            visitor: perceived,
            stand,
            intercept,
        };
        let velocity = walk.step(commands.translation, position, yaw, &targets, person, dt);
        let speed = velocity.norm();
        let new_yaw = turn.step(
            commands.rotation,
            position,
            yaw,
            speed,
            &targets,
            person,
            dt,
        );
        gaze.step(
            t,
            commands.head,
            position,
            yaw,
            turn.yaw_rate,
            &targets,
            person,
            dt,
            &mut rng_event,
        );
        let shoulder = (
            position + r * Vector2::new(0.0, person.shoulder_left),
            person.shoulder_height,
        );
        hand = arm.step(
            commands.arm,
            shoulder,
            yaw,
            &targets,
            person,
            dt,
            &mut rng_event,
        );
        position += velocity * dt;
        if position.y < lo {
            position.y = lo;
            walk.velocity.y = walk.velocity.y.max(0.0);
        } else if position.y > hi {
            position.y = hi;
            walk.velocity.y = walk.velocity.y.min(0.0);
        }
        yaw = new_yaw;
        offset = gait.step(speed, person, dt, &mut rng_gait);
        visitor.step(dt);
    }
    let agent = AgentConfig {
        body: body_params(person),
        start,
        human: None,
    };
    Ok(PersonRun {
        trajectory: Trajectory {
            world: *world,
            agent,
            ticks,
            stop: reason,
        },
        decided: decided_log,
        perceived_d: perceived_log,
        traits: *person,
        saccades: std::mem::take(&mut gaze.saccades),
        stepping_turns: turn.steps,
    })
}
