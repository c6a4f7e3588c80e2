//! Fidelity: how well one script (a learned one) reproduces another (the
//! ground truth). The one definition of each measure, used by the tests,
//! `codegen score`, the main job's `metrics.json` and the robustness
//! harness.
//!
//! | measure | module | definition |
//! |---|---|---|
//! | structure match | [`structure`] | same associations (resource, canonical primitive, target) and the same outermost branch uses (target and the associations below) |
//! | boundary error | [`boundary`] | per shared association, the Hausdorff distance between the `d` values where each script switches it on or off over the sweep; the largest over the associations |
//! | open-loop agreement | [`open_loop()`] | per resource, the share of the sweep on which both command the same primitive and target, or both leave it free |
//! | behavior agreement | [`behavior`] | closed loop: the share of ticks on which the two Pepper robots are within 0.25 m, 30° heading, 30° gaze and 0.25 m hand; reproduced at ≥ 90 % |
//! | command agreement | [`behavior`] | closed loop: per resource, the share of ticks with the same command or one that moves the robot identically |
//!
//! The sweep ([`Sweep`]) is 0.005 m fine. Over which range: the
//! demonstrated one ([`Sweep::over`] the report's `d_range`) when the
//! learned script comes from a demonstration, since nothing outside it
//! could be learned; the corridor's whole range, 6.0 → 0.0 m
//! ([`Sweep::default`]), when no demonstration is at hand (`codegen score`
//! without `--range`).
//!
//! **Strategy reproduced** means the behavior is reproduced in every
//! closed-loop run (behavior level, not command level).

pub mod behavior;
pub mod boundary;
pub mod open_loop;
pub mod structure;
pub mod sweep;

use playful::Program;
use serde::{Deserialize, Serialize};

pub use behavior::{
    closed_loop, compare_runs, BehaviorChecks, BehaviorThresholds, ClosedLoop, Scenario,
    SCRIPTED_SECONDS,
};
pub use boundary::BoundaryError;
pub use open_loop::ResourceAgreement;
pub use structure::{Association, BranchUse, Structure};
pub use sweep::{Named, Sweep};

use crate::error::ConfigError;
use crate::scenario::ScenarioError;

/// Errors of the fidelity measures.
#[derive(Debug, thiserror::Error)]
pub enum FidelityError {
    /// A script's library has no feature `d`.
    #[error("the library of the {0} script has no feature `d`, which the fidelity sweep varies")]
    NoFeatureD(&'static str),
    /// The sweep is not a finite range with a positive step.
    #[error(
        "invalid sweep {from} -> {to} by {step}: expected finite values, a step > 0 and at most {} samples",
        sweep::MAX_SAMPLES
    )]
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

impl From<ConfigError> for FidelityError {
    fn from(e: ConfigError) -> Self {
        FidelityError::Scenario(ScenarioError::Config(e))
    }
}

/// The open-loop measures: structure, boundaries, per-resource agreement
/// over one sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OpenLoop {
    /// The structures compared.
    #[serde(flatten)]
    pub structure: Structure,
    /// The sweep the boundaries and the agreement were measured over.
    pub sweep: Sweep,
    /// Largest boundary error over the shared associations (none shared:
    /// `None`).
    pub max_boundary_error_m: Option<f64>,
    /// Per shared association.
    pub boundaries: Vec<BoundaryError>,
    /// Per truth resource.
    pub open_loop: Vec<ResourceAgreement>,
}

impl OpenLoop {
    /// The lowest per-resource open-loop agreement.
    pub fn worst_agreement(&self) -> f64 {
        open_loop::worst(&self.open_loop)
    }
}

/// Every open-loop measure of `learned` against `truth` over `sweep`.
pub fn open_loop(
    learned: &Program,
    truth: &Program,
    sweep: &Sweep,
) -> Result<OpenLoop, FidelityError> {
    let ls = sweep::commands_on_d(learned, sweep, "learned")?;
    let ts = sweep::commands_on_d(truth, sweep, "truth")?;
    let (lres, tres) = (sweep::resource_names(learned), sweep::resource_names(truth));
    let (la, ta) = (
        structure::associations(learned),
        structure::associations(truth),
    );
    let boundaries =
        boundary::boundary_errors(la.intersection(&ta), (&ls, &lres), (&ts, &tres), sweep);
    Ok(OpenLoop {
        structure: structure::structure(learned, truth),
        sweep: *sweep,
        max_boundary_error_m: boundaries.iter().map(|b| b.error_m).reduce(f64::max),
        boundaries,
        open_loop: open_loop::open_loop((&ls, &lres), (&ts, &tres)),
    })
}

/// Every measure: open loop over `sweep`, closed loop in each (scenario,
/// seed) run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fidelity {
    /// Structure, boundaries and open-loop agreement.
    #[serde(flatten)]
    pub open: OpenLoop,
    /// One entry per closed-loop run.
    pub closed_loop: Vec<ClosedLoop>,
    /// Mean behavior agreement over the runs (1 without runs).
    pub behavior_agreement: f64,
    /// The behavior is reproduced in every run.
    pub behavior_reproduced: bool,
    /// Behavior level: the same as `behavior_reproduced`.
    pub strategy_reproduced: bool,
}

/// [`open_loop()`] over `sweep` and [`closed_loop`] in every run of `runs`.
pub fn fidelity(
    learned: &Program,
    truth: &Program,
    sweep: &Sweep,
    runs: &[(Scenario, u64)],
    thresholds: &BehaviorThresholds,
) -> Result<Fidelity, FidelityError> {
    let open = open_loop(learned, truth, sweep)?;
    let closed_loop = runs
        .iter()
        .map(|(s, seed)| closed_loop(learned, truth, s, *seed, thresholds))
        .collect::<Result<Vec<_>, _>>()?;
    let behavior_agreement = if closed_loop.is_empty() {
        1.0
    } else {
        closed_loop
            .iter()
            .map(|c| c.behavior_agreement)
            .sum::<f64>()
            / closed_loop.len() as f64
    };
    let behavior_reproduced = closed_loop.iter().all(|c| c.behavior_reproduced);
    Ok(Fidelity {
        open,
        closed_loop,
        behavior_agreement,
        behavior_reproduced,
        strategy_reproduced: behavior_reproduced,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::visitor::Behavior;
    use playful::{compile_str, Library};

    fn program(text: &str) -> Program {
        compile_str("t", text, &Library::pepper()).unwrap()
    }

    fn runs() -> Vec<(Scenario, u64)> {
        Scenario::scripted().into_iter().map(|s| (s, 1)).collect()
    }

    #[test]
    fn a_script_reproduces_itself() {
        let p = program(
            "targeting visitor: turn_toward\ntargeting visitor: go_toward, whenever d in [3.0, 4.5]\ntargeting stand: go_toward, whenever d < 3.0\nwaving, whenever d > 3.5\n",
        );
        let f = fidelity(&p, &p, &Sweep::default(), &runs(), &Default::default()).unwrap();
        assert!(f.open.structure.structure_match);
        assert_eq!(f.open.max_boundary_error_m, Some(0.0));
        assert!(f.open.open_loop.iter().all(|r| r.agreement == 1.0));
        assert_eq!(f.closed_loop.len(), 3);
        for c in &f.closed_loop {
            assert_eq!(c.behavior_agreement, 1.0);
            assert_eq!(c.command_agreement, 1.0);
            assert_eq!(c.max_distance_m, 0.0);
            assert!(c.behavior_reproduced);
            assert_eq!(c.ticks, 4001);
        }
        assert!(f.strategy_reproduced);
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
        assert!(!open.structure.structure_match);
        assert_eq!(
            open.structure.missing_associations,
            vec!["wheels_translation: go_toward visitor"]
        );
        let rot = &open.open_loop[0];
        assert_eq!(
            (rot.resource.as_str(), rot.agreement),
            ("wheels_rotation", 1.0)
        );
        let tr = &open.open_loop[1];
        // Same below 3.0 (601 samples of 1201), different above.
        assert!(tr.agreement < 0.6 && tr.agreement > 0.4, "{tr:?}");
        let c = closed_loop(
            &other,
            &truth,
            &Scenario::Scripted(Behavior::Approach),
            1,
            &Default::default(),
        )
        .unwrap();
        assert!(!c.behavior_reproduced, "{c:?}");
        assert!(c.checks.position < 0.9 && c.checks.hand < 1.0, "{c:?}");
        assert!(c.max_distance_m >= c.mean_distance_m && c.mean_distance_m > 0.0);
        assert_eq!(c.commands[0].agreement, 1.0);
        assert!(c.commands[3].agreement < 1.0);
    }

    #[test]
    fn moving_alike_is_not_held_against_a_script() {
        // The truth stops; the learned script goes toward the intercept,
        // which the robot starting beside the stand reaches within seconds
        // and then stands at, and whose stop commands go_stop.
        let truth = program(
            "targeting intercept: go_toward, whenever d > 3.0\ngo_stop, whenever d < 3.0\n",
        );
        let learned = program("targeting intercept: go_toward\n");
        let c = closed_loop(
            &learned,
            &truth,
            &Scenario::Scripted(Behavior::Approach),
            1,
            &Default::default(),
        )
        .unwrap();
        assert!(c.commands[1].agreement > 0.99, "{c:?}");
        assert!(c.behavior_reproduced);
        // A robot that faces the wrong way still fails: the truth turns
        // toward the visitor, the learned one toward the stand.
        let truth = program("targeting visitor: turn_toward\n");
        let learned = program("targeting stand: turn_toward\n");
        let c = closed_loop(
            &learned,
            &truth,
            &Scenario::Scripted(Behavior::PassBy),
            1,
            &Default::default(),
        )
        .unwrap();
        assert!(!c.behavior_reproduced && c.checks.heading < 0.5, "{c:?}");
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
            Err(FidelityError::BadSweep { .. })
        ));
        let q = program("arm_freeze\n");
        let strict = BehaviorThresholds {
            hand_m: 0.0,
            ..Default::default()
        };
        let c = closed_loop(&q, &p, &Scenario::Scripted(Behavior::PassBy), 2, &strict).unwrap();
        assert!(c.commands[3].agreement < 0.01);
        assert!(!c.behavior_reproduced);
        let lax = BehaviorThresholds {
            hand_m: 10.0,
            ..Default::default()
        };
        let c = closed_loop(&q, &p, &Scenario::Scripted(Behavior::PassBy), 2, &lax).unwrap();
        assert!(c.behavior_reproduced);
    }
}
