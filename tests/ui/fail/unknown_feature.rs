// A misspelt feature in a comparison.
use playful_macro::playful;

playful! {
    mod behavior;
    library = pepper;
    script {
        waving, whenever dist > 2.0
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
