// Mistakes in the macro's own settings: a misspelt key, an unknown built-in library.
use playful_macro::playful;

playful! {
    mod behavior;
    libary = pepper;
    script {
        waving
    }
}

playful! {
    mod other;
    library = peper;
    script {
        waving
    }
}

fn main() {
    let _ = behavior::Behavior::new();
    let _ = other::Behavior::new();
}
