//! The robustness harness: how the learner fares on a grid of truth
//! scripts × demonstrator seeds, each demonstration learned and the learned
//! script scored by [`crate::fidelity`] against the truth.
//!
//! One **case** is (demonstrator, truth script, seed): the demonstrator
//! executes the truth (one approach demonstration, or several pooled), the
//! learner learns a script from the recordings, and the learned script is
//! scored:
//! * open loop over the demonstrated range of `d` ([`fidelity::open_loop()`]):
//!   structure, largest boundary error, per-resource agreement (its worst
//!   resource is the case's *worst-resource open-loop agreement*);
//! * closed loop in every run of [`Grid::runs`] (by default approach,
//!   pass-by and return with visitor seeds 1 and 2, and five ETH/UCY
//!   pedestrians): behavior agreement and reproduction, command agreement
//!   per resource;
//! * its size, statements plus intervals ([`script_size`]), against the
//!   truth's.
//!
//! A case whose demonstration or learning fails counts as reproduced in no
//! run. Per script, the summary gives the share of runs with the behavior
//! reproduced, the mean command agreement per resource, the largest
//! boundary error, the mean worst-resource open-loop agreement and the share
//! of cases no longer than the truth; the total pools every case.
//!
//! Beside the project's truth scripts, [`unseen_truth`] draws held-out
//! ones: random stand strategies the learner was not developed on.
//!
//! The cases run on [`Grid::threads`] threads; every case is seeded, so the
//! figures do not depend on the thread count.

mod unseen;

pub use unseen::{unseen_truth, MIN_BAND_M, SWITCH_RANGE_M};

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use lrpd_core::demo::Demonstration;
use lrpd_core::Learned;
use playful::ast::{Cond, Script};
use playful::Program;
use serde::{Deserialize, Serialize};

use crate::control::Resource;
use crate::fidelity::{self, BehaviorChecks, BehaviorThresholds, Scenario, Sweep};
use crate::record::Recording;
use crate::visitor::Behavior;
use crate::world::WorldConfig;

/// Statements (top level and inside branches) plus intervals (comparisons
/// and `in` ranges of the conditions): how long a script is.
pub fn script_size(script: &Script) -> usize {
    fn intervals(c: &Cond) -> usize {
        match c {
            Cond::Cmp { .. } | Cond::In { .. } => 1,
            Cond::Not(c, _) => intervals(c),
            Cond::And(a, b) | Cond::Or(a, b) => intervals(a) + intervals(b),
            Cond::Bool(..) | Cond::Eval { .. } => 0,
        }
    }
    script
        .statements
        .iter()
        .chain(script.branches.iter().flat_map(|b| b.body.iter()))
        .map(|s| 1 + s.condition.as_ref().map_or(0, intervals))
        .sum()
}

/// A truth script of the grid.
#[derive(Debug, Clone)]
pub struct Truth {
    /// Its name in the tables.
    pub name: String,
    /// The checked program the demonstrator executes.
    pub program: Program,
    /// Its length as written ([`script_size`]).
    pub size: usize,
}

impl Truth {
    /// Parses and checks `text` against `library` (`name` in messages and
    /// tables).
    pub fn compile(name: &str, text: &str, library: &playful::Library) -> Result<Truth, String> {
        let (script, program) = playful::compile_script(name, text, library)?;
        Ok(Truth {
            name: name.to_string(),
            program,
            size: script_size(&script),
        })
    }
}

/// Makes the recordings of one case: truth and seed in, recordings out.
pub type Demonstrate<'a> = dyn Fn(&Program, u64) -> Result<Vec<Recording>, String> + Sync + 'a;

/// Learns one script from a case's demonstrations.
pub type Learn<'a> = dyn Fn(&[Demonstration]) -> Result<Learned, String> + Sync + 'a;

/// What to run.
pub struct Grid<'a> {
    /// The demonstrator's name in the tables (`realistic`, `ideal`, ...).
    pub demonstrator: String,
    /// Truth scripts.
    pub scripts: Vec<Truth>,
    /// Demonstrator seeds.
    pub seeds: Vec<u64>,
    /// The closed-loop runs each learned script is scored in.
    pub runs: Vec<(Scenario, u64)>,
    /// Makes a case's recordings.
    pub demonstrate: &'a Demonstrate<'a>,
    /// Learns from them.
    pub learn: &'a Learn<'a>,
    /// Worker threads (at least 1).
    pub threads: usize,
}

/// The default closed-loop runs: approach, pass-by and return with visitor
/// seeds 1 and 2, then `tracks` ETH/UCY pedestrians
/// ([`crate::eth_ucy::bundled_tracks`]).
pub fn default_runs(tracks: usize) -> Result<Vec<(Scenario, u64)>, crate::TrackError> {
    let world = WorldConfig::default();
    let mut runs = Vec::new();
    for b in [Behavior::Approach, Behavior::PassBy, Behavior::Return] {
        for seed in [1, 2] {
            runs.push((Scenario::Scripted(b), seed));
        }
    }
    for (name, track) in crate::eth_ucy::bundled_tracks(tracks)? {
        runs.push((Scenario::track(name, track, &world), 0));
    }
    Ok(runs)
}

/// One closed-loop run of a case, in short.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Run {
    /// Scenario name.
    pub scenario: String,
    /// Visitor seed.
    pub seed: u64,
    /// Share of ticks on which the robots behave alike.
    pub behavior_agreement: f64,
    /// At least 90 % of them.
    pub behavior_reproduced: bool,
    /// Command agreement per resource ([`Resource::ALL`] order).
    pub commands: Vec<f64>,
    /// Each behavior check on its own (position, heading, gaze, hand).
    pub checks: BehaviorChecks,
}

/// One case's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// The truth script's name.
    pub script: String,
    /// The demonstrator seed.
    pub seed: u64,
    /// Why the case failed (demonstration or learning), if it did.
    pub error: Option<String>,
    /// The learned script (empty on failure).
    pub learned: String,
    /// Same associations and branch uses as the truth.
    pub structure_match: bool,
    /// Largest boundary error over the demonstrated range, m.
    pub max_boundary_error_m: Option<f64>,
    /// Open-loop agreement per truth resource.
    pub open_loop: Vec<f64>,
    /// The lowest of them (0 on failure).
    pub worst_open_loop: f64,
    /// The closed-loop runs.
    pub runs: Vec<Run>,
    /// Statements plus intervals of the learned script.
    pub learned_size: usize,
    /// The same of the truth.
    pub truth_size: usize,
    /// The head's share of the gaze the learner used (its report's
    /// `calibration`; 1 on failure).
    #[serde(default = "full_turn")]
    pub head_gain: f64,
    /// The side of the arm the learner read the gestures from (1 left,
    /// −1 right; 1 on failure).
    #[serde(default = "full_turn")]
    pub arm_side: f64,
}

fn full_turn() -> f64 {
    1.0
}

impl Case {
    /// Runs with the behavior reproduced.
    pub fn reproduced(&self) -> usize {
        self.runs.iter().filter(|r| r.behavior_reproduced).count()
    }

    /// The learned script is no longer than the truth (false on failure).
    pub fn no_longer(&self) -> bool {
        self.error.is_none() && self.learned_size <= self.truth_size
    }
}

fn failed(script: &str, seed: u64, truth_size: usize, error: String) -> Case {
    Case {
        script: script.to_string(),
        seed,
        error: Some(error),
        learned: String::new(),
        structure_match: false,
        max_boundary_error_m: None,
        open_loop: Vec::new(),
        worst_open_loop: 0.0,
        runs: Vec::new(),
        learned_size: 0,
        truth_size,
        head_gain: 1.0,
        arm_side: 1.0,
    }
}

/// Runs one case.
pub fn run_case(grid: &Grid<'_>, truth: &Truth, seed: u64) -> Case {
    let (name, truth_size) = (truth.name.as_str(), truth.size);
    let truth = &truth.program;
    let recordings = match (grid.demonstrate)(truth, seed) {
        Ok(r) => r,
        Err(e) => return failed(name, seed, truth_size, format!("demonstration: {e}")),
    };
    let demos: Vec<Demonstration> = recordings.into_iter().map(|r| r.demonstration).collect();
    let learned = match (grid.learn)(&demos) {
        Ok(l) => l,
        Err(e) => return failed(name, seed, truth_size, format!("learning: {e}")),
    };
    let [lo, hi] = learned.report.d_range;
    let open = match fidelity::open_loop(&learned.program, truth, &Sweep::over(lo, hi)) {
        Ok(o) => o,
        Err(e) => return failed(name, seed, truth_size, format!("scoring: {e}")),
    };
    let thresholds = BehaviorThresholds::default();
    let mut runs = Vec::new();
    for (scenario, vseed) in &grid.runs {
        match fidelity::closed_loop(&learned.program, truth, scenario, *vseed, &thresholds) {
            Ok(c) => runs.push(Run {
                scenario: c.scenario.clone(),
                seed: *vseed,
                behavior_agreement: c.behavior_agreement,
                behavior_reproduced: c.behavior_reproduced,
                commands: c.commands.iter().map(|r| r.agreement).collect(),
                checks: c.checks,
            }),
            Err(e) => return failed(name, seed, truth_size, format!("closed loop: {e}")),
        }
    }
    Case {
        script: name.to_string(),
        seed,
        error: None,
        structure_match: open.structure.structure_match,
        max_boundary_error_m: open.max_boundary_error_m,
        worst_open_loop: open.worst_agreement(),
        open_loop: open.open_loop.iter().map(|r| r.agreement).collect(),
        runs,
        learned_size: script_size(&learned.script),
        truth_size,
        head_gain: learned.report.calibration.head_gain.gain,
        arm_side: learned.report.calibration.arm_side.side,
        learned: learned.text,
    }
}

/// Runs every case of the grid (script-major, then seed), in parallel.
pub fn run_grid(grid: &Grid<'_>) -> Vec<Case> {
    let jobs: Vec<(usize, u64)> = (0..grid.scripts.len())
        .flat_map(|s| grid.seeds.iter().map(move |&seed| (s, seed)))
        .collect();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Case>>> = Mutex::new(vec![None; jobs.len()]);
    std::thread::scope(|scope| {
        for _ in 0..grid.threads.max(1) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(&(s, seed)) = jobs.get(i) else {
                    break;
                };
                let case = run_case(grid, &grid.scripts[s], seed);
                if let Ok(mut r) = results.lock() {
                    r[i] = Some(case);
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_default()
        .into_iter()
        .flatten()
        .collect()
}

/// One row of the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// The script (or `total`).
    pub script: String,
    /// Cases.
    pub cases: usize,
    /// Cases that failed to demonstrate or learn.
    pub failures: usize,
    /// Closed-loop runs, counting [`Grid::runs`] per case (failed cases included).
    pub runs: usize,
    /// Share of those runs with the behavior reproduced.
    pub behavior_reproduced: f64,
    /// Mean command agreement per resource over the runs that ran.
    pub command_agreement: Vec<f64>,
    /// Largest boundary error over the cases (`None` when none shared one).
    pub max_boundary_error_m: Option<f64>,
    /// Mean worst-resource open-loop agreement (failed cases count 0).
    pub mean_worst_open_loop: f64,
    /// Share of cases with the same structure as the truth.
    pub structure_match: f64,
    /// Share of cases no longer than the truth (statements plus intervals).
    pub no_longer: f64,
}

/// The summary of `cases` under the name `name`, with `runs_per_case`
/// closed-loop runs expected per case.
pub fn summarize(name: &str, cases: &[&Case], runs_per_case: usize) -> Summary {
    let n = cases.len().max(1) as f64;
    let runs = cases.len() * runs_per_case;
    let reproduced: usize = cases.iter().map(|c| c.reproduced()).sum();
    let mut command = vec![0.0; Resource::ALL.len()];
    let mut ran = 0usize;
    for r in cases.iter().flat_map(|c| &c.runs) {
        for (sum, a) in command.iter_mut().zip(&r.commands) {
            *sum += a;
        }
        ran += 1;
    }
    for c in &mut command {
        *c /= ran.max(1) as f64;
    }
    Summary {
        script: name.to_string(),
        cases: cases.len(),
        failures: cases.iter().filter(|c| c.error.is_some()).count(),
        runs,
        behavior_reproduced: reproduced as f64 / runs.max(1) as f64,
        command_agreement: command,
        max_boundary_error_m: cases
            .iter()
            .filter_map(|c| c.max_boundary_error_m)
            .reduce(f64::max),
        mean_worst_open_loop: cases.iter().map(|c| c.worst_open_loop).sum::<f64>() / n,
        structure_match: cases.iter().filter(|c| c.structure_match).count() as f64 / n,
        no_longer: cases.iter().filter(|c| c.no_longer()).count() as f64 / n,
    }
}

/// Per script in grid order, then the total.
pub fn summaries(grid: &Grid<'_>, cases: &[Case]) -> Vec<Summary> {
    let mut out: Vec<Summary> = grid
        .scripts
        .iter()
        .map(|truth| {
            let mine: Vec<&Case> = cases.iter().filter(|c| c.script == truth.name).collect();
            summarize(&truth.name, &mine, grid.runs.len())
        })
        .collect();
    let all: Vec<&Case> = cases.iter().collect();
    out.push(summarize("total", &all, grid.runs.len()));
    out
}

/// The summary table as Markdown.
pub fn render(demonstrator: &str, rows: &[Summary]) -> String {
    let mut out = format!(
        "demonstrator: {demonstrator}\n\n| script | cases | behavior reproduced | command agreement (rotation, translation, head, arm) | largest boundary error | mean worst open loop | structure match | no longer than truth |\n|---|---|---|---|---|---|---|---|\n"
    );
    for r in rows {
        let cmd: Vec<String> = r
            .command_agreement
            .iter()
            .map(|a| format!("{:.2}", a))
            .collect();
        let failed = if r.failures > 0 {
            format!(" ({} failed)", r.failures)
        } else {
            String::new()
        };
        out.push_str(&format!(
            "| {} | {}{} | {:.0} % of {} | {} | {} | {:.2} | {:.0} % | {:.0} % |\n",
            r.script,
            r.cases,
            failed,
            100.0 * r.behavior_reproduced,
            r.runs,
            cmd.join(", "),
            r.max_boundary_error_m
                .map_or("—".to_string(), |e| format!("{e:.2} m")),
            r.mean_worst_open_loop,
            100.0 * r.structure_match,
            100.0 * r.no_longer,
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use playful::Library;

    #[test]
    fn size_counts_statements_and_intervals() {
        let t = Truth::compile(
            "t",
            "go_stop\ntargeting visitor: A, whenever d > 3.0 or d in [1.0, 2.0]\n\nA:\n    turn_toward\n    look_at\n",
            &Library::pepper(),
        )
        .unwrap();
        assert_eq!(t.size, 2 + 2 + 2);
        assert!(Truth::compile("bad", "go_nowhere\n", &Library::pepper())
            .unwrap_err()
            .contains("bad:1:1"));
    }
}
