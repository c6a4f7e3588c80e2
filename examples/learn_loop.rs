//! Demonstrate a ground-truth script with the simulated human, learn from
//! the recording, and print the learned script next to the truth.
//!
//! `cargo run --example learn_loop -- examples/scripts/listing2.pf [seed]`
use stand_sim::{scenario, Behavior, MocapNoise};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args
        .get(1)
        .cloned()
        .unwrap_or("examples/scripts/listing2.pf".into());
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let lib = playful::Library::pepper();
    let text = std::fs::read_to_string(&path).expect("script");
    let truth = playful::compile_str(&path, &text, &lib).expect("truth checks");
    let rec = scenario::demonstrate(&truth, Behavior::Approach, seed, &MocapNoise::seeded(seed))
        .expect("demonstration");
    println!(
        "demonstration: {} frames, {:.1} s",
        rec.demonstration.frames.len(),
        rec.demonstration.frames.last().map(|f| f.t).unwrap_or(0.0)
    );
    let learned = lrpd_core::learn(&rec.demonstration, &lib, &Default::default()).expect("learn");
    println!("--- truth\n{}", text.trim_end());
    println!("--- learned\n{}", learned.text);
    for r in &learned.report.resources {
        println!("{}: agreement {:.3}", r.resource, r.agreement);
        for s in &r.segments {
            if s.end - s.start > 20 {
                println!("   d {:.2}..{:.2}  {}", s.d[0], s.d[1], s.association);
            }
        }
    }
}
