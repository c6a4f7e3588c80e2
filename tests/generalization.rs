//! The "not done until": one simulated demonstration of
//! demonstrator 2's strategy is enough. The script learned from it is
//! checked in (`examples/scripts/learned/demonstrator2-learned.pf`), compiled
//! with `playful!`, and the compiled behavior is compared with the ground
//! truth ([`stand_sim::fidelity`]) in the paper's three scenarios — (a)
//! approach, (b) pass-by, (c) return — and on a real pedestrian track from
//! ETH/UCY.

use std::path::{Path, PathBuf};

use playful_macro::playful;
use stand_sim::eth_ucy::{self, LongEnough};
use stand_sim::fidelity::{compare_runs, ClosedLoop, Scenario};
use stand_sim::scenario::demonstrate;
use stand_sim::Behavior;
use stand_sim::MocapNoise;
use stand_sim::ScriptPolicy;
use stand_sim::WorldConfig;

playful! {
    mod learned;
    library = pepper;
    file = "examples/scripts/learned/demonstrator2-learned.pf";
}

/// The demonstration's seed (visitor, human imperfection, mocap noise).
const SEED: u64 = 1;
/// Where the learned script is checked in, relative to the workspace root.
const LEARNED: &str = "examples/scripts/learned/demonstrator2-learned.pf";
const TRUTH: &str = "examples/scripts/demonstrator2.pf";
/// Set to regenerate the learned script instead of checking it.
const REGENERATE: &str = "LRPD_REGENERATE";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn truth() -> playful::Program {
    let text = std::fs::read_to_string(root().join(TRUTH)).expect("the truth script");
    playful::compile_str(TRUTH, &text, &playful::Library::pepper()).expect("the truth checks")
}

/// The file's expected content: a provenance header and the learned text.
fn learned_file_text() -> String {
    let truth = truth();
    let rec = demonstrate(&truth, Behavior::Approach, SEED, &MocapNoise::seeded(SEED))
        .expect("the demonstration runs");
    let learned = lrpd_core::learn(
        &rec.demonstration,
        &playful::Library::pepper(),
        &Default::default(),
    )
    .expect("the learner succeeds");
    format!(
        "# Learned by lrpd_core::learn (default options) from one simulated\n\
         # demonstration of {TRUTH}: stand_sim::scenario::demonstrate,\n\
         # Behavior::Approach, seed {SEED}, MocapNoise::seeded({SEED}).\n\
         # Generated file: regenerate with\n\
         #   {REGENERATE}=1 cargo test -p lrpd --test generalization\n\
         {}",
        learned.text
    )
}

#[test]
fn the_checked_in_learned_script_is_up_to_date() {
    let expected = learned_file_text();
    let path = root().join(LEARNED);
    if std::env::var_os(REGENERATE).is_some() {
        std::fs::create_dir_all(path.parent().expect("a parent")).expect("mkdir");
        std::fs::write(&path, &expected).expect("write the learned script");
    }
    let found = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        found == expected,
        "{LEARNED} is stale (the learner or the simulator changed).\n\
         Regenerate it with `{REGENERATE}=1 cargo test -p lrpd --test generalization`, \
         review the diff and commit it.\n--- checked in\n{found}\n--- learned now\n{expected}"
    );
    // The compiled module is this very file.
    assert_eq!(learned::SCRIPT, found);
}

stand_sim::compiled_policy!(Compiled, learned);

fn eth_track() -> Scenario {
    let path = Path::new(eth_ucy::DATA_DIR).join("biwi_eth.txt");
    assert!(
        Path::new(&path).is_file(),
        "the bundled ETH/UCY data is missing: expected {}",
        path.display()
    );
    let (info, track) = eth_ucy::pick(&path, &LongEnough::default())
        .unwrap_or_else(|e| panic!("no usable pedestrian in {}: {e}", path.display()));
    Scenario::track(
        format!("biwi_eth #{}", info.id),
        track,
        &WorldConfig::default(),
    )
}

/// Compiled learned behavior against the interpreted truth.
fn score(scenario: &Scenario) -> ClosedLoop {
    let mut compiled = Compiled(learned::Behavior::new());
    let mut truth = ScriptPolicy::new(truth()).expect("the Pepper runs the truth");
    let a = scenario.run(&mut compiled, SEED).expect("learned run");
    let b = scenario.run(&mut truth, SEED).expect("truth run");
    compare_runs(scenario.name(), SEED, &a, &b, &Default::default())
}

fn report(c: &ClosedLoop) -> String {
    let per: Vec<String> = c
        .commands
        .iter()
        .map(|r| format!("{} {:.1}%", r.resource, 100.0 * r.agreement))
        .collect();
    format!(
        "{}: {} ticks, behavior {:.1}% ({:?}), commands all four {:.1}%, {}; distance mean {:.3} m, max {:.3} m; reproduced: {}",
        c.scenario,
        c.ticks,
        100.0 * c.behavior_agreement,
        c.checks,
        100.0 * c.command_agreement,
        per.join(", "),
        c.mean_distance_m,
        c.max_distance_m,
        c.behavior_reproduced
    )
}

/// The behavior (where the robot is, faces, looks, holds its hand) is
/// reproduced in every scenario: the two robots are within 0.25 m, 30° and
/// 0.25 m on at least 90 % of the ticks; the commands agree too. (Before the
/// parsimonious evaluations, the learned wave was [3.9, 4.0] against the
/// truth's [3.8, 4.1]: the following `arm_freeze` held each hand where its
/// wave left it, more than 0.25 m apart, and the behavior was reproduced
/// only in the approach.)
#[test]
fn the_learned_strategy_generalizes_to_every_scenario() {
    let mut scenarios = Scenario::scripted();
    scenarios.push(eth_track());
    let results: Vec<ClosedLoop> = scenarios.iter().map(score).collect();
    for c in &results {
        println!("{}", report(c));
    }
    for c in &results {
        assert!(c.ticks > 100, "{}", report(c));
        assert!(c.behavior_reproduced, "not reproduced: {}", report(c));
        assert!(c.command_agreement >= 0.95, "{}", report(c));
        // Within a few centimetres on average: the ideal demonstrator
        // reacts in 0.2 s, faster than the people the learner's delay
        // prior is set for, so its bounds sit up to 0.1 m early.
        assert!(c.mean_distance_m <= 0.05, "{}", report(c));
    }
}

#[test]
fn the_compiled_learned_behavior_matches_its_interpretation() {
    let program = playful::compile_str(LEARNED, learned::SCRIPT, &playful::Library::pepper())
        .expect("the learned script checks");
    for scenario in Scenario::scripted() {
        let mut compiled = Compiled(learned::Behavior::new());
        let mut interpreted = ScriptPolicy::new(program.clone()).expect("runs");
        let a = scenario.run(&mut compiled, SEED).expect("compiled run");
        let b = scenario
            .run(&mut interpreted, SEED)
            .expect("interpreted run");
        assert_eq!(a.ticks, b.ticks, "{}", scenario.name());
    }
}
