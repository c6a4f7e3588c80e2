//! The reference interpreter's semantics (see the module doc of `interp.rs`):
//! activation, priority resolution, transitions, three-valued logic on NaN,
//! sensors. Expected values are derived by hand from the scripts' text.

mod common;

use common::{compile, grasping, script, show, test_lib};
use playful::SimpleWorld;
use playful::{Interpreter, Library, Program};

/// The Pepper resources, by id.
const ROTATION: usize = 0;
const TRANSLATION: usize = 1;
const HEAD: usize = 2;
const ARM: usize = 3;

fn world(d: f64) -> SimpleWorld {
    SimpleWorld {
        features: vec![d],
        evaluations: vec![],
    }
}

fn commands(p: &Program, it: &mut Interpreter, w: &SimpleWorld) -> Vec<String> {
    let step = it.tick(w).clone();
    step.commands.iter().map(|c| show(p, c)).collect()
}

/// What Listing 2 commands at distance `d`, written from the listing:
///
/// ```text
/// wheels_translation_freeze, whenever d in [2.1,2.5]
/// targeting stand: go_toward, whenever d in [0.6,2.0]
/// targeting visitor: A, whenever d > 2.7        (A = turning_toward, looking_at)
/// targeting intercept: go_toward, whenever d > 2.7
/// arm_freeze, whenever d > 4.7
/// waving, whenever d in [2.9,4.6]
/// targeting stand: B, whenever d < 2.7          (B = A, pointing_at)
/// ```
fn listing2_expected(d: f64) -> [&'static str; 4] {
    let rotation = if d > 2.7 {
        "turn_toward visitor"
    } else if d < 2.7 {
        "turn_toward stand"
    } else {
        "-"
    };
    let translation = if (2.1..=2.5).contains(&d) {
        "go_stop"
    } else if (0.6..=2.0).contains(&d) {
        "go_toward stand"
    } else if d > 2.7 {
        "go_toward intercept"
    } else {
        "-"
    };
    let head = if d > 2.7 {
        "look_at visitor"
    } else if d < 2.7 {
        "look_at stand"
    } else {
        "-"
    };
    let arm = if d > 4.7 {
        "arm_freeze"
    } else if (2.9..=4.6).contains(&d) {
        "waving"
    } else if d < 2.7 {
        "point_toward stand"
    } else {
        "-"
    };
    [rotation, translation, head, arm]
}

/// The distances 6.00, 5.99, ..., 0.00, each exactly the double nearest to
/// its decimal (so `d == 2.7` happens, as in the listing's bounds).
fn sweep() -> impl Iterator<Item = f64> {
    (0..=600).rev().map(|i| i as f64 / 100.0)
}

#[test]
fn listing2_sweep_every_resource() {
    let p = compile(&script("listing2.pf"), &Library::pepper());
    let mut it = Interpreter::new(p.clone());
    let mut prev = ["-"; 4];
    let mut checked = 0;
    for d in sweep() {
        let step = it.tick(&world(d)).clone();
        let got: Vec<String> = step.commands.iter().map(|c| show(&p, c)).collect();
        let want = listing2_expected(d);
        assert_eq!(got, want, "at d = {d}");
        // Transitions: exactly the resources whose command changed.
        for r in 0..4 {
            let started = step.started.iter().find(|(x, _)| *x == r);
            let stopped = step.stopped.iter().find(|(x, _)| *x == r);
            if prev[r] == want[r] {
                assert!(started.is_none() && stopped.is_none(), "d = {d}, r = {r}");
            } else {
                assert_eq!(
                    started.map(|(_, c)| show(&p, &Some(*c))),
                    (want[r] != "-").then(|| want[r].to_string()),
                    "started at d = {d}, r = {r}"
                );
                assert_eq!(
                    stopped.map(|(_, c)| show(&p, &Some(*c))),
                    (prev[r] != "-").then(|| prev[r].to_string()),
                    "stopped at d = {d}, r = {r}"
                );
            }
        }
        prev = want;
        checked += 1;
    }
    assert_eq!(checked, 601);
}

#[test]
fn listing2_named_points() {
    let p = compile(&script("listing2.pf"), &Library::pepper());
    let mut it = Interpreter::new(p.clone());
    let at = |it: &mut Interpreter, d: f64| commands(&p, it, &world(d));
    // The base turns toward the visitor and goes toward the intercept point,
    // the head looks at the visitor, the arm waves.
    assert_eq!(
        at(&mut it, 3.0),
        [
            "turn_toward visitor",
            "go_toward intercept",
            "look_at visitor",
            "waving"
        ]
    );
    // Branch B targets the stand: turn toward it, look at it, point at it;
    // the root statement goes toward it.
    assert_eq!(
        at(&mut it, 1.0),
        [
            "turn_toward stand",
            "go_toward stand",
            "look_at stand",
            "point_toward stand"
        ]
    );
    assert_eq!(at(&mut it, 2.3)[TRANSLATION], "go_stop");
    assert_eq!(at(&mut it, 2.6)[TRANSLATION], "-");
    assert_eq!(at(&mut it, 2.6)[ROTATION], "turn_toward stand");
    // Exactly on the bound 2.7 neither A (d > 2.7) nor B (d < 2.7) holds.
    assert_eq!(at(&mut it, 2.7), ["-", "-", "-", "-"]);
    assert_eq!(at(&mut it, 4.65)[ARM], "-");
    assert_eq!(at(&mut it, 4.6)[ARM], "waving");
    assert_eq!(at(&mut it, 5.0)[ARM], "arm_freeze");
    assert_eq!(at(&mut it, 0.5)[TRANSLATION], "-");
    assert_eq!(at(&mut it, 0.6)[TRANSLATION], "go_toward stand");
    assert_eq!(at(&mut it, 0.0)[HEAD], "look_at stand");
}

/// Listing 3 with its target corrected to the stand.
fn listing3_expected(d: f64) -> [&'static str; 4] {
    // targeting visitor: A, whenever d < 5.1
    let rotation = if d < 5.1 { "turn_toward visitor" } else { "-" };
    let head = if d < 5.1 { "look_at visitor" } else { "-" };
    let translation = if d > 4.8 {
        "go_stop"
    } else if (3.2..=4.6).contains(&d) {
        "go_toward visitor"
    } else if (0.7..=3.0).contains(&d) {
        "go_toward stand"
    } else {
        "-"
    };
    let arm = if d > 4.2 {
        "arm_freeze"
    } else if (3.8..=4.1).contains(&d) {
        "waving"
    } else if (0.8..=3.7).contains(&d) {
        "point_toward stand"
    } else {
        "-"
    };
    [rotation, translation, head, arm]
}

#[test]
fn listing3_stand_sweep() {
    let p = compile(&script("listing3-stand.pf"), &Library::pepper());
    let mut it = Interpreter::new(p.clone());
    for d in sweep() {
        assert_eq!(
            commands(&p, &mut it, &world(d)),
            listing3_expected(d),
            "d = {d}"
        );
    }
}

#[test]
fn listing1_look_at_beats_head_search_when_seen() {
    let lib = grasping();
    let p = compile(&script("listing1.pf"), &lib);
    let (head, arm) = (lib.resource("head").unwrap(), lib.resource("arm").unwrap());
    let seen = lib
        .evaluations
        .iter()
        .position(|e| e.name == "seen")
        .unwrap();
    let close = lib
        .evaluations
        .iter()
        .position(|e| e.name == "close")
        .unwrap();
    let mut it = Interpreter::new(p.clone());
    let w = |s: bool, c: bool| {
        let mut ev = vec![false; 2];
        ev[seen] = s;
        ev[close] = c;
        SimpleWorld {
            features: vec![f64::NAN],
            evaluations: ev,
        }
    };
    let step = it.tick(&w(false, false)).clone();
    assert_eq!(show(&p, &step.commands[head]), "head_search");
    assert_eq!(show(&p, &step.commands[arm]), "-");
    let step = it.tick(&w(true, false)).clone();
    assert_eq!(show(&p, &step.commands[head]), "look_at ball");
    assert_eq!(step.stopped.len(), 1);
    assert_eq!(show(&p, &Some(step.stopped[0].1)), "head_search");
    assert_eq!(show(&p, &Some(step.started[0].1)), "look_at ball");
    let step = it.tick(&w(true, true)).clone();
    assert_eq!(show(&p, &step.commands[head]), "look_at ball");
    assert_eq!(show(&p, &step.commands[arm]), "grasp ball");
    let step = it.tick(&w(false, true)).clone();
    assert_eq!(show(&p, &step.commands[head]), "head_search");
    assert_eq!(show(&p, &step.commands[arm]), "grasp ball");
    // The sensor statement runs every tick.
    let bd = lib
        .sensors
        .iter()
        .position(|s| s.name == "ball_detection")
        .unwrap();
    let ball = lib.target("ball").unwrap();
    assert_eq!(step.sensors, vec![(bd, ball)]);
}

/// Runs `text` against the test library and returns r1's and r2's commands.
fn run(text: &str, x: f64, e: bool, f: bool) -> [String; 2] {
    let p = compile(text, &test_lib());
    let mut it = Interpreter::new(p.clone());
    let step = it
        .tick(&SimpleWorld {
            features: vec![x, 0.0],
            evaluations: vec![e, f, false],
        })
        .clone();
    [show(&p, &step.commands[0]), show(&p, &step.commands[1])]
}

#[test]
fn default_priority_is_one() {
    let s = "m1, priority of 0.5 if e, priority of 1.5\nm2\n";
    // e: m1 has 0.5 < 1 (m2's implicit priority)
    assert_eq!(run(s, 0.0, true, false)[0], "m2");
    // not e: m1 has 1.5 > 1
    assert_eq!(run(s, 0.0, false, false)[0], "m1");
}

#[test]
fn priority_chain_first_holding_clause_wins() {
    let s = "m1, priority of 3 if e, priority of 2 if f, priority of 0\nm2, priority of 2.5\n";
    assert_eq!(run(s, 0.0, true, false)[0], "m1"); // 3 > 2.5
    assert_eq!(run(s, 0.0, true, true)[0], "m1"); // first clause, 3
    assert_eq!(run(s, 0.0, false, true)[0], "m2"); // 2 < 2.5
    assert_eq!(run(s, 0.0, false, false)[0], "m2"); // 0 < 2.5
                                                    // Priority 0 is still active.
    let s = "m1, priority of 3 if e, priority of 0\n";
    assert_eq!(run(s, 0.0, false, false)[0], "m1");
}

#[test]
fn priority_chain_with_no_holding_clause_disables() {
    let s = "m1, priority of 3 if e\n";
    assert_eq!(run(s, 0.0, true, false)[0], "m1");
    assert_eq!(run(s, 0.0, false, false)[0], "-");
    let s = "m1, priority of 3 if x > 1 and e\n";
    assert_eq!(run(s, f64::NAN, true, false)[0], "-");
    assert_eq!(run(s, 2.0, true, false)[0], "m1");
}

#[test]
fn negative_priority_disables() {
    assert_eq!(run("m1, priority of -1\n", 0.0, false, false)[0], "-");
    assert_eq!(run("m1, priority of -0.001\n", 0.0, false, false)[0], "-");
    // Playful 1.x's idiom: a positive priority while a condition holds, else off.
    let s = "m1, priority of 2 if e, priority of -1\nm2, priority of 1\n";
    assert_eq!(run(s, 0.0, true, false)[0], "m1");
    assert_eq!(run(s, 0.0, false, false)[0], "m2");
    // A disabled branch disables its whole body.
    let s = "B, priority of -1\nB:\n    m1, priority of 5\n    n1\n";
    assert_eq!(run(s, 0.0, false, false), ["-", "-"]);
}

#[test]
fn ties_go_to_the_earlier_statement() {
    // Conditions on evaluations: the checker cannot prove the overlap, the
    // interpreter breaks the tie by declaration order.
    let a = "m1, whenever e\nm2, whenever e or f\n";
    assert_eq!(run(a, 0.0, true, false)[0], "m1");
    assert_eq!(run(a, 0.0, false, true)[0], "m2");
    let b = "m2, whenever e or f\nm1, whenever e\n";
    assert_eq!(run(b, 0.0, true, false)[0], "m2");
    // Conditional priorities that tie.
    let c = "m3, priority of 2 if e\nm1, priority of 2 if f\n";
    assert_eq!(run(c, 0.0, true, true)[0], "m3");
    let c = "m1, priority of 2 if f\nm3, priority of 2 if e\n";
    assert_eq!(run(c, 0.0, true, true)[0], "m1");
}

#[test]
fn priorities_compare_along_the_path_parent_first() {
    // m1's own priority 5 does not matter: its parent B (1) loses to m2 (2).
    let s = "B, priority of 1\nm2, priority of 2\nB:\n    m1, priority of 5\n";
    assert_eq!(run(s, 0.0, false, false)[0], "m2");
    // B (3) beats m2 (2) whatever m1's own priority.
    let s = "B, priority of 3\nm2, priority of 2\nB:\n    m1, priority of 0\n";
    assert_eq!(run(s, 0.0, false, false)[0], "m1");
    // Tied parents: the children decide.
    let s = "C, priority of 2\nD, priority of 2\nC:\n    m1, priority of 1\nD:\n    m2, priority of 3\n";
    assert_eq!(run(s, 0.0, false, false)[0], "m2");
    let s = "C, priority of 2\nD, priority of 2\nC:\n    m1, priority of 4\nD:\n    m2, priority of 3\n";
    assert_eq!(run(s, 0.0, false, false)[0], "m1");
    // A path that is a prefix of the other ties: the earlier node wins
    // (B's child m1 comes before the root's m2 in depth-first order).
    let s = "B, priority of 2\nm2, priority of 2, whenever e\nB:\n    m1, priority of 1\n";
    assert_eq!(run(s, 0.0, true, false)[0], "m1");
    let s = "m2, priority of 2, whenever e\nB, priority of 2\nB:\n    m1, priority of 1\n";
    assert_eq!(run(s, 0.0, true, false)[0], "m2");
}

#[test]
fn inactive_parent_deactivates_children() {
    let s = "B, whenever x > 1\nB:\n    m1\n    n1, whenever x > -10\n";
    assert_eq!(run(s, 2.0, false, false), ["m1", "n1"]);
    assert_eq!(run(s, 0.0, false, false), ["-", "-"]);
}

#[test]
fn targets_are_inherited_and_replaced() {
    let s = "targeting t: B\nB:\n    tm\n    targeting u: tn\n";
    assert_eq!(run(s, 0.0, false, false), ["tm t", "tn u"]);
    let s = "targeting u: B\nB:\n    C\nC:\n    tm\n";
    assert_eq!(run(s, 0.0, false, false)[0], "tm u");
}

#[test]
fn started_and_stopped_transitions() {
    let lib = test_lib();
    let text = "m1, whenever x > 1\nm2, whenever x < 1\ntargeting t: tn, whenever y > 0\ntargeting u: tn, whenever y <= 0\n";
    let p = compile(text, &lib);
    let mut it = Interpreter::new(p.clone());
    let w = |x: f64, y: f64| SimpleWorld {
        features: vec![x, y],
        evaluations: vec![],
    };
    let names = |v: &[(usize, playful::Command)]| -> Vec<(usize, String)> {
        v.iter().map(|(r, c)| (*r, show(&p, &Some(*c)))).collect()
    };
    let s = it.tick(&w(2.0, 1.0)).clone();
    assert_eq!(names(&s.started), [(0, "m1".into()), (1, "tn t".into())]);
    assert!(s.stopped.is_empty());
    let s = it.tick(&w(2.0, 1.0)).clone();
    assert!(s.started.is_empty() && s.stopped.is_empty());
    // Switching primitive on r1 and target on r2.
    let s = it.tick(&w(0.0, -1.0)).clone();
    assert_eq!(names(&s.stopped), [(0, "m1".into()), (1, "tn t".into())]);
    assert_eq!(names(&s.started), [(0, "m2".into()), (1, "tn u".into())]);
    // r1 becomes free: a stop and no start.
    let s = it.tick(&w(1.0, -1.0)).clone();
    assert_eq!(names(&s.stopped), [(0, "m2".into())]);
    assert!(s.started.is_empty());
    assert_eq!(show(&p, &s.commands[0]), "-");
    assert_eq!(it.ticks(), 4);
    // After a reset every running command starts again.
    it.reset();
    assert_eq!(it.ticks(), 0);
    assert!(it.last().commands.iter().all(|c| c.is_none()));
    let s = it.tick(&w(1.0, -1.0)).clone();
    assert_eq!(names(&s.started), [(1, "tn u".into())]);
}

#[test]
fn changed_arguments_restart_a_command() {
    let lib = test_lib();
    let p = compile("m1, whenever x > 1 | speed=2\nm1, whenever x <= 1\n", &lib);
    let mut it = Interpreter::new(p.clone());
    let w = |x: f64| SimpleWorld {
        features: vec![x, 0.0],
        evaluations: vec![],
    };
    let a = it.tick(&w(2.0)).commands[0].unwrap();
    let s = it.tick(&w(0.0)).clone();
    let b = s.commands[0].unwrap();
    assert_eq!(a.motor, b.motor);
    assert_ne!(a.args, b.args);
    assert_eq!(s.stopped, vec![(0, a)]);
    assert_eq!(s.started, vec![(0, b)]);
    let speed = |c: playful::Command| p.arg_sets[c.args].clone();
    assert_eq!(
        speed(a),
        vec![("speed".to_string(), playful::library::Literal::Number(2.0))]
    );
    assert_eq!(
        speed(b),
        vec![("speed".to_string(), playful::library::Literal::Number(1.0))]
    );
}

#[test]
fn nan_feature_activates_nothing_that_reads_it() {
    let nan = f64::NAN;
    for cond in [
        "x > 1",
        "x < 1",
        "x >= 1",
        "x <= 1",
        "x in [0, 1]",
        "not x > 1",
        "not x < 1",
        "not x in [0, 1]",
        "not not x > 1",
        "not (x > 1 and x < 3)",
        "not (x > 1 or x < -3)",
        "x > 1 or x <= 1",
        "not x > 1 or not x <= 1",
        "x > 1 or not x > 1",
        "not (x > 1 or e)",
        "not (x > 1 and not e)",
    ] {
        let s = format!("m1, whenever {cond}\n");
        assert_eq!(run(&s, nan, false, false)[0], "-", "{cond} on NaN");
        // Sanity: each condition does hold for some real value.
        let holds_somewhere = [-5.0, 0.5, 2.0, 5.0]
            .iter()
            .any(|&x| run(&s, x, false, false)[0] == "m1");
        assert!(holds_somewhere, "{cond} never holds");
    }
    // A definite part decides: `true or unknown` is true, `false and unknown` false.
    assert_eq!(run("m1, whenever x > 1 or e\n", nan, true, false)[0], "m1");
    assert_eq!(run("m1, whenever e and x > 1\n", nan, true, false)[0], "-");
    assert_eq!(
        run("m1, whenever not (e and x > 1)\n", nan, false, false)[0],
        "m1"
    );
    assert_eq!(
        run("m1, whenever not (x > 1 and x < 0)\n", nan, false, false)[0],
        "-"
    );
    // Another feature's NaN does not matter.
    let p = compile("m1, whenever y > 1\nn1, whenever x > 1\n", &test_lib());
    let mut it = Interpreter::new(p.clone());
    let s = it.tick(&SimpleWorld {
        features: vec![nan, 2.0],
        evaluations: vec![],
    });
    assert_eq!(show(&p, &s.commands[0]), "m1");
    assert_eq!(show(&p, &s.commands[1]), "-");
    // A NaN in a priority condition: the clause does not apply.
    assert_eq!(
        run(
            "m1, priority of 3 if not x > 1, priority of -1\n",
            nan,
            false,
            false
        )[0],
        "-"
    );
}

#[test]
fn sensors_are_reported_in_declaration_order_without_repeats() {
    let lib = test_lib();
    let text = "s2\ns1 | out=u\nB, whenever x > 1\nB:\n    s1\n    s2 | out=u\n";
    let p = compile(text, &lib);
    let mut it = Interpreter::new(p.clone());
    let (s1, s2) = (0, 1);
    let (t, u) = (lib.target("t").unwrap(), lib.target("u").unwrap());
    let w = |x: f64| SimpleWorld {
        features: vec![x, 0.0],
        evaluations: vec![],
    };
    assert_eq!(it.tick(&w(0.0)).sensors, vec![(s2, u), (s1, u)]);
    assert_eq!(it.tick(&w(2.0)).sensors, vec![(s2, u), (s1, u), (s1, t)]);
    assert_eq!(it.tick(&w(f64::NAN)).sensors, vec![(s2, u), (s1, u)]);
    // Sensors drive no resource.
    assert!(it.last().commands.iter().all(|c| c.is_none()));
}

#[test]
fn evaluations_receive_target_and_arguments() {
    use playful::library::Literal;
    use playful::World;
    struct W;
    impl World for W {
        fn feature(&self, _: usize) -> f64 {
            0.0
        }
        fn evaluate(&self, eval: usize, target: Option<usize>, args: &[(String, Literal)]) -> bool {
            // `near` (id 2) of target u (id 1) with threshold 0.25 only.
            eval == 2
                && target == Some(1)
                && args == [("threshold".to_string(), Literal::Number(0.25))]
        }
    }
    let lib = test_lib();
    let p = compile(
        "targeting u: tm, whenever near(threshold=0.25)\ntargeting t: tn, whenever near(threshold=0.25)\n",
        &lib,
    );
    let mut it = Interpreter::new(p.clone());
    let s = it.tick(&W);
    assert_eq!(show(&p, &s.commands[0]), "tm u");
    assert_eq!(show(&p, &s.commands[1]), "-");
    let p = compile("targeting u: tm, whenever near\n", &lib);
    let mut it = Interpreter::new(p.clone());
    assert_eq!(show(&p, &it.tick(&W).commands[0]), "-");
}

#[test]
fn branch_parameters_flow_into_arguments() {
    use playful::library::Literal;
    let lib = test_lib();
    let p = compile(
        "B, whenever e | speed=3\nB, whenever not e\nB | speed=1.5 :\n    m1 | speed=speed\n    targeting t: tn | gain=speed\n",
        &lib,
    );
    let mut it = Interpreter::new(p.clone());
    let w = |e: bool| SimpleWorld {
        features: vec![0.0, 0.0],
        evaluations: vec![e],
    };
    let arg = |c: Option<playful::Command>, k: &str| {
        p.arg_sets[c.unwrap().args]
            .iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| v.clone())
    };
    let s = it.tick(&w(true)).clone();
    assert_eq!(arg(s.commands[0], "speed"), Some(Literal::Number(3.0)));
    assert_eq!(arg(s.commands[1], "gain"), Some(Literal::Number(3.0)));
    // The other parameters keep the library's defaults.
    assert_eq!(arg(s.commands[1], "label"), Some(Literal::Str("g".into())));
    assert_eq!(arg(s.commands[1], "flag"), Some(Literal::Bool(true)));
    assert_eq!(
        arg(s.commands[1], "range"),
        Some(Literal::List(vec![1.0, 2.0]))
    );
    let s = it.tick(&w(false)).clone();
    assert_eq!(arg(s.commands[0], "speed"), Some(Literal::Number(1.5)));
    assert_eq!(arg(s.commands[1], "gain"), Some(Literal::Number(1.5)));
    assert_eq!(s.started.len(), 2);
}
