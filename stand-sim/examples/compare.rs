//! Two scripts run side by side in one closed-loop scenario: every half
//! second, d, both robots' positions, headings, gazes and commands (a
//! developer tool for reading why a learned script's behavior differs).
//!
//! ```text
//! cargo run --release -p stand-sim --example compare -- TRUTH.pf LEARNED.pf [approach|pass-by|return|track:N] [SEED]
//! ```
//!
//! `track:N`: the harness's N-th bundled ETH/UCY pedestrian (from 0).

use playful::Library;
use stand_sim::fidelity::Scenario;
use stand_sim::Behavior;
use stand_sim::ScriptPolicy;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: compare TRUTH.pf LEARNED.pf [approach|pass-by|return|track:N] [SEED]";
    let load = |i: usize| -> Result<playful::Program, Box<dyn std::error::Error>> {
        let path = args.get(i).ok_or(usage)?;
        let text = std::fs::read_to_string(path)?;
        Ok(playful::compile_str(path, &text, &Library::pepper())?)
    };
    let (truth, learned) = (load(0)?, load(1)?);
    let scenario = match args.get(2).map(String::as_str).unwrap_or("approach") {
        "approach" => Scenario::Scripted(Behavior::Approach),
        "pass-by" => Scenario::Scripted(Behavior::PassBy),
        "return" => Scenario::Scripted(Behavior::Return),
        other => {
            let n: usize = other
                .strip_prefix("track:")
                .and_then(|n| n.parse().ok())
                .ok_or(usage)?;
            let (name, track) = stand_sim::eth_ucy::bundled_tracks(n + 1)?
                .into_iter()
                .nth(n)
                .ok_or("no such bundled track")?;
            println!("track {name}");
            Scenario::track(name, track, &stand_sim::WorldConfig::default())
        }
    };
    let seed: u64 = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(1);
    let a = scenario.run(&mut ScriptPolicy::new(truth)?, seed)?;
    let b = scenario.run(&mut ScriptPolicy::new(learned)?, seed)?;
    let stand = a.world.stand();
    for (x, y) in a.ticks.iter().zip(&b.ticks).step_by(50) {
        let d = nalgebra::distance(&x.visitor, &stand);
        let fmt = |l: [Option<stand_sim::Label>; 4]| {
            l.iter()
                .map(|l| l.map_or("-".to_string(), |l| l.to_string()))
                .collect::<Vec<_>>()
                .join(", ")
        };
        println!(
            "t={:5.1} d={:4.2} truth ({:5.2},{:5.2}) yaw {:5.2} head {:5.2} | learned ({:5.2},{:5.2}) yaw {:5.2} head {:5.2}\n    truth: {}\n    learned: {}",
            x.t,
            d,
            x.pose.position.x,
            x.pose.position.y,
            x.pose.yaw,
            x.head_yaw,
            y.pose.position.x,
            y.pose.position.y,
            y.pose.yaw,
            y.head_yaw,
            fmt(x.commands.labels()),
            fmt(y.commands.labels()),
        );
    }
    Ok(())
}
