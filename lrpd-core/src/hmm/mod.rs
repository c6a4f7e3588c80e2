//! Log-space Viterbi decoding of hidden Markov models (the paper's
//! target-primitive activation detection, section "Target-primitive
//! Activation Detection").
//!
//! Owns the HMM inputs ([`Emissions`], [`Transitions`], [`DenseTransitions`]),
//! the O(T·K) [`viterbi_structured`] decoder for uniform and sticky
//! transitions (and [`StreamingViterbi`], the same fed block by block), the general O(T·K²) [`viterbi_dense`] decoder, and the
//! dispatching [`viterbi`]. All decoders break ties towards the lowest state
//! index and agree exactly with each other.

mod dense;
mod error;
mod model;
mod stream;
mod structured;

pub use dense::viterbi_dense;
pub use error::HmmError;
pub use model::{DenseTransitions, Emissions, Transitions, ViterbiPath, MAX_STATES};
pub use stream::StreamingViterbi;
pub use structured::viterbi_structured;

/// Decodes with the best decoder for the transition model: structured
/// (O(T·K)) for [`Transitions::Uniform`] and [`Transitions::Sticky`], dense
/// (O(T·K²)) for [`Transitions::Dense`].
pub fn viterbi(
    log_pi: &[f64],
    emissions: &Emissions,
    transitions: &Transitions,
) -> Result<ViterbiPath, HmmError> {
    match transitions {
        Transitions::Dense(dense) => viterbi_dense(log_pi, emissions, dense),
        _ => viterbi_structured(log_pi, emissions, transitions),
    }
}
