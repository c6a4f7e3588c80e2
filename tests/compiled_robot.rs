//! The Pepper driven by a behavior compiled with `playful!` moves exactly as
//! when driven by the reference interpreter: bitwise-equal poses at every
//! tick, in the three scenarios (approach, pass-by, return), for
//! demonstrator 2's strategy (and Listing 2's, whose branches differ).

use playful_macro::playful;
use stand_sim::fidelity::Scenario;
use stand_sim::ScriptPolicy;
use stand_sim::Trajectory;

playful! {
    mod demonstrator2;
    library = pepper;
    file = "examples/scripts/demonstrator2.pf";
}

playful! {
    mod listing2;
    library = pepper;
    file = "examples/scripts/listing2.pf";
}

// Each resource's command goes through the canonical names, the same path
// the interpreter's commands take (`stand_sim::apply`).
stand_sim::compiled_policy!(Demonstrator2, demonstrator2);
stand_sim::compiled_policy!(Listing2, listing2);

fn interpreted(text: &str) -> ScriptPolicy {
    let program = playful::compile_str("script", text, &playful::Library::pepper())
        .expect("the script checks");
    ScriptPolicy::new(program).expect("the Pepper runs it")
}

fn assert_bitwise_equal(a: &Trajectory, b: &Trajectory, what: &str) {
    assert_eq!(a.ticks.len(), b.ticks.len(), "{what}: tick counts");
    for (x, y) in a.ticks.iter().zip(&b.ticks) {
        let bits = |t: &stand_sim::Tick| {
            [
                t.pose.position.x,
                t.pose.position.y,
                t.pose.yaw,
                t.head_yaw,
                t.hand.x,
                t.hand.y,
                t.hand.z,
            ]
            .map(f64::to_bits)
        };
        assert_eq!(bits(x), bits(y), "{what}: poses differ at t = {}", x.t);
        assert_eq!(x.commands, y.commands, "{what}: commands at t = {}", x.t);
    }
}

#[test]
fn compiled_demonstrator2_drives_the_pepper_like_the_interpreter() {
    for scenario in Scenario::scripted() {
        for seed in [1, 2] {
            let mut compiled = Demonstrator2(demonstrator2::Behavior::new());
            let mut reference = interpreted(demonstrator2::SCRIPT);
            let a = scenario.run(&mut compiled, seed).expect("compiled run");
            let b = scenario.run(&mut reference, seed).expect("interpreted run");
            assert!(a.ticks.len() > 1000);
            // The strategy does something in every scenario.
            assert!(a.ticks.iter().any(|k| k.commands.translation.is_some()));
            assert_bitwise_equal(&a, &b, &format!("{} seed {seed}", scenario.name()));
        }
    }
}

#[test]
fn compiled_listing2_drives_the_pepper_like_the_interpreter() {
    for scenario in Scenario::scripted() {
        let mut compiled = Listing2(listing2::Behavior::new());
        let mut reference = interpreted(listing2::SCRIPT);
        let a = scenario.run(&mut compiled, 3).expect("compiled run");
        let b = scenario.run(&mut reference, 3).expect("interpreted run");
        assert_bitwise_equal(&a, &b, &scenario.name());
    }
}
