//! The simulation loop: a [`Policy`] decides motor commands from an
//! [`Observation`], the controllers drive the agent's body, the visitor moves,
//! and every tick is stored in a [`Trajectory`] together with the commands in
//! effect (the ground-truth labels).
//!
//! One tick `k` (time `t = k · dt`, rounded to the nanosecond):
//! 1. observe the world at `t` (visitor, stand, intercept, own pose, `d`);
//! 2. the policy decides; a human's [`Imperfection`] delays the decision, the
//!    robot's takes effect at once;
//! 3. the tick is stored: the state at `t` and the commands in effect at `t`
//!    (the ones that act from `t` to `t + dt`);
//! 4. the stop rule is checked;
//! 5. the controllers compute the setpoint (plus a human's control noise), the
//!    body integrates `dt`, the visitor moves `dt`.

use lrpd_core::demo::{Demonstration, Frame, SCHEMA_VERSION};
use nalgebra::{Point2, Point3};
use serde::{Deserialize, Serialize};

use crate::body::{BodyParams, BodyState, Pose};
use crate::control::{setpoint, MotorCommands, Targets};
use crate::error::ConfigError;
use crate::human::{HumanModel, Imperfection};
use crate::visitor::VisitorMotion;
use crate::world::WorldConfig;

/// What a policy sees at one tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// Time since the start, seconds.
    pub t: f64,
    /// Visitor position.
    pub visitor: Point2<f64>,
    /// Stand position.
    pub stand: Point2<f64>,
    /// Intercept point.
    pub intercept: Point2<f64>,
    /// The agent's own pose.
    pub agent: Pose,
    /// The agent's head yaw, world frame.
    pub head_yaw: f64,
    /// Visitor–stand distance, metres (the paper's feature `d`).
    pub d: f64,
}

/// Something that decides the motor commands every tick (a hand-written
/// strategy, the Playful interpreter, a compiled script, ...).
pub trait Policy {
    /// The commands for this tick.
    fn decide(&mut self, obs: &Observation) -> MotorCommands;
}

impl<F: FnMut(&Observation) -> MotorCommands> Policy for F {
    fn decide(&mut self, obs: &Observation) -> MotorCommands {
        self(obs)
    }
}

/// Who is simulated: body, start pose and (for a human) imperfections.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AgentConfig {
    /// Limits and gains of the body.
    pub body: BodyParams,
    /// Pose at `t = 0` (at rest, head centred, hand at rest).
    pub start: Pose,
    /// `Some` for a human demonstrator: reaction delay and control noise.
    pub human: Option<HumanModel>,
}

impl AgentConfig {
    /// The Pepper robot, perfect actuation, starting at [`Pose::start`].
    pub fn pepper(world: &WorldConfig) -> Self {
        Self {
            body: BodyParams::pepper(),
            start: Pose::start(world),
            human: None,
        }
    }

    /// A human demonstrator with the default [`HumanModel`] under `seed`,
    /// starting at [`Pose::start`].
    pub fn human(world: &WorldConfig, seed: u64) -> Self {
        Self {
            body: BodyParams::human(),
            start: Pose::start(world),
            human: Some(HumanModel::seeded(seed)),
        }
    }
}

/// When a simulation ends.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StopRule {
    /// Hard limit, seconds.
    pub max_duration: f64,
    /// Stop once the visitor is within this distance of the stand (the
    /// paper: "recording stops when the visitor reaches the stand").
    pub visitor_reached: Option<f64>,
    /// How long to go on after the visitor reached the stand, seconds.
    pub linger: f64,
}

impl StopRule {
    /// Run exactly `seconds`.
    pub fn duration(seconds: f64) -> Self {
        Self {
            max_duration: seconds,
            visitor_reached: None,
            linger: 0.0,
        }
    }

    /// Stop when the visitor is within `distance` of the stand (at most
    /// `max_duration`).
    pub fn visitor_at_stand(distance: f64, max_duration: f64) -> Self {
        Self {
            max_duration,
            visitor_reached: Some(distance),
            linger: 0.0,
        }
    }

    /// Checks that the numbers are finite and non-negative.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let reached = self.visitor_reached.unwrap_or(0.0);
        for (name, v) in [
            ("max_duration", self.max_duration),
            ("visitor_reached", reached),
            ("linger", self.linger),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ConfigError::Invalid {
                    field: name.to_string(),
                    reason: format!("{v} must be finite and >= 0"),
                });
            }
        }
        Ok(())
    }
}

/// Why a simulation ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// `max_duration` was reached.
    MaxDuration,
    /// The visitor reached the stand (plus the linger time).
    VisitorReached,
}

/// The stored state of one tick.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tick {
    /// Time, seconds.
    pub t: f64,
    /// Agent base pose.
    pub pose: Pose,
    /// Agent head yaw, world frame.
    pub head_yaw: f64,
    /// Agent left hand, world frame.
    pub hand: Point3<f64>,
    /// Visitor position.
    pub visitor: Point2<f64>,
    /// The commands in effect during this tick (after any reaction delay):
    /// the ground-truth labels.
    pub commands: MotorCommands,
}

/// A whole simulated run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// The world it ran in.
    pub world: WorldConfig,
    /// The agent that ran.
    pub agent: AgentConfig,
    /// One entry per tick, `t = k · dt`.
    pub ticks: Vec<Tick>,
    /// Why it ended.
    pub stop: StopReason,
}

impl Trajectory {
    /// Visitor–stand distance at each tick.
    pub fn d(&self) -> Vec<f64> {
        let stand = self.world.stand();
        self.ticks
            .iter()
            .map(|k| nalgebra::distance(&k.visitor, &stand))
            .collect()
    }

    /// Duration from the first to the last tick, seconds.
    pub fn duration(&self) -> f64 {
        self.ticks.last().map_or(0.0, |k| k.t)
    }

    /// One tick as a demonstration frame (exact, noise-free).
    pub fn frame(&self, tick: &Tick) -> Frame {
        Frame {
            t: tick.t,
            body: tick.pose.position,
            body_yaw: tick.pose.yaw,
            head_yaw: tick.head_yaw,
            hand: tick.hand,
            visitor: tick.visitor,
            stand: self.world.stand(),
        }
    }

    /// The exact (noise-free) demonstration; see [`crate::record()`] for the
    /// motion-capture version.
    pub fn to_demonstration(&self, source: impl Into<String>) -> Demonstration {
        Demonstration {
            version: SCHEMA_VERSION,
            source: source.into(),
            frames: self.ticks.iter().map(|k| self.frame(k)).collect(),
        }
    }
}

/// Most ticks one simulation may run (about 28 h at 100 Hz).
pub const MAX_TICKS: usize = 10_000_000;

/// Runs `policy` on `agent` against `visitor` in `world` until `stop`.
/// Fails on an invalid configuration (including a non-finite start pose and
/// a run longer than [`MAX_TICKS`]).
pub fn simulate<V, P>(
    world: &WorldConfig,
    visitor: &mut V,
    agent: &AgentConfig,
    policy: &mut P,
    stop: &StopRule,
) -> Result<Trajectory, ConfigError>
where
    V: VisitorMotion + ?Sized,
    P: Policy + ?Sized,
{
    world.validate()?;
    agent.body.validate()?;
    stop.validate()?;
    let start = agent.start;
    if !(start.position.x.is_finite() && start.position.y.is_finite() && start.yaw.is_finite()) {
        return Err(ConfigError::Invalid {
            field: "start".to_string(),
            reason: "the start pose must be finite".to_string(),
        });
    }
    let dt = world.dt;
    let ticks_needed = (stop.max_duration / dt + 1e-9).floor();
    if ticks_needed >= MAX_TICKS as f64 {
        return Err(ConfigError::Invalid {
            field: "max_duration".to_string(),
            reason: format!(
                "{} s at {} s steps exceeds {MAX_TICKS} ticks",
                stop.max_duration, dt
            ),
        });
    }
    let max_ticks = ticks_needed as usize;
    let (mut imperfection, params) = match &agent.human {
        Some(model) => {
            let (imp, params) = Imperfection::new(model, &agent.body, dt)?;
            (Some(imp), params)
        }
        None => (None, agent.body),
    };
    let stand = world.stand();
    let intercept = world.intercept();
    let mut body = BodyState::at_rest(agent.start, &params);
    let mut ticks = Vec::with_capacity((max_ticks + 1).min(1 << 16));
    let mut reached_at: Option<f64> = None;
    let mut reason = StopReason::MaxDuration;
    for k in 0..=max_ticks {
        // Rounded to the nanosecond so that times print cleanly (0.3, not
        // 0.30000000000000004); dt >= 1e-5 keeps them strictly increasing.
        let t = (k as f64 * dt * 1e9).round() / 1e9;
        let visitor_position = visitor.position();
        let d = nalgebra::distance(&visitor_position, &stand);
        let obs = Observation {
            t,
            visitor: visitor_position,
            stand,
            intercept,
            agent: body.pose,
            head_yaw: body.head_yaw_world(),
            d,
        };
        let decided = policy.decide(&obs);
        let commands = match imperfection.as_mut() {
            Some(imp) => imp.delay(decided),
            None => decided,
        };
        ticks.push(Tick {
            t,
            pose: body.pose,
            head_yaw: body.head_yaw_world(),
            hand: body.hand_world(&params),
            visitor: visitor_position,
            commands,
        });
        if let Some(limit) = stop.visitor_reached {
            if reached_at.is_none() && d <= limit {
                reached_at = Some(t);
            }
            if reached_at.is_some_and(|t0| t - t0 >= stop.linger - 1e-9) {
                reason = StopReason::VisitorReached;
                break;
            }
        }
        let targets = Targets {
            visitor: visitor_position,
            stand,
            intercept,
        };
        let mut set = setpoint(&commands, &body, &params, &targets, t);
        if let Some(imp) = imperfection.as_mut() {
            imp.perturb(&mut set, dt);
        }
        body.step(&set, &params, world, dt);
        visitor.step(dt);
    }
    Ok(Trajectory {
        world: *world,
        agent: *agent,
        ticks,
        stop: reason,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{Rotation, Target};
    use crate::visitor::{Behavior, ScriptedVisitor};

    fn turn_to_visitor(_: &Observation) -> MotorCommands {
        MotorCommands {
            rotation: Some(Rotation::TurnToward(Target::Visitor)),
            ..MotorCommands::FREE
        }
    }

    #[test]
    fn ticks_are_on_the_clock_and_labels_are_the_commands() {
        let world = WorldConfig::default();
        let mut visitor = ScriptedVisitor::sampled(Behavior::PassBy, &world, 1).unwrap();
        let agent = AgentConfig::pepper(&world);
        let traj = simulate(
            &world,
            &mut visitor,
            &agent,
            &mut turn_to_visitor,
            &StopRule::duration(3.0),
        )
        .unwrap();
        assert_eq!(traj.ticks.len(), 301);
        assert_eq!(traj.stop, StopReason::MaxDuration);
        assert!((traj.duration() - 3.0).abs() < 1e-9);
        assert!(traj
            .ticks
            .iter()
            .all(|k| k.commands == turn_to_visitor(&dummy_obs())));
        let demo = traj.to_demonstration("test");
        assert_eq!(demo.frames.len(), 301);
        assert!(demo.frames.windows(2).all(|w| w[1].t > w[0].t));
        assert!((demo.frames[0].d() - traj.d()[0]).abs() < 1e-12);
        assert_eq!(demo.frames[0].intercept(), world.intercept());
    }

    fn dummy_obs() -> Observation {
        Observation {
            t: 0.0,
            visitor: Point2::origin(),
            stand: Point2::origin(),
            intercept: Point2::origin(),
            agent: Pose::new(0.0, 0.0, 0.0),
            head_yaw: 0.0,
            d: 0.0,
        }
    }

    #[test]
    fn human_labels_are_delayed_commands() {
        let world = WorldConfig::default();
        let mut visitor = ScriptedVisitor::sampled(Behavior::PassBy, &world, 1).unwrap();
        let agent = AgentConfig::human(&world, 4);
        let traj = simulate(
            &world,
            &mut visitor,
            &agent,
            &mut turn_to_visitor,
            &StopRule::duration(1.0),
        )
        .unwrap();
        assert!(traj.ticks[..20]
            .iter()
            .all(|k| k.commands == MotorCommands::FREE));
        assert!(traj.ticks[20..]
            .iter()
            .all(|k| k.commands.rotation.is_some()));
    }

    #[test]
    fn stops_when_the_visitor_reaches_the_stand() {
        let world = WorldConfig::default();
        let mut visitor = ScriptedVisitor::sampled(Behavior::Approach, &world, 2).unwrap();
        let agent = AgentConfig::pepper(&world);
        let mut rule = StopRule::visitor_at_stand(0.6, 60.0);
        rule.linger = 1.0;
        let traj = simulate(&world, &mut visitor, &agent, &mut turn_to_visitor, &rule).unwrap();
        assert_eq!(traj.stop, StopReason::VisitorReached);
        let d = traj.d();
        let first = d.iter().position(|&x| x <= 0.6).unwrap();
        assert_eq!(d.len() - 1 - first, 100, "lingered 1 s after reaching");
        assert!(traj.duration() < 15.0);
    }

    #[test]
    fn invalid_configurations_are_errors() {
        let world = WorldConfig::default();
        let mut visitor = ScriptedVisitor::sampled(Behavior::PassBy, &world, 1).unwrap();
        let mut agent = AgentConfig::pepper(&world);
        agent.body.max_speed = f64::NAN;
        let r = simulate(
            &world,
            &mut visitor,
            &agent,
            &mut turn_to_visitor,
            &StopRule::duration(1.0),
        );
        assert!(r.is_err());
        let agent = AgentConfig::pepper(&world);
        for seconds in [-1.0, 1e300, f64::INFINITY] {
            let stop = StopRule::duration(seconds);
            let r = simulate(&world, &mut visitor, &agent, &mut turn_to_visitor, &stop);
            assert!(r.is_err(), "{seconds} s accepted");
        }
        let mut agent = AgentConfig::pepper(&world);
        agent.start.yaw = f64::NAN;
        let stop = StopRule::duration(1.0);
        assert!(simulate(&world, &mut visitor, &agent, &mut turn_to_visitor, &stop).is_err());
    }
}
