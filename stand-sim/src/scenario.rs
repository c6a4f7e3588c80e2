//! The experiment's runs, end to end: a human demonstrator executing a
//! ground-truth script for a slow visitor (a 30–60 s demonstration, recorded
//! with mocap noise and ground-truth labels), and the Pepper robot executing
//! a script for any visitor.

use crate::body::{BodyParams, Pose};
use crate::drive::{DriveError, ScriptPolicy};
use crate::error::ConfigError;
use crate::record::{record, MocapNoise, Recording};
use crate::sim::{simulate, AgentConfig, Policy, StopRule, Trajectory};
use crate::visitor::{Behavior, ScriptedVisitor, VisitorMotion, VisitorParams, VisitorVariation};
use crate::world::WorldConfig;
use playful::Program;

/// Errors of a scenario run.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// A configuration value is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The script cannot drive the simulated body.
    #[error(transparent)]
    Drive(#[from] DriveError),
}

/// How long a demonstration lasts at most, seconds.
pub const DEMONSTRATION_MAX_S: f64 = 60.0;

/// A slow visitor of `behavior` for demonstrations (0.15–0.25 m/s).
pub fn demonstration_visitor(
    behavior: Behavior,
    world: &WorldConfig,
    seed: u64,
) -> Result<ScriptedVisitor, ConfigError> {
    let params = VisitorParams::sample(behavior, &VisitorVariation::slow(behavior), seed)?;
    ScriptedVisitor::new(params, world)
}

/// A human demonstrator executing `truth` (through the reference
/// interpreter) for a slow visitor of `behavior`; recording stops 4 s after
/// the visitor reaches the stand (or at 60 s), captured with `noise`.
pub fn demonstrate(
    truth: &Program,
    behavior: Behavior,
    seed: u64,
    noise: &MocapNoise,
) -> Result<Recording, ScenarioError> {
    let world = WorldConfig::default();
    let mut visitor = demonstration_visitor(behavior, &world, seed)?;
    demonstrate_with(truth, &world, &mut visitor, seed, noise)
}

/// Where the human demonstrator starts and how fast they walk.
///
/// A demonstration can only show what the demonstrator visibly did: an
/// association whose motion another association explains equally well is
/// not identifiable. Standing still at the intercept point is both
/// `go_stop` and `go_toward intercept` after arrival, so a script that
/// switches from one to the other there (demonstrator 1's strategy) needs a
/// demonstrator who is still on the way when the switch happens:
/// [`DemonstratorSetup::from_entrance`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DemonstratorSetup {
    /// The demonstrator's pose at `t = 0`.
    pub start: Pose,
    /// Walking pace: the body's top speed, m/s (at most the human's 1.3).
    pub pace: f64,
}

impl DemonstratorSetup {
    /// The default: waiting beside the stand ([`Pose::start`]) facing the end
    /// wall (+x), a pose no association explains, so that resources the
    /// script leaves free look free in the recording instead of looking like
    /// tracking the visitor by chance; walking at a human's full pace.
    pub fn beside_stand(world: &WorldConfig) -> Self {
        let mut start = Pose::start(world);
        start.yaw = 0.0;
        Self {
            start,
            pace: BodyParams::human().max_speed,
        }
    }

    /// Starting near the entrance, on the stand's side of the corridor
    /// (0.5 m from the entrance and from that wall, facing the end wall),
    /// and strolling at a slow visitor's pace, 0.15 m/s: the demonstrator
    /// walks to the stand area as the visitor approaches, and for all but
    /// the slowest demonstration visitors is still on the way to the
    /// intercept point when the visitor is 2.6 m from the stand.
    pub fn from_entrance(world: &WorldConfig) -> Self {
        Self {
            start: Pose::new(0.5, world.corridor_width - 0.5, 0.0),
            pace: 0.15,
        }
    }

    /// The human body and model of this set-up under `seed`.
    pub fn agent(&self, world: &WorldConfig, seed: u64) -> Result<AgentConfig, ConfigError> {
        let mut agent = AgentConfig::human(world, seed);
        let top = agent.body.max_speed;
        if !(self.pace.is_finite() && self.pace > 0.0 && self.pace <= top) {
            return Err(ConfigError::Invalid {
                field: "pace".to_string(),
                reason: format!("{} m/s is not in (0, {top}] m/s", self.pace),
            });
        }
        let p = self.start.position;
        let inside = (0.0..=world.corridor_length).contains(&p.x)
            && (0.0..=world.corridor_width).contains(&p.y)
            && self.start.yaw.is_finite();
        if !inside {
            return Err(ConfigError::Invalid {
                field: "start".to_string(),
                reason: format!(
                    "({}, {}, yaw {}) is not a pose inside the {} m x {} m corridor",
                    p.x, p.y, self.start.yaw, world.corridor_length, world.corridor_width
                ),
            });
        }
        agent.body.max_speed = self.pace;
        agent.start = self.start;
        Ok(agent)
    }
}

/// [`demonstrate`] with any visitor, from [`DemonstratorSetup::beside_stand`].
pub fn demonstrate_with<V: VisitorMotion + ?Sized>(
    truth: &Program,
    world: &WorldConfig,
    visitor: &mut V,
    seed: u64,
    noise: &MocapNoise,
) -> Result<Recording, ScenarioError> {
    let setup = DemonstratorSetup::beside_stand(world);
    demonstrate_from(truth, world, visitor, &setup, seed, noise)
}

/// [`demonstrate`] with any visitor and demonstrator set-up.
pub fn demonstrate_from<V: VisitorMotion + ?Sized>(
    truth: &Program,
    world: &WorldConfig,
    visitor: &mut V,
    setup: &DemonstratorSetup,
    seed: u64,
    noise: &MocapNoise,
) -> Result<Recording, ScenarioError> {
    let agent = setup.agent(world, seed)?;
    let mut policy = ScriptPolicy::new(truth.clone())?;
    let stop = StopRule {
        max_duration: DEMONSTRATION_MAX_S,
        visitor_reached: Some(0.6),
        linger: 4.0,
    };
    let run = simulate(world, visitor, &agent, &mut policy, &stop)?;
    Ok(record(
        &run,
        noise,
        format!("simulated demonstration, seed {seed}"),
    )?)
}

/// The Pepper robot running `policy` against `visitor` for `seconds`.
pub fn run_robot<V: VisitorMotion + ?Sized, P: Policy + ?Sized>(
    world: &WorldConfig,
    visitor: &mut V,
    policy: &mut P,
    seconds: f64,
) -> Result<Trajectory, ScenarioError> {
    let agent = AgentConfig::pepper(world);
    Ok(simulate(
        world,
        visitor,
        &agent,
        policy,
        &StopRule::duration(seconds),
    )?)
}

/// The Pepper robot running `program` (reference interpreter) against a
/// nominal-speed visitor of `behavior`, for `seconds`.
pub fn run_script(
    program: &Program,
    behavior: Behavior,
    seed: u64,
    seconds: f64,
) -> Result<Trajectory, ScenarioError> {
    let world = WorldConfig::default();
    let mut visitor = ScriptedVisitor::sampled(behavior, &world, seed)?;
    let mut policy = ScriptPolicy::new(program.clone())?;
    run_robot(&world, &mut visitor, &mut policy, seconds)
}
