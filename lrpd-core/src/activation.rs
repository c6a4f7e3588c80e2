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
use crate::inverse::{log_emissions_into, Association, InverseParams, Primitive};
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
            for &t in &targets {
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

/// Decodes every resource's activations from precomputed features.
pub fn detect(
    features: &[FrameFeatures],
    library: &Library,
    params: &InverseParams,
    transitions: &Transitions,
    merge: &SegmentMerge,
) -> Result<Vec<ResourceActivations>, ActivationError> {
    let mut tables = EmissionTables::new(library, params, features.len())?;
    tables.push(features, params);
    tables.decode(transitions, merge)
}

/// Frames per block when a demonstration is processed block by block.
pub const BLOCK_FRAMES: usize = 4096;

/// What [`detect_demo`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct Detected {
    /// Per resource.
    pub activations: Vec<ResourceActivations>,
    /// Each frame's time, s.
    pub t: Vec<f64>,
    /// Each frame's `d`, m.
    pub d: Vec<f64>,
}

/// Decodes every resource's activations of a demonstration, computing its
/// features block by block ([`BLOCK_FRAMES`]) so that memory holds the
/// emissions, not every frame's features.
pub fn detect_demo(
    demo: &crate::demo::Demonstration,
    library: &Library,
    params: &InverseParams,
    transitions: &Transitions,
    merge: &SegmentMerge,
) -> Result<Detected, ActivationError> {
    let n = demo.frames.len();
    let mut ts = Vec::with_capacity(n);
    let mut ds = Vec::with_capacity(n);
    let mut tables = EmissionTables::new(library, params, n)?;
    let mut block = Vec::with_capacity(BLOCK_FRAMES);
    let mut scratch = crate::features::FeatureScratch::default();
    for start in (0..n).step_by(BLOCK_FRAMES) {
        crate::features::compute_range_into(
            demo,
            start,
            start + BLOCK_FRAMES,
            &mut block,
            &mut scratch,
        );
        ts.extend(block.iter().map(|f| f.t));
        ds.extend(block.iter().map(|f| f.d));
        tables.push(&block, params);
    }
    Ok(Detected {
        activations: tables.decode(transitions, merge)?,
        t: ts,
        d: ds,
    })
}

/// Every resource's emission matrix (T × K, its associations then the idle
/// state), filled block by block, then decoded.
struct EmissionTables {
    assoc: Vec<Vec<(usize, Association)>>,
    idle: f64,
    data: Vec<Vec<f64>>,
    n: usize,
}

impl EmissionTables {
    /// Empty tables for `n` frames.
    fn new(library: &Library, params: &InverseParams, n: usize) -> Result<Self, ActivationError> {
        let assoc = associations(library)?;
        let idle = -0.5 * params.idle_residual * params.idle_residual;
        if !idle.is_finite() {
            return Err(ActivationError::Decode(format!(
                "the idle residual must be finite, found {}",
                params.idle_residual
            )));
        }
        let data = assoc
            .iter()
            .map(|states| {
                if states.is_empty() {
                    Vec::new()
                } else {
                    Vec::with_capacity(n * (states.len() + 1))
                }
            })
            .collect();
        Ok(Self {
            assoc,
            idle,
            data,
            n,
        })
    }

    /// Appends the rows of `block`: one association (column) at a time, so
    /// the primitive's inverse model is chosen once per column, not per cell.
    fn push(&mut self, block: &[FrameFeatures], params: &InverseParams) {
        for (states, d) in self.assoc.iter().zip(&mut self.data) {
            if states.is_empty() {
                continue;
            }
            let k = states.len() + 1;
            let base = d.len();
            d.resize(base + block.len() * k, self.idle);
            let rows = d.get_mut(base..).unwrap_or_default();
            for (j, (_, a)) in states.iter().enumerate() {
                let column = rows.chunks_exact_mut(k).filter_map(|row| row.get_mut(j));
                log_emissions_into(*a, block, params, column);
            }
        }
    }

    /// Decodes each resource and cleans its path up.
    fn decode(
        self,
        transitions: &Transitions,
        merge: &SegmentMerge,
    ) -> Result<Vec<ResourceActivations>, ActivationError> {
        let n = self.n;
        let mut out = Vec::new();
        for (r, (states, data)) in self.assoc.into_iter().zip(self.data).enumerate() {
            if states.is_empty() {
                continue;
            }
            let k = states.len() + 1;
            let em = Emissions::from_finite(n, k, data)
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

/// Relabels short segments (see [`SegmentMerge`]) to their cheaper
/// neighbour until no short segment can be relabelled within the loss bound.
pub fn merge_short_segments(
    path: &mut [usize],
    log_b: &[f64],
    k: usize,
    min_frames: usize,
    max_loss: f64,
) {
    if path.is_empty() || k == 0 || min_frames == 0 {
        return;
    }
    // Segments as (start, end exclusive, label).
    let mut segs: Vec<(usize, usize, usize)> = Vec::new();
    let mut start = 0;
    for i in 1..=path.len() {
        if i == path.len() || path[i] != path[start] {
            segs.push((start, i, path[start]));
            start = i;
        }
    }
    let loss_of = |a: usize, b: usize, from: usize, to: usize| -> f64 {
        (a..b)
            .map(|t| {
                let row = t * k;
                log_b.get(row + from).copied().unwrap_or(0.0)
                    - log_b.get(row + to).copied().unwrap_or(0.0)
            })
            .sum::<f64>()
            / (b - a) as f64
    };
    // The cheapest relabelling of segment `si`, if within bounds.
    let candidate = |segs: &[(usize, usize, usize)], si: usize| -> Option<(f64, usize)> {
        let (a, b, label) = segs[si];
        if b - a >= min_frames {
            return None;
        }
        let mut best: Option<(f64, usize)> = None;
        let neighbours = [si.checked_sub(1), (si + 1 < segs.len()).then_some(si + 1)];
        for n in neighbours.into_iter().flatten() {
            let c = segs[n].2;
            let loss = loss_of(a, b, label, c);
            if loss <= max_loss && best.is_none_or(|(l, _)| loss < l) {
                best = Some((loss, c));
            }
        }
        best
    };
    // Passes from left to right: relabel each short segment that a
    // neighbour explains within the bound, fuse equal neighbours; stop when
    // a pass changes nothing. Each pass is linear in the number of frames.
    loop {
        let mut changed = false;
        let mut out: Vec<(usize, usize, usize)> = Vec::with_capacity(segs.len());
        let mut i = 0;
        while i < segs.len() {
            let mut seg = segs[i];
            // Neighbours as they are now: the fused one on the left.
            let view = [out.last().copied(), Some(seg), segs.get(i + 1).copied()];
            let window: Vec<(usize, usize, usize)> = view.iter().flatten().copied().collect();
            let at = usize::from(out.last().is_some());
            if let Some((_, label)) = candidate(&window, at) {
                seg.2 = label;
                changed = true;
            }
            match out.last_mut() {
                Some(last) if last.2 == seg.2 => last.1 = seg.1,
                _ => out.push(seg),
            }
            i += 1;
        }
        segs = out;
        if !changed {
            break;
        }
    }
    for (a, b, label) in segs {
        for s in &mut path[a..b] {
            *s = label;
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
