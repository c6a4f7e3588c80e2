//! A person whose head turns only part of the way onto what they look at
//! (`scenario::with_head_share`; the eyes do the rest) is read by the
//! learner's estimated share of the gaze (`InverseParams::head_gain`): the
//! estimate recovers the share, and the behavior the learned script
//! gives on the harness is the one the head-for-gaze learner loses.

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

/// One realistic approach demonstration per case, its head turned `share`
/// of the way; returns the runs reproduced and the shares estimated.
fn reproduced(share: f64, estimate: bool) -> (usize, usize, Vec<f64>) {
    let demonstrate = |truth: &playful::Program, seed: u64| -> Result<Vec<Recording>, String> {
        let world = WorldConfig::default();
        let kind = HumanKind::Realistic;
        let setup =
            scenario::default_setup(kind, truth, &world, seed).map_err(|e| e.to_string())?;
        let mut visitor = scenario::visitor_for(kind, Behavior::Approach, &world, seed)
            .map_err(|e| e.to_string())?;
        let mut rec =
            scenario::demonstrate_as(kind, truth, &world, &mut *visitor, Some(&setup), seed)
                .map_err(|e| e.to_string())?;
        scenario::with_head_share(&mut rec.demonstration, share);
        Ok(vec![rec])
    };
    let gains = Mutex::new(Vec::new());
    let learn = |demos: &[Demonstration]| -> Result<Learned, String> {
        let options = LearnOptions {
            estimate_head_gain: estimate,
            ..Default::default()
        };
        let learned = lrpd_core::learn_pooled(demos, &Library::pepper(), &options)
            .map_err(|e| e.to_string())?;
        gains.lock().unwrap().push(learned.report.head_gain.gain);
        Ok(learned)
    };
    let grid = Grid {
        demonstrator: "realistic".to_string(),
        scripts: vec![truth("demonstrator1"), truth("greeter")],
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
    // The project's people turn the head all the way: the share stays 1
    // (0.95 at most, a bias of a few degrees on a small offset).
    let (ok_full, all, gains) = reproduced(1.0, true);
    assert!(gains.iter().all(|&g| g >= 0.95), "{gains:?}");
    // A head turning 65 % of the way: the estimate finds it within 0.1.
    let (ok, all_part, gains) = reproduced(0.65, true);
    assert_eq!(all, all_part);
    assert!(
        gains.iter().all(|&g| (g - 0.65).abs() <= 0.1 + 1e-9),
        "{gains:?}"
    );
    // Taking the head for the gaze loses the behavior (measured 32 of 48
    // runs); the estimated share keeps it (46 of 48, as with a full turn).
    let (given, _, gains_given) = reproduced(0.65, false);
    assert!(gains_given.iter().all(|&g| g == 1.0));
    println!("reproduced: full turn {ok_full}/{all}, 65 % estimated {ok}/{all}, 65 % given {given}/{all}");
    assert!(ok * 10 >= all * 9, "{ok} of {all}");
    assert!(
        ok >= given + all / 8,
        "estimated {ok}, given {given} of {all}"
    );
    assert!(ok + 2 >= ok_full, "estimated {ok}, full turn {ok_full}");
}
