//! Learning time against demonstration length: 1, 10 and 60 minutes at
//! 100 Hz (issue target: the 60-minute learn under 150 ms on one core, cost
//! linear in length).
//!
//! `cargo bench --bench learn`
//!
//! `learn_50hz/60` is the 60-minute demonstration learned with
//! `LearnOptions::decode_rate_hz` 50 (every other frame decoded).
//!
//! `learn_pooled/N` is the same hour as N pooled demonstrations of 60/N
//! minutes each (`lrpd_core::learn_pooled`): pooling is linear in the total
//! length when it stays near `learn/60`.
//!
//! The long demonstrations tile one simulated 30–60 s demonstration of
//! demonstrator 2's strategy end to end (time shifted), so every minute holds
//! the same mix of activity as a real recording.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use playful::Library;
use stand_sim::{scenario, Behavior, MocapNoise};

fn bench(c: &mut Criterion) {
    let lib = Library::pepper();
    let text = include_str!("../examples/scripts/demonstrator2.pf");
    let truth = playful::compile_str("demonstrator2.pf", text, &lib).expect("truth checks");
    let rec = scenario::demonstrate(&truth, Behavior::Approach, 1, &MocapNoise::seeded(1))
        .expect("demonstration");
    let options = lrpd_core::LearnOptions::default();
    let mut group = c.benchmark_group("learn");
    group.sample_size(10);
    for minutes in [1.0, 10.0, 60.0] {
        let demo = scenario::tiled(&rec.demonstration, minutes);
        group.throughput(Throughput::Elements(demo.frames.len() as u64));
        group.bench_with_input(BenchmarkId::from_parameter(minutes), &demo, |b, demo| {
            b.iter(|| lrpd_core::learn(demo, &lib, &options).expect("learns"))
        });
    }
    group.finish();
    let fast = lrpd_core::LearnOptions {
        decode_rate_hz: 50.0,
        ..Default::default()
    };
    let mut group = c.benchmark_group("learn_50hz");
    group.sample_size(10);
    let demo = scenario::tiled(&rec.demonstration, 60.0);
    group.throughput(Throughput::Elements(demo.frames.len() as u64));
    group.bench_with_input(BenchmarkId::from_parameter(60), &demo, |b, demo| {
        b.iter(|| lrpd_core::learn(demo, &lib, &fast).expect("learns"))
    });
    group.finish();
    let mut group = c.benchmark_group("learn_pooled");
    group.sample_size(10);
    for parts in [3usize, 6, 12] {
        let part = scenario::tiled(&rec.demonstration, 60.0 / parts as f64);
        let demos = vec![part; parts];
        let frames: usize = demos.iter().map(|d| d.frames.len()).sum();
        group.throughput(Throughput::Elements(frames as u64));
        group.bench_with_input(BenchmarkId::from_parameter(parts), &demos, |b, demos| {
            b.iter(|| lrpd_core::learn_pooled(demos, &lib, &options).expect("learns"))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
