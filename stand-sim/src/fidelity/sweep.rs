//! The sweep of `d`: which values the open-loop measures sample, and what a
//! script commands on each resource at each of them (the reference
//! interpreter ticked once per value, in sweep order).

use playful::Program;
use playful::{Interpreter, SimpleWorld};
use serde::{Deserialize, Serialize};

use super::FidelityError;

/// Most samples one sweep may have.
pub const MAX_SAMPLES: usize = 10_000_000;

/// The sampled range of `d`: from `from` to `to` (either direction) by `step`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sweep {
    /// First value, m.
    pub from: f64,
    /// Last value, m.
    pub to: f64,
    /// Step, m (> 0).
    pub step: f64,
}

/// The step of every fidelity sweep, m.
pub const STEP: f64 = 0.005;

impl Default for Sweep {
    /// 6.0 → 0.0 m by 0.005 m (1201 samples): the corridor's whole range,
    /// downward as a visitor approaches.
    fn default() -> Self {
        Sweep {
            from: 6.0,
            to: 0.0,
            step: STEP,
        }
    }
}

impl Sweep {
    /// The demonstrated range `[lo, hi]`, downward by [`STEP`]: what a
    /// demonstration could show. Falls back to the default sweep when the
    /// range is not finite or empty.
    pub fn over(lo: f64, hi: f64) -> Sweep {
        if lo.is_finite() && hi.is_finite() && hi > lo {
            Sweep {
                from: hi,
                to: lo,
                step: STEP,
            }
        } else {
            Sweep::default()
        }
    }

    /// Checks that the ends are finite, the step positive and the sample
    /// count at most [`MAX_SAMPLES`].
    pub fn validate(&self) -> Result<(), FidelityError> {
        let Sweep { from, to, step } = *self;
        let bad = || FidelityError::BadSweep { from, to, step };
        if !(from.is_finite() && to.is_finite() && step.is_finite() && step > 0.0) {
            return Err(bad());
        }
        if (to - from).abs() / step >= MAX_SAMPLES as f64 {
            return Err(bad());
        }
        Ok(())
    }

    /// Length of the swept range, m.
    pub fn span(&self) -> f64 {
        (self.to - self.from).abs()
    }

    /// The sampled values, rounded to 1e-9 so that printed values are exact
    /// (empty for an invalid sweep).
    pub fn values(&self) -> Vec<f64> {
        if self.validate().is_err() {
            return Vec::new();
        }
        let Sweep { from, to, step } = *self;
        let n = ((to - from).abs() / step + 1e-6).floor() as usize;
        let sign = if to < from { -1.0 } else { 1.0 };
        (0..=n)
            .map(|i| ((from + sign * step * i as f64) * 1e9).round() / 1e9)
            .collect()
    }
}

/// A command by names: primitive and target (`""` when untargeted); `None`
/// when the resource is free.
pub type Named = Option<(String, String)>;

/// The resources of `program`'s library, by name, in library order.
pub fn resource_names(program: &Program) -> Vec<String> {
    program
        .library
        .resources
        .iter()
        .map(|r| r.name.clone())
        .collect()
}

/// Ticks `program` over `values` of feature `feature` (every other feature
/// NaN, every evaluation false); per sample, the command of each resource
/// (library order) by names. The same host tracer as `codegen trace`
/// ([`playful::trace::Recorder`]).
pub fn commands(program: &Program, feature: usize, values: &[f64]) -> Vec<Vec<Named>> {
    recording(program, feature, values, &[]).commands_named(program)
}

/// Ticks `program` over `values` of feature `feature` (every other feature
/// NaN, every evaluation false but those in `truths`) with the host
/// recorder, which keeps every tick's features, activations and winners.
pub fn recording(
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

/// [`commands`] over `sweep` on the feature `d`; fails when the library has
/// no `d` (`role` names the script in the error).
pub fn commands_on_d(
    program: &Program,
    sweep: &Sweep,
    role: &'static str,
) -> Result<Vec<Vec<Named>>, FidelityError> {
    sweep.validate()?;
    let d = program
        .library
        .feature("d")
        .ok_or(FidelityError::NoFeatureD(role))?;
    Ok(commands(program, d, &sweep.values()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_run_in_either_direction_and_bad_sweeps_are_refused() {
        let down = Sweep {
            from: 1.0,
            to: 0.0,
            step: 0.25,
        };
        assert_eq!(down.values(), vec![1.0, 0.75, 0.5, 0.25, 0.0]);
        let up = Sweep {
            from: 0.0,
            to: 0.5,
            step: 0.25,
        };
        assert_eq!(up.values(), vec![0.0, 0.25, 0.5]);
        assert_eq!(Sweep::default().values().len(), 1201);
        for bad in [
            Sweep { step: 0.0, ..down },
            Sweep {
                from: f64::NAN,
                ..down
            },
            Sweep {
                step: 1e-12,
                ..down
            },
        ] {
            assert!(bad.validate().is_err(), "{bad:?}");
            assert!(bad.values().is_empty());
        }
        assert_eq!(Sweep::over(0.5, 4.0).from, 4.0);
        assert_eq!(Sweep::over(4.0, 0.5), Sweep::default());
    }
}
