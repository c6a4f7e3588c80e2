// A mistake in an inline library: the error points at the library's token.
use playful_macro::playful;

playful! {
    mod behavior;
    library {
        resource head
        motor look on hed targeted
    }
    script {
        head_search
    }
}

fn main() {
    let mut b = behavior::Behavior::new();
    let _step: behavior::Step = b.tick(&());
}

impl behavior::World for () {}
