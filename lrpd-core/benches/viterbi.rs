//! Viterbi decoder throughput, in state transitions per second (T·K·K per decode).
//!
//! The problems come from the SplitMix64 generator also implemented in
//! `scripts/hmmlearn_bench.py`, so hmmlearn is timed on identical matrices.
//! Run: `cargo bench -p lrpd-core --bench viterbi`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use lrpd_core::hmm::{viterbi_dense, viterbi_structured, DenseTransitions, Emissions, Transitions};

/// SplitMix64, identical to the Python benchmark's generator.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// A probability vector: (u + 0.01) normalised by a left-to-right sum.
    fn distribution(&mut self, k: usize) -> Vec<f64> {
        let w: Vec<f64> = (0..k).map(|_| self.uniform() + 0.01).collect();
        let mut s = 0.0;
        for x in &w {
            s += x;
        }
        w.iter().map(|x| x / s).collect()
    }
}

/// One benchmark problem: start probabilities, transition matrix (row-major,
/// linear) and log-emissions (T × K), drawn in that order from seed `k`.
struct Problem {
    startprob: Vec<f64>,
    transmat: Vec<f64>,
    emissions: Emissions,
}

fn problem(k: usize, t: usize) -> Problem {
    let mut rng = SplitMix64(k as u64);
    let startprob = rng.distribution(k);
    let mut transmat = Vec::with_capacity(k * k);
    for _ in 0..k {
        transmat.extend(rng.distribution(k));
    }
    let data: Vec<f64> = (0..t * k).map(|_| -10.0 * rng.uniform()).collect();
    let emissions = match Emissions::new(t, k, data) {
        Ok(e) => e,
        Err(e) => panic!("benchmark emissions: {e}"),
    };
    Problem {
        startprob,
        transmat,
        emissions,
    }
}

fn bench_dense(c: &mut Criterion) {
    let t = 10_000;
    let mut group = c.benchmark_group("viterbi_dense");
    group.sample_size(20);
    for k in [2usize, 16, 32, 64] {
        let p = problem(k, t);
        let log_pi: Vec<f64> = p.startprob.iter().map(|x| x.ln()).collect();
        let a = match DenseTransitions::from_probs(k, &p.transmat) {
            Ok(a) => a,
            Err(e) => panic!("benchmark transitions: {e}"),
        };
        group.throughput(Throughput::Elements((t * k * k) as u64));
        group.bench_with_input(BenchmarkId::new("T=10000", k), &k, |b, _| {
            b.iter(|| viterbi_dense(&log_pi, &p.emissions, &a))
        });
    }
    group.finish();
}

fn bench_structured(c: &mut Criterion) {
    let t = 10_000;
    let mut group = c.benchmark_group("viterbi_structured");
    group.sample_size(20);
    for k in [2usize, 16, 64] {
        let p = problem(k, t);
        let log_pi: Vec<f64> = p.startprob.iter().map(|x| x.ln()).collect();
        let sticky = Transitions::Sticky { stay: 0.9 };
        // Elements = T·K·K: the equivalent dense work, for comparison.
        group.throughput(Throughput::Elements((t * k * k) as u64));
        group.bench_with_input(BenchmarkId::new("sticky T=10000", k), &k, |b, _| {
            b.iter(|| viterbi_structured(&log_pi, &p.emissions, &sticky))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_dense, bench_structured);
criterion_main!(benches);
