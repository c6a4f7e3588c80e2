// Two statements on the same resource, same priority, both true at d = 3.5.
use playful_macro::playful;

playful! {
    mod behavior;
    library = pepper;
    script {
        waving, whenever d > 3.0
        arm_freeze, whenever d in [2.0, 4.0]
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
