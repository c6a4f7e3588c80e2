//! Closed loop: the Pepper runs each script against the same seeded visitor
//! (a scripted [`Behavior`] or a recorded track), from the same start, for
//! the same time, and the two runs are compared tick by tick, at two levels.
//!
//! * **Behavior** (what the robots do): on a tick the two robots *behave
//!   alike* when all four hold ([`BehaviorThresholds`]):
//!   * their base positions are within 0.25 m;
//!   * their headings are within 30°;
//!   * their gazes (head yaw, world frame) are within 30°;
//!   * their left hands are within 0.25 m (3-D).
//!
//!   `behavior_agreement` is the share of ticks on which the robots behave
//!   alike; the behavior is **reproduced** when it is at least 90 %.
//!   0.25 m is about the Pepper's radius and 30° the half-width of a
//!   person's attention cone: a robot inside both looks, to a visitor, like
//!   it is doing the same thing. A robot that faces or walks the wrong way
//!   fails these checks whatever its commands say.
//! * **Commands** (what the robots are told): per resource, the share of
//!   ticks on which the learned command is the truth's or *moves the robot
//!   identically*: applied to the truth robot's state at that tick, both
//!   commands' controllers ask for the same velocity of that resource
//!   ([`same_motion`]). So `go_stop` and `go_toward` a target already reached agree
//!   while the robot stands, and so do no statement and a stop primitive,
//!   while a robot that is still moving tells them apart (a stop primitive
//!   brakes with the full acceleration, a free wheel coasts).
//!   `command_agreement` is the share of ticks on which all four resources
//!   agree.
//!
//! Also reported: the mean and largest distance between the two robots.

use playful::Program;
use serde::{Deserialize, Serialize};

use super::open_loop::ResourceAgreement;
use super::FidelityError;
use crate::body::{wrap_angle, BodyState};
use crate::control::{setpoint, MotorCommands, Resource, Targets};
use crate::drive::ScriptPolicy;
use crate::error::ConfigError;
use crate::scenario::{run_robot, ScenarioError};
use crate::sim::{Policy, Trajectory};
use crate::track::{Placement, Track, TrackVisitor};
use crate::visitor::{Behavior, ScriptedVisitor, VisitorMotion};
use crate::world::WorldConfig;

/// A visitor to run the robot against.
#[derive(Debug, Clone, PartialEq)]
pub enum Scenario {
    /// One of the three scripted behaviors (nominal speed, seeded).
    Scripted(Behavior),
    /// A recorded track replayed with a placement.
    Track {
        /// Name in reports.
        name: String,
        /// The track in its own coordinates.
        track: Track,
        /// Where it plays in the corridor.
        placement: Placement,
    },
}

/// How long a robot run against a scripted visitor lasts, s.
pub const SCRIPTED_SECONDS: f64 = 40.0;

impl Scenario {
    /// The three scripted scenarios (a) approach, (b) pass-by, (c) return.
    pub fn scripted() -> Vec<Scenario> {
        [Behavior::Approach, Behavior::PassBy, Behavior::Return]
            .into_iter()
            .map(Scenario::Scripted)
            .collect()
    }

    /// A recorded track with [`Placement::auto`].
    pub fn track(name: impl Into<String>, track: Track, world: &WorldConfig) -> Scenario {
        let placement = Placement::auto(&track, world);
        Scenario::Track {
            name: name.into(),
            track,
            placement,
        }
    }

    /// `approach`, `pass-by`, `return`, or the track's name.
    pub fn name(&self) -> String {
        match self {
            Scenario::Scripted(Behavior::Approach) => "approach".into(),
            Scenario::Scripted(Behavior::PassBy) => "pass-by".into(),
            Scenario::Scripted(Behavior::Return) => "return".into(),
            Scenario::Track { name, .. } => name.clone(),
        }
    }

    /// A fresh visitor (the same one for the same `seed`; a track ignores it).
    pub fn visitor(
        &self,
        world: &WorldConfig,
        seed: u64,
    ) -> Result<Box<dyn VisitorMotion>, ConfigError> {
        Ok(match self {
            Scenario::Scripted(b) => Box::new(ScriptedVisitor::sampled(*b, world, seed)?),
            Scenario::Track {
                track, placement, ..
            } => Box::new(TrackVisitor::new(track, placement)),
        })
    }

    /// How long a robot run lasts: [`SCRIPTED_SECONDS`], or a track's replay
    /// time (clamped to 1–600 s).
    pub fn seconds(&self) -> f64 {
        match self {
            Scenario::Scripted(_) => SCRIPTED_SECONDS,
            Scenario::Track {
                track, placement, ..
            } => TrackVisitor::new(track, placement)
                .end_time()
                .clamp(1.0, 600.0),
        }
    }

    /// The Pepper running `policy` in this scenario.
    pub fn run<P: Policy + ?Sized>(
        &self,
        policy: &mut P,
        seed: u64,
    ) -> Result<Trajectory, ScenarioError> {
        let world = WorldConfig::default();
        let mut visitor = self.visitor(&world, seed)?;
        run_robot(&world, &mut *visitor, policy, self.seconds())
    }
}

/// When two robots behave alike (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BehaviorThresholds {
    /// Largest distance between the base positions, m.
    pub position_m: f64,
    /// Largest heading difference, degrees.
    pub heading_deg: f64,
    /// Largest gaze (world head yaw) difference, degrees.
    pub gaze_deg: f64,
    /// Largest distance between the hands, m.
    pub hand_m: f64,
    /// Least share of ticks alike for the behavior to count as reproduced.
    pub min_agreement: f64,
}

impl Default for BehaviorThresholds {
    /// 0.25 m, 30°, 30°, 0.25 m, on at least 90 % of the ticks.
    fn default() -> Self {
        BehaviorThresholds {
            position_m: 0.25,
            heading_deg: 30.0,
            gaze_deg: 30.0,
            hand_m: 0.25,
            min_agreement: 0.9,
        }
    }
}

/// Per check, the share of ticks on which it holds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BehaviorChecks {
    /// Positions within [`BehaviorThresholds::position_m`].
    pub position: f64,
    /// Headings within [`BehaviorThresholds::heading_deg`].
    pub heading: f64,
    /// Gazes within [`BehaviorThresholds::gaze_deg`].
    pub gaze: f64,
    /// Hands within [`BehaviorThresholds::hand_m`].
    pub hand: f64,
}

/// One closed-loop comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClosedLoop {
    /// The scenario's name.
    pub scenario: String,
    /// The visitor's seed.
    pub seed: u64,
    /// Ticks compared (those both runs have).
    pub ticks: usize,
    /// Share of ticks on which the robots behave alike.
    pub behavior_agreement: f64,
    /// `behavior_agreement` ≥ [`BehaviorThresholds::min_agreement`].
    pub behavior_reproduced: bool,
    /// Each behavior check on its own.
    pub checks: BehaviorChecks,
    /// Command agreement per resource, in [`Resource::ALL`] order.
    pub commands: Vec<ResourceAgreement>,
    /// Share of ticks on which all four resources' commands agree.
    pub command_agreement: f64,
    /// Mean distance between the two robots' base positions, m.
    pub mean_distance_m: f64,
    /// Largest distance between them, m.
    pub max_distance_m: f64,
}

impl ClosedLoop {
    /// The lowest per-resource command agreement (1 without ticks).
    pub fn min_command_agreement(&self) -> f64 {
        super::open_loop::worst(&self.commands)
    }
}

/// The state of the body at tick `k` of `traj`, reconstructed from the
/// stored poses (velocities by backward differences of the positions and
/// yaws, zero at the first tick).
pub fn state_at(traj: &Trajectory, k: usize) -> BodyState {
    let params = &traj.agent.body;
    let tick = &traj.ticks[k];
    let mut state = BodyState::at_rest(tick.pose, params);
    if k > 0 {
        let prev = &traj.ticks[k - 1];
        let dt = tick.t - prev.t;
        if dt > 0.0 {
            state.velocity = (tick.pose.position - prev.pose.position) / dt;
            state.yaw_rate = wrap_angle(tick.pose.yaw - prev.pose.yaw) / dt;
        }
    }
    state.head = wrap_angle(tick.head_yaw - tick.pose.yaw);
    let shoulder = state.shoulder_world(params);
    state.hand = state.world_to_body(tick.hand - shoulder);
    state
}

/// How close two setpoints of one resource must be to count as the same
/// motion: 0.02 m/s for the base and the hand, 0.02 rad/s for the yaw and
/// the head (about a centimetre or a degree per second: what a P controller
/// still does at a target it has reached).
pub const SAME_MOTION_TOLERANCE: f64 = 0.02;

/// Whether commands `a` and `b` move `resource` identically from `state`:
/// the controllers ask for the same velocity of that resource (within
/// [`SAME_MOTION_TOLERANCE`]) and, for the wheels, with the same
/// acceleration limit unless the resource already moves at that velocity.
pub fn same_motion(
    resource: Resource,
    a: &MotorCommands,
    b: &MotorCommands,
    state: &BodyState,
    traj: &Trajectory,
    targets: &Targets,
    t: f64,
) -> bool {
    let params = &traj.agent.body;
    let (x, y) = (
        setpoint(a, state, params, targets, t),
        setpoint(b, state, params, targets, t),
    );
    let tol = SAME_MOTION_TOLERANCE;
    match resource {
        Resource::WheelsRotation => {
            (x.yaw_rate - y.yaw_rate).abs() <= tol
                && (x.yaw_accel == y.yaw_accel || (state.yaw_rate - y.yaw_rate).abs() <= tol)
        }
        Resource::WheelsTranslation => {
            (x.velocity - y.velocity).norm() <= tol
                && (x.accel == y.accel || (state.velocity - y.velocity).norm() <= tol)
        }
        Resource::Head => (x.head_rate - y.head_rate).abs() <= tol,
        Resource::Arm => (x.hand_velocity - y.hand_velocity).norm() <= tol,
    }
}

/// Compares two robot runs tick by tick (`learned` against `truth`).
pub fn compare_runs(
    scenario: impl Into<String>,
    seed: u64,
    learned: &Trajectory,
    truth: &Trajectory,
    thresholds: &BehaviorThresholds,
) -> ClosedLoop {
    let n = learned.ticks.len().min(truth.ticks.len());
    let (stand, intercept) = (truth.world.stand(), truth.world.intercept());
    let mut per = [0usize; 4];
    let mut all_commands = 0usize;
    let mut checks = [0usize; 4];
    let mut alike = 0usize;
    let mut sum = 0.0;
    let mut max: f64 = 0.0;
    let heading = thresholds.heading_deg.to_radians();
    let gaze = thresholds.gaze_deg.to_radians();
    for k in 0..n {
        let (a, b) = (&learned.ticks[k], &truth.ticks[k]);
        // Commands.
        let (la, lb) = (a.commands.labels(), b.commands.labels());
        let mut state = None;
        let mut all = true;
        for (i, r) in Resource::ALL.into_iter().enumerate() {
            let same = la[i] == lb[i] || {
                let s = *state.get_or_insert_with(|| state_at(truth, k));
                let targets = Targets {
                    visitor: b.visitor,
                    stand,
                    intercept,
                };
                same_motion(r, &a.commands, &b.commands, &s, truth, &targets, b.t)
            };
            per[i] += usize::from(same);
            all &= same;
        }
        all_commands += usize::from(all);
        // Behavior.
        let d = nalgebra::distance(&a.pose.position, &b.pose.position);
        let ok = [
            d <= thresholds.position_m,
            wrap_angle(a.pose.yaw - b.pose.yaw).abs() <= heading,
            wrap_angle(a.head_yaw - b.head_yaw).abs() <= gaze,
            nalgebra::distance(&a.hand, &b.hand) <= thresholds.hand_m,
        ];
        for (c, o) in checks.iter_mut().zip(ok) {
            *c += usize::from(o);
        }
        alike += usize::from(ok.iter().all(|&o| o));
        sum += d;
        max = max.max(d);
    }
    let share = |k: usize| k as f64 / n.max(1) as f64;
    let commands = Resource::ALL
        .iter()
        .zip(per)
        .map(|(r, k)| ResourceAgreement {
            resource: r.name().to_string(),
            agreement: share(k),
        })
        .collect();
    let behavior_agreement = share(alike);
    ClosedLoop {
        scenario: scenario.into(),
        seed,
        ticks: n,
        behavior_agreement,
        behavior_reproduced: n > 0 && behavior_agreement >= thresholds.min_agreement,
        checks: BehaviorChecks {
            position: share(checks[0]),
            heading: share(checks[1]),
            gaze: share(checks[2]),
            hand: share(checks[3]),
        },
        commands,
        command_agreement: share(all_commands),
        mean_distance_m: sum / n.max(1) as f64,
        max_distance_m: max,
    }
}

/// The Pepper runs `learned` and `truth` (reference interpreter) against
/// the same visitor of `scenario` under `seed`; see [`compare_runs`].
pub fn closed_loop(
    learned: &Program,
    truth: &Program,
    scenario: &Scenario,
    seed: u64,
    thresholds: &BehaviorThresholds,
) -> Result<ClosedLoop, FidelityError> {
    let mut l = ScriptPolicy::new(learned.clone()).map_err(ScenarioError::from)?;
    let mut t = ScriptPolicy::new(truth.clone()).map_err(ScenarioError::from)?;
    let a = scenario.run(&mut l, seed)?;
    let b = scenario.run(&mut t, seed)?;
    Ok(compare_runs(scenario.name(), seed, &a, &b, thresholds))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::{BodyParams, Pose};
    use crate::control::{Target, Translation};
    use crate::sim::{AgentConfig, StopReason, Tick};
    use nalgebra::Vector2;

    fn traj_at(pose: Pose, previous: Pose) -> Trajectory {
        let world = WorldConfig::default();
        let params = BodyParams::pepper();
        let tick = |t: f64, pose: Pose| {
            let s = BodyState::at_rest(pose, &params);
            Tick {
                t,
                pose,
                head_yaw: pose.yaw,
                hand: s.hand_world(&params),
                visitor: nalgebra::Point2::new(1.0, 1.5),
                commands: MotorCommands::FREE,
            }
        };
        Trajectory {
            world,
            agent: AgentConfig::pepper(&world),
            ticks: vec![tick(0.0, previous), tick(0.01, pose)],
            stop: StopReason::MaxDuration,
        }
    }

    #[test]
    fn a_reached_target_and_a_stop_move_alike_only_at_rest() {
        let world = WorldConfig::default();
        let stand = world.stand();
        // Standing 0.3 m from the stand (its safety distance): reached.
        let here = Pose::new(stand.x - 0.3, stand.y, 0.0);
        let traj = traj_at(here, here);
        let state = state_at(&traj, 1);
        assert_eq!(state.velocity, Vector2::zeros());
        let targets = Targets {
            visitor: traj.ticks[1].visitor,
            stand,
            intercept: world.intercept(),
        };
        let go = MotorCommands {
            translation: Some(Translation::GoToward(Target::Stand)),
            ..MotorCommands::FREE
        };
        let stop = MotorCommands {
            translation: Some(Translation::GoStop),
            ..MotorCommands::FREE
        };
        let r = Resource::WheelsTranslation;
        assert!(same_motion(r, &go, &stop, &state, &traj, &targets, 0.01));
        assert!(same_motion(
            r,
            &MotorCommands::FREE,
            &stop,
            &state,
            &traj,
            &targets,
            0.01
        ));
        // Far from the stand, going toward it is not stopping.
        let far = Pose::new(1.0, 1.5, 0.0);
        let traj = traj_at(far, far);
        let state = state_at(&traj, 1);
        assert!(!same_motion(r, &go, &stop, &state, &traj, &targets, 0.01));
        // Moving: a stop brakes harder than a free wheel coasts.
        let before = Pose::new(0.995, 1.5, 0.0);
        let traj = traj_at(far, before);
        let state = state_at(&traj, 1);
        assert!((state.velocity.x - 0.5).abs() < 1e-9);
        assert!(!same_motion(
            r,
            &MotorCommands::FREE,
            &stop,
            &state,
            &traj,
            &targets,
            0.01
        ));
    }
}
