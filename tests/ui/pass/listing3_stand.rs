// The paper's Listing 3 (demonstrator 2) with `targeting stand:` on its last
// statement (as printed, it targets the primitive `waving`: see
// `fail/primitive_as_target.rs`).
use playful_macro::playful;

playful! {
    mod listing3;
    library = pepper;
    script {
        wheels_translation_freeze, whenever d > 4.8
        targeting visitor: go_toward, whenever d in [3.2,4.6]
        targeting stand: go_toward, whenever d in [0.7,3.0]
        targeting visitor: A, whenever d < 5.1
        arm_freeze, whenever d > 4.2
        waving, whenever d in [3.8,4.1]
        targeting stand: pointing_at, whenever d in [0.8,3.7]

        A:
            turning_toward
            looking_at
    }
}

use listing3::{Arm, Target, WheelsTranslation};

struct Visitor(f64);

impl listing3::World for Visitor {
    fn d(&self) -> f64 {
        self.0
    }
}

fn main() {
    let mut b = listing3::Behavior::new();
    let s = b.tick(&Visitor(4.0));
    assert_eq!(s.commands.arm, Some(Arm::Waving));
    assert_eq!(
        s.commands.wheels_translation,
        Some(WheelsTranslation::GoToward { target: Target::Visitor })
    );
    let s = b.tick(&Visitor(2.0));
    assert_eq!(s.commands.arm, Some(Arm::PointToward { target: Target::Stand }));
    assert_eq!(s.stopped.arm, Some(Arm::Waving));
    assert_eq!(s.started.arm, Some(Arm::PointToward { target: Target::Stand }));
    let s = b.tick(&Visitor(6.0));
    assert_eq!(s.commands.wheels_translation, Some(WheelsTranslation::GoStop));
    assert_eq!(s.commands.head, None);
}
