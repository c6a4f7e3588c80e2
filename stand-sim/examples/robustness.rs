//! The robustness harness ([`stand_sim::harness`]) over the project's truth
//! scripts: for each demonstrator model, each script and seeds 1..=N, one
//! demonstration with an approaching visitor, learned by `lrpd_core::learn`,
//! and the learned script scored against the truth in approach, pass-by and
//! return (visitor seeds 1 and 2) and on five ETH/UCY pedestrians.
//!
//! ```text
//! cargo run --release -p stand-sim --example robustness -- \
//!     [--human realistic|ideal|wide|both] [--seeds N] [--tracks N] [--threads N] \
//!     [--script NAME]... [--unseen N] [--out FILE.json] [--cases] [--pool] \
//!     [--decode-rate HZ] [--head-share S] [--head-gain-given] \
//!     [--arm left|right] [--arm-side-given]
//! ```
//!
//! `--head-share S` (0 < S ≤ 1, default 1): every demonstration as recorded
//! from a person whose head turns only S of the gaze's offset from the
//! trunk ([`stand_sim::scenario::with_head_share`]): people the learner's
//! head models must read by its estimated share
//! (`InverseParams::head_gain`). `--head-gain-given`: the learner takes the
//! head for the gaze (`LearnOptions::estimate_head_gain` off, share 1), as
//! before it estimated the share.
//!
//! `--arm right`: the realistic and wide people gesture with the right arm
//! (`DemonstratorSetup::right_arm`; their shoulder, rest and waving poses
//! mirrored across the trunk). `--arm-side-given`: the learner
//! reads the arm from the left shoulder (`LearnOptions::estimate_arm_side`
//! off), as before it estimated the side.
//!
//! `--decode-rate HZ`: the learner's `LearnOptions::decode_rate_hz` (default
//! 0, every frame; 50 decodes the 100 Hz demonstrations at every other frame).
//!
//! `--unseen N` (or `--unseen A-B`): instead of the project's scripts, the
//! held-out unseen truth scripts 1..=N (or A..=B; random stand strategies,
//! [`stand_sim::harness::unseen_truth`]; `--cases` prints each truth too).
//!
//! `--pool`: each case learns from three pooled demonstrations by the same
//! person (seed), with an approaching, a passing-by and a returning visitor
//! (`lrpd_core::learn_pooled`), instead of one approach.
//!
//! Prints one Markdown table per demonstrator (per script: share of runs
//! with the behavior reproduced, mean command agreement per resource,
//! largest boundary error, mean worst-resource open-loop agreement,
//! structure match, share no longer than the truth; and the total), and
//! writes the same, with every case, as JSON (default
//! `lrpd-out/robustness.json`). `--cases` also prints each learned script.

use std::error::Error;
use std::path::{Path, PathBuf};

use lrpd_core::demo::Demonstration;
use playful::{Library, Program};
use stand_sim::harness::{self, Case, Grid, Summary, Truth};
use stand_sim::scenario::{self, first_walk, DemonstratorSetup, HumanKind};
use stand_sim::Behavior;
use stand_sim::{Target, WorldConfig};

/// The truth scripts: the paper's two strategies and six of the project's.
const SCRIPTS: [&str; 8] = [
    "demonstrator1",
    "demonstrator2",
    "greeter",
    "pointer",
    "watcher",
    "escort",
    "beckoner",
    "flagger",
];

struct Args {
    kinds: Vec<HumanKind>,
    seeds: u64,
    tracks: usize,
    threads: usize,
    scripts: Vec<String>,
    out: PathBuf,
    cases: bool,
    pool: bool,
    unseen: Option<std::ops::RangeInclusive<u64>>,
    decode_rate_hz: f64,
    head_share: f64,
    head_gain_given: bool,
    right_arm: bool,
    arm_side_given: bool,
}

fn args() -> Result<Args, String> {
    let mut a = Args {
        kinds: HumanKind::ALL.to_vec(),
        seeds: 5,
        tracks: 5,
        threads: std::thread::available_parallelism().map_or(2, |n| n.get()),
        scripts: Vec::new(),
        out: PathBuf::from("lrpd-out/robustness.json"),
        cases: false,
        pool: false,
        unseen: None,
        decode_rate_hz: 0.0,
        head_share: 1.0,
        head_gain_given: false,
        right_arm: false,
        arm_side_given: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--human" => {
                let v = value()?;
                a.kinds = match v.as_str() {
                    "both" => HumanKind::ALL.to_vec(),
                    other => vec![HumanKind::from_name(other).ok_or(format!(
                        "--human {other}: expected realistic, ideal, wide or both"
                    ))?],
                };
            }
            "--seeds" => a.seeds = value()?.parse().map_err(|e| format!("--seeds: {e}"))?,
            "--tracks" => a.tracks = value()?.parse().map_err(|e| format!("--tracks: {e}"))?,
            "--threads" => a.threads = value()?.parse().map_err(|e| format!("--threads: {e}"))?,
            "--script" => a.scripts.push(value()?),
            "--out" => a.out = PathBuf::from(value()?),
            "--cases" => a.cases = true,
            "--pool" => a.pool = true,
            "--head-gain-given" => a.head_gain_given = true,
            "--arm-side-given" => a.arm_side_given = true,
            "--arm" => {
                a.right_arm = match value()?.as_str() {
                    "left" => false,
                    "right" => true,
                    other => return Err(format!("--arm {other}: expected left or right")),
                }
            }
            "--decode-rate" => {
                a.decode_rate_hz = value()?
                    .parse()
                    .map_err(|e| format!("--decode-rate: {e}"))?
            }
            "--head-share" => {
                let v: f64 = value()?.parse().map_err(|e| format!("--head-share: {e}"))?;
                if !(v > 0.0 && v <= 1.0) {
                    return Err(format!("--head-share {v}: expected a share in (0, 1]"));
                }
                a.head_share = v;
            }
            "--unseen" => {
                let v = value()?;
                let num = |s: &str| s.parse::<u64>().map_err(|e| format!("--unseen {v}: {e}"));
                a.unseen = Some(match v.split_once('-') {
                    Some((lo, hi)) => num(lo)?..=num(hi)?,
                    None => 1..=num(&v)?,
                });
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    if a.scripts.is_empty() {
        a.scripts = SCRIPTS.iter().map(|s| s.to_string()).collect();
    }
    Ok(a)
}

fn load(name: &str) -> Result<Truth, String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/scripts")
        .join(format!("{name}.pf"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut truth = Truth::compile(&path.display().to_string(), &text, &Library::pepper())?;
    truth.name = name.to_string();
    Ok(truth)
}

/// The set-up of a case: the kind's default; for the ideal demonstrator,
/// the entrance at a stroll when the script's first walk goes to the stand
/// or the intercept (the rule the realistic person follows by default), so
/// that the walk is visible for both.
fn setup(kind: HumanKind, truth: &Program, seed: u64) -> Result<DemonstratorSetup, String> {
    let world = WorldConfig::default();
    match kind {
        HumanKind::Realistic | HumanKind::Wide => {
            scenario::default_setup(kind, truth, &world, seed).map_err(|e| e.to_string())
        }
        HumanKind::Ideal => Ok(match first_walk(truth).map_err(|e| e.to_string())? {
            Some(Target::Stand | Target::Intercept) => DemonstratorSetup::from_entrance(&world),
            _ => DemonstratorSetup::beside_stand(&world),
        }),
    }
}

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn Error>> {
    let args = args()?;
    let scripts = if let Some(range) = args.unseen.clone() {
        range
            .map(|i| {
                let name = format!("unseen{i}");
                Truth::compile(&name, &harness::unseen_truth(i), &Library::pepper())
            })
            .collect::<Result<Vec<_>, String>>()?
    } else {
        args.scripts
            .iter()
            .map(|s| load(s))
            .collect::<Result<Vec<_>, String>>()?
    };
    let runs = harness::default_runs(args.tracks)?;
    let learn = |demos: &[Demonstration]| {
        let options = lrpd_core::LearnOptions {
            decode_rate_hz: args.decode_rate_hz,
            estimate_head_gain: !args.head_gain_given,
            estimate_arm_side: !args.arm_side_given,
            ..Default::default()
        };
        lrpd_core::learn_pooled(demos, &Library::pepper(), &options).map_err(|e| e.to_string())
    };
    let behaviors: Vec<Behavior> = if args.pool {
        vec![Behavior::Approach, Behavior::PassBy, Behavior::Return]
    } else {
        vec![Behavior::Approach]
    };
    let mut report = serde_json::Map::new();
    for kind in &args.kinds {
        let kind = *kind;
        let behaviors = &behaviors;
        let demonstrate = move |truth: &Program, seed: u64| {
            let world = WorldConfig::default();
            let mut setup = setup(kind, truth, seed)?;
            setup.right_arm = args.right_arm;
            behaviors
                .iter()
                .map(|b| {
                    let mut visitor =
                        scenario::visitor_for(kind, *b, &world, seed).map_err(|e| e.to_string())?;
                    let mut demo = scenario::demonstrate_as(
                        kind,
                        truth,
                        &world,
                        &mut *visitor,
                        Some(&setup),
                        seed,
                    )
                    .map_err(|e| e.to_string())?;
                    scenario::with_head_share(&mut demo.demonstration, args.head_share);
                    Ok(demo)
                })
                .collect::<Result<Vec<_>, String>>()
        };
        let grid = Grid {
            demonstrator: if args.pool {
                format!("{} (3 pooled)", kind.name())
            } else {
                kind.name().to_string()
            },
            scripts: scripts.clone(),
            seeds: (1..=args.seeds).collect(),
            runs: runs.clone(),
            demonstrate: &demonstrate,
            learn: &learn,
            threads: args.threads,
        };
        let started = std::time::Instant::now();
        let cases: Vec<Case> = harness::run_grid(&grid);
        let rows: Vec<Summary> = harness::summaries(&grid, &cases);
        if args.cases {
            for c in &cases {
                if let Some(i) = c.script.strip_prefix("unseen").and_then(|i| i.parse().ok()) {
                    println!("--- truth {}:\n{}", c.script, harness::unseen_truth(i));
                }
                println!(
                    "--- {} seed {} ({}): reproduced {}/{}, worst open loop {:.2}{}\n{}",
                    c.script,
                    c.seed,
                    kind.name(),
                    c.reproduced(),
                    grid.runs.len(),
                    c.worst_open_loop,
                    c.error
                        .as_ref()
                        .map(|e| format!(", error: {e}"))
                        .unwrap_or_default(),
                    c.learned
                );
                for r in c.runs.iter().filter(|r| !r.behavior_reproduced) {
                    println!(
                        "    {} {}: {:.2} (position {:.2}, heading {:.2}, gaze {:.2}, hand {:.2})",
                        r.scenario,
                        r.seed,
                        r.behavior_agreement,
                        r.checks.position,
                        r.checks.heading,
                        r.checks.gaze,
                        r.checks.hand
                    );
                }
            }
        }
        println!("{}", harness::render(&grid.demonstrator, &rows));
        println!(
            "({} cases x {} runs in {:.1} s)\n",
            cases.len(),
            grid.runs.len(),
            started.elapsed().as_secs_f64()
        );
        report.insert(
            kind.name().to_string(),
            serde_json::json!({
                "runs": grid.runs.iter().map(|(s, seed)| format!("{} (seed {seed})", s.name())).collect::<Vec<_>>(),
                "summary": rows,
                "cases": cases,
            }),
        );
    }
    if let Some(dir) = args.out.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)?;
        }
    }
    let json = serde_json::to_string_pretty(&report)? + "\n";
    let tmp = args.out.with_extension("json.tmp");
    std::fs::write(&tmp, json)?;
    std::fs::rename(&tmp, &args.out)?;
    println!("wrote {}", args.out.display());
    Ok(())
}
