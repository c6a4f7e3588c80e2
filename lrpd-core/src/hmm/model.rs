//! HMM inputs and outputs: emission matrices, transition models and decoded paths.
//!
//! Conventions: `K` states, `T` observations, everything in natural-log
//! space. Transition `(i, j)` is the probability of moving *from* state `i`
//! at time `t` *to* state `j` at time `t + 1` (rows are sources).

use super::error::HmmError;

/// Largest number of states any decoder accepts (backpointers are `u32`).
pub const MAX_STATES: usize = u32::MAX as usize;

/// Checks a slice of log-probabilities: no NaN and no +∞.
pub(crate) fn check_log_probs(what: &'static str, values: &[f64]) -> Result<(), HmmError> {
    // The common case, all valid, in one branch-free pass (NaN and +∞ are
    // exactly the values not below +∞).
    if values.iter().fold(true, |ok, v| ok & (*v < f64::INFINITY)) {
        return Ok(());
    }
    match values
        .iter()
        .position(|v| v.is_nan() || *v == f64::INFINITY)
    {
        Some(index) => Err(HmmError::InvalidLogProb {
            what,
            index,
            value: values.get(index).copied().unwrap_or(f64::NAN),
        }),
        None => Ok(()),
    }
}

/// Log-emission probabilities `log p(o_t | state j)`, a `T × K` row-major matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct Emissions {
    k: usize,
    t: usize,
    data: Vec<f64>,
}

impl Emissions {
    /// Wraps `data` (`t * k` values, row `t` holding the K states' log-likelihoods).
    ///
    /// Fails when the length does not match, `k == 0`, or a value is NaN or
    /// +∞ (−∞, an impossible observation, is allowed). `t == 0` is accepted
    /// here but rejected by the decoders.
    pub fn new(t: usize, k: usize, data: Vec<f64>) -> Result<Self, HmmError> {
        if k == 0 {
            return Err(HmmError::NoStates);
        }
        let expected = t.checked_mul(k).ok_or(HmmError::TooLarge { t, k })?;
        if data.len() != expected {
            return Err(HmmError::DimensionMismatch {
                what: "emissions",
                expected,
                found: data.len(),
            });
        }
        check_log_probs("emissions", &data)?;
        Ok(Self { k, t, data })
    }

    /// Wraps `data` that its builder made finite by construction (the
    /// learner's emission tables: non-finite residuals are already mapped
    /// to a large finite penalty), skipping the scan of every value that
    /// [`Emissions::new`] makes — on an hour of demonstration that scan
    /// alone reads 60 MB. The shape is still checked; a stray NaN would only
    /// make the decoded path meaningless, never unsafe.
    pub(crate) fn from_finite(t: usize, k: usize, data: Vec<f64>) -> Result<Self, HmmError> {
        if k == 0 {
            return Err(HmmError::NoStates);
        }
        let expected = t.checked_mul(k).ok_or(HmmError::TooLarge { t, k })?;
        if data.len() != expected {
            return Err(HmmError::DimensionMismatch {
                what: "emissions",
                expected,
                found: data.len(),
            });
        }
        debug_assert!(check_log_probs("emissions", &data).is_ok());
        Ok(Self { k, t, data })
    }

    /// Builds from one row per observation (all rows of equal length `K`).
    pub fn from_rows(rows: &[Vec<f64>]) -> Result<Self, HmmError> {
        let k = rows.first().map_or(0, Vec::len);
        let mut data = Vec::with_capacity(rows.len().saturating_mul(k));
        for row in rows {
            if row.len() != k {
                return Err(HmmError::DimensionMismatch {
                    what: "emission row",
                    expected: k,
                    found: row.len(),
                });
            }
            data.extend_from_slice(row);
        }
        Self::new(rows.len(), k, data)
    }

    /// Number of states K.
    pub fn k(&self) -> usize {
        self.k
    }

    /// Number of observations T.
    pub fn t(&self) -> usize {
        self.t
    }

    /// The row of time `t`, if `t < T`.
    pub fn row(&self, t: usize) -> Option<&[f64]> {
        let start = t.checked_mul(self.k)?;
        self.data.get(start..start.checked_add(self.k)?)
    }

    /// All values, row-major.
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }
}

/// A dense `K × K` transition matrix, stored in log space both row-major
/// (`log a[i][j]` at `i * K + j`) and transposed (at `j * K + i`).
#[derive(Debug, Clone, PartialEq)]
pub struct DenseTransitions {
    k: usize,
    log: Vec<f64>,
    log_transposed: Vec<f64>,
}

impl DenseTransitions {
    /// From linear probabilities, row-major: `probs[i * k + j] = P(j at t+1 | i at t)`.
    ///
    /// Every value must be a finite non-negative number and every row must
    /// sum to 1 within 1e-6. Zeros become −∞ in log space.
    pub fn from_probs(k: usize, probs: &[f64]) -> Result<Self, HmmError> {
        Self::check_shape(k, probs.len())?;
        if let Some(index) = probs.iter().position(|p| !(p.is_finite() && *p >= 0.0)) {
            return Err(HmmError::InvalidProb {
                what: "transitions",
                index,
                value: probs.get(index).copied().unwrap_or(f64::NAN),
            });
        }
        for (row, values) in probs.chunks_exact(k).enumerate() {
            let sum: f64 = values.iter().sum();
            if (sum - 1.0).abs() > 1e-6 {
                return Err(HmmError::NotNormalised { row, sum });
            }
        }
        Ok(Self::from_valid_log(
            k,
            probs.iter().map(|p| p.ln()).collect(),
        ))
    }

    /// From log-probabilities, row-major: `log[i * k + j] = ln P(j at t+1 | i at t)`.
    ///
    /// Values must not be NaN or +∞ (−∞ is allowed). Rows are taken as they
    /// are: they need not be normalised (any additive log-scores work).
    pub fn from_log(k: usize, log: &[f64]) -> Result<Self, HmmError> {
        Self::check_shape(k, log.len())?;
        check_log_probs("transitions", log)?;
        Ok(Self::from_valid_log(k, log.to_vec()))
    }

    fn check_shape(k: usize, len: usize) -> Result<usize, HmmError> {
        if k == 0 {
            return Err(HmmError::NoStates);
        }
        if k > MAX_STATES {
            return Err(HmmError::TooManyStates(k));
        }
        let expected = k.checked_mul(k).ok_or(HmmError::TooLarge { t: k, k })?;
        if len != expected {
            return Err(HmmError::DimensionMismatch {
                what: "transitions",
                expected,
                found: len,
            });
        }
        Ok(expected)
    }

    fn from_valid_log(k: usize, log: Vec<f64>) -> Self {
        let mut log_transposed = vec![0.0; log.len()];
        for (i, row) in log.chunks_exact(k).enumerate() {
            for (j, &v) in row.iter().enumerate() {
                if let Some(slot) = log_transposed.get_mut(j * k + i) {
                    *slot = v;
                }
            }
        }
        Self {
            k,
            log,
            log_transposed,
        }
    }

    /// Number of states K.
    pub fn k(&self) -> usize {
        self.k
    }

    /// `ln P(j at t+1 | i at t)`, or `None` outside the matrix.
    pub fn log_prob(&self, i: usize, j: usize) -> Option<f64> {
        if i >= self.k || j >= self.k {
            return None;
        }
        self.log.get(i * self.k + j).copied()
    }

    /// The log matrix, row-major (rows are source states).
    pub fn log_matrix(&self) -> &[f64] {
        &self.log
    }

    /// The transposed log matrix: row `j` holds `ln P(j | i)` for every source `i`.
    pub fn log_matrix_transposed(&self) -> &[f64] {
        &self.log_transposed
    }
}

/// A transition model.
#[derive(Debug, Clone, PartialEq)]
pub enum Transitions {
    /// Every transition has probability 1/K (the paper's choice).
    Uniform,
    /// Self-transition probability `stay`; the remaining `1 - stay` is spread
    /// uniformly over the other K − 1 states. With K = 1 the only transition
    /// has probability 1 whatever `stay` is.
    Sticky {
        /// Probability of staying in the same state, in [0, 1].
        stay: f64,
    },
    /// An arbitrary matrix (see [`DenseTransitions`]; stored in log space).
    Dense(DenseTransitions),
}

/// The two distinct log-probabilities of a structured model with `k` states:
/// `(self, other)`.
pub(crate) fn structured_log_probs(
    transitions: &Transitions,
    k: usize,
) -> Result<(f64, f64), HmmError> {
    let kf = k as f64;
    match transitions {
        Transitions::Uniform => {
            let l = -kf.ln();
            Ok((l, l))
        }
        Transitions::Sticky { stay } => {
            if !(0.0..=1.0).contains(stay) {
                return Err(HmmError::InvalidStay(*stay));
            }
            if k == 1 {
                return Ok((0.0, f64::NEG_INFINITY));
            }
            Ok((stay.ln(), ((1.0 - stay) / (kf - 1.0)).ln()))
        }
        Transitions::Dense(_) => Err(HmmError::NotStructured),
    }
}

impl Transitions {
    /// The equivalent dense matrix for `k` states (the same log values the
    /// structured decoder uses, so both decoders agree exactly).
    pub fn to_dense(&self, k: usize) -> Result<DenseTransitions, HmmError> {
        if let Transitions::Dense(d) = self {
            if d.k() != k {
                return Err(HmmError::DimensionMismatch {
                    what: "transitions",
                    expected: k.saturating_mul(k),
                    found: d.k().saturating_mul(d.k()),
                });
            }
            return Ok(d.clone());
        }
        DenseTransitions::check_shape(k, k.checked_mul(k).unwrap_or(0))?;
        let (stay, other) = structured_log_probs(self, k)?;
        let log = (0..k * k)
            .map(|x| if x / k == x % k { stay } else { other })
            .collect();
        Ok(DenseTransitions::from_valid_log(k, log))
    }
}

/// A decoded state sequence.
#[derive(Debug, Clone, PartialEq)]
pub struct ViterbiPath {
    /// The most likely state at each time step (length T).
    pub states: Vec<usize>,
    /// Its joint log-probability `ln p(states, observations)`; −∞ when every
    /// path is impossible (the path is then the all-ties path: state 0 wherever
    /// nothing distinguishes the states).
    pub log_prob: f64,
}

/// Common checks of the decoders: `T > 0`, `K` consistent, valid `log_pi`.
pub(crate) fn check_inputs(log_pi: &[f64], emissions: &Emissions) -> Result<(), HmmError> {
    if emissions.k() == 0 {
        return Err(HmmError::NoStates);
    }
    if emissions.k() > MAX_STATES {
        return Err(HmmError::TooManyStates(emissions.k()));
    }
    if emissions.t() == 0 {
        return Err(HmmError::NoObservations);
    }
    if log_pi.len() != emissions.k() {
        return Err(HmmError::DimensionMismatch {
            what: "log_pi",
            expected: emissions.k(),
            found: log_pi.len(),
        });
    }
    check_log_probs("log_pi", log_pi)
}
