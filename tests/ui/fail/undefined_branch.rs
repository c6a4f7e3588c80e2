// A statement naming a branch that is never defined.
use playful_macro::playful;

playful! {
    mod behavior;
    library = pepper;
    script {
        targeting visitor: A, whenever d > 2.0
        targeting stand: Bee, whenever d < 1.0

        A:
            look_at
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
