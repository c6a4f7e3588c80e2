//! Viterbi fed block by block: [`StreamingViterbi`] takes the emission rows
//! of consecutive blocks of observations and keeps only the current scores
//! and the backpointers, so a long recording is decoded without its T × K
//! emission matrix ever being held in memory (an hour at 100 Hz with six
//! states is 17 MB of `f64` per resource).
//!
//! The result is exactly [`viterbi_structured`]'s on the concatenated rows:
//! for 3 ≤ K ≤ 8 the same register kernel runs the same steps; for other K
//! the rows are kept and handed to [`viterbi_structured`] at the end.

use super::error::HmmError;
use super::model::{check_log_probs, structured_log_probs, Emissions, Transitions, ViterbiPath};
use super::structured::{finish_packed, first_small, steps_small, viterbi_structured};

/// The largest K decoded in streaming (a step's K one-byte backpointers
/// in one `usize`); others are buffered.
const STREAM_MAX_K: usize = 8;

/// The largest K streamed on this target: as many as a `usize` has bytes.
const STREAM_MAX_K_HERE: usize = if usize::BITS as usize / 8 < STREAM_MAX_K {
    usize::BITS as usize / 8
} else {
    STREAM_MAX_K
};

/// A Viterbi decoder for [`Transitions::Uniform`] or [`Transitions::Sticky`]
/// fed one block of emission rows at a time.
#[derive(Debug, Clone)]
pub struct StreamingViterbi {
    k: usize,
    log_pi: Vec<f64>,
    transitions: Transitions,
    stay: f64,
    other: f64,
    t: usize,
    state: State,
}

#[derive(Debug, Clone)]
enum State {
    /// 3 ≤ K ≤ 8: the scores (first K used) and one byte per state and
    /// step, a step's bytes packed in one word (which the traceback turns
    /// into the path's state in place).
    Streaming {
        delta: [f64; STREAM_MAX_K],
        back: Vec<usize>,
    },
    /// Other K: the rows, decoded at the end.
    Buffered { rows: Vec<f64> },
}

impl StreamingViterbi {
    /// A decoder for `log_pi.len()` states; `expected_t` (a capacity hint)
    /// is how many observations will come.
    ///
    /// Fails for [`Transitions::Dense`], an empty or invalid `log_pi`, or a
    /// stay probability outside [0, 1].
    pub fn new(
        log_pi: &[f64],
        transitions: &Transitions,
        expected_t: usize,
    ) -> Result<Self, HmmError> {
        let k = log_pi.len();
        if k == 0 {
            return Err(HmmError::NoStates);
        }
        check_log_probs("log_pi", log_pi)?;
        let (stay, other) = structured_log_probs(transitions, k)?;
        let state = if (3..=STREAM_MAX_K_HERE).contains(&k) {
            State::Streaming {
                delta: [f64::NEG_INFINITY; STREAM_MAX_K],
                // One word more than the steps: the path's last state.
                back: Vec::with_capacity(expected_t),
            }
        } else {
            State::Buffered {
                rows: Vec::with_capacity(expected_t.saturating_mul(k)),
            }
        };
        Ok(Self {
            k,
            log_pi: log_pi.to_vec(),
            transitions: transitions.clone(),
            stay,
            other,
            t: 0,
            state,
        })
    }

    /// The number of states.
    pub fn k(&self) -> usize {
        self.k
    }

    /// Observations received so far.
    pub fn t(&self) -> usize {
        self.t
    }

    /// Feeds the next observations: `rows` holds whole rows of K
    /// log-likelihoods. Fails (and takes nothing) when the length is not a
    /// multiple of K or a value is NaN or +∞; `index` in the error counts
    /// from the start of `rows`.
    pub fn push(&mut self, rows: &[f64]) -> Result<(), HmmError> {
        self.push_checked(rows, true)
    }

    /// [`Self::push`] of rows the caller knows hold no NaN and no +∞ (the
    /// learner's emission rows: finite by construction), without the pass
    /// that checks them (still made in debug builds).
    pub(crate) fn push_finite(&mut self, rows: &[f64]) -> Result<(), HmmError> {
        debug_assert!(check_log_probs("emissions", rows).is_ok());
        self.push_checked(rows, false)
    }

    /// [`Self::push`], checking the values only with `check`.
    #[inline(always)]
    fn push_checked(&mut self, rows: &[f64], check: bool) -> Result<(), HmmError> {
        let k = self.k;
        if !rows.len().is_multiple_of(k) {
            return Err(HmmError::DimensionMismatch {
                what: "emission rows",
                expected: rows.len() / k * k + k,
                found: rows.len(),
            });
        }
        if check {
            check_log_probs("emissions", rows)?;
        }
        let (stay, other) = (self.stay, self.other);
        match &mut self.state {
            State::Buffered { rows: kept } => kept.extend_from_slice(rows),
            State::Streaming { delta, back } => {
                let mut chunks = rows.chunks_exact(k);
                if self.t == 0 {
                    if let Some(first) = chunks.next() {
                        let scores = first_small::<STREAM_MAX_K>(&self.log_pi, first);
                        delta[..k].copy_from_slice(&scores[..k]);
                    }
                }
                macro_rules! steps {
                    ($($n:literal)*) => {
                        match k {
                            $($n => {
                                let mut d = [0.0; $n];
                                d.copy_from_slice(&delta[..$n]);
                                steps_small::<$n>(chunks, &mut d, back, stay, other);
                                delta[..$n].copy_from_slice(&d);
                            })*
                            _ => {}
                        }
                    };
                }
                steps!(3 4 5 6 7 8);
            }
        }
        self.t += rows.len() / k;
        Ok(())
    }

    /// The most likely path through everything fed, identical to
    /// [`viterbi_structured`] on the concatenated rows. Fails when nothing
    /// was fed.
    pub fn finish(self) -> Result<ViterbiPath, HmmError> {
        if self.t == 0 {
            return Err(HmmError::NoObservations);
        }
        match self.state {
            State::Buffered { rows } => {
                let emissions = Emissions::from_finite(self.t, self.k, rows)?;
                viterbi_structured(&self.log_pi, &emissions, &self.transitions)
            }
            State::Streaming { delta, back } => {
                macro_rules! finish {
                    ($($n:literal)*) => {
                        match self.k {
                            $($n => {
                                let mut d = [0.0; $n];
                                d.copy_from_slice(&delta[..$n]);
                                return Ok(finish_packed::<$n>(d, back, self.t));
                            })*
                            _ => {}
                        }
                    };
                }
                finish!(3 4 5 6 7 8);
                Err(HmmError::NoStates)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_rows_are_refused_and_leave_the_decoder_as_it_was() {
        let sticky = Transitions::Sticky { stay: 0.9 };
        let mut s = StreamingViterbi::new(&[-1.0; 4], &sticky, 3).expect("decoder");
        assert!(s.push(&[0.0; 8]).is_ok());
        assert!(matches!(
            s.push(&[0.0; 6]),
            Err(HmmError::DimensionMismatch { .. })
        ));
        assert!(matches!(
            s.push(&[0.0, f64::NAN, 0.0, 0.0]),
            Err(HmmError::InvalidLogProb { index: 1, .. })
        ));
        assert_eq!(s.t(), 2);
        let path = s.finish().expect("decodes");
        assert_eq!(path.states.len(), 2);
    }

    #[test]
    fn nothing_fed_and_bad_set_ups_are_errors() {
        let sticky = Transitions::Sticky { stay: 0.9 };
        let s = StreamingViterbi::new(&[0.0; 3], &sticky, 0).expect("decoder");
        assert!(matches!(s.finish(), Err(HmmError::NoObservations)));
        assert!(matches!(
            StreamingViterbi::new(&[], &sticky, 0),
            Err(HmmError::NoStates)
        ));
        assert!(StreamingViterbi::new(&[0.0, f64::NAN], &sticky, 0).is_err());
        let dense = Transitions::Uniform.to_dense(2).expect("dense");
        assert!(StreamingViterbi::new(&[0.0; 2], &Transitions::Dense(dense), 0).is_err());
    }
}
