//! The whole loop in one program: a simulated human demonstrates a
//! ground-truth strategy, the learner turns the recording into a Playful
//! script, the script runs the Pepper — interpreted (the script learned
//! now, from any truth given at run time) and compiled with `playful!` (the
//! checked-in `examples/scripts/learned/demonstrator2-learned.pf`) — in the
//! paper's three scenarios and on a real ETH/UCY pedestrian track, and the
//! measures of [`stand_sim::fidelity`] say whether the strategy is reproduced.
//!
//! Writes into the output directory: `learned.pf`, `metrics.json`,
//! `states.{svg,png}` (the demonstration's decoded activations against `d`,
//! like the paper's figure "states"), `demonstration.{svg,png}` (figure
//! "generalization" a) and `robot-<scenario>.{svg,png}` (b, c, d and the
//! track: the Pepper running the learned script).
//!
//! ```text
//! cargo run --example whole_loop -- [TRUTH.pf] [--out DIR] [--seed N]
//! ```
//!
//! Defaults: `examples/scripts/demonstrator2.pf`, `lrpd-out/whole-loop`,
//! seed 1 (the seed of the checked-in learned script).

use std::error::Error;
use std::path::{Path, PathBuf};

use lrpd_core::Learned;
use playful::{Library, Program};
use playful_macro::playful;
use stand_sim::eth_ucy::{self, LongEnough};
use stand_sim::fidelity::{self, compare_runs, ClosedLoop, Scenario, Sweep};
use stand_sim::scenario::demonstrate;
use stand_sim::Behavior;
use stand_sim::MocapNoise;
use stand_sim::ScriptPolicy;
use stand_sim::{plot_timeline, plot_top_down, Timeline, TimelineSample, TopDown, WorldConfig};

playful! {
    mod compiled;
    library = pepper;
    file = "examples/scripts/learned/demonstrator2-learned.pf";
}

stand_sim::compiled_policy!(Compiled, compiled);

struct Args {
    truth: PathBuf,
    out: PathBuf,
    seed: u64,
}

fn args() -> Result<Args, String> {
    let mut a = Args {
        truth: PathBuf::from("examples/scripts/demonstrator2.pf"),
        out: PathBuf::from("lrpd-out/whole-loop"),
        seed: 1,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--out" => a.out = it.next().ok_or("--out needs a directory")?.into(),
            "--seed" => {
                let s = it.next().ok_or("--seed needs a number")?;
                a.seed = s
                    .parse()
                    .map_err(|_| format!("--seed `{s}`: not a number"))?;
            }
            "-h" | "--help" => {
                return Err("usage: whole_loop [TRUTH.pf] [--out DIR] [--seed N]".to_string())
            }
            _ if arg.starts_with('-') => return Err(format!("unknown option `{arg}`")),
            _ => a.truth = arg.into(),
        }
    }
    Ok(a)
}

/// The demonstration's decoded activations against `d` (figure "states").
fn states_timeline(
    learned: &Learned,
    demo: &lrpd_core::demo::Demonstration,
    lib: &Library,
) -> Timeline {
    let resources = learned
        .activations
        .iter()
        .map(|ra| {
            lib.resources
                .get(ra.resource)
                .map(|r| r.name.clone())
                .unwrap_or_default()
        })
        .collect();
    let samples = demo
        .frames
        .iter()
        .enumerate()
        .map(|(i, f)| TimelineSample {
            d: f.d(),
            labels: learned
                .activations
                .iter()
                .map(|ra| {
                    let s = *ra.path.get(i)?;
                    let (motor, assoc) = ra.states.get(s)?;
                    Some(assoc.label(&lib.motors.get(*motor)?.name))
                })
                .collect(),
        })
        .filter(|s| s.d.is_finite())
        .collect();
    Timeline { resources, samples }
}

fn eth_track(world: &WorldConfig) -> Result<Scenario, Box<dyn Error>> {
    let path = Path::new(eth_ucy::DATA_DIR).join("biwi_eth.txt");
    if !path.is_file() {
        return Err(format!("the ETH/UCY data is missing: expected {}", path.display()).into());
    }
    let (info, track) = eth_ucy::pick(&path, &LongEnough::default())?;
    Ok(Scenario::track(
        format!("biwi_eth-{}", info.id),
        track,
        world,
    ))
}

fn line(c: &ClosedLoop) -> String {
    let per: Vec<String> = c
        .commands
        .iter()
        .map(|r| format!("{} {:5.1}%", r.resource, 100.0 * r.agreement))
        .collect();
    format!(
        "  {:<14} behavior {:5.1}% | commands all four {:5.1}% | {} | distance mean {:.3} m max {:.3} m | reproduced: {}",
        c.scenario,
        100.0 * c.behavior_agreement,
        100.0 * c.command_agreement,
        per.join(", "),
        c.mean_distance_m,
        c.max_distance_m,
        c.behavior_reproduced
    )
}

fn run() -> Result<(), Box<dyn Error>> {
    let args = args()?;
    let lib = Library::pepper();
    let text = std::fs::read_to_string(&args.truth)
        .map_err(|e| format!("cannot read {}: {e}", args.truth.display()))?;
    let truth: Program = playful::compile_str(&args.truth.display().to_string(), &text, &lib)?;
    let world = WorldConfig::default();

    // 1. Demonstrate.
    let rec = demonstrate(
        &truth,
        Behavior::Approach,
        args.seed,
        &MocapNoise::seeded(args.seed),
    )?;
    let demo = &rec.demonstration;
    println!(
        "demonstration: {} frames, {:.1} s (seed {})",
        demo.frames.len(),
        demo.frames.last().map_or(0.0, |f| f.t),
        args.seed
    );

    // 2. Learn.
    let learned = lrpd_core::learn(demo, &lib, &Default::default())?;
    println!("--- truth ({})\n{}", args.truth.display(), text.trim_end());
    println!("--- learned\n{}", learned.text);
    let same_as_compiled = compiled::SCRIPT.ends_with(&learned.text);
    println!(
        "the compiled module (demonstrator2-learned.pf) {} the script learned now",
        if same_as_compiled {
            "is"
        } else {
            "differs from"
        }
    );

    // 3. Run the robot: interpreted (learned now) and compiled (checked in).
    let mut scenarios = Scenario::scripted();
    scenarios.push(eth_track(&world)?);
    let open = fidelity::open_loop(&learned.program, &truth, &Sweep::default())?.open_loop;
    let mut interpreted = Vec::new();
    let mut compiled_runs = Vec::new();
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    let thresholds = fidelity::BehaviorThresholds::default();
    for s in &scenarios {
        let truth_run = s.run(&mut ScriptPolicy::new(truth.clone())?, args.seed)?;
        let learned_run = s.run(&mut ScriptPolicy::new(learned.program.clone())?, args.seed)?;
        let compiled_run = s.run(&mut Compiled(compiled::Behavior::new()), args.seed)?;
        interpreted.push(compare_runs(
            s.name(),
            args.seed,
            &learned_run,
            &truth_run,
            &thresholds,
        ));
        compiled_runs.push(compare_runs(
            s.name(),
            args.seed,
            &compiled_run,
            &truth_run,
            &thresholds,
        ));
        let name = s.name();
        plot_top_down(
            &TopDown::from_trajectory(&learned_run, "robot (learned script)"),
            &format!("Pepper running the learned script: {name}"),
            &args.out.join(format!("robot-{name}.svg")),
            &args.out.join(format!("robot-{name}.png")),
        )?;
    }

    // 4. Plots of the demonstration.
    plot_timeline(
        &states_timeline(&learned, demo, &lib),
        "demonstration: decoded activations",
        &args.out.join("states.svg"),
        &args.out.join("states.png"),
    )?;
    plot_top_down(
        &TopDown::from_demonstration(demo, &world, "demonstrator"),
        "demonstration (simulated, mocap)",
        &args.out.join("demonstration.svg"),
        &args.out.join("demonstration.png"),
    )?;

    // 5. Metrics.
    println!("open loop (d 6.0 -> 0.0 by 0.005):");
    for r in &open {
        println!("  {:<20} {:5.1}%", r.resource, 100.0 * r.agreement);
    }
    println!("closed loop, the script learned now (interpreter) vs the truth:");
    for c in &interpreted {
        println!("{}", line(c));
    }
    println!("closed loop, demonstrator2-learned.pf (playful!) vs the truth:");
    for c in &compiled_runs {
        println!("{}", line(c));
    }
    let reproduced = interpreted.iter().all(|c| c.behavior_reproduced);
    println!("strategy reproduced in every scenario: {reproduced}");
    // The script learned now, interpreted; and the checked-in one, compiled.
    let json = serde_json::to_string_pretty(&serde_json::json!({
        "truth": args.truth.display().to_string(),
        "seed": args.seed,
        "learned_script": learned.text,
        "open_loop": open,
        "closed_loop_interpreted": interpreted,
        "closed_loop_compiled": compiled_runs,
    }))?;
    std::fs::write(args.out.join("metrics.json"), json + "\n")?;
    std::fs::write(args.out.join("learned.pf"), &learned.text)?;
    println!(
        "wrote {}/{{learned.pf, metrics.json, states, demonstration, robot-*}}.{{svg,png}}",
        args.out.display()
    );
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("whole_loop: {e}");
        std::process::exit(1);
    }
}
