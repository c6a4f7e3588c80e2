//! The thread CPU time of one `lrpd_core::learn` (the measure of
//! learning time, on one core), best of N, for 1, 10 and 60 minutes at
//! 100 Hz: the same demonstrations as `cargo bench --bench learn` (one
//! simulated demonstration of demonstrator 2's strategy tiled end to end).
//!
//! `cargo run --release --example learn_time -- [--runs N] [--minutes 1,10,60] [--decode-rate HZ]`
//!
//! `--decode-rate HZ` sets `LearnOptions::decode_rate_hz` (default 0: every
//! frame; 50: every other frame of the 100 Hz recording).
//!
//! It prints the best and the median wall time and CPU time of the
//! calling thread, read from `/proc/thread-self/schedstat` (Linux; the other
//! core's load shows less there than in wall time). The learner decodes
//! long recordings on two threads when it has two cores, so the calling
//! thread's CPU time is then only its share: the one-core figure is the
//! run pinned to one core, `taskset -c 1 ...`, where the learner uses one
//! thread. To compare two builds, run their binaries
//! (`target/release/examples/learn_time`) in turn.

use playful::Library;
use stand_sim::{scenario, Behavior, MocapNoise};

/// This thread's CPU time so far, ns (`None` off Linux).
fn thread_cpu_ns() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

/// "best B ms, median M ms" of `times` (ms, not empty).
fn best_and_median(times: &mut [f64]) -> String {
    times.sort_by(f64::total_cmp);
    let median = times.get(times.len() / 2).copied().unwrap_or(f64::NAN);
    let best = times.first().copied().unwrap_or(f64::NAN);
    format!("best {best:.1} ms, median {median:.1} ms")
}

fn main() {
    let mut runs = 11usize;
    let mut minutes = vec![1.0, 10.0, 60.0];
    let mut decode_rate_hz = 0.0;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--runs" => runs = args.next().and_then(|v| v.parse().ok()).unwrap_or(runs),
            "--decode-rate" => {
                decode_rate_hz = args
                    .next()
                    .and_then(|v| v.parse().ok())
                    .unwrap_or(decode_rate_hz)
            }
            "--minutes" => {
                minutes = args
                    .next()
                    .map(|v| v.split(',').filter_map(|m| m.parse().ok()).collect())
                    .unwrap_or(minutes)
            }
            other => {
                eprintln!(
                    "unknown argument {other}; usage: learn_time [--runs N] [--minutes 1,10,60] [--decode-rate HZ]"
                );
                std::process::exit(2);
            }
        }
    }
    let lib = Library::pepper();
    let text = include_str!("scripts/demonstrator2.pf");
    let truth = playful::compile_str("demonstrator2.pf", text, &lib).expect("truth checks");
    let rec = scenario::demonstrate(&truth, Behavior::Approach, 1, &MocapNoise::seeded(1))
        .expect("demonstration");
    let options = lrpd_core::LearnOptions {
        decode_rate_hz,
        ..Default::default()
    };
    for &m in &minutes {
        let demo = scenario::tiled(&rec.demonstration, m);
        let (mut walls, mut cpus) = (Vec::new(), Vec::new());
        for _ in 0..runs.max(1) {
            let wall = std::time::Instant::now();
            let cpu = thread_cpu_ns();
            let learned = lrpd_core::learn(&demo, &lib, &options).expect("learns");
            let cpu = match (cpu, thread_cpu_ns()) {
                (Some(a), Some(b)) => Some((b - a) as f64 / 1e6),
                _ => None,
            };
            walls.push(wall.elapsed().as_secs_f64() * 1e3);
            std::hint::black_box(learned);
            cpus.extend(cpu);
        }
        let cpu = if cpus.is_empty() {
            String::new()
        } else {
            format!("; thread CPU {}", best_and_median(&mut cpus))
        };
        println!(
            "{m} min ({} frames), {runs} runs: wall {}{cpu}",
            demo.frames.len(),
            best_and_median(&mut walls)
        );
    }
}
