//! Target-primitive activation detection (Algorithm LRPD, lines 3 and 5):
//! per resource, an HMM whose states are that resource's associations, with
//! the inverse models' Gaussian emissions, decoded by Viterbi.
//!
//! **Transitions.** The paper uses a uniform matrix. We default to a sticky
//! one (self-transition probability [`DEFAULT_STAY`]): on simulated
//! demonstrations with ground truth it recovers the labels better, because
//! a person keeps doing what they do for many frames at 100 Hz (measured by
//! the `activation_accuracy_uniform_vs_sticky` test, which asserts it and
//! prints both figures).

use crate::features::FrameFeatures;
use crate::hmm::{viterbi_structured, Emissions, Transitions};
use crate::inverse::{log_emission, Association, InverseParams, Primitive};
use playful::Library;

/// The default self-transition probability of the sticky HMM.
pub const DEFAULT_STAY: f64 = 0.998;

/// One resource's associations (the HMM states) and its decoded activations.
#[derive(Debug, Clone, PartialEq)]
pub struct ResourceActivations {
    /// The resource's index in the library.
    pub resource: usize,
    /// The states: (motor index in the library, association).
    pub states: Vec<(usize, Association)>,
    /// The decoded state per frame; `states.len()` is the idle state.
    pub path: Vec<usize>,
    /// The path's log-probability.
    pub log_prob: f64,
}

/// Errors of the detection step.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ActivationError {
    /// The library has a primitive no inverse model exists for.
    #[error(
        "no inverse model for primitive `{0}` (the learner knows the Pepper library's primitives)"
    )]
    NoInverseModel(String),
    /// The library has a target the demonstration does not record.
    #[error(
        "the demonstration does not record target `{0}` (it records visitor, stand and intercept)"
    )]
    UnknownTarget(String),
    /// The decoder failed.
    #[error("decoding failed: {0}")]
    Decode(String),
}

/// The associations of every resource of `library`, with their motor index.
pub fn associations(library: &Library) -> Result<Vec<Vec<(usize, Association)>>, ActivationError> {
    let mut targets = Vec::new();
    for t in &library.targets {
        match crate::features::TARGETS.iter().position(|n| *n == t.name) {
            Some(i) => targets.push(i),
            None => return Err(ActivationError::UnknownTarget(t.name.clone())),
        }
    }
    let mut out = vec![Vec::new(); library.resources.len()];
    for (mi, m) in library.motors.iter().enumerate() {
        let prim = Primitive::from_name(&m.name)
            .ok_or_else(|| ActivationError::NoInverseModel(m.name.clone()))?;
        if m.targeted {
            for (li, &t) in targets.iter().enumerate() {
                let _ = li;
                out[m.resource].push((
                    mi,
                    Association {
                        primitive: prim,
                        target: Some(t),
                    },
                ));
            }
        } else {
            out[m.resource].push((
                mi,
                Association {
                    primitive: prim,
                    target: None,
                },
            ));
        }
    }
    Ok(out)
}

/// Decodes every resource's activations.
pub fn detect(
    features: &[FrameFeatures],
    library: &Library,
    params: &InverseParams,
    transitions: &Transitions,
) -> Result<Vec<ResourceActivations>, ActivationError> {
    let assoc = associations(library)?;
    let mut out = Vec::new();
    for (r, states) in assoc.into_iter().enumerate() {
        if states.is_empty() {
            continue;
        }
        // The associations, then the idle state.
        let k = states.len() + 1;
        let idle = -0.5 * params.idle_residual * params.idle_residual;
        let mut data = Vec::with_capacity(features.len() * k);
        for f in features {
            for (_, a) in &states {
                data.push(log_emission(*a, f, params));
            }
            data.push(idle);
        }
        let em = Emissions::new(features.len(), k, data)
            .map_err(|e| ActivationError::Decode(e.to_string()))?;
        let log_pi = vec![-(k as f64).ln(); k];
        let path = viterbi_structured(&log_pi, &em, transitions)
            .map_err(|e| ActivationError::Decode(e.to_string()))?;
        out.push(ResourceActivations {
            resource: r,
            states,
            path: path.states,
            log_prob: path.log_prob,
        });
    }
    Ok(out)
}
