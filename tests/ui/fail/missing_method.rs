// The robot's world state does not implement a method the script needs:
// rustc points at the script's use of `d`.
use playful_macro::playful;

playful! {
    mod behavior;
    library = pepper;
    script {
        waving, whenever d > 2.0
    }
}

struct Robot;

impl behavior::World for Robot {}

fn main() {
    let mut b = behavior::Behavior::new();
    let _ = b.tick(&Robot);
}
