//! Fidelity of a learned script to a ground-truth script, for the CLI: a
//! thin layer over [`stand_sim::fidelity`], which owns every definition
//! (structure, boundary error, open-loop, behavior and command agreement),
//! plus the robot runs and sweeps the other subcommands share.

use playful::Program;
use stand_sim::fidelity::{self, BehaviorThresholds, Fidelity, Scenario, Sweep};
use stand_sim::scenario::run_robot;
use stand_sim::ScriptPolicy;
use stand_sim::{Track, WorldConfig};

use crate::error::{CliError, Result};
use crate::input::VisitorSpec;

pub use stand_sim::fidelity::sweep::{resource_names, Named};

/// The sampled values of a sweep from `from` to `to` by `step` (> 0),
/// rounded to 1e-9 so that printed values are exact.
pub fn sweep_values(from: f64, to: f64, step: f64) -> Vec<f64> {
    Sweep { from, to, step }.values()
}

/// Ticks `program` over `values` of feature `feature`; per sample, the
/// command of each resource (library order) by names.
pub fn sweep(program: &Program, feature: usize, values: &[f64]) -> Vec<Vec<Named>> {
    fidelity::sweep::commands(program, feature, values)
}

/// Ticks `program` over `values` of feature `feature` (every other feature
/// NaN, every evaluation false but those in `truths`) with the host recorder.
pub fn sweep_recording(
    program: &Program,
    feature: usize,
    values: &[f64],
    truths: &[usize],
) -> playful::trace::Recorder {
    fidelity::sweep::recording(program, feature, values, truths)
}

/// Scores `learned` against `truth` (both checked against libraries the
/// simulated Pepper supports): open loop over `sweep`, closed loop in each
/// scenario with the visitor seed `seed`.
pub fn score(
    learned: &Program,
    truth: &Program,
    scenarios: &[VisitorSpec],
    seed: u64,
    sweep: &Sweep,
) -> Result<Fidelity> {
    let runs = scenarios
        .iter()
        .map(|spec| Ok((scenario_of(spec)?, seed)))
        .collect::<Result<Vec<_>>>()?;
    fidelity::fidelity(learned, truth, sweep, &runs, &BehaviorThresholds::default())
        .map_err(|e| CliError::input(e.to_string()))
}

/// Runs the Pepper with `program` against the visitor of `spec`.
pub fn robot_run(
    program: &Program,
    spec: &VisitorSpec,
    seed: u64,
    seconds: Option<f64>,
) -> Result<stand_sim::Trajectory> {
    let world = WorldConfig::default();
    let (mut visitor, default_s) = spec.robot_visitor(&world, seed)?;
    let mut policy =
        ScriptPolicy::new(program.clone()).map_err(|e| CliError::input(e.to_string()))?;
    run_robot(
        &world,
        &mut *visitor,
        &mut policy,
        seconds.unwrap_or(default_s),
    )
    .map_err(|e| CliError::input(e.to_string()))
}

/// The fidelity scenario for a command-line visitor (a track file is read
/// and placed automatically).
pub fn scenario_of(spec: &VisitorSpec) -> Result<Scenario> {
    Ok(match spec {
        VisitorSpec::Scripted(b) => Scenario::Scripted(*b),
        VisitorSpec::Track(path) => {
            let track = Track::from_csv_path(path).map_err(|e| CliError::input(e.to_string()))?;
            Scenario::track(spec.name(), track, &WorldConfig::default())
        }
    })
}
