//! Errors of the HMM decoders: malformed model or observation inputs.

/// Invalid input to an HMM decoder.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HmmError {
    /// The model has no states.
    #[error("the model has no states (K = 0)")]
    NoStates,
    /// There are no observations to decode.
    #[error("there are no observations to decode (T = 0)")]
    NoObservations,
    /// An input has the wrong length.
    #[error("{what} has {found} values, expected {expected}")]
    DimensionMismatch {
        /// Which input.
        what: &'static str,
        /// The length required.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// A log-probability is NaN or +infinity (−infinity, i.e. probability 0, is allowed).
    #[error("{what}[{index}] = {value} is not a valid log-probability (NaN or +inf)")]
    InvalidLogProb {
        /// Which input.
        what: &'static str,
        /// Flat index of the value.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A probability is negative, NaN or infinite.
    #[error("{what}[{index}] = {value} is not a probability")]
    InvalidProb {
        /// Which input.
        what: &'static str,
        /// Flat index of the value.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A row of a transition matrix does not sum to 1.
    #[error("transition matrix row {row} sums to {sum}, expected 1 (tolerance 1e-6)")]
    NotNormalised {
        /// The row (source state).
        row: usize,
        /// Its sum.
        sum: f64,
    },
    /// The `stay` probability of sticky transitions is outside [0, 1].
    #[error("sticky transitions need 0 <= stay <= 1, got {0}")]
    InvalidStay(f64),
    /// More states than the backpointer type can index.
    #[error("{0} states are more than this decoder supports (at most 2^32)")]
    TooManyStates(usize),
    /// The dimensions overflow `usize`.
    #[error("T × K = {t} × {k} overflows")]
    TooLarge {
        /// Number of observations.
        t: usize,
        /// Number of states.
        k: usize,
    },
    /// `viterbi_structured` was given dense transitions.
    #[error("viterbi_structured needs Uniform or Sticky transitions; use viterbi_dense for a dense matrix")]
    NotStructured,
}
