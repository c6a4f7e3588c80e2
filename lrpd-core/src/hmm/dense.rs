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
    if (3..=SMALL_MAX).contains(&k) {
        let small: SmallFn = select_small(k);
        return Ok(small(
            log_pi,
            emissions.as_slice(),
            transitions.log_matrix(),
            k,
        ));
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

/// The largest K decoded by [`small`].
const SMALL_MAX: usize = 8;

/// A small-K decoder: (log π, emissions, log A, K) to the path.
type SmallFn = fn(&[f64], &[f64], &[f64], usize) -> ViterbiPath;

/// Small K (3 to [`SMALL_MAX`]): the K states padded to `P` lanes (4 or
/// 8: one SIMD register with AVX2 / AVX-512), scores in registers, and one
/// byte of backpointer per lane and step, filled during the forward pass;
/// the backward pass only follows bytes.
///
/// Each step computes all `P × P` sums `prev[i] + log a[i][j]` at once and
/// reduces them over `i` in a balanced tree (depth log₂ P instead of a
/// chain of K), each node keeping the left (lower-index) half unless the
/// right half is strictly greater: the lowest-index argmax of the very
/// sums the general decoder compares, so the maxima, the path and the
/// score are the general decoder's. Padded lanes hold −∞ (their rows and
/// columns of the matrix are −∞, and they are reset every step), so they
/// never win a comparison against a real state and lose every tie.
#[inline(always)]
fn small<const P: usize>(
    log_pi: &[f64],
    emissions: &[f64],
    log_a: &[f64],
    k: usize,
) -> ViterbiPath {
    const NEG: f64 = f64::NEG_INFINITY;
    let mut a = [[NEG; P]; P];
    for (i, row) in log_a.chunks_exact(k).take(P).enumerate() {
        for (j, &v) in row.iter().take(P).enumerate() {
            a[i][j] = v;
        }
    }
    let live: [bool; P] = std::array::from_fn(|j| j < k);
    let mut rows = emissions.chunks_exact(k);
    let mut prev = [NEG; P];
    if let Some(b) = rows.next() {
        for (j, d) in prev.iter_mut().enumerate() {
            if let (Some(p), Some(b)) = (log_pi.get(j), b.get(j)) {
                *d = p + b;
            }
        }
    }
    let mut back: Vec<[u8; P]> = Vec::with_capacity(rows.len());
    for b in rows {
        let e: [f64; P] = std::array::from_fn(|j| b.get(j).copied().unwrap_or(0.0));
        let (v, ix) = reduce::<P>(&prev, &a);
        let mut bits = [0u8; P];
        for j in 0..P {
            prev[j] = if live[j] { v[j] + e[j] } else { NEG };
            bits[j] = ix[j] as u8;
        }
        back.push(bits);
    }
    let mut state = 0;
    for j in 1..k.min(P) {
        if prev[j] > prev[state] {
            state = j;
        }
    }
    let log_prob = prev[state];
    let mut states = vec![0usize; back.len() + 1];
    if let Some(s) = states.last_mut() {
        *s = state;
    }
    for (slot, bits) in states.iter_mut().rev().skip(1).zip(back.iter().rev()) {
        state = usize::from(bits[state % P]);
        *slot = state;
    }
    ViterbiPath { states, log_prob }
}

/// Lanes of scores and the predecessors they come from.
type Lanes<const P: usize> = ([f64; P], [f64; P]);

/// Predecessor `i`'s candidates `prev[i] + log a[i][j]` for every lane `j`.
#[inline(always)]
fn leaf<const P: usize>(prev: &[f64; P], a: &[[f64; P]; P], i: usize) -> Lanes<P> {
    let d = prev[i % P];
    let row = &a[i % P];
    (std::array::from_fn(|j| d + row[j]), [i as f64; P])
}

/// Per lane, the right candidates where strictly greater, else the left
/// (lower-index) ones.
#[inline(always)]
fn pick<const P: usize>(l: Lanes<P>, r: Lanes<P>) -> Lanes<P> {
    let right: [bool; P] = std::array::from_fn(|j| r.0[j] > l.0[j]);
    (
        std::array::from_fn(|j| if right[j] { r.0[j] } else { l.0[j] }),
        std::array::from_fn(|j| if right[j] { r.1[j] } else { l.1[j] }),
    )
}

/// The balanced tree of [`pick`]s over the `P` predecessors (4 or 8).
#[inline(always)]
fn reduce<const P: usize>(prev: &[f64; P], a: &[[f64; P]; P]) -> Lanes<P> {
    let l = |i| leaf::<P>(prev, a, i);
    let low = pick(pick(l(0), l(1)), pick(l(2), l(3)));
    if P <= 4 {
        return low;
    }
    let high = pick(pick(l(4), l(5)), pick(l(6), l(7)));
    pick(low, high)
}

/// The small-K decoder for `k` with the fastest instructions this CPU has.
fn select_small(k: usize) -> SmallFn {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            return if k <= 4 {
                small_avx2::<1>
            } else {
                small_avx2::<2>
            };
        }
    }
    if k <= 4 {
        small::<4>
    } else {
        small::<8>
    }
}

#[cfg(target_arch = "x86_64")]
fn small_avx2<const H: usize>(pi: &[f64], b: &[f64], a: &[f64], k: usize) -> ViterbiPath {
    // SAFETY: only selected by `select_small` after detecting AVX2, for
    // 3 <= k <= 4 H.
    unsafe { small_avx2_impl::<H>(pi, b, a, k) }
}

/// `v` with its lanes permuted: lane `l` takes lane `l ^ x` (`x < 4`).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn xor_lanes(v: std::arch::x86_64::__m256d, x: usize) -> std::arch::x86_64::__m256d {
    use std::arch::x86_64::*;
    match x {
        0 => v,
        1 => _mm256_permute_pd::<0b0101>(v),
        2 => _mm256_permute2f128_pd::<0x01>(v, v),
        _ => _mm256_permute_pd::<0b0101>(_mm256_permute2f128_pd::<0x01>(v, v)),
    }
}

/// [`small`] with AVX2 for `P = 4 H` lanes in `H` registers of 4.
///
/// No broadcasts: candidate `s` of lane `j` is predecessor `j ^ s`, whose
/// score is lane `j ^ s` of the previous scores, reached by an in-register
/// permutation (and, for `s >= 4`, the other register), plus the matrix
/// entry `log a[j ^ s][j]` laid out once per `s`. Only the maxima (a
/// balanced tree of `max`) are on the step-to-step dependency chain; the
/// backpointer, the lowest predecessor index whose candidate equals the
/// maximum, is computed beside it. Same sums, same maxima, same
/// lowest-index argmax as [`small`] and the general decoder.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn small_avx2_impl<const H: usize>(
    log_pi: &[f64],
    emissions: &[f64],
    log_a: &[f64],
    k: usize,
) -> ViterbiPath {
    use std::arch::x86_64::*;
    const NEG: f64 = f64::NEG_INFINITY;
    let p = 4 * H;
    let at = |i: usize, j: usize| {
        if i < k && j < k {
            log_a.get(i * k + j).copied().unwrap_or(NEG)
        } else {
            NEG
        }
    };
    let lanes = |f: &dyn Fn(usize) -> f64| _mm256_setr_pd(f(0), f(1), f(2), f(3));
    let zero = _mm256_setzero_pd();
    let mut d = [[zero; 8]; H];
    let mut idx = [[zero; 8]; H];
    for h in 0..H {
        for s in 0..p {
            d[h][s] = lanes(&|l| at((4 * h + l) ^ s, 4 * h + l));
            idx[h][s] = lanes(&|l| (((4 * h + l) ^ s) + 8) as f64);
        }
    }
    let live = |j: usize| if j < k { -1i64 } else { 0 };
    let mask: [__m256i; H] = std::array::from_fn(|h| {
        _mm256_setr_epi64x(
            live(4 * h),
            live(4 * h + 1),
            live(4 * h + 2),
            live(4 * h + 3),
        )
    });
    let mut rows = emissions.chunks_exact(k);
    let mut prev = [_mm256_set1_pd(NEG); 2];
    if let Some(b) = rows.next() {
        for (h, v) in prev.iter_mut().enumerate().take(H) {
            let x = |l: usize| {
                let j = 4 * h + l;
                match (log_pi.get(j), b.get(j)) {
                    (Some(p), Some(b)) if j < k => p + b,
                    _ => NEG,
                }
            };
            *v = lanes(&x);
        }
    }
    let mut back = vec![0u64; rows.len()];
    let [mut p0, mut p1] = prev;
    for (b, slot) in rows.zip(back.iter_mut()) {
        if H == 1 {
            let e = _mm256_maskload_pd(b.as_ptr(), mask[0]);
            let (n0, w0) = half::<false>(p0, p0, &d[0], &idx[0], e);
            p0 = n0;
            *slot = u64::from(w0);
        } else {
            let e0 = _mm256_maskload_pd(b.as_ptr(), mask[0]);
            let e1 = _mm256_maskload_pd(b.as_ptr().add(4), mask[H - 1]);
            let (n0, w0) = half::<true>(p0, p1, &d[0], &idx[0], e0);
            let (n1, w1) = half::<true>(p1, p0, &d[H - 1], &idx[H - 1], e1);
            (p0, p1) = (n0, n1);
            *slot = u64::from(w0) | (u64::from(w1) << 32);
        }
    }
    let prev = [p0, p1];
    let mut last = [NEG; 8];
    for (h, v) in prev.iter().enumerate() {
        _mm256_storeu_pd(last.as_mut_ptr().add(4 * h), *v);
    }
    let mut state = 0;
    for j in 1..k.min(p) {
        if last[j] > last[state] {
            state = j;
        }
    }
    let log_prob = last[state];
    let mut states = vec![0usize; back.len() + 1];
    if let Some(s) = states.last_mut() {
        *s = state;
    }
    for (slot, bits) in states.iter_mut().rev().skip(1).zip(back.iter().rev()) {
        state = ((bits >> (8 * (state % 8))) & 0xFF) as usize;
        *slot = state;
    }
    ViterbiPath { states, log_prob }
}

/// One register of 4 destination lanes of one step: the maxima of the
/// candidates `s < 4` (predecessors in `same`) and, when `EIGHT`, `s >= 4`
/// (in `other`), plus the emissions `e`; and the 4 backpointer bytes.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn half<const EIGHT: bool>(
    same: std::arch::x86_64::__m256d,
    other: std::arch::x86_64::__m256d,
    d: &[std::arch::x86_64::__m256d; 8],
    idx: &[std::arch::x86_64::__m256d; 8],
    e: std::arch::x86_64::__m256d,
) -> (std::arch::x86_64::__m256d, u32) {
    use std::arch::x86_64::*;
    let c0 = _mm256_add_pd(same, d[0]);
    let c1 = _mm256_add_pd(xor_lanes(same, 1), d[1]);
    let c2 = _mm256_add_pd(xor_lanes(same, 2), d[2]);
    let c3 = _mm256_add_pd(xor_lanes(same, 3), d[3]);
    let low = _mm256_max_pd(_mm256_max_pd(c0, c1), _mm256_max_pd(c2, c3));
    // `idx` holds predecessor + 8 (8.0 to 15.0: biased exponent 0x402).
    // Where the candidate is the maximum, that; else `idx | 1024.0` as bits
    // (exponent 0x402 | 0x409 = 0x40B: at least 4096.0, finite).
    let big = _mm256_set1_pd(1024.0);
    let pick = |c: __m256d, m: __m256d, i: __m256d| {
        _mm256_or_pd(i, _mm256_andnot_pd(_mm256_cmp_pd::<_CMP_EQ_OQ>(c, m), big))
    };
    let (m, lowest) = if EIGHT {
        let c4 = _mm256_add_pd(other, d[4]);
        let c5 = _mm256_add_pd(xor_lanes(other, 1), d[5]);
        let c6 = _mm256_add_pd(xor_lanes(other, 2), d[6]);
        let c7 = _mm256_add_pd(xor_lanes(other, 3), d[7]);
        let high = _mm256_max_pd(_mm256_max_pd(c4, c5), _mm256_max_pd(c6, c7));
        let m = _mm256_max_pd(low, high);
        let a = _mm256_min_pd(pick(c0, m, idx[0]), pick(c1, m, idx[1]));
        let b = _mm256_min_pd(pick(c2, m, idx[2]), pick(c3, m, idx[3]));
        let c = _mm256_min_pd(pick(c4, m, idx[4]), pick(c5, m, idx[5]));
        let f = _mm256_min_pd(pick(c6, m, idx[6]), pick(c7, m, idx[7]));
        (m, _mm256_min_pd(_mm256_min_pd(a, b), _mm256_min_pd(c, f)))
    } else {
        let a = _mm256_min_pd(pick(c0, low, idx[0]), pick(c1, low, idx[1]));
        let b = _mm256_min_pd(pick(c2, low, idx[2]), pick(c3, low, idx[3]));
        (low, _mm256_min_pd(a, b))
    };
    let i32s = _mm256_cvtpd_epi32(_mm256_sub_pd(lowest, _mm256_set1_pd(8.0)));
    let i16s = _mm_packs_epi32(i32s, i32s);
    let i8s = _mm_packus_epi16(i16s, i16s);
    (_mm256_add_pd(m, e), _mm_cvtsi128_si32(i8s) as u32)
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
    use super::super::model::DenseTransitions;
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

    /// The small-K decoders (portable and AVX2) give the general decoder's
    /// path and score (lattice + recomputed predecessors) bit for bit,
    /// ties and impossible states included, for every K from 3 to 8.
    #[test]
    fn small_k_matches_the_general_decoder() {
        let mut x: u64 = 0x2545_F491_4F6C_DD1D;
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
        for k in 3..=SMALL_MAX {
            for t_len in (1..=24).chain([257, 1000]) {
                for _ in 0..10 {
                    let log_pi: Vec<f64> = (0..k).map(|_| next()).collect();
                    let a: Vec<f64> = (0..k * k).map(|_| next()).collect();
                    let emissions: Vec<f64> = (0..t_len * k).map(|_| next()).collect();
                    let mut lattice = vec![0.0; t_len * k];
                    forward_with::<8>(&log_pi, &emissions, &a, k, &mut lattice);
                    let dense = DenseTransitions::from_log(k, &a).expect("valid");
                    let expected = backtrack(&lattice, dense.log_matrix_transposed(), k, t_len);
                    let mut decoders: Vec<(&str, SmallFn)> =
                        vec![("portable", if k <= 4 { small::<4> } else { small::<8> })];
                    #[cfg(target_arch = "x86_64")]
                    if std::arch::is_x86_feature_detected!("avx2") {
                        decoders.push((
                            "avx2",
                            if k <= 4 {
                                small_avx2::<1>
                            } else {
                                small_avx2::<2>
                            },
                        ));
                    }
                    for (name, decode) in decoders {
                        let got = decode(&log_pi, &emissions, &a, k);
                        assert_eq!(got.states, expected.states, "{name}, K = {k}, T = {t_len}");
                        assert_eq!(
                            got.log_prob.to_bits(),
                            expected.log_prob.to_bits(),
                            "{name}, K = {k}, T = {t_len}"
                        );
                    }
                }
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
