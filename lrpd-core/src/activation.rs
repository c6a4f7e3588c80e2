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
    merge: &SegmentMerge,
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
        let mut states_path = path.states;
        merge_short_segments(
            &mut states_path,
            em.as_slice(),
            k,
            merge.min_frames,
            merge.max_loss,
        );
        out.push(ResourceActivations {
            resource: r,
            states,
            path: states_path,
            log_prob: path.log_prob,
        });
    }
    Ok(out)
}

/// Clean-up of the decoded path: a short segment that a neighbouring
/// segment's association explains almost as well is given to that neighbour.
/// This removes target aliasing — the visitor walking past the intercept
/// point makes `turn_toward intercept` fit for a moment as well as
/// `turn_toward visitor` — without touching short segments the data
/// really single out (a brief wave costs many nats per frame to relabel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentMerge {
    /// Segments shorter than this many frames are candidates.
    pub min_frames: usize,
    /// Largest mean log-likelihood loss per frame, in nats, accepted to relabel.
    pub max_loss: f64,
}

/// Relabels short segments (see [`SegmentMerge`]) until nothing changes.
pub fn merge_short_segments(
    path: &mut [usize],
    log_b: &[f64],
    k: usize,
    min_frames: usize,
    max_loss: f64,
) {
    if path.is_empty() || k == 0 {
        return;
    }
    for _ in 0..path.len() {
        // Segments as (start, end exclusive).
        let mut segs: Vec<(usize, usize)> = Vec::new();
        let mut start = 0;
        for i in 1..=path.len() {
            if i == path.len() || path[i] != path[start] {
                segs.push((start, i));
                start = i;
            }
        }
        let mut best: Option<(f64, usize, usize)> = None; // (loss, segment, new label)
        for (si, &(a, b)) in segs.iter().enumerate() {
            if b - a >= min_frames {
                continue;
            }
            let label = path[a];
            let mut candidates = Vec::new();
            if si > 0 {
                candidates.push(path[segs[si - 1].0]);
            }
            if si + 1 < segs.len() {
                candidates.push(path[segs[si + 1].0]);
            }
            for c in candidates {
                let loss: f64 = (a..b)
                    .map(|t| {
                        let row = t * k;
                        log_b.get(row + label).copied().unwrap_or(0.0)
                            - log_b.get(row + c).copied().unwrap_or(0.0)
                    })
                    .sum::<f64>()
                    / (b - a) as f64;
                if loss <= max_loss && best.is_none_or(|(l, _, _)| loss < l) {
                    best = Some((loss, si, c));
                }
            }
        }
        match best {
            Some((_, si, c)) => {
                let (a, b) = segs[si];
                for s in &mut path[a..b] {
                    *s = c;
                }
            }
            None => return,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_aliased_segment_merges_but_a_distinct_one_stays() {
        // Two states; frames 10..14 slightly prefer state 1 (aliasing),
        // frames 30..34 strongly prefer it.
        let k = 2;
        let mut log_b = vec![0.0; 50 * k];
        let mut path = vec![0usize; 50];
        for t in 10..14 {
            log_b[t * k] = -0.2;
            path[t] = 1;
        }
        for t in 30..34 {
            log_b[t * k] = -8.0;
            path[t] = 1;
        }
        merge_short_segments(&mut path, &log_b, k, 10, 1.0);
        assert!(path[10..14].iter().all(|&s| s == 0));
        assert!(path[30..34].iter().all(|&s| s == 1));
    }
}
