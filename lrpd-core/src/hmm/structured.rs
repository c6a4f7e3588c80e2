//! The O(T·K) Viterbi decoder for structured transitions (uniform and sticky).
//!
//! When every off-diagonal transition has the same log-probability `o` and
//! every self-transition the same `s`, the best predecessor of state `j` is
//! either `j` itself or the best *other* state, that is the overall best
//! state at `t − 1` (or the second best when `j` is the best). Tracking the
//! best two states makes one time step cost O(K) instead of O(K²).
//!
//! Tie-breaking is the same as [`viterbi_dense`](super::viterbi_dense): the
//! lowest state index wins, both among predecessors and for the final
//! state. To agree *exactly* with the dense decoder, candidate scores are
//! compared after the same floating-point additions the dense decoder does
//! (`delta[i] + o` and `delta[j] + s`), so two distinct `delta` values that
//! round to the same sum tie here exactly as they do there.

use super::error::HmmError;
use super::model::{check_inputs, structured_log_probs, Emissions, Transitions, ViterbiPath};

/// A backpointer storage type (`u16` for K ≤ 65 536, `u32` otherwise).
pub(crate) trait BackPointer: Copy + Default {
    /// Converts a state index (callers guarantee it fits the type).
    fn from_index(i: usize) -> Self;
    /// The state index.
    fn index(self) -> usize;
}

impl BackPointer for u16 {
    fn from_index(i: usize) -> Self {
        // Only used when K <= 65 536, so every state index fits.
        i as u16
    }
    fn index(self) -> usize {
        usize::from(self)
    }
}

impl BackPointer for u32 {
    fn from_index(i: usize) -> Self {
        // K <= MAX_STATES = 2^32 is checked by the decoders.
        i as u32
    }
    fn index(self) -> usize {
        // u32 -> usize is lossless on every supported target.
        self as usize
    }
}

/// Viterbi decoding with [`Transitions::Uniform`] or [`Transitions::Sticky`]
/// in O(T·K) time and O(T·K) backpointer memory (`u16` when K ≤ 65 536).
///
/// With K = 2 the work is delegated to the dense two-state kernel (same
/// result, less overhead). Returns [`HmmError::NotStructured`] for
/// [`Transitions::Dense`]. Ties are
/// broken towards the lowest state index; the result is identical to
/// [`viterbi_dense`](super::viterbi_dense) on
/// [`Transitions::to_dense`].
pub fn viterbi_structured(
    log_pi: &[f64],
    emissions: &Emissions,
    transitions: &Transitions,
) -> Result<ViterbiPath, HmmError> {
    check_inputs(log_pi, emissions)?;
    let k = emissions.k();
    let (stay, other) = structured_log_probs(transitions, k)?;
    if k == 2 {
        // Two states (the paper's binary activations): the dense decoder's
        // register-only two-state kernel is faster than any bookkeeping, and
        // gives the identical result on the equivalent matrix.
        let dense = transitions.to_dense(k)?;
        return super::dense::viterbi_dense(log_pi, emissions, &dense);
    }
    // Few states (a resource's associations, K ≤ 8): a fixed-size kernel
    // whose arrays live in registers. From nine states on the general
    // kernel is as fast (measured at K = 16: 0.74 against 0.82 ms for
    // T = 10 000 in `cargo bench -p lrpd-core --bench viterbi`).
    macro_rules! small {
        ($($n:literal)*) => {
            match k {
                $($n => return Ok(decode_small::<$n>(log_pi, emissions, stay, other)),)*
                _ => {}
            }
        };
    }
    small!(3 4 5 6 7 8);
    if k <= usize::from(u16::MAX) + 1 {
        Ok(dispatch::<u16>(log_pi, emissions, stay, other))
    } else {
        Ok(dispatch::<u32>(log_pi, emissions, stay, other))
    }
}

/// Runs [`decode`] compiled for the best instruction set of this CPU (the
/// results are identical: the same IEEE operations in the same order).
fn dispatch<B: BackPointer>(
    log_pi: &[f64],
    emissions: &Emissions,
    stay: f64,
    other: f64,
) -> ViterbiPath {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            return unsafe { decode_avx2::<B>(log_pi, emissions, stay, other) };
        }
    }
    decode::<B>(log_pi, emissions, stay, other)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn decode_avx2<B: BackPointer>(
    log_pi: &[f64],
    emissions: &Emissions,
    stay: f64,
    other: f64,
) -> ViterbiPath {
    decode::<B>(log_pi, emissions, stay, other)
}

/// [`decode`] for a fixed, small K: the same comparisons in the same order
/// (so the same path and log-probability, ties included), on arrays the
/// compiler keeps in registers, with one-byte backpointers.
fn decode_small<const K: usize>(
    log_pi: &[f64],
    emissions: &Emissions,
    stay: f64,
    other: f64,
) -> ViterbiPath {
    let t_len = emissions.t();
    let mut rows = emissions.as_slice().chunks_exact(K);
    let mut delta = [f64::NEG_INFINITY; K];
    if let Some(first) = rows.next() {
        delta = first_small::<K>(log_pi, first);
    }
    let mut back: Vec<u8> = Vec::with_capacity(t_len.saturating_sub(1) * K);
    steps_small::<K>(rows, &mut delta, &mut back, stay, other);
    finish_small(delta, &back, t_len)
}

/// The scores of the first observation, `log_pi + b_0`.
#[inline(always)]
pub(crate) fn first_small<const K: usize>(log_pi: &[f64], first: &[f64]) -> [f64; K] {
    let mut delta = [f64::NEG_INFINITY; K];
    for ((d, p), b) in delta.iter_mut().zip(log_pi).zip(first) {
        *d = p + b;
    }
    delta
}

/// Where the small kernels put each step's K one-byte backpointers.
pub(crate) trait BackSink {
    /// Appends one step's backpointers.
    fn push_step<const K: usize>(&mut self, bp: [u8; K]);
}

/// One byte per state and step, in order.
impl BackSink for Vec<u8> {
    #[inline(always)]
    fn push_step<const K: usize>(&mut self, bp: [u8; K]) {
        self.extend_from_slice(&bp);
    }
}

/// One word per step, state `j`'s backpointer in byte `j` (little end
/// first; K ≤ 8 on a 64-bit target): the traceback turns the words into
/// the path in place ([`finish_packed`]).
impl BackSink for Vec<usize> {
    #[inline(always)]
    fn push_step<const K: usize>(&mut self, bp: [u8; K]) {
        let mut bytes = [0u8; 8];
        for (b, &p) in bytes.iter_mut().zip(&bp) {
            *b = p;
        }
        // Only used where a usize holds K bytes (see `finish_packed`).
        self.push(u64::from_le_bytes(bytes) as usize);
    }
}

/// The forward steps of [`decode_small`] over `rows` (K values each),
/// appending K one-byte backpointers per step to `back`.
#[inline(always)]
pub(crate) fn steps_small<const K: usize>(
    rows: std::slice::ChunksExact<'_, f64>,
    delta: &mut [f64; K],
    back: &mut impl BackSink,
    stay: f64,
    other: f64,
) {
    // The sticky step pays off for a resource's handful of states, where
    // the best state rarely changes and its branches predict well.
    if stay >= other {
        sticky_steps::<K>(rows, delta, back, stay, other);
        return;
    }
    let mut delta_now = *delta;
    for row in rows {
        let mut moved = [0.0f64; K];
        for (m, d) in moved.iter_mut().zip(&delta_now) {
            *m = d + other;
        }
        // Best other predecessor and the runner-up in one pass, both the
        // lowest index among equal values (a later equal value never
        // displaces an earlier one).
        let (mut j1, mut v1) = (0usize, moved[0]);
        let (mut j2, mut v2) = (usize::MAX, f64::NEG_INFINITY);
        for (i, &m) in moved.iter().enumerate().skip(1) {
            if m > v1 {
                (j2, v2) = (j1, v1);
                (j1, v1) = (i, m);
            } else if j2 == usize::MAX || m > v2 {
                (j2, v2) = (i, m);
            }
        }
        let mut next = [0.0f64; K];
        let mut bp = [0u8; K];
        for j in 0..K {
            let own = delta_now[j] + stay;
            let b = row.get(j).copied().unwrap_or(f64::NEG_INFINITY);
            let (value, index) = if j == j1 {
                if j2 != usize::MAX && (v2 > own || (v2 == own && j2 < j1)) {
                    (v2, j2)
                } else {
                    (own, j)
                }
            } else if j < j1 {
                if v1 > own {
                    (v1, j1)
                } else {
                    (own, j)
                }
            } else if v1 >= own {
                (v1, j1)
            } else {
                (own, j)
            };
            next[j] = value + b;
            // K <= 8: every index fits a byte.
            bp[j] = index as u8;
        }
        delta_now = next;
        back.push_step(bp);
    }
    *delta = delta_now;
}

/// The forward steps of [`decode_small`] when staying is at least as likely
/// as moving (sticky or uniform transitions). Then the best state `j1`
/// keeps itself (`delta[j1] + s ≥ delta[j1] + o ≥` every other candidate,
/// also after rounding), and any other state `j` compares its own score
/// with `j1`'s only — no runner-up to track, and the per-state choice is
/// branch-free. Ties resolve as in the general kernel: to `j1` when it has
/// the lower index, to `j` otherwise.
#[inline(always)]
fn sticky_steps<const K: usize>(
    rows: std::slice::ChunksExact<'_, f64>,
    delta: &mut [f64; K],
    back: &mut impl BackSink,
    stay: f64,
    other: f64,
) {
    for row in rows {
        let (mut j1, mut v1) = (0usize, delta[0] + other);
        for (i, d) in delta.iter().enumerate().skip(1) {
            let m = d + other;
            if m > v1 {
                (j1, v1) = (i, m);
            }
        }
        let mut next = [0.0f64; K];
        let mut bp = [0u8; K];
        for (j, ((n, p), (d, b))) in next
            .iter_mut()
            .zip(bp.iter_mut())
            .zip(delta.iter().zip(row))
            .enumerate()
        {
            let own = d + stay;
            let moves = j != j1 && (v1 > own || (v1 == own && j1 < j));
            *n = if moves { v1 } else { own } + b;
            // K <= 8: every index fits a byte.
            *p = if moves { j1 as u8 } else { j as u8 };
        }
        *delta = next;
        back.push_step(bp);
    }
}

/// The end of [`decode_small`]: the best final state (lowest index on
/// ties) and the path back through the one-byte backpointers.
pub(crate) fn finish_small<const K: usize>(
    delta: [f64; K],
    back: &[u8],
    t_len: usize,
) -> ViterbiPath {
    let (back, _) = back.as_chunks::<K>();
    let (mut last, mut best) = (0usize, delta[0]);
    for (i, &d) in delta.iter().enumerate().skip(1) {
        if d > best {
            (last, best) = (i, d);
        }
    }
    let mut states = vec![0usize; t_len];
    let mut state = last;
    if let Some(s) = states.last_mut() {
        *s = state;
    }
    for (slot, bp) in states.iter_mut().rev().skip(1).zip(back.iter().rev()) {
        state = bp.get(state).map_or(0, |&b| usize::from(b));
        *slot = state;
    }
    ViterbiPath {
        states,
        log_prob: best,
    }
}

/// [`finish_small`] for backpointers packed one word per step
/// ([`BackSink`] for `Vec<usize>`, `t_len - 1` words): the path is traced
/// back in the words' own memory (step `t`'s word is read just before
/// frame `t`'s state overwrites it), so it costs no second buffer.
pub(crate) fn finish_packed<const K: usize>(
    delta: [f64; K],
    mut back: Vec<usize>,
    t_len: usize,
) -> ViterbiPath {
    let (mut last, mut best) = (0usize, delta[0]);
    for (i, &d) in delta.iter().enumerate().skip(1) {
        if d > best {
            (last, best) = (i, d);
        }
    }
    back.truncate(t_len.saturating_sub(1));
    back.resize(t_len, last);
    let mut state = last;
    for slot in back.iter_mut().rev().skip(1) {
        // state < K ≤ 8, within the word's bytes.
        state = ((*slot as u64 >> (8 * state)) & 0xff) as usize;
        *slot = state;
    }
    ViterbiPath {
        states: back,
        log_prob: best,
    }
}

/// A `(value, index)` maximum; ties go to the lowest index.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Best {
    /// The maximum.
    pub value: f64,
    /// Its lowest index.
    pub index: usize,
}

#[inline(always)]
fn decode<B: BackPointer>(
    log_pi: &[f64],
    emissions: &Emissions,
    stay: f64,
    other: f64,
) -> ViterbiPath {
    let k = emissions.k();
    let t_len = emissions.t();
    let mut delta: Vec<f64> = Vec::with_capacity(k);
    let mut next: Vec<f64> = vec![0.0; k];
    let mut moved: Vec<f64> = vec![0.0; k];
    let mut back: Vec<B> = vec![B::default(); t_len.saturating_sub(1).saturating_mul(k)];

    let mut rows = emissions.as_slice().chunks_exact(k);
    if let Some(first) = rows.next() {
        delta.extend(log_pi.iter().zip(first).map(|(p, b)| p + b));
    }
    for (row, bp) in rows.zip(back.chunks_exact_mut(k)) {
        // Score of arriving from i into any state other than i; best two.
        for (m, d) in moved.iter_mut().zip(&delta) {
            *m = d + other;
        }
        let (best1, best2) = top_two(&moved);
        let j1 = best1.index;
        // Every state j except j1 takes j1 as its best other predecessor;
        // on a tie the lower index wins, so j < j1 keeps itself and j > j1
        // switches. Two branch-free loops, then j1 itself.
        let v1 = best1.value;
        let split = j1.min(k);
        let (next_lo, next_hi) = next.split_at_mut(split);
        let (bp_lo, bp_hi) = bp.split_at_mut(split);
        let (row_lo, row_hi) = row.split_at(split);
        let (delta_lo, delta_hi) = delta.split_at(split);
        let lo = next_lo
            .iter_mut()
            .zip(bp_lo.iter_mut())
            .zip(row_lo)
            .zip(delta_lo);
        for (j, (((out, p), b), d)) in lo.enumerate() {
            let own = d + stay;
            // max / index select written so that the compiler emits no branch.
            let take = usize::from(v1 > own);
            *out = if v1 > own { v1 } else { own } + b;
            *p = B::from_index(j ^ ((j ^ j1) & take.wrapping_neg()));
        }
        let hi = next_hi
            .iter_mut()
            .zip(bp_hi.iter_mut())
            .zip(row_hi)
            .zip(delta_hi);
        for (j, (((out, p), b), d)) in hi.enumerate().skip(1) {
            let j = j + split;
            let own = d + stay;
            let take = usize::from(v1 >= own);
            *out = if own > v1 { own } else { v1 } + b;
            *p = B::from_index(j ^ ((j ^ j1) & take.wrapping_neg()));
        }
        // j1's best other predecessor is best2 (none when K = 1).
        if let (Some(out), Some(p), Some(b), Some(&d)) =
            (next.get_mut(j1), bp.get_mut(j1), row.get(j1), delta.get(j1))
        {
            let own = d + stay;
            let (value, index) = match best2 {
                Some(o) if o.value > own || (o.value == own && o.index < j1) => (o.value, o.index),
                _ => (own, j1),
            };
            *out = value + b;
            *p = B::from_index(index);
        }
        std::mem::swap(&mut delta, &mut next);
    }

    let last = argmax(&delta);
    let mut states = vec![0usize; t_len];
    let mut state = last.index;
    if let Some(s) = states.last_mut() {
        *s = state;
    }
    for (slot, bp) in states
        .iter_mut()
        .rev()
        .skip(1)
        .zip(back.chunks_exact(k).rev())
    {
        state = bp.get(state).map_or(0, |b| b.index());
        *slot = state;
    }
    ViterbiPath {
        states,
        log_prob: last.value,
    }
}

/// Lowest-index maximum of a slice (`(-inf, 0)` when empty).
pub(crate) fn argmax(values: &[f64]) -> Best {
    let mut best = Best {
        value: values.first().copied().unwrap_or(f64::NEG_INFINITY),
        index: 0,
    };
    for (i, &v) in values.iter().enumerate().skip(1) {
        if v > best.value {
            best = Best { value: v, index: i };
        }
    }
    best
}

/// Maximum of a slice (−∞ when empty), in a form the compiler vectorises:
/// four independent accumulators (`max` is exact, so grouping is free).
#[inline(always)]
pub(crate) fn max_of(values: &[f64]) -> f64 {
    let mut acc = [f64::NEG_INFINITY; 4];
    let mut chunks = values.chunks_exact(4);
    for chunk in &mut chunks {
        for (a, &v) in acc.iter_mut().zip(chunk) {
            *a = if v > *a { v } else { *a };
        }
    }
    for &v in chunks.remainder() {
        acc[0] = if v > acc[0] { v } else { acc[0] };
    }
    let [a, b, c, d] = acc;
    let ab = if b > a { b } else { a };
    let cd = if d > c { d } else { c };
    if cd > ab {
        cd
    } else {
        ab
    }
}

/// The best and second-best entries (lowest index on ties); the second is
/// the best among all indices other than the first's (`None` when there is
/// only one entry).
#[inline(always)]
fn top_two(values: &[f64]) -> (Best, Option<Best>) {
    let first_value = max_of(values);
    let first_index = values.iter().position(|&v| v == first_value).unwrap_or(0);
    let (before, after) = values.split_at(first_index.min(values.len()));
    let after = after.get(1..).unwrap_or_default();
    if values.len() < 2 {
        return (
            Best {
                value: first_value,
                index: first_index,
            },
            None,
        );
    }
    let m_before = max_of(before);
    let m_after = max_of(after);
    let second = if m_before >= m_after {
        // Ties prefer the lower indices, i.e. `before`, unless it is empty.
        match before.iter().position(|&v| v == m_before) {
            Some(i) => Best {
                value: m_before,
                index: i,
            },
            None => Best {
                value: m_after,
                index: first_index + 1 + after.iter().position(|&v| v == m_after).unwrap_or(0),
            },
        }
    } else {
        Best {
            value: m_after,
            index: first_index + 1 + after.iter().position(|&v| v == m_after).unwrap_or(0),
        }
    };
    (
        Best {
            value: first_value,
            index: first_index,
        },
        Some(second),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn top_two_breaks_ties_towards_low_indices() {
        let (a, b) = top_two(&[5.0, 3.0, 5.0]);
        assert_eq!((a.index, b.map(|b| b.index)), (0, Some(2)));
        let (a, b) = top_two(&[3.0, 5.0, 5.0]);
        assert_eq!((a.index, b.map(|b| b.index)), (1, Some(2)));
        let (a, b) = top_two(&[5.0, 5.0, 3.0]);
        assert_eq!((a.index, b.map(|b| b.index)), (0, Some(1)));
        let (a, b) = top_two(&[f64::NEG_INFINITY; 3]);
        assert_eq!((a.index, b.map(|b| b.index)), (0, Some(1)));
        let (a, b) = top_two(&[1.0]);
        assert_eq!((a.index, b.map(|b| b.index)), (0, None));
    }
}
