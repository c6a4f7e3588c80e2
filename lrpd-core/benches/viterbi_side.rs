//! The dense Viterbi on problems written by `scripts/hmmlearn_bench.py`, so
//! that hmmlearn and this crate decode the very same log-matrices side by
//! side in one run (the script drives both and compares the paths).
//!
//! `viterbi_side PROBLEM.bin PATH.bin REPEAT` reads the problem (`u64` K,
//! `u64` T, then little-endian `f64`s: π (K), A row-major (K × K),
//! log-emissions (T × K); π and A are linear, as hmmlearn's `_hmmc.viterbi`
//! takes them, and their logs are taken here with the same libm `log`), decodes it REPEAT times, prints
//! `best_s=<seconds> median_s=<seconds> log_prob=<value>` and writes the
//! path as little-endian `u32`s to PATH.bin.
//!
//! Without arguments (as under `cargo bench`) it does nothing: the script
//! runs it.

use std::time::Instant;

use lrpd_core::hmm::{viterbi_dense, DenseTransitions, Emissions};

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let [problem, path_out, repeat] = args.as_slice() else {
        eprintln!("viterbi_side: run by scripts/hmmlearn_bench.py (PROBLEM.bin PATH.bin REPEAT)");
        return;
    };
    let repeat: usize = repeat.parse().expect("REPEAT is a number");
    let bytes = std::fs::read(problem).expect("problem file");
    let word = |i: usize| u64::from_le_bytes(bytes[8 * i..8 * i + 8].try_into().expect("8 bytes"));
    let (k, t) = (word(0) as usize, word(1) as usize);
    let floats: Vec<f64> = bytes[16..]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect();
    assert_eq!(floats.len(), k + k * k + t * k, "problem size");
    let (pi, rest) = floats.split_at(k);
    let (probs, log_b) = rest.split_at(k * k);
    let log_pi: Vec<f64> = pi.iter().map(|p| p.ln()).collect();
    let log_pi = log_pi.as_slice();
    let a = DenseTransitions::from_probs(k, probs).expect("transitions");
    let emissions = Emissions::new(t, k, log_b.to_vec()).expect("emissions");
    let mut times = Vec::with_capacity(repeat);
    let mut path = None;
    for _ in 0..repeat.max(1) {
        let start = Instant::now();
        let p = viterbi_dense(log_pi, &emissions, &a).expect("decodes");
        times.push(start.elapsed().as_secs_f64());
        path = Some(p);
    }
    let path = path.expect("decoded once");
    times.sort_by(f64::total_cmp);
    let out: Vec<u8> = path
        .states
        .iter()
        .flat_map(|&s| (s as u32).to_le_bytes())
        .collect();
    std::fs::write(path_out, out).expect("path file");
    println!(
        "best_s={} median_s={} log_prob={}",
        times[0],
        times[times.len() / 2],
        path.log_prob
    );
}
