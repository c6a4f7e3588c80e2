//! Viterbi decoder throughput, in state transitions per second (T·K·K per decode).
//!
//! `viterbi_dense`: the uniform-random problems come from the SplitMix64
//! generator also implemented in `scripts/hmmlearn_bench.py`, so hmmlearn is
//! timed on identical matrices. `viterbi_dense_sticky`: sticky matrices
//! (Dirichlet rows mixed with 0.1 × identity) and Gaussian log-emissions;
//! the side-by-side comparison with hmmlearn on such matrices is
//! `scripts/hmmlearn_bench.py --side --kind sticky` (which feeds both the
//! same numbers through `benches/viterbi_side.rs`).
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

/// A sticky problem: Dirichlet(1) rows (normalised `-ln u`) mixed with
/// 0.1 × identity, Gaussian log-emissions (Box–Muller), drawn from seed `k`.
fn sticky_problem(k: usize, t: usize) -> Problem {
    let mut rng = SplitMix64(1000 + k as u64);
    let dirichlet = |rng: &mut SplitMix64| {
        let w: Vec<f64> = (0..k).map(|_| -(1.0 - rng.uniform()).ln()).collect();
        let s: f64 = w.iter().sum();
        w.into_iter().map(|x| x / s).collect::<Vec<f64>>()
    };
    let startprob = dirichlet(&mut rng);
    let mut transmat = Vec::with_capacity(k * k);
    for i in 0..k {
        let row = dirichlet(&mut rng);
        transmat.extend(
            row.iter()
                .enumerate()
                .map(|(j, p)| 0.9 * p + if i == j { 0.1 } else { 0.0 }),
        );
    }
    let data: Vec<f64> = (0..t * k)
        .map(|_| {
            let (u, v) = (1.0 - rng.uniform(), rng.uniform());
            -1.0 + 2.0 * (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        })
        .collect();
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

/// Every K a learner's model has (3 to 8), odd sizes around the SIMD
/// widths, and the large ones.
const KS: [usize; 15] = [2, 3, 4, 5, 6, 7, 8, 12, 16, 17, 24, 31, 32, 33, 64];

fn bench_dense(c: &mut Criterion) {
    let t = 10_000;
    let mut group = c.benchmark_group("viterbi_dense");
    group.sample_size(20);
    for k in KS {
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
    let mut group = c.benchmark_group("viterbi_dense_sticky");
    group.sample_size(20);
    for k in KS {
        let p = sticky_problem(k, t);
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
