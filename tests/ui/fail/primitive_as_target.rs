// The paper's Listing 3 as printed: `waving` is a primitive, not a target.
use playful_macro::playful;

playful! {
    mod behavior;
    library = pepper;
    script {
        wheels_translation_freeze, whenever d > 4.8
        targeting visitor: go_toward, whenever d in [3.2,4.6]
        targeting stand: go_toward, whenever d in [0.7,3.0]
        targeting visitor: A, whenever d < 5.1
        arm_freeze, whenever d > 4.2
        waving, whenever d in [3.8,4.1]
        targeting waving: pointing_at, whenever d in [0.8,3.7]

        A:
            turning_toward
            looking_at
    }
}

struct Robot;

impl behavior::World for Robot {
    fn d(&self) -> f64 {
        1.0
    }
}

fn main() {
    let mut b = behavior::Behavior::new();
    let step: behavior::Step = b.tick(&Robot);
    let _ = step.commands.head;
}
