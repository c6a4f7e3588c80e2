//! Fidelity of a learned script to a ground-truth script.
//!
//! * **structure**: the two scripts use the same associations (resource,
//!   canonical primitive, target) and the same branch uses (target and the
//!   associations below them, whatever the branch names);
//! * **boundaries**: per association present in both, the `d` values where
//!   the script starts or stops commanding it over the sweep (the sweep's
//!   ends count when the association is active there); the error is the
//!   Hausdorff distance between the two boundary sets, and
//!   `max_boundary_error_m` the largest over the associations;
//! * **open loop** and **closed loop**: [`stand_sim::metrics`] (per resource,
//!   the share of a sweep of `d` from 6.0 down to 0.0 in steps of 0.005 m
//!   where both scripts command the same; per scenario, the Pepper running
//!   each script against the same seeded visitor: per-resource and all-four
//!   agreement, mean and max distance between the robots, and whether the
//!   strategy is reproduced under [`stand_sim::metrics::Thresholds`]).

use std::collections::BTreeSet;

use playful::interp::{Interpreter, SimpleWorld};
use playful::ir::NodeKind;
use playful::Program;
use serde::Serialize;
use stand_sim::drive::ScriptPolicy;
use stand_sim::metrics::{self, ClosedLoop, ResourceAgreement, Scenario, Sweep, Thresholds};
use stand_sim::scenario::run_robot;
use stand_sim::{Track, WorldConfig};

use crate::error::{CliError, Result};
use crate::input::VisitorSpec;

/// The boundary sweep: from, to, step (m).
pub const SWEEP: (f64, f64, f64) = (6.0, 0.0, 0.01);

/// A command by names: primitive and target (`""` when untargeted).
pub type Named = Option<(String, String)>;

/// The sampled values of a sweep from `from` to `to` by `step` (> 0),
/// rounded to 1e-9 so that printed values are exact.
pub fn sweep_values(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from).abs() / step + 1e-6).floor() as usize;
    let sign = if to < from { -1.0 } else { 1.0 };
    (0..=n)
        .map(|i| ((from + sign * step * i as f64) * 1e9).round() / 1e9)
        .collect()
}

/// The resources of `program`'s library, by name.
pub fn resource_names(program: &Program) -> Vec<String> {
    program
        .library
        .resources
        .iter()
        .map(|r| r.name.clone())
        .collect()
}

/// Ticks `program` over `values` of feature `feature`; per sample, the
/// command of each resource (library order) by names.
pub fn sweep(program: &Program, feature: usize, values: &[f64]) -> Vec<Vec<Named>> {
    sweep_recording(program, feature, values, &[]).commands_named(program)
}

/// Ticks `program` over `values` of feature `feature` (every other feature
/// NaN, every evaluation false but those in `truths`) with the host recorder.
pub fn sweep_recording(
    program: &Program,
    feature: usize,
    values: &[f64],
    truths: &[usize],
) -> playful::trace::Recorder {
    let lib = &program.library;
    let mut world = SimpleWorld {
        features: vec![f64::NAN; lib.features.len()],
        evaluations: vec![false; lib.evaluations.len()],
    };
    for &e in truths {
        if let Some(slot) = world.evaluations.get_mut(e) {
            *slot = true;
        }
    }
    let mut interp = Interpreter::new(program.clone());
    let mut recorder = playful::trace::Recorder::default();
    for &v in values {
        if let Some(slot) = world.features.get_mut(feature) {
            *slot = v;
        }
        interp.tick_traced(&world, &mut recorder);
    }
    recorder
}

/// One association: resource, primitive, target (`""` when untargeted).
type Assoc = (String, String, String);

/// The associations a program's motor nodes can command.
fn associations(program: &Program) -> BTreeSet<Assoc> {
    let lib = &program.library;
    program
        .nodes
        .iter()
        .filter_map(|n| match n.kind {
            NodeKind::Motor { motor, .. } => {
                let m = lib.motors.get(motor)?;
                let res = lib.resources.get(m.resource)?.name.clone();
                let target = if m.targeted {
                    n.target
                        .and_then(|t| lib.targets.get(t))
                        .map(|t| t.name.clone())
                        .unwrap_or_default()
                } else {
                    String::new()
                };
                Some((res, m.name.clone(), target))
            }
            _ => None,
        })
        .collect()
}

/// The branch uses: per use, its target and the sorted associations below it.
fn branch_uses(program: &Program) -> Vec<(String, Vec<Assoc>)> {
    let lib = &program.library;
    let mut uses: Vec<(String, Vec<Assoc>)> = Vec::new();
    for (i, n) in program.nodes.iter().enumerate() {
        if let NodeKind::Branch(_) = n.kind {
            let target = n
                .target
                .and_then(|t| lib.targets.get(t))
                .map(|t| t.name.clone())
                .unwrap_or_default();
            let mut members: Vec<Assoc> = Vec::new();
            for m in program.nodes.get(i + 1..n.end).unwrap_or(&[]) {
                if let NodeKind::Motor { motor, .. } = m.kind {
                    if let Some(md) = lib.motors.get(motor) {
                        let res = lib
                            .resources
                            .get(md.resource)
                            .map(|r| r.name.clone())
                            .unwrap_or_default();
                        let t = if md.targeted {
                            m.target
                                .and_then(|t| lib.targets.get(t))
                                .map(|t| t.name.clone())
                                .unwrap_or_default()
                        } else {
                            String::new()
                        };
                        members.push((res, md.name.clone(), t));
                    }
                }
            }
            members.sort();
            members.dedup();
            // Nested uses: only the outermost ones count.
            if n.depth == 0 {
                uses.push((target, members));
            }
        }
    }
    uses.sort();
    uses
}

/// The boundary error of one association present in both scripts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoundaryError {
    /// `resource: primitive target`.
    pub association: String,
    /// Hausdorff distance between the boundary sets, m.
    pub error_m: f64,
}

/// Every fidelity metric.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Score {
    /// Same associations and same branch uses.
    pub structure_match: bool,
    /// Associations only the learned script has.
    pub extra_associations: Vec<String>,
    /// Associations only the truth has.
    pub missing_associations: Vec<String>,
    /// Largest boundary error over shared associations (none shared: null).
    pub max_boundary_error_m: Option<f64>,
    /// Per shared association.
    pub boundaries: Vec<BoundaryError>,
    /// Per resource.
    pub open_loop: Vec<ResourceAgreement>,
    /// Per scenario.
    pub closed_loop: Vec<ClosedLoop>,
    /// Every scenario reproduced.
    pub strategy_reproduced: bool,
}

fn assoc_name(a: &Assoc) -> String {
    if a.2.is_empty() {
        format!("{}: {}", a.0, a.1)
    } else {
        format!("{}: {} {}", a.0, a.1, a.2)
    }
}

/// Where an association's activity changes over the sweep.
fn boundaries(samples: &[Vec<Named>], values: &[f64], res: usize, a: &Assoc) -> Vec<f64> {
    let on: Vec<bool> = samples
        .iter()
        .map(|s| matches!(s.get(res), Some(Some((p, t))) if *p == a.1 && *t == a.2))
        .collect();
    let mut out = Vec::new();
    if on.first() == Some(&true) {
        out.push(values[0]);
    }
    for i in 1..on.len() {
        if on[i] != on[i - 1] {
            out.push((values[i] + values[i - 1]) / 2.0);
        }
    }
    if on.len() > 1 && on.last() == Some(&true) {
        out.push(values[values.len() - 1]);
    }
    out
}

fn hausdorff(a: &[f64], b: &[f64]) -> f64 {
    let one = |x: &[f64], y: &[f64]| {
        x.iter()
            .map(|p| {
                y.iter()
                    .map(|q| (p - q).abs())
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    };
    match (a.is_empty(), b.is_empty()) {
        (true, true) => 0.0,
        (false, false) => one(a, b).max(one(b, a)),
        // Never active in one script over the sweep: the whole sweep.
        _ => (SWEEP.0 - SWEEP.1).abs(),
    }
}

/// Scores `learned` against `truth` (both checked against libraries the
/// simulated Pepper supports) in the given scenarios.
pub fn score(
    learned: &Program,
    truth: &Program,
    scenarios: &[VisitorSpec],
    seed: u64,
) -> Result<Score> {
    let la = associations(learned);
    let ta = associations(truth);
    let extra: Vec<String> = la.difference(&ta).map(assoc_name).collect();
    let missing: Vec<String> = ta.difference(&la).map(assoc_name).collect();
    let structure_match =
        extra.is_empty() && missing.is_empty() && branch_uses(learned) == branch_uses(truth);

    let values = sweep_values(SWEEP.0, SWEEP.1, SWEEP.2);
    let feature = |p: &Program| {
        p.library
            .feature("d")
            .ok_or_else(|| CliError::input("the library has no feature `d`, which scoring sweeps"))
    };
    let ls = sweep(learned, feature(learned)?, &values);
    let ts = sweep(truth, feature(truth)?, &values);
    let lres = resource_names(learned);
    let tres = resource_names(truth);

    let mut boundary_errors = Vec::new();
    for a in la.intersection(&ta) {
        let (Some(li), Some(ti)) = (
            lres.iter().position(|r| *r == a.0),
            tres.iter().position(|r| *r == a.0),
        ) else {
            continue;
        };
        let e = hausdorff(
            &boundaries(&ls, &values, li, a),
            &boundaries(&ts, &values, ti, a),
        );
        boundary_errors.push(BoundaryError {
            association: assoc_name(a),
            error_m: (e * 1e6).round() / 1e6,
        });
    }
    let max_boundary_error_m = boundary_errors.iter().map(|b| b.error_m).reduce(f64::max);

    let open_loop = metrics::open_loop(learned, truth, &Sweep::default())
        .map_err(|e| CliError::input(e.to_string()))?;
    let thresholds = Thresholds::default();
    let mut closed_loop = Vec::new();
    for spec in scenarios {
        let scenario = scenario_of(spec)?;
        closed_loop.push(
            metrics::closed_loop(learned, truth, &scenario, seed, &thresholds)
                .map_err(|e| CliError::input(e.to_string()))?,
        );
    }
    let strategy_reproduced = closed_loop.iter().all(|c| c.strategy_reproduced);
    Ok(Score {
        structure_match,
        extra_associations: extra,
        missing_associations: missing,
        max_boundary_error_m,
        boundaries: boundary_errors,
        open_loop,
        closed_loop,
        strategy_reproduced,
    })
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

/// The metrics' scenario for a command-line visitor (a track file is read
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
