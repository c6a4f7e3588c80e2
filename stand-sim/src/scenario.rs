//! The experiment's runs, end to end: a human demonstrator executing a
//! ground-truth script for a slow visitor (a 30–60 s demonstration, recorded
//! with mocap noise and ground-truth labels), and the Pepper robot executing
//! a script for any visitor.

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

/// [`demonstrate`] with any visitor.
pub fn demonstrate_with<V: VisitorMotion + ?Sized>(
    truth: &Program,
    world: &WorldConfig,
    visitor: &mut V,
    seed: u64,
    noise: &MocapNoise,
) -> Result<Recording, ScenarioError> {
    let mut agent = AgentConfig::human(world, seed);
    // The demonstrator waits beside the stand facing the end wall (+x), a
    // pose no association explains, so that resources the script leaves
    // free look free in the recording instead of looking like tracking the
    // visitor by chance.
    agent.start.yaw = 0.0;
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
