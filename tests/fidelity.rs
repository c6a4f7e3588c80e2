//! Fidelity of the learner on synthetic demonstrations with ground truth:
//! a simulated human executes a known script for a slow approaching visitor
//! (100 Hz, 1 cm / 1° mocap noise, 30–60 s), the learner learns from the
//! recording, and the learned script is compared with the truth.
//!
//! Run with `cargo test --test fidelity -- --nocapture` to see the figures.

use playful::{Library, Program};
use stand_sim::fidelity::{self, Sweep};
use stand_sim::scenario::{self, DemonstratorSetup};
use stand_sim::{Behavior, WorldConfig};
use stand_sim::{MocapNoise, Recording};

struct Outcome {
    comparison: fidelity::OpenLoop,
    program: Program,
    truth: Program,
    report: lrpd_core::report::Report,
    accuracy: Vec<(String, f64)>,
    learned: String,
    duration: f64,
}

fn program(path: &str) -> Program {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    playful::compile_str(path, &text, &Library::pepper()).unwrap_or_else(|e| panic!("{e}"))
}

/// Frame-wise accuracy of the decoded activations against the labels.
fn accuracy(rec: &Recording, learned: &lrpd_core::Learned) -> Vec<(String, f64)> {
    learned
        .report
        .resources
        .iter()
        .map(|r| {
            let mut decoded = vec![String::new(); rec.demonstration.frames.len()];
            for s in &r.segments {
                for d in decoded.iter_mut().take(s.end + 1).skip(s.start) {
                    *d = s.association.clone();
                }
            }
            let truth: Vec<String> = rec
                .labels
                .iter()
                .filter(|l| l.resource.name() == r.resource)
                .map(|l| match &l.label {
                    Some(l) => l.to_string(),
                    None => lrpd_core::report::IDLE.to_string(),
                })
                .collect();
            let same = decoded.iter().zip(&truth).filter(|(a, b)| a == b).count();
            (r.resource.clone(), same as f64 / truth.len().max(1) as f64)
        })
        .collect()
}

/// The fidelity module's open-loop measures over the demonstrated range.
fn compare(learned: &Program, truth: &Program, lo: f64, hi: f64) -> fidelity::OpenLoop {
    fidelity::open_loop(learned, truth, &Sweep::over(lo, hi)).expect("scripts with d")
}

/// The largest boundary error (none shared: infinite).
fn max_error(c: &fidelity::OpenLoop) -> f64 {
    c.max_boundary_error_m.unwrap_or(f64::INFINITY)
}

fn run(path: &str, seed: u64) -> Outcome {
    let world = WorldConfig::default();
    run_from(path, &DemonstratorSetup::beside_stand(&world), seed)
}

fn run_from(path: &str, setup: &DemonstratorSetup, seed: u64) -> Outcome {
    let truth = program(path);
    let world = WorldConfig::default();
    let mut visitor =
        scenario::demonstration_visitor(Behavior::Approach, &world, seed).expect("visitor");
    let rec = scenario::demonstrate_from(
        &truth,
        &world,
        &mut visitor,
        setup,
        seed,
        &MocapNoise::seeded(seed),
    )
    .expect("demonstration");
    let frames = &rec.demonstration.frames;
    let duration = frames.last().map(|f| f.t).unwrap_or(0.0) - frames[0].t;
    let learned = lrpd_core::learn(&rec.demonstration, &Library::pepper(), &Default::default())
        .expect("learning succeeds");
    let (lo, hi) = (learned.report.d_range[0], learned.report.d_range[1]);
    let comparison = compare(&learned.program, &truth, lo, hi);
    let accuracy = accuracy(&rec, &learned);
    println!(
        "=== {path} (seed {seed}, {duration:.1} s)\n{}",
        learned.text
    );
    println!(
        "structure_match {} missing {:?} extra {:?} max_boundary_error_m {:.2}",
        comparison.structure.structure_match,
        comparison.structure.missing_associations,
        comparison.structure.extra_associations,
        max_error(&comparison)
    );
    println!(
        "open loop {:?}\nframe accuracy {:?}",
        comparison.open_loop, accuracy
    );
    Outcome {
        comparison,
        program: learned.program.clone(),
        truth: truth.clone(),
        report: learned.report.clone(),
        accuracy,
        learned: learned.text,
        duration,
    }
}

fn assert_recovered(o: &Outcome) {
    assert!(
        (30.0..=60.0).contains(&o.duration),
        "demonstration lasts {}",
        o.duration
    );
    assert!(
        o.comparison.structure.structure_match,
        "structure differs:\n{}",
        o.learned
    );
    assert!(
        max_error(&o.comparison) <= 0.15,
        "boundary error {} m:\n{}",
        max_error(&o.comparison),
        o.learned
    );
}

fn assert_agreement(o: &Outcome, frame: f64, open_loop: f64) {
    assert!(
        (30.0..=60.0).contains(&o.duration),
        "demonstration lasts {}",
        o.duration
    );
    for (r, a) in &o.accuracy {
        assert!(*a >= frame, "{r}: frame accuracy {a}\n{}", o.learned);
    }
    for fidelity::ResourceAgreement {
        resource: r,
        agreement: a,
    } in &o.comparison.open_loop
    {
        assert!(
            *a >= open_loop,
            "{r}: open-loop agreement {a}\n{}",
            o.learned
        );
    }
}

/// Meets the bar: same associations and branches, every end within 0.15 m.
#[test]
fn greeter_is_recovered() {
    assert_recovered(&run("examples/scripts/greeter.pf", 3));
}

/// Meets the bar on every resource but the wheels' translation: in this
/// seed the simulated demonstrator's `go_stop` drifts 16 cm toward the
/// stand it stands beside (its velocity noise integrates), which the
/// learner reads as arriving at the stand (`go_toward stand`) until the
/// visitor is near. The robot's behavior is the same: it is reproduced at
/// the behavior level.
#[test]
fn watcher_is_recovered() {
    let o = run("examples/scripts/watcher.pf", 6);
    let s = &o.comparison.structure;
    assert!(s.missing_associations.is_empty(), "{}", o.learned);
    assert!(
        s.extra_associations
            .iter()
            .all(|a| a == "wheels_translation: go_toward stand"),
        "{}",
        o.learned
    );
    assert!(s.missing_branches.is_empty() && s.extra_branches.is_empty());
    for b in &o.comparison.boundaries {
        if !b.association.starts_with("wheels_translation") {
            assert!(b.error_m <= 0.15, "{b:?}\n{}", o.learned);
        }
    }
    for scenario in fidelity::Scenario::scripted() {
        let c = fidelity::closed_loop(&o.program, &o.truth, &scenario, 1, &Default::default())
            .expect("runs");
        assert!(c.behavior_reproduced, "{c:?}\n{}", o.learned);
    }
}

/// Meets the bar.
#[test]
fn pointer_is_recovered() {
    assert_recovered(&run("examples/scripts/pointer.pf", 5));
}

/// Following a moving visitor at the safety distance looks like going toward
/// whatever lies behind them (the intercept, the stand), so extra
/// associations appear; agreement stays high on the other resources.
#[test]
fn escort_agreement() {
    let o = run("examples/scripts/escort.pf", 4);
    assert_agreement(&o, 0.6, 0.6);
    assert!(
        o.comparison.structure.missing_associations.is_empty(),
        "{:?}",
        o.comparison.structure.missing_associations
    );
}

/// Demonstrator 2's strategy as a complete script: recovered to the bar.
#[test]
fn demonstrator_2_strategy_is_recovered() {
    for seed in [1, 3, 4] {
        assert_recovered(&run("examples/scripts/demonstrator2.pf", seed));
    }
}

/// The paper's Listing 3 verbatim (pointing at the stand): where it leaves a
/// resource free, the demonstrator stands still, which the learner reads as
/// the stop primitives; agreement stays high.
#[test]
fn listing_3_agreement() {
    let o = run("examples/scripts/listing3-stand.pf", 2);
    assert_agreement(&o, 0.7, 0.8);
}

/// Demonstrator 1's strategy as a complete script (Listing 2), recovered to
/// the bar. Its `wheels_translation_freeze` follows `go_toward intercept`:
/// a demonstrator who has already arrived at the intercept stands still
/// under both, so the switch is only visible when they are still walking
/// there as the visitor reaches 2.6 m — the set-up from the entrance at a
/// stroll. (Seed 3's visitor, at 0.15 m/s, arrives just as the demonstrator
/// does: the freeze is then invisible and the learner writes `go_toward
/// intercept` down to 2.1 m.)
#[test]
fn demonstrator_1_strategy_is_recovered() {
    let setup = DemonstratorSetup::from_entrance(&WorldConfig::default());
    for seed in [1, 2, 4] {
        assert_recovered(&run_from("examples/scripts/demonstrator1.pf", &setup, seed));
    }
}

/// The same strategy demonstrated from beside the stand: the demonstrator
/// reaches the intercept within two seconds and then stands still for
/// fifteen, so the freeze cannot be told from `go_toward intercept` after
/// arrival; everything else is recovered.
#[test]
fn demonstrator_1_from_beside_the_stand() {
    let o = run("examples/scripts/demonstrator1.pf", 1);
    assert_eq!(
        o.comparison.structure.missing_associations,
        ["wheels_translation: go_stop"],
        "{}",
        o.learned
    );
    assert!(
        o.comparison.structure.extra_associations.is_empty(),
        "{}",
        o.learned
    );
    // The learner says it cannot tell the stop from the reached intercept.
    let said = o.report.ambiguities.iter().find(|a| {
        a.resource == "wheels_translation"
            && [a.chosen.as_str()]
                .into_iter()
                .chain(a.alternatives.iter().map(String::as_str))
                .any(|x| x == "go_stop")
            && [a.chosen.as_str()]
                .into_iter()
                .chain(a.alternatives.iter().map(String::as_str))
                .any(|x| x == "go_toward intercept")
    });
    let said = said.unwrap_or_else(|| panic!("not reported: {:?}", o.report.ambiguities));
    assert!(said.separate_by.contains("farther"), "{}", said.line());
    assert_agreement(&o, 0.85, 0.8);
}

/// Pooling resolves it: the demonstration from beside the stand cannot show
/// the freeze, one from the entrance can; learned together, the script has
/// the freeze again, with the truth's structure and bounds.
#[test]
fn pooling_resolves_the_unidentifiable_stop() {
    let truth = program("examples/scripts/demonstrator1.pf");
    let world = WorldConfig::default();
    let mut demos = Vec::new();
    for setup in [
        DemonstratorSetup::beside_stand(&world),
        DemonstratorSetup::from_entrance(&world),
    ] {
        let mut visitor =
            scenario::demonstration_visitor(Behavior::Approach, &world, 1).expect("visitor");
        let rec = scenario::demonstrate_from(
            &truth,
            &world,
            &mut visitor,
            &setup,
            1,
            &MocapNoise::seeded(1),
        )
        .expect("demonstration");
        demos.push(rec.demonstration);
    }
    let alone =
        lrpd_core::learn(&demos[0], &Library::pepper(), &Default::default()).expect("learns");
    assert!(!alone.text.contains("go_stop"), "{}", alone.text);
    let pooled =
        lrpd_core::learn_pooled(&demos, &Library::pepper(), &Default::default()).expect("learns");
    let [lo, hi] = pooled.report.d_range;
    let c = compare(&pooled.program, &truth, lo, hi);
    assert_eq!(pooled.report.demonstrations, 2);
    assert!(c.structure.structure_match, "{}", pooled.text);
    assert!(max_error(&c) <= 0.15, "{}", pooled.text);
}

/// How often the bar is met over seeds 1–8 for both of the paper's
/// strategies (demonstrator 1 from the entrance, demonstrator 2 from beside
/// the stand): at least 6 of 8 each (7 of 8 measured). `cargo test --test
/// fidelity seed_sweep -- --nocapture` prints each seed.
#[test]
fn seed_sweep() {
    let world = WorldConfig::default();
    let setups = [
        (
            "examples/scripts/demonstrator1.pf",
            DemonstratorSetup::from_entrance(&world),
        ),
        (
            "examples/scripts/demonstrator2.pf",
            DemonstratorSetup::beside_stand(&world),
        ),
    ];
    for (path, setup) in setups {
        let mut met = 0;
        for seed in 1..=8 {
            let o = run_from(path, &setup, seed);
            let ok = o.comparison.structure.structure_match && max_error(&o.comparison) <= 0.15;
            met += usize::from(ok);
            println!(
                "SWEEP {path} seed {seed}: bar met {ok} (structure {}, max error {:.2} m)",
                o.comparison.structure.structure_match,
                max_error(&o.comparison)
            );
        }
        println!("SWEEP {path}: {met} of 8 seeds meet the bar");
        assert!(met >= 6, "{path}: only {met} of 8");
    }
}

/// Learns demonstrator 2's strategy from its approach demonstrations
/// (seeds 1 and 3) with `options` and asserts the bar: the structure
/// matches and every boundary is within 0.15 m.
fn recovers_demonstrator2(label: &str, options: &lrpd_core::LearnOptions) {
    let truth = program("examples/scripts/demonstrator2.pf");
    for seed in [1, 3] {
        let rec =
            scenario::demonstrate(&truth, Behavior::Approach, seed, &MocapNoise::seeded(seed))
                .expect("demonstration");
        let learned = lrpd_core::learn(&rec.demonstration, &Library::pepper(), options)
            .expect("learning succeeds");
        let (lo, hi) = (learned.report.d_range[0], learned.report.d_range[1]);
        let c = compare(&learned.program, &truth, lo, hi);
        println!(
            "=== {label}, demonstrator2.pf seed {seed}\n{}structure_match {} max_boundary_error_m {:.2}",
            learned.text,
            c.structure.structure_match,
            max_error(&c)
        );
        assert!(c.structure.structure_match, "{}", learned.text);
        assert!(max_error(&c) <= 0.15, "{}", learned.text);
    }
}

/// A second classifier plugs in through `Evaluator::Classifier`: the
/// depth-limited decision tree over `d` recovers demonstrator 2's strategy
/// to the same bar.
#[test]
fn tree_classifier_plugs_in() {
    let options = lrpd_core::LearnOptions {
        evaluator: lrpd_core::Evaluator::Classifier(std::sync::Arc::new(
            lrpd_core::TreeClassifier::default(),
        )),
        ..Default::default()
    };
    recovers_demonstrator2("tree classifier", &options);
}

/// Decoding at 50 Hz (`LearnOptions::decode_rate_hz`, every other frame of
/// the 100 Hz recordings) recovers demonstrator 2's strategy to the same
/// bar as decoding every frame.
#[test]
fn decoding_at_50_hz_recovers_the_strategy() {
    let options = lrpd_core::LearnOptions {
        decode_rate_hz: 50.0,
        ..Default::default()
    };
    recovers_demonstrator2("50 Hz", &options);
}

/// The paper's uniform transitions against the sticky default, on the same
/// recordings: mean frame accuracy over resources and scripts.
#[test]
fn activation_accuracy_uniform_vs_sticky() {
    use lrpd_core::Switching;
    let mut totals = [0.0f64; 2];
    let mut n = 0.0;
    for (path, seed) in [
        ("examples/scripts/greeter.pf", 3),
        ("examples/scripts/listing2.pf", 1),
        ("examples/scripts/listing3-stand.pf", 2),
    ] {
        let truth = program(path);
        let rec =
            scenario::demonstrate(&truth, Behavior::Approach, seed, &MocapNoise::seeded(seed))
                .expect("demonstration");
        for (i, transitions) in [
            Switching::Uniform,
            Switching::Sticky {
                stay: lrpd_core::DEFAULT_STAY,
            },
        ]
        .into_iter()
        .enumerate()
        {
            let options = lrpd_core::LearnOptions {
                transitions,
                ..Default::default()
            };
            let learned = lrpd_core::learn(&rec.demonstration, &Library::pepper(), &options)
                .expect("learning succeeds");
            let acc = accuracy(&rec, &learned);
            totals[i] += acc.iter().map(|(_, a)| a).sum::<f64>() / acc.len() as f64;
        }
        n += 1.0;
    }
    let (uniform, sticky) = (totals[0] / n, totals[1] / n);
    println!("mean frame accuracy: uniform {uniform:.3}, sticky {sticky:.3}");
    assert!(sticky > uniform, "uniform {uniform} sticky {sticky}");
}
