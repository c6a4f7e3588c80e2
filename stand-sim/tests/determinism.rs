//! One seed, one run: simulation and capture are reproducible.

use proptest::prelude::*;
use stand_sim::{
    record, simulate, AgentConfig, Behavior, Demonstrator1, Demonstrator2, MocapNoise,
    ScriptedVisitor, StopRule, Trajectory, WorldConfig,
};

fn run(behavior: Behavior, seed: u64, demonstrator: u8) -> Trajectory {
    let world = WorldConfig::default();
    let mut visitor = ScriptedVisitor::sampled(behavior, &world, seed).unwrap();
    let agent = AgentConfig::human(&world, seed);
    let stop = StopRule::duration(8.0);
    match demonstrator {
        1 => simulate(
            &world,
            &mut visitor,
            &agent,
            &mut Demonstrator1::new(),
            &stop,
        ),
        _ => simulate(
            &world,
            &mut visitor,
            &agent,
            &mut Demonstrator2::new(),
            &stop,
        ),
    }
    .unwrap()
}

#[test]
fn same_seed_same_run_and_capture() {
    for behavior in [Behavior::Approach, Behavior::PassBy, Behavior::Return] {
        let a = run(behavior, 21, 1);
        let b = run(behavior, 21, 1);
        assert_eq!(a, b);
        let ra = record(&a, &MocapNoise::seeded(21), "a").unwrap();
        let rb = record(&b, &MocapNoise::seeded(21), "a").unwrap();
        assert_eq!(ra, rb);
        assert_eq!(ra.mocap.to_csv_string(), rb.mocap.to_csv_string());
        assert_ne!(a, run(behavior, 22, 1), "another seed changes the run");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    /// Any seed: the run is reproducible and stays in the corridor's width.
    #[test]
    fn any_seed_is_reproducible_and_bounded(seed in 0u64..10_000, demonstrator in 1u8..3) {
        let a = run(Behavior::Return, seed, demonstrator);
        let b = run(Behavior::Return, seed, demonstrator);
        prop_assert_eq!(&a, &b);
        for tick in &a.ticks {
            prop_assert!(tick.pose.position.y >= 0.25 - 1e-9);
            prop_assert!(tick.pose.position.y <= 2.75 + 1e-9);
            prop_assert!(tick.pose.yaw.abs() <= std::f64::consts::PI + 1e-12);
        }
    }
}
