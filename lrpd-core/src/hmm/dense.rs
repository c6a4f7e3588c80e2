//! The general O(T·K²) Viterbi decoder for an arbitrary dense transition matrix.
//!
//! Forward pass: only maxima are computed, `delta_t[j] = max_i (delta_{t-1}[i]
//! + log a[i][j]) + log b_t[j]`, vectorised across destination states: for a
//! block of destinations `j0..j0+B` the accumulators stay in registers while
//! the predecessors `i` stream through contiguous row segments of the
//! row-major matrix (no bounds checks in the lane loop, fixed-size arrays
//! that the compiler turns into SIMD `max` instructions). The whole lattice
//! `delta` is kept, so no backpointers are stored during the forward pass.
//!
//! Backward pass: the predecessor of state `s` at time `t` is recomputed as
//! the lowest-index argmax of `delta_{t-1}[i] + log a[i][s]` over the
//! transposed matrix row `s` (contiguous). It is computed from the same
//! floating-point sums as the forward maxima, so it is exactly the
//! backpointer a max+argmax forward pass would have stored; the backward
//! pass costs O(T·K).
//!
//! On x86-64 the forward kernel is compiled a second time with AVX2
//! (and once more with AVX-512F) and picked at run time when the CPU
//! supports it; results are bit-identical because `max` is exact.
//!
//! Tie-breaking: the lowest state index wins, among predecessors and for the
//! final state.

use super::error::HmmError;
use super::model::{check_inputs, DenseTransitions, Emissions, ViterbiPath};
use super::structured::{argmax, max_of, Best};

/// Viterbi decoding with a dense transition matrix, O(T·K²) time and
/// O(T·K) memory (the lattice of `f64` scores).
///
/// Ties are broken towards the lowest state index (predecessors and final
/// state).
pub fn viterbi_dense(
    log_pi: &[f64],
    emissions: &Emissions,
    transitions: &DenseTransitions,
) -> Result<ViterbiPath, HmmError> {
    check_inputs(log_pi, emissions)?;
    let k = emissions.k();
    if transitions.k() != k {
        return Err(HmmError::DimensionMismatch {
            what: "transitions",
            expected: k.saturating_mul(k),
            found: transitions.k().saturating_mul(transitions.k()),
        });
    }
    let t_len = emissions.t();
    if let (Some(pi), Some(a)) = (
        two_state_pair(log_pi),
        two_state_matrix(transitions.log_matrix(), k),
    ) {
        return Ok(two_state(pi, emissions.as_slice(), a));
    }
    let mut lattice = vec![0.0; emissions.as_slice().len()];
    forward(
        log_pi,
        emissions.as_slice(),
        transitions.log_matrix(),
        k,
        &mut lattice,
    );
    Ok(backtrack(
        &lattice,
        transitions.log_matrix_transposed(),
        k,
        t_len,
    ))
}

/// The forward pass: fills `lattice` (T × K) with the Viterbi scores.
type ForwardFn = fn(&[f64], &[f64], &[f64], usize, &mut [f64]);

/// Runs the fastest forward pass this CPU supports.
fn forward(log_pi: &[f64], emissions: &[f64], a: &[f64], k: usize, lattice: &mut [f64]) {
    let pass: ForwardFn = select_forward();
    pass(log_pi, emissions, a, k, lattice);
}

/// The forward pass with the destination block width `W`.
#[inline(always)]
fn forward_with<const W: usize>(
    log_pi: &[f64],
    emissions: &[f64],
    a: &[f64],
    k: usize,
    lattice: &mut [f64],
) {
    let mut rows = emissions.chunks_exact(k);
    let Some((first, mut rest)) = lattice.split_at_mut_checked(k) else {
        return;
    };
    if let Some(b) = rows.next() {
        for ((d, p), b) in first.iter_mut().zip(log_pi).zip(b) {
            *d = p + b;
        }
    }
    let mut prev: &[f64] = first;
    for b in rows {
        let Some((cur, tail)) = std::mem::take(&mut rest).split_at_mut_checked(k) else {
            break;
        };
        step_blocks::<W>(prev, a, k, cur);
        for (d, b) in cur.iter_mut().zip(b) {
            *d += b;
        }
        prev = cur;
        rest = tail;
    }
}

/// The paper's binary activation HMM (K = 2): scores in two registers and
/// one byte of backpointers per step (bit `s` set when state `s`'s
/// predecessor is state 1), filled during the forward pass from the same
/// comparisons that pick the maxima; the backward pass only follows bits.
///
/// Ties go to state 0, as in the general decoder.
fn two_state(log_pi: [f64; 2], emissions: &[f64], [a00, a01, a10, a11]: [f64; 4]) -> ViterbiPath {
    let mut rows = emissions.chunks_exact(2);
    let (mut d0, mut d1) = match rows.next() {
        Some([b0, b1]) => (log_pi[0] + b0, log_pi[1] + b1),
        _ => (log_pi[0], log_pi[1]),
    };
    let mut back = Vec::with_capacity(rows.len());
    for b in rows {
        let [b0, b1] = b else { break };
        let (x, y) = (d0 + a00, d1 + a10);
        let from1_to0 = y > x;
        let n0 = if from1_to0 { y } else { x } + b0;
        let (x, y) = (d0 + a01, d1 + a11);
        let from1_to1 = y > x;
        let n1 = if from1_to1 { y } else { x } + b1;
        back.push(u8::from(from1_to0) | (u8::from(from1_to1) << 1));
        (d0, d1) = (n0, n1);
    }
    let (mut state, log_prob) = if d1 > d0 { (1usize, d1) } else { (0, d0) };
    let mut states = vec![0usize; back.len() + 1];
    if let Some(s) = states.last_mut() {
        *s = state;
    }
    for (slot, bits) in states.iter_mut().rev().skip(1).zip(back.iter().rev()) {
        state = usize::from((bits >> state) & 1);
        *slot = state;
    }
    ViterbiPath { states, log_prob }
}

/// The two start log-probabilities, `None` for other sizes.
#[inline(always)]
fn two_state_pair(log_pi: &[f64]) -> Option<[f64; 2]> {
    log_pi.try_into().ok()
}

/// The four log-probabilities of a 2-state matrix, `None` for other sizes.
#[inline(always)]
fn two_state_matrix(a: &[f64], k: usize) -> Option<[f64; 4]> {
    if k != 2 {
        return None;
    }
    a.try_into().ok()
}

/// Recovers the path from the lattice (see the module documentation).
fn backtrack(lattice: &[f64], at: &[f64], k: usize, t_len: usize) -> ViterbiPath {
    let mut lattice_rows = lattice.chunks_exact(k).rev();
    let last = lattice_rows.next().map_or(
        Best {
            value: f64::NEG_INFINITY,
            index: 0,
        },
        argmax,
    );
    let mut states = vec![0usize; t_len];
    let mut state = last.index;
    if let Some(s) = states.last_mut() {
        *s = state;
    }
    let mut scores = vec![0.0; k];
    for (slot, prev) in states.iter_mut().rev().skip(1).zip(lattice_rows) {
        let column = at.get(state * k..state * k + k).unwrap_or_default();
        for (s, (d, a)) in scores.iter_mut().zip(prev.iter().zip(column)) {
            *s = d + a;
        }
        // Lowest index reaching the maximum: the forward pass's predecessor.
        state = if k < 8 {
            argmax(&scores).index
        } else {
            let best = max_of(&scores);
            scores.iter().position(|&v| v == best).unwrap_or(0)
        };
        *slot = state;
    }
    ViterbiPath {
        states,
        log_prob: last.value,
    }
}

/// The fastest forward pass this CPU supports.
fn select_forward() -> ForwardFn {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            return forward_avx512;
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            return forward_avx2;
        }
    }
    forward_generic
}

#[cfg(target_arch = "x86_64")]
fn forward_avx2(log_pi: &[f64], emissions: &[f64], a: &[f64], k: usize, lattice: &mut [f64]) {
    // SAFETY: only selected by `select_forward` after detecting AVX2.
    unsafe { forward_avx2_impl(log_pi, emissions, a, k, lattice) }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn forward_avx2_impl(
    log_pi: &[f64],
    emissions: &[f64],
    a: &[f64],
    k: usize,
    lattice: &mut [f64],
) {
    forward_with::<16>(log_pi, emissions, a, k, lattice);
}

#[cfg(target_arch = "x86_64")]
fn forward_avx512(log_pi: &[f64], emissions: &[f64], a: &[f64], k: usize, lattice: &mut [f64]) {
    // SAFETY: only selected by `select_forward` after detecting AVX-512F.
    unsafe { forward_avx512_impl(log_pi, emissions, a, k, lattice) }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn forward_avx512_impl(
    log_pi: &[f64],
    emissions: &[f64],
    a: &[f64],
    k: usize,
    lattice: &mut [f64],
) {
    forward_with::<16>(log_pi, emissions, a, k, lattice);
}

/// The portable forward pass (SSE2 on x86-64).
fn forward_generic(log_pi: &[f64], emissions: &[f64], a: &[f64], k: usize, lattice: &mut [f64]) {
    forward_with::<8>(log_pi, emissions, a, k, lattice);
}

/// One forward step, `out[j] = max_i prev[i] + a[i * k + j]`: destinations
/// in blocks of `W`, then of 16, 8, 4 and 1.
#[inline(always)]
fn step_blocks<const W: usize>(prev: &[f64], a: &[f64], k: usize, out: &mut [f64]) {
    let mut j0 = 0;
    let rest = blocks::<W>(prev, a, k, &mut j0, out);
    let rest = if W > 16 {
        blocks::<16>(prev, a, k, &mut j0, rest)
    } else {
        rest
    };
    let rest = if W > 8 {
        blocks::<8>(prev, a, k, &mut j0, rest)
    } else {
        rest
    };
    let rest = blocks::<4>(prev, a, k, &mut j0, rest);
    blocks::<1>(prev, a, k, &mut j0, rest);
}

/// Fills as many whole blocks of `B` destinations as fit; returns the rest.
#[inline(always)]
fn blocks<'o, const B: usize>(
    prev: &[f64],
    a: &[f64],
    k: usize,
    j0: &mut usize,
    out: &'o mut [f64],
) -> &'o mut [f64] {
    let mut chunks = out.chunks_exact_mut(B);
    for block in &mut chunks {
        max_block::<B>(prev, a, k, *j0, block);
        *j0 += B;
    }
    chunks.into_remainder()
}

/// `out[l] = max_i prev[i] + a[i * k + j0 + l]` for `l < B`, the `B`
/// accumulators held in registers while the predecessors stream by.
///
/// Predecessors are taken two at a time and combined before touching the
/// accumulator, which halves the loop-carried dependency chain; `max` is
/// exact, so the grouping does not change the result.
#[inline(always)]
fn max_block<const B: usize>(prev: &[f64], a: &[f64], k: usize, j0: usize, out: &mut [f64]) {
    let mut acc = [f64::NEG_INFINITY; B];
    let mut pairs = prev.chunks_exact(2);
    for (d, rows) in (&mut pairs).zip(a.chunks_exact(2 * k)) {
        let (r0, r1) = rows.split_at(k);
        let (Some(x0), Some(x1), [d0, d1]) = (segment::<B>(r0, j0), segment::<B>(r1, j0), d) else {
            continue;
        };
        for (acc, (x0, x1)) in acc.iter_mut().zip(x0.iter().zip(x1)) {
            let v0 = d0 + x0;
            let v1 = d1 + x1;
            let v = if v1 > v0 { v1 } else { v0 };
            *acc = if v > *acc { v } else { *acc };
        }
    }
    if let [d] = pairs.remainder() {
        let last_row = a.chunks_exact(k).nth(prev.len() - 1);
        if let Some(x) = last_row.and_then(|r| segment::<B>(r, j0)) {
            for (acc, x) in acc.iter_mut().zip(x) {
                let v = d + x;
                *acc = if v > *acc { v } else { *acc };
            }
        }
    }
    for (o, acc) in out.iter_mut().zip(acc) {
        *o = acc;
    }
}

/// `row[j0..j0 + B]` as an array reference (`None` if out of range).
#[inline(always)]
fn segment<const B: usize>(row: &[f64], j0: usize) -> Option<&[f64; B]> {
    row.get(j0..j0.checked_add(B)?)
        .and_then(|s| s.try_into().ok())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Scalar forward pass: the definition.
    fn forward_scalar(log_pi: &[f64], emissions: &[f64], a: &[f64], k: usize) -> Vec<f64> {
        let t_len = emissions.len() / k;
        let mut lattice = vec![0.0; t_len * k];
        for j in 0..k {
            lattice[j] = log_pi[j] + emissions[j];
        }
        for t in 1..t_len {
            for j in 0..k {
                let mut best = f64::NEG_INFINITY;
                for i in 0..k {
                    let v = lattice[(t - 1) * k + i] + a[i * k + j];
                    if v > best {
                        best = v;
                    }
                }
                lattice[t * k + j] = best + emissions[t * k + j];
            }
        }
        lattice
    }

    /// The two-state decoder gives the general decoder's path and score
    /// (lattice + recomputed predecessors), ties and impossible states
    /// included.
    #[test]
    fn two_state_matches_the_general_decoder() {
        let mut x: u64 = 0x9E37_79B9;
        let mut next = move || {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            match x >> 60 {
                0 => f64::NEG_INFINITY,
                r if r < 7 => -f64::from(u32::try_from(r % 2).unwrap_or(0)),
                _ => -((x >> 11) as f64) / 9_007_199_254_740_992.0 * 4.0,
            }
        };
        for t_len in (1..=40).chain([257, 1000]) {
            for _ in 0..20 {
                let log_pi = [next(), next()];
                let a = [next(), next(), next(), next()];
                let emissions: Vec<f64> = (0..t_len * 2).map(|_| next()).collect();
                let mut lattice = vec![0.0; t_len * 2];
                forward_with::<8>(&log_pi, &emissions, &a, 2, &mut lattice);
                let at = [a[0], a[2], a[1], a[3]];
                let expected = backtrack(&lattice, &at, 2, t_len);
                let got = two_state(log_pi, &emissions, a);
                assert_eq!(got.states, expected.states, "T = {t_len}");
                assert_eq!(got.log_prob.to_bits(), expected.log_prob.to_bits());
            }
        }
    }

    /// Every compiled kernel available on this CPU gives the definition's
    /// lattice bit for bit, for all block-size remainders.
    #[test]
    fn every_kernel_matches_the_scalar_definition() {
        let mut kernels: Vec<(&str, ForwardFn)> = vec![("generic", forward_generic)];
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                kernels.push(("avx2", forward_avx2));
            }
            if std::arch::is_x86_feature_detected!("avx512f") {
                kernels.push(("avx512", forward_avx512));
            }
        }
        let mut x: u64 = 0x1234_5678;
        let mut next = move || {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            match x >> 60 {
                0 => f64::NEG_INFINITY,
                r if r < 6 => -f64::from(u32::try_from(r % 3).unwrap_or(0)),
                _ => -((x >> 11) as f64) / 9_007_199_254_740_992.0 * 8.0,
            }
        };
        for k in (1..=40).chain([47, 64, 65]) {
            let t_len = 7;
            let log_pi: Vec<f64> = (0..k).map(|_| next()).collect();
            let a: Vec<f64> = (0..k * k).map(|_| next()).collect();
            let emissions: Vec<f64> = (0..t_len * k).map(|_| next()).collect();
            let expected = forward_scalar(&log_pi, &emissions, &a, k);
            for (name, kernel) in &kernels {
                let mut lattice = vec![0.0; t_len * k];
                kernel(&log_pi, &emissions, &a, k, &mut lattice);
                let same = lattice
                    .iter()
                    .zip(&expected)
                    .all(|(x, y)| x.to_bits() == y.to_bits());
                assert!(same, "kernel {name} differs at K = {k}");
            }
        }
    }
}
