// The paper's Listing 2 (demonstrator 1, the stand scenario) against the Pepper library.
use playful_macro::playful;

playful! {
    mod listing2;
    library = pepper;
    script {
        wheels_translation_freeze, whenever d in [2.1,2.5]
        targeting stand: go_toward, whenever d in [0.6,2.0]
        targeting visitor: A, whenever d > 2.7
        targeting intercept: go_toward, whenever d > 2.7
        arm_freeze, whenever d > 4.7
        waving, whenever d in [2.9,4.6]
        targeting stand: B, whenever d < 2.7

        A:
            turning_toward
            looking_at

        B:
            A
            pointing_at
    }
}

use listing2::{Arm, Head, Target, WheelsRotation, WheelsTranslation};

struct Visitor(f64);

impl listing2::World for Visitor {
    fn d(&self) -> f64 {
        self.0
    }
}

fn main() {
    let mut b = listing2::Behavior::new();
    let far = b.tick(&Visitor(5.0));
    assert_eq!(far.commands.arm, Some(Arm::ArmFreeze));
    assert_eq!(
        far.commands.wheels_translation,
        Some(WheelsTranslation::GoToward { target: Target::Intercept })
    );
    assert_eq!(far.commands.head, Some(Head::LookAt { target: Target::Visitor }));
    let near = b.tick(&Visitor(1.0));
    assert_eq!(near.commands.arm, Some(Arm::PointToward { target: Target::Stand }));
    assert_eq!(
        near.commands.wheels_rotation,
        Some(WheelsRotation::TurnToward { target: Target::Stand })
    );
    assert_eq!(near.stopped.arm, Some(Arm::ArmFreeze));
    // NaN: nothing holds.
    let lost = b.tick(&Visitor(f64::NAN));
    assert_eq!(lost.commands, listing2::Commands::NONE);
    assert_eq!(lost.stopped.arm, Some(Arm::PointToward { target: Target::Stand }));
    // Exactly on a bound: intervals include their ends.
    let edge = b.tick(&Visitor(2.5));
    assert_eq!(edge.commands.wheels_translation, Some(WheelsTranslation::GoStop));
}
