//! What the learner reads off a person before decoding them, on the
//! harness: a person whose head turns only part of the way onto what they
//! look at (`scenario::with_head_share`; the eyes do the rest) is read by
//! the estimated share of the gaze (`InverseParams::head_gain`), and one
//! who gestures with the right arm (`DemonstratorSetup::right_arm`) from
//! the right shoulder (`InverseParams::arm_side`): each estimate recovers
//! the person's, and the behavior the learned script gives is the one the
//! learner loses without it.

use std::sync::Mutex;

use lrpd_core::demo::Demonstration;
use lrpd_core::{LearnOptions, Learned};
use playful::Library;
use stand_sim::harness::{self, Grid, Truth};
use stand_sim::scenario::{self, HumanKind};
use stand_sim::{Behavior, Recording, WorldConfig};

fn truth(name: &str) -> Truth {
    let path = format!(
        "{}/../examples/scripts/{name}.pf",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("script");
    let mut t = Truth::compile(&path, &text, &Library::pepper()).expect("checks");
    t.name = name.to_string();
    t
}

/// How the person differs, and whether the learner estimates it.
#[derive(Clone, Copy)]
struct Person {
    head_share: f64,
    right_arm: bool,
    estimate: bool,
}

/// One realistic approach demonstration per case by `person`; returns the
/// runs reproduced, all runs, and per case the share and the arm's side
/// the learner used.
fn reproduced(person: Person, scripts: &[&str]) -> (usize, usize, Vec<(f64, f64)>) {
    let demonstrate = |truth: &playful::Program, seed: u64| -> Result<Vec<Recording>, String> {
        let world = WorldConfig::default();
        let kind = HumanKind::Realistic;
        let mut setup =
            scenario::default_setup(kind, truth, &world, seed).map_err(|e| e.to_string())?;
        setup.right_arm = person.right_arm;
        let mut visitor = scenario::visitor_for(kind, Behavior::Approach, &world, seed)
            .map_err(|e| e.to_string())?;
        let mut rec =
            scenario::demonstrate_as(kind, truth, &world, &mut *visitor, Some(&setup), seed)
                .map_err(|e| e.to_string())?;
        scenario::with_head_share(&mut rec.demonstration, person.head_share);
        Ok(vec![rec])
    };
    let gains = Mutex::new(Vec::new());
    let learn = |demos: &[Demonstration]| -> Result<Learned, String> {
        let options = LearnOptions {
            estimate_head_gain: person.estimate,
            estimate_arm_side: person.estimate,
            ..Default::default()
        };
        let learned = lrpd_core::learn_pooled(demos, &Library::pepper(), &options)
            .map_err(|e| e.to_string())?;
        let c = &learned.report.calibration;
        gains
            .lock()
            .unwrap()
            .push((c.head_gain.gain, c.arm_side.side));
        Ok(learned)
    };
    let grid = Grid {
        demonstrator: "realistic".to_string(),
        scripts: scripts.iter().map(|s| truth(s)).collect(),
        seeds: vec![1, 2, 3, 4],
        runs: harness::default_runs(0).expect("runs"),
        demonstrate: &demonstrate,
        learn: &learn,
        threads: 2,
    };
    let cases = harness::run_grid(&grid);
    let ok = cases.iter().map(|c| c.reproduced()).sum();
    let all = cases.iter().map(|c| c.runs.len()).sum();
    (ok, all, gains.into_inner().unwrap())
}

#[test]
fn the_head_s_share_of_the_gaze_is_estimated_and_the_behavior_kept() {
    let scripts = ["demonstrator1", "greeter"];
    let person = |head_share, estimate| Person {
        head_share,
        right_arm: false,
        estimate,
    };
    // The project's people turn the head all the way: the share stays 1
    // (0.95 at most, a bias of a few degrees on a small offset).
    let (ok_full, all, found) = reproduced(person(1.0, true), &scripts);
    assert!(found.iter().all(|&(g, _)| g >= 0.95), "{found:?}");
    // A head turning 65 % of the way: the estimate finds it within 0.1.
    let (ok, all_part, found) = reproduced(person(0.65, true), &scripts);
    assert_eq!(all, all_part);
    assert!(
        found.iter().all(|&(g, _)| (g - 0.65).abs() <= 0.1 + 1e-9),
        "{found:?}"
    );
    // Taking the head for the gaze loses the behavior (measured 32 of 48
    // runs); the estimated share keeps it (46 of 48, as with a full turn).
    let (given, _, found) = reproduced(person(0.65, false), &scripts);
    assert!(found.iter().all(|&(g, _)| g == 1.0));
    println!("reproduced: full turn {ok_full}/{all}, 65 % estimated {ok}/{all}, 65 % given {given}/{all}");
    assert!(ok * 10 >= all * 9, "{ok} of {all}");
    assert!(
        ok >= given + all / 8,
        "estimated {ok}, given {given} of {all}"
    );
    assert!(ok + 2 >= ok_full, "estimated {ok}, full turn {ok_full}");
}

#[test]
fn the_gesturing_arm_s_side_is_estimated_and_the_behavior_kept() {
    // Scripts whose arm rests part of the time (a hand that never hangs
    // tells nothing, and the left arm is the prior) and whose gestures a
    // right arm read from the left shoulder loses (on 20 seeds: 1 % and
    // 29 % of runs against 67 % and 96 %).
    let scripts = ["demonstrator2", "beckoner"];
    let person = |right_arm, estimate| Person {
        head_share: 1.0,
        right_arm,
        estimate,
    };
    let (ok_left, all, found) = reproduced(person(false, true), &scripts);
    assert!(found.iter().all(|&(_, side)| side == 1.0), "{found:?}");
    let (ok, _, found) = reproduced(person(true, true), &scripts);
    assert!(found.iter().all(|&(_, side)| side == -1.0), "{found:?}");
    let (given, _, _) = reproduced(person(true, false), &scripts);
    println!("reproduced: left arm {ok_left}/{all}, right arm estimated {ok}/{all}, right arm read as the left {given}/{all}");
    // Measured: left 41, right estimated 37, right read as the left 13
    // of 48 (on 20 seeds the right arm estimated is the left's, 67 % and
    // 96 %: these four seeds differ by chance).
    assert!(ok >= 2 * given, "estimated {ok}, given {given} of {all}");
    assert!(ok + 6 >= ok_left, "estimated {ok}, left arm {ok_left}");
}
