// A script file that does not exist: the error points at the path.
use playful_macro::playful;

playful! {
    mod behavior;
    library = pepper;
    file = "scripts/no_such_script.pf";
}

fn main() {
    let mut b = behavior::Behavior::new();
    let _step: behavior::Step = b.tick(&());
}

impl behavior::World for () {
    fn d(&self) -> f64 {
        0.0
    }
}
