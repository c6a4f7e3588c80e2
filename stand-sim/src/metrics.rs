//! How well one script (a learned one) reproduces another (the ground
//! truth), open loop over the feature `d` and closed loop with the Pepper in
//! the corridor.
//!
//! # Definitions
//!
//! * **Open loop**, per resource ([`open_loop`]): both scripts are ticked by
//!   the reference interpreter over a fine sweep of `d` ([`Sweep`], default
//!   6.0 → 0.0 m in steps of 0.005 m, downward as a visitor approaches; see
//!   [`lrpd_core::compare::sweep`]). The agreement is the share of sampled
//!   values at which both scripts command the same primitive with the same
//!   target on that resource, or both leave it free.
//! * **Closed loop**, per scenario ([`closed_loop`], [`compare_runs`]): the
//!   Pepper runs each script against the same seeded visitor (one of the
//!   three [`Behavior`]s or a recorded track), from the same start, for the
//!   same time. Over the ticks both runs have:
//!   * per resource, the share of ticks in which both robots are commanded
//!     the same label ([`MotorCommands::label`]: primitive and target, or
//!     free);
//!   * `agreement`: the share of ticks in which all four resources agree;
//!   * the distance between the two robots' base positions, mean and max.
//! * **Strategy reproduced** ([`Thresholds`]): *every* resource agrees on at
//!   least `min_agreement` (default 85 %) of the ticks **and** the mean
//!   distance between the two robots is at most `max_mean_distance_m`
//!   (default 0.3 m).
//!
//! Why these thresholds: a learned interval end is rounded to the learner's
//! 0.1 m grid and the paper groups domains with a 0.3 m tolerance, so a
//! faithful script still switches a little early or late. A visitor at the
//! nominal 1 m/s crosses 0.3 m of `d` in 0.3 s; a run lasts 40 s and every
//! resource switches two to four times, so boundary offsets of that size
//! cost a few percent of the ticks per resource; 85 % leaves room for that
//! while a resource running a different primitive for a whole phase (a
//! different strategy: pointing instead of waving, the stand instead of the
//! visitor) costs far more. Per resource rather than only all-four, so a
//! good score on three resources cannot hide a fourth that does something
//! else. The distance criterion checks that the robot *goes where the
//! demonstrator went* (toward the visitor, back to the stand), which label
//! agreement alone does not: 0.3 m is the paper's grouping tolerance and
//! about the Pepper's radius, well below the 1–2 m excursions that tell the
//! two demonstrated strategies apart. The all-four agreement is reported but
//! not thresholded (four small offsets at different places add up).

use lrpd_core::compare;
use playful::Program;
use serde::{Deserialize, Serialize};

use crate::control::{MotorCommands, Resource};
use crate::drive::ScriptPolicy;
use crate::error::ConfigError;
use crate::scenario::{run_robot, ScenarioError};
use crate::sim::{Policy, Trajectory};
use crate::track::{Placement, Track, TrackVisitor};
use crate::visitor::{Behavior, ScriptedVisitor, VisitorMotion};
use crate::world::WorldConfig;

/// The sampled range of `d` for the open-loop metric.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    /// First value (the sweep runs downward from here), m.
    pub from: f64,
    /// Last value, m.
    pub to: f64,
    /// Step, m (> 0).
    pub step: f64,
}

impl Default for Sweep {
    /// 6.0 → 0.0 m by 0.005 m (1201 samples).
    fn default() -> Self {
        Sweep {
            from: 6.0,
            to: 0.0,
            step: 0.005,
        }
    }
}

/// The pass/fail criterion of [`ClosedLoop::strategy_reproduced`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Thresholds {
    /// Least share of ticks on which *each* resource must agree.
    pub min_agreement: f64,
    /// Largest mean distance between the two robots, m.
    pub max_mean_distance_m: f64,
}

impl Default for Thresholds {
    /// 85 % per resource, 0.3 m mean distance (see the module doc).
    fn default() -> Self {
        Thresholds {
            min_agreement: 0.85,
            max_mean_distance_m: 0.3,
        }
    }
}

/// Errors of the metrics.
#[derive(Debug, thiserror::Error)]
pub enum MetricsError {
    /// A script's library has no feature `d`.
    #[error("the library of the {0} script has no feature `d`, which the metrics sweep")]
    NoFeatureD(&'static str),
    /// The sweep is not a finite range with a positive step.
    #[error("invalid sweep {from} -> {to} by {step}: expected finite values and a step > 0")]
    BadSweep {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
        /// Step.
        step: f64,
    },
    /// A robot run failed.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
}

impl From<ConfigError> for MetricsError {
    fn from(e: ConfigError) -> Self {
        MetricsError::Scenario(ScenarioError::Config(e))
    }
}

/// Agreement on one resource.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResourceAgreement {
    /// Resource name (`wheels_rotation`, ...).
    pub resource: String,
    /// Share of samples (open loop) or ticks (closed loop) in agreement.
    pub agreement: f64,
}

/// Open-loop agreement per resource of `truth`'s library, in library order
/// (a resource the learned script's library lacks counts as free there).
pub fn open_loop(
    learned: &Program,
    truth: &Program,
    sweep: &Sweep,
) -> Result<Vec<ResourceAgreement>, MetricsError> {
    let Sweep { from, to, step } = *sweep;
    if !(from.is_finite() && to.is_finite() && step.is_finite() && step > 0.0) {
        return Err(MetricsError::BadSweep { from, to, step });
    }
    for (role, p) in [("learned", learned), ("truth", truth)] {
        if p.library.feature("d").is_none() {
            return Err(MetricsError::NoFeatureD(role));
        }
    }
    let (lo, hi) = (from.min(to), from.max(to));
    let (_, ll) = compare::sweep(learned, lo, hi, step);
    let (_, tl) = compare::sweep(truth, lo, hi, step);
    let names = |p: &Program| -> Vec<String> {
        p.library.resources.iter().map(|r| r.name.clone()).collect()
    };
    let lres = names(learned);
    Ok(names(truth)
        .into_iter()
        .enumerate()
        .map(|(ti, name)| {
            let t = tl.get(ti).map(Vec::as_slice).unwrap_or(&[]);
            let l = lres
                .iter()
                .position(|r| *r == name)
                .and_then(|li| ll.get(li))
                .map(Vec::as_slice)
                .unwrap_or(&[]);
            let same = t
                .iter()
                .enumerate()
                .filter(|(i, x)| l.get(*i).map_or(x.is_empty(), |y| y == *x))
                .count();
            ResourceAgreement {
                resource: name,
                agreement: same as f64 / t.len().max(1) as f64,
            }
        })
        .collect())
}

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

/// Closed-loop agreement in one scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClosedLoop {
    /// The scenario's name.
    pub scenario: String,
    /// Ticks compared (those both runs have).
    pub ticks: usize,
    /// Per resource, in [`Resource::ALL`] order.
    pub resources: Vec<ResourceAgreement>,
    /// Share of ticks in which all four resources agree.
    pub agreement: f64,
    /// Mean distance between the two robots' base positions, m.
    pub mean_distance_m: f64,
    /// Largest distance between them, m.
    pub max_distance_m: f64,
    /// Every resource agrees on at least [`Thresholds::min_agreement`] of
    /// the ticks and the mean distance is at most
    /// [`Thresholds::max_mean_distance_m`].
    pub strategy_reproduced: bool,
}

impl ClosedLoop {
    /// The lowest per-resource agreement (1 when there are no ticks).
    pub fn min_resource_agreement(&self) -> f64 {
        self.resources
            .iter()
            .map(|r| r.agreement)
            .fold(1.0, f64::min)
    }
}

/// Compares two robot runs tick by tick (`learned` against `truth`).
pub fn compare_runs(
    scenario: impl Into<String>,
    learned: &Trajectory,
    truth: &Trajectory,
    thresholds: &Thresholds,
) -> ClosedLoop {
    let n = learned.ticks.len().min(truth.ticks.len());
    let mut per = [0usize; 4];
    let mut all = 0usize;
    let mut sum = 0.0;
    let mut max: f64 = 0.0;
    for (a, b) in learned.ticks.iter().zip(&truth.ticks) {
        let same = same_labels(&a.commands, &b.commands);
        for (count, s) in per.iter_mut().zip(same) {
            *count += usize::from(s);
        }
        all += usize::from(same.iter().all(|&s| s));
        let d = nalgebra::distance(&a.pose.position, &b.pose.position);
        sum += d;
        max = max.max(d);
    }
    let share = |k: usize| k as f64 / n.max(1) as f64;
    let resources: Vec<ResourceAgreement> = Resource::ALL
        .iter()
        .zip(per)
        .map(|(r, k)| ResourceAgreement {
            resource: r.name().to_string(),
            agreement: share(k),
        })
        .collect();
    let mean_distance_m = sum / n.max(1) as f64;
    let strategy_reproduced = resources
        .iter()
        .all(|r| r.agreement >= thresholds.min_agreement)
        && mean_distance_m <= thresholds.max_mean_distance_m;
    ClosedLoop {
        scenario: scenario.into(),
        ticks: n,
        resources,
        agreement: share(all),
        mean_distance_m,
        max_distance_m: max,
        strategy_reproduced,
    }
}

fn same_labels(a: &MotorCommands, b: &MotorCommands) -> [bool; 4] {
    let (x, y) = (a.labels(), b.labels());
    [0, 1, 2, 3].map(|i| x[i] == y[i])
}

/// The Pepper runs `learned` and `truth` (reference interpreter) against
/// the same visitor of `scenario` under `seed`; see [`compare_runs`].
pub fn closed_loop(
    learned: &Program,
    truth: &Program,
    scenario: &Scenario,
    seed: u64,
    thresholds: &Thresholds,
) -> Result<ClosedLoop, MetricsError> {
    let mut l = ScriptPolicy::new(learned.clone()).map_err(ScenarioError::from)?;
    let mut t = ScriptPolicy::new(truth.clone()).map_err(ScenarioError::from)?;
    let a = scenario.run(&mut l, seed)?;
    let b = scenario.run(&mut t, seed)?;
    Ok(compare_runs(scenario.name(), &a, &b, thresholds))
}

/// Open and closed loop together.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Per resource, over the sweep.
    pub open_loop: Vec<ResourceAgreement>,
    /// Per scenario.
    pub closed_loop: Vec<ClosedLoop>,
    /// Reproduced in every scenario.
    pub strategy_reproduced: bool,
}

/// Every metric of `learned` against `truth`, closed loop in `scenarios`.
pub fn metrics(
    learned: &Program,
    truth: &Program,
    scenarios: &[Scenario],
    seed: u64,
    sweep: &Sweep,
    thresholds: &Thresholds,
) -> Result<Metrics, MetricsError> {
    let open_loop = open_loop(learned, truth, sweep)?;
    let closed_loop = scenarios
        .iter()
        .map(|s| closed_loop(learned, truth, s, seed, thresholds))
        .collect::<Result<Vec<_>, _>>()?;
    let strategy_reproduced = closed_loop.iter().all(|c| c.strategy_reproduced);
    Ok(Metrics {
        open_loop,
        closed_loop,
        strategy_reproduced,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use playful::{compile_str, Library};

    fn program(text: &str) -> Program {
        compile_str("t", text, &Library::pepper()).unwrap()
    }

    #[test]
    fn a_script_reproduces_itself() {
        let p = program(
            "targeting visitor: turn_toward\ntargeting visitor: go_toward, whenever d in [3.0, 4.5]\ntargeting stand: go_toward, whenever d < 3.0\nwaving, whenever d > 3.5\n",
        );
        let m = metrics(
            &p,
            &p,
            &Scenario::scripted(),
            1,
            &Sweep::default(),
            &Thresholds::default(),
        )
        .unwrap();
        assert!(m.open_loop.iter().all(|r| r.agreement == 1.0));
        assert_eq!(m.closed_loop.len(), 3);
        for c in &m.closed_loop {
            assert_eq!(c.agreement, 1.0);
            assert_eq!(c.max_distance_m, 0.0);
            assert!(c.strategy_reproduced);
            assert_eq!(c.ticks, 4001);
        }
    }

    #[test]
    fn a_different_strategy_is_not_reproduced() {
        let truth = program(
            "targeting visitor: turn_toward\ntargeting visitor: go_toward, whenever d in [3.0, 4.5]\ntargeting stand: go_toward, whenever d < 3.0\n",
        );
        let other = program(
            "targeting visitor: turn_toward\ntargeting stand: go_toward\ntargeting stand: pointing_at, whenever d < 1.0\n",
        );
        let open = open_loop(&other, &truth, &Sweep::default()).unwrap();
        let rot = open.iter().find(|r| r.resource == "wheels_rotation");
        assert_eq!(rot.map(|r| r.agreement), Some(1.0));
        let tr = open
            .iter()
            .find(|r| r.resource == "wheels_translation")
            .unwrap();
        // Same below 3.0 (601 samples of 1201), different above.
        assert!(tr.agreement < 0.6 && tr.agreement > 0.4, "{tr:?}");
        let c = closed_loop(
            &other,
            &truth,
            &Scenario::Scripted(Behavior::Approach),
            1,
            &Thresholds::default(),
        )
        .unwrap();
        assert!(!c.strategy_reproduced, "{c:?}");
        assert!(c.max_distance_m >= c.mean_distance_m && c.mean_distance_m > 0.0);
        assert_eq!(c.resources[0].agreement, 1.0);
        assert!(c.resources[3].agreement < 1.0);
    }

    #[test]
    fn thresholds_decide_and_bad_sweeps_are_errors() {
        let p = program("waving\n");
        let bad = Sweep {
            from: 6.0,
            to: 0.0,
            step: 0.0,
        };
        assert!(matches!(
            open_loop(&p, &p, &bad),
            Err(MetricsError::BadSweep { .. })
        ));
        let q = program("arm_freeze\n");
        let strict = Thresholds {
            min_agreement: 1.0,
            max_mean_distance_m: 0.0,
        };
        let c = closed_loop(&q, &p, &Scenario::Scripted(Behavior::PassBy), 2, &strict).unwrap();
        assert_eq!(c.resources[3].agreement, 0.0);
        assert!(!c.strategy_reproduced);
        let lax = Thresholds {
            min_agreement: 0.0,
            max_mean_distance_m: 10.0,
        };
        let c = closed_loop(&q, &p, &Scenario::Scripted(Behavior::PassBy), 2, &lax).unwrap();
        assert!(c.strategy_reproduced);
    }
}
