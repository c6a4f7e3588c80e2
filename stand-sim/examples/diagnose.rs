//! One demonstration of one truth script, decoded: per resource, the share
//! of frames whose decoded association is the label, and the most frequent
//! confusions; then the learned script and its reaction delays.
//!
//! ```text
//! cargo run --release -p stand-sim --example diagnose -- SCRIPT.pf [realistic|ideal] [SEED]
//! ```

use std::collections::BTreeMap;

use playful::Library;
use stand_sim::scenario::{self, HumanKind};
use stand_sim::visitor::Behavior;
use stand_sim::WorldConfig;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args
        .first()
        .ok_or("usage: diagnose SCRIPT.pf [realistic|ideal] [SEED]")?;
    let kind = args
        .get(1)
        .map(|k| HumanKind::from_name(k).ok_or("realistic or ideal"))
        .transpose()?
        .unwrap_or_default();
    let seed: u64 = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(1);
    let text = std::fs::read_to_string(path)?;
    let truth = playful::compile_str(path, &text, &Library::pepper())?;
    let world = WorldConfig::default();
    let mut visitor = scenario::visitor_for(kind, Behavior::Approach, &world, seed)?;
    let rec = scenario::demonstrate_as(kind, &truth, &world, &mut *visitor, None, seed)?;
    let learned = lrpd_core::learn(&rec.demonstration, &Library::pepper(), &Default::default())?;
    for r in &learned.report.resources {
        let mut decoded = vec![String::new(); rec.demonstration.frames.len()];
        for s in &r.segments {
            for d in decoded.iter_mut().take(s.end + 1).skip(s.start) {
                *d = s.association.clone();
            }
        }
        let labels: Vec<String> = rec
            .labels
            .iter()
            .filter(|l| l.resource.name() == r.resource)
            .map(|l| l.label.map_or("free".to_string(), |l| l.to_string()))
            .collect();
        let mut confusion: BTreeMap<(String, String), usize> = BTreeMap::new();
        for (d, l) in decoded.iter().zip(&labels) {
            *confusion.entry((l.clone(), d.clone())).or_default() += 1;
        }
        let same: usize = confusion
            .iter()
            .filter(|((l, d), _)| l == d)
            .map(|(_, n)| n)
            .sum();
        println!(
            "{}: {:.3} of frames",
            r.resource,
            same as f64 / labels.len().max(1) as f64
        );
        let mut wrong: Vec<_> = confusion.iter().filter(|((l, d), _)| l != d).collect();
        wrong.sort_by(|a, b| b.1.cmp(a.1));
        for ((l, d), n) in wrong.iter().take(4) {
            println!("    label {l:<22} decoded {d:<22} {n} frames");
        }
    }
    if let Ok(which) = std::env::var("DIAGNOSE_SEGMENTS") {
        for r in learned
            .report
            .resources
            .iter()
            .filter(|r| r.resource == which)
        {
            for s in r.segments.iter().filter(|s| s.end - s.start >= 10) {
                println!(
                    "    {:<24} t {:6.2}-{:6.2}  d {:.2}-{:.2}",
                    s.association, s.t[0], s.t[1], s.d[0], s.d[1]
                );
            }
        }
    }
    println!("{}", learned.text);
    for d in &learned.report.delays {
        println!("delay {}: {:.2} s", d.resource, d.delay_s);
    }
    Ok(())
}
