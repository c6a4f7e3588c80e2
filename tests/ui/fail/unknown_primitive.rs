// A misspelt primitive: the error points at it and suggests the right name.
use playful_macro::playful;

playful! {
    mod behavior;
    library = pepper;
    script {
        targeting visitor: turn_towrd, whenever d > 2.0
        waving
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
